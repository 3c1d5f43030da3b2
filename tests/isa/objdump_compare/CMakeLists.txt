# The disassembler against bfin-elf-objdump: over the GNU sim Blackfin test
# suite (assembled) and over random words of every encoding group.
add_executable(objdump_compare objdump_compare.cc)
target_link_libraries(objdump_compare PRIVATE orgsim_isa)
target_compile_definitions(objdump_compare PRIVATE
  ORGSIM_TOOLCHAIN_DIR="${ORGSIM_TOOLCHAIN_DIR}" ORGSIM_CACHE="${ORGSIM_CACHE}")

add_test(NAME isa_objdump_compare_suite COMMAND objdump_compare --suite)
set_tests_properties(isa_objdump_compare_suite PROPERTIES TIMEOUT 900)
add_test(NAME isa_objdump_compare_random COMMAND objdump_compare --random 200000 --seed 1)
