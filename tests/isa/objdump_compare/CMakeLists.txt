# The disassembler against bfin-elf-objdump: over the GNU sim Blackfin test
# suite (assembled) and over random words of every encoding group.
add_executable(objdump_compare objdump_compare.cc)
target_link_libraries(objdump_compare PRIVATE orgsim_isa)
target_compile_definitions(objdump_compare PRIVATE
  ORGSIM_TOOLCHAIN_DIR="${ORGSIM_TOOLCHAIN_DIR}" ORGSIM_CACHE="${ORGSIM_CACHE}")

add_test(NAME isa_objdump_compare_suite COMMAND objdump_compare --suite)
set_tests_properties(isa_objdump_compare_suite PROPERTIES TIMEOUT 900)
add_test(NAME isa_objdump_compare_random COMMAND objdump_compare --random 200000 --seed 1)
# A file that does not assemble fails the comparison (exit 1, named), next to
# one that does.
add_test(NAME isa_objdump_compare_unassembled
  COMMAND sh -c "\"$1\" \"$2\" \"$3\" > out.txt 2>&1; rc=$?; cat out.txt; test $rc -eq 1 && grep -q 'did not assemble: .*does_not_assemble.s' out.txt && grep -q 'assembled 1 files, 1 did not assemble' out.txt" sh
          $<TARGET_FILE:objdump_compare> ${CMAKE_CURRENT_SOURCE_DIR}/does_not_assemble.s
          ${PROJECT_SOURCE_DIR}/tests/timing/hwloop.S)

# Over the differential corpus's ELF files (tests/diff: every case at -O0/-O2/-Os,
# newlib included): every executable section, whitespace-normalised. The driver
# compiles the ELFs itself through run_diff.py's cache; the isa_diff_elfs fixture
# (tests/diff) builds them once before this and isa_diff run side by side.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME isa_objdump_diff_corpus
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/diff_corpus.py
          --build-dir ${CMAKE_BINARY_DIR}
          --toolchain ${ORGSIM_TOOLCHAIN_DIR}
          --objdump-compare $<TARGET_FILE:objdump_compare>)
set_tests_properties(isa_objdump_diff_corpus PROPERTIES
  TIMEOUT 1800 FIXTURES_REQUIRED isa_diff_elfs)
