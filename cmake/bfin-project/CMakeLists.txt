# The bfin-elf half of the build: firmware/ and vision/ cross-compiled with the
# toolchain from tools/bootstrap. Driven from the top-level CMakeLists.txt.
cmake_minimum_required(VERSION 3.25)
project(orgsim_bfin LANGUAGES C ASM)

add_compile_options(-Wall -Wextra)
add_subdirectory(${ORGSIM_SOURCE_DIR}/firmware firmware)
add_subdirectory(${ORGSIM_SOURCE_DIR}/vision vision-bfin)
