cmake_minimum_required(VERSION 3.25)
project(orgsim VERSION 0.1.0 LANGUAGES C CXX)

# One build: host C++ (simulator, tests, tools) and, as an external project
# driven from here, the bfin-elf cross build of firmware/ and vision/.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ORGSIM_WERROR "Treat warnings as errors" OFF)
option(ORGSIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(ORGSIM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(ORGSIM_CROSS "Cross-build firmware/ and vision/ for bfin-elf" ON)
option(ORGSIM_WITH_SYSTEMC "Build the SystemC models" ON)

set(ORGSIM_CACHE "$ENV{HOME}/.cache/orgsim" CACHE PATH "orgsim cache root (toolchain)")
if(DEFINED ENV{ORGSIM_CACHE})
  set(ORGSIM_CACHE "$ENV{ORGSIM_CACHE}" CACHE PATH "" FORCE)
endif()
set(ORGSIM_TOOLCHAIN_DIR "${ORGSIM_CACHE}/toolchain" CACHE PATH "bfin-elf toolchain prefix")

# ccache when present: rebuilds of unchanged sources in another checkout or
# build folder (CI's warm runs, several worktrees) come from its cache.
find_program(ORGSIM_CCACHE ccache)
if(ORGSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${ORGSIM_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ORGSIM_CCACHE})
endif()

add_compile_options(-Wall -Wextra)
if(ORGSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(ORGSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
include(cmake/OrgsimHelpers.cmake)

find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)

add_subdirectory(isa)
add_subdirectory(vision)
# The organism protocol engine for the host tests (the firmware build adds
# the same folder for bfin-elf).
add_subdirectory(firmware/organism)
add_subdirectory(testbench)
if(ORGSIM_WITH_SYSTEMC)
  add_subdirectory(models)
  add_subdirectory(rtl)
endif()

# --- cross build -----------------------------------------------------------
if(ORGSIM_CROSS)
  include(ExternalProject)
  ExternalProject_Add(bfin
    SOURCE_DIR ${CMAKE_SOURCE_DIR}/cmake/bfin-project
    BINARY_DIR ${CMAKE_BINARY_DIR}/bfin
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/cmake/bfin-elf.cmake
      -DORGSIM_TOOLCHAIN_DIR=${ORGSIM_TOOLCHAIN_DIR}
      -DORGSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR}
      -DCMAKE_BUILD_TYPE=Release
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  set(ORGSIM_BFIN_DIR ${CMAKE_BINARY_DIR}/bfin CACHE INTERNAL "")

  # ISS speed benchmark (docs/performance.md): `ninja bench_iss` runs the
  # firmware/bench workloads under orgsim-run and bfin-elf-run. Not part of
  # `all`, not a test.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    set(ORGSIM_BENCH_REPS 3 CACHE STRING "bench_iss: orgsim-run repetitions per mode")
    add_custom_target(bench_iss
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/bench-iss
              --build-dir ${CMAKE_BINARY_DIR}
              --orgsim-run $<TARGET_FILE:orgsim-run>
              --bfin-elf-run ${ORGSIM_TOOLCHAIN_DIR}/bin/bfin-elf-run
              --reps ${ORGSIM_BENCH_REPS}
              --json ${CMAKE_BINARY_DIR}/bench-iss.json
      USES_TERMINAL VERBATIM)
    add_dependencies(bench_iss orgsim-run bfin)
    # RTL camera path against the TLM path (docs/rtl.md "Speed"): not a test.
    if(ORGSIM_WITH_SYSTEMC)
      add_custom_target(bench_rtl_camera
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/bench-rtl-camera
                --build-dir ${CMAKE_BINARY_DIR} --reps ${ORGSIM_BENCH_REPS}
                --json ${CMAKE_BINARY_DIR}/bench-rtl-camera.json
        USES_TERMINAL VERBATIM)
      add_dependencies(bench_rtl_camera orgsim bfin)
    endif()
    # Platform overhead against the ISS alone (docs/performance.md,
    # "Platform"): `ninja bench_platform`. Not part of `all`, not a test.
    add_custom_target(bench_platform
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/bench-platform
              --build-dir ${CMAKE_BINARY_DIR} --reps ${ORGSIM_BENCH_REPS}
      USES_TERMINAL VERBATIM)
    add_dependencies(bench_platform orgsim-run orgsim bfin)
    # Organism speed for 1, 2, 4 and 16 modules (docs/performance.md,
    # "Organism"): `ninja bench_organism`.
    add_custom_target(bench_organism
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/bench-organism
              --orgsim $<TARGET_FILE:orgsim> --work ${CMAKE_BINARY_DIR}/bench-organism
      USES_TERMINAL VERBATIM)
    add_dependencies(bench_organism orgsim bfin)
  endif()
endif()

add_subdirectory(tests)
