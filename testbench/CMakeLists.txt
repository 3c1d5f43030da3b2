# The organism top level, scenarios and the `orgsim` command-line tool.
add_executable(orgsim cli/orgsim.cc cli/cli_util.cc cli/bench_vision.cc cli/trace.cc cli/run_module.cc cli/ldr.cc
               cli/platform_run.cc)
target_link_libraries(orgsim PRIVATE orgsim_models)
target_compile_definitions(orgsim PRIVATE
  ORGSIM_VERSION="${PROJECT_VERSION}"
  ORGSIM_DEFAULT_BFIN_DIR="${CMAKE_BINARY_DIR}/bfin")
add_dependencies(orgsim orgsim-run)
