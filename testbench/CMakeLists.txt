# The organism top level, scenarios and the `orgsim` command-line tool.
find_package(yaml-cpp REQUIRED)

# The configuration reader alone (it uses the models' value parsers only).
add_library(orgsim_config STATIC organism/config.cc)
target_include_directories(orgsim_config PUBLIC organism/include)
target_link_libraries(orgsim_config PUBLIC orgsim_models yaml-cpp)

find_package(MPI REQUIRED COMPONENTS CXX)
add_library(orgsim_testbench STATIC organism/organism.cc organism/trace_writer.cc
  organism/mpi_exchange.cc)
target_link_libraries(orgsim_testbench PUBLIC orgsim_config MPI::MPI_CXX)

add_executable(orgsim cli/orgsim.cc cli/cli_util.cc cli/bench_vision.cc cli/trace.cc
  cli/run_module.cc cli/run_organism.cc cli/plot.cc cli/ldr.cc cli/platform_run.cc)
target_link_libraries(orgsim PRIVATE orgsim_testbench)
target_compile_definitions(orgsim PRIVATE
  ORGSIM_VERSION="${PROJECT_VERSION}"
  ORGSIM_DEFAULT_BFIN_DIR="${CMAKE_BINARY_DIR}/bfin")
add_dependencies(orgsim orgsim-run)
# The plotting script beside the binary, where `orgsim plot` looks for it.
configure_file(plot/orgsim_plot.py ${CMAKE_CURRENT_BINARY_DIR}/orgsim_plot.py COPYONLY)
