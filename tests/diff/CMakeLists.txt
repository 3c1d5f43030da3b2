# Differential test of orgsim-run against the GNU reference simulator: every
# C program in cases/ is built at -O0/-O2/-Os and must give the same stdout and
# exit status under both. While the ISS is being completed the test asks for a
# minimum number of passing cases; raise it as the simulator improves (and drop
# --expect-min-pass once every case passes).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
# 333 of 339 pass: the 6 open cases are abort() (reference reports death by
# signal 6, orgsim-run exits 128+6) and a read-after-lseek case where the two
# simulators disagree; both are being looked into.
set(ORGSIM_DIFF_MIN_PASS 333)
add_test(NAME isa_diff
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_diff.py
          --build-dir ${CMAKE_BINARY_DIR}
          --toolchain ${ORGSIM_TOOLCHAIN_DIR}
          --sim "$<TARGET_FILE:orgsim-run> --sandbox {sandbox}"
          --jobs 2
          --expect-min-pass ${ORGSIM_DIFF_MIN_PASS})
set_tests_properties(isa_diff PROPERTIES TIMEOUT 3600 PROCESSORS 2)
