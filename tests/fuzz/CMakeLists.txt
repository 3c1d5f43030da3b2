# libFuzzer targets for the ISS (ORGSIM_FUZZ=ON, clang only). See docs/fuzzing.md.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DORGSIM_FUZZ=ON \
#       -DORGSIM_CROSS=OFF -DORGSIM_WITH_SYSTEMC=OFF
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ORGSIM_FUZZ needs clang: configure with CC=clang CXX=clang++")
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)

# The ISS sources again, instrumented for coverage and the sanitizers (the
# regular orgsim_isa keeps the flags of the rest of the build).
set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
get_target_property(isa_sources orgsim_isa SOURCES)
get_target_property(isa_dir orgsim_isa SOURCE_DIR)
set(isa_fuzz_sources)
foreach(src ${isa_sources})
  if(NOT IS_ABSOLUTE ${src})
    set(src ${isa_dir}/${src})
  endif()
  list(APPEND isa_fuzz_sources ${src})
endforeach()
# CMP tracing lets libFuzzer solve comparisons with constants; it costs about
# a third of the run time. Long campaigns on corpora whose coverage has
# levelled off turn it off (docs/fuzzing.md).
option(ORGSIM_FUZZ_TRACE_CMP "Instrument comparisons for libFuzzer (trace-cmp)" ON)
set(fuzz_coverage -fsanitize=fuzzer-no-link)
if(NOT ORGSIM_FUZZ_TRACE_CMP)
  list(APPEND fuzz_coverage -fno-sanitize-coverage=trace-cmp)
endif()
add_library(orgsim_isa_fuzz STATIC ${isa_fuzz_sources})
target_include_directories(orgsim_isa_fuzz PUBLIC ${isa_dir}/include)
target_compile_options(orgsim_isa_fuzz
  PUBLIC ${fuzz_sanitizers} -fno-omit-frame-pointer -g
  PRIVATE ${fuzz_coverage} -O2)
target_link_options(orgsim_isa_fuzz PUBLIC -fsanitize=fuzzer,address,undefined)

# The harness is sanitized but not coverage-instrumented: its loops are not
# what the fuzzer should explore, and instrumenting them costs.
add_library(orgsim_fuzz_harness STATIC fuzz_harness.cc)
target_include_directories(orgsim_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(orgsim_fuzz_harness PRIVATE -O2)
target_link_libraries(orgsim_fuzz_harness PUBLIC orgsim_isa_fuzz)

set(ORGSIM_FUZZ_TARGETS fuzz_execute fuzz_elf)
foreach(name ${ORGSIM_FUZZ_TARGETS})
  add_executable(${name} ${name}.cc)
  target_compile_options(${name} PRIVATE -O2)
  target_link_libraries(${name} PRIVATE orgsim_fuzz_harness)
endforeach()
# The two execution engines compared on the same code (engine_diff.h).
add_executable(fuzz_engines fuzz_engines.cc engine_diff.cc)
target_compile_options(fuzz_engines PRIVATE -O2)
target_link_libraries(fuzz_engines PRIVATE orgsim_fuzz_harness)

# Seed corpora, generated from the GNU sim test suite (assembled and linked
# with the bfin-elf toolchain) plus a few built-in programs; never committed.
set(ORGSIM_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_custom_command(
  OUTPUT ${ORGSIM_FUZZ_CORPUS}/stamp
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py
          --toolchain ${ORGSIM_TOOLCHAIN_DIR} --out ${ORGSIM_FUZZ_CORPUS}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py
          ${CMAKE_SOURCE_DIR}/tests/robustness/elfgen.py
  COMMENT "Generating fuzz seed corpora"
  VERBATIM)
add_custom_target(fuzz_seeds ALL DEPENDS ${ORGSIM_FUZZ_CORPUS}/stamp)

# Smoke runs: a short fuzzing session on a copy of the seeds (libFuzzer adds
# to its corpus directory); any finding fails the test.
# Input size limits: code up to 512 bytes, ELF files up to 16 KiB (the
# linked suite programs are 5-10 KiB).
set(fuzz_execute_max_len 512)
set(fuzz_elf_max_len 16384)
foreach(name ${ORGSIM_FUZZ_TARGETS})
  string(REPLACE "fuzz_" "" kind ${name})
  add_test(NAME ${name}_smoke
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:${name}>
            ${ORGSIM_FUZZ_CORPUS}/${kind} ${CMAKE_CURRENT_BINARY_DIR}/smoke-${kind} 20000
            ${${name}_max_len})
  set_tests_properties(${name}_smoke PROPERTIES TIMEOUT 1800)
endforeach()
add_test(NAME fuzz_engines_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:fuzz_engines>
          ${ORGSIM_FUZZ_CORPUS}/execute ${CMAKE_CURRENT_BINARY_DIR}/smoke-engines 20000
          ${fuzz_execute_max_len})
set_tests_properties(fuzz_engines_smoke PROPERTIES TIMEOUT 1800)
