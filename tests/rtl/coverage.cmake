# rtl_coverage: merges the unit testbenches' line coverage and annotates the
# sources (verilator_coverage), then prints the per-file summary that
# docs/rtl.md quotes. Fails when a testbench left no data.
file(GLOB dats ${DIR}/rtl_*.coverage.dat)
list(LENGTH dats n)
if(n EQUAL 0)
  message(FATAL_ERROR "no coverage data in ${DIR} (run rtl_ov7670_video, rtl_ppi_rx, rtl_cam_ppi, rtl_hessian_accel)")
endif()
execute_process(COMMAND ${COVERAGE} --write ${DIR}/rtl_coverage.dat ${dats} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "verilator_coverage --write failed")
endif()
file(REMOVE_RECURSE ${DIR}/rtl_coverage_annotated)
# The data names the sources relative to rtl/.
execute_process(COMMAND ${COVERAGE} --annotate ${DIR}/rtl_coverage_annotated --annotate-min 1
                        ${DIR}/rtl_coverage.dat
                WORKING_DIRECTORY ${SRC}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "verilator_coverage --annotate failed")
endif()
