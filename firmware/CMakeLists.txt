# Bare-metal C for bfin-elf. Built only by the cross build (cmake/bfin-project).

# Programs that run under the standalone ISS (newlib's simulator support,
# -msim) are the smoke tests of the toolchain and of orgsim-run.
add_executable(hello.elf apps/hello/hello.c)
target_compile_options(hello.elf PRIVATE -O2)
target_link_libraries(hello.elf PRIVATE m)
