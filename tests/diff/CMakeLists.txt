# Differential test of orgsim-run against the GNU reference simulator: every
# C program in cases/ is built at -O0/-O2/-Os and must give the same stdout and
# exit status under both. While the ISS is being completed the test asks for a
# minimum number of passing cases; raise it as the simulator improves (and drop
# --expect-min-pass once every case passes).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
# 354 of 357 pass: the open case is sys_file_lowlevel (read after lseek:
# orgsim-run reads 4 bytes, the reference 0), at all three optimisation levels.
set(ORGSIM_DIFF_MIN_PASS 354)
add_test(NAME isa_diff
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_diff.py
          --build-dir ${CMAKE_BINARY_DIR}
          --toolchain ${ORGSIM_TOOLCHAIN_DIR}
          --sim "$<TARGET_FILE:orgsim-run> --sandbox {sandbox}"
          --jobs 2
          --expect-min-pass ${ORGSIM_DIFF_MIN_PASS})
set_tests_properties(isa_diff PROPERTIES TIMEOUT 3600 PROCESSORS 2)
