# Trace baselines (traces/README.md): for every committed traces/surf_stepN.trace
# (the SURF ladder; tests named stepN) and traces/vision_bench.trace (the
# vision benchmark; tests named vision_bench),
#   trace_check_X          `orgsim trace check` reruns the program (on one
#                          platform module, in-process)
#                          and compares with the baseline (fails on a stage
#                          slower beyond the tolerance, a stage missing or new,
#                          a changed output or setting, an expectation not
#                          met); saves what it recorded
#   trace_rerecord_X       that recording equals the baseline byte for byte
#                          (same build and settings: a deterministic trace)
#   trace_perturbed_X      check fails against doctored copies of the baseline
#                          and of the recording and passes within the tolerance
#                          (check_perturbed.sh)
# The first needs the cross build; the others reuse its recording.
file(GLOB ORGSIM_TRACE_BASELINES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/traces/surf_step*.trace
     ${PROJECT_SOURCE_DIR}/traces/vision_bench*.trace)
foreach(baseline ${ORGSIM_TRACE_BASELINES})
  get_filename_component(name ${baseline} NAME_WE)
  string(REPLACE "surf_step" "step" n ${name})
  set(saved ${CMAKE_CURRENT_BINARY_DIR}/${name}.trace)
  add_test(NAME trace_check_${n}
    COMMAND $<TARGET_FILE:orgsim> trace check ${baseline} --bfin-dir ${ORGSIM_BFIN_DIR} --save ${saved})
  add_test(NAME trace_rerecord_${n}
    COMMAND ${CMAKE_COMMAND} -E compare_files ${baseline} ${saved})
  add_test(NAME trace_perturbed_${n}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_perturbed.sh $<TARGET_FILE:orgsim> ${baseline} ${saved}
            ${CMAKE_CURRENT_BINARY_DIR}/perturbed_${n})
  # the float step runs ~2.3 minutes of host time, twice side by side
  set_tests_properties(trace_check_${n} PROPERTIES TIMEOUT 1200 FIXTURES_SETUP trace_${n})
  set_tests_properties(trace_rerecord_${n} trace_perturbed_${n} PROPERTIES FIXTURES_REQUIRED trace_${n})
endforeach()
# Over 2 minutes of host time each on the platform (the float steps at
# 320 x 240); CI runs them, `ctest -LE slow` leaves them out.
foreach(n step1 step2)
  if(TEST trace_check_${n})
    set_tests_properties(trace_check_${n} PROPERTIES LABELS slow)
  endif()
endforeach()

# The benchmark's platform runs (in-process, forked children, as the
# ladder's): a program that faults, or one that prints no measurement, fails
# `record` and `orgsim bench vision` with exit 1 and writes no trace; the
# real program in the same copied layout passes.
add_test(NAME trace_record_vision_failure
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_vision_failure.sh $<TARGET_FILE:orgsim>
          ${ORGSIM_BFIN_DIR} ${CMAKE_CURRENT_BINARY_DIR}/vision_failure)
set_tests_properties(trace_record_vision_failure PROPERTIES TIMEOUT 300)

# The ladder's platform runs (in-process, forked children): a program that
# faults there fails `record` with its status and message.
add_test(NAME trace_record_platform_failure
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_platform_failure.sh $<TARGET_FILE:orgsim>
          ${ORGSIM_BFIN_DIR} ${CMAKE_CURRENT_BINARY_DIR}/platform_failure)
set_tests_properties(trace_record_platform_failure PROPERTIES TIMEOUT 300)

# The row DMA of step 4 changes where data comes from, not what is computed:
# its recorded frame digests (keypoints, descriptors, matches, inliers,
# corners) equal step 3's, line for line.
if(TEST trace_check_step3 AND TEST trace_check_step4)
  add_test(NAME trace_dma_same_outputs_step4
    COMMAND sh -c "grep '^digest frame' \"$1\" > \"$3\".3 && grep '^digest frame' \"$2\" > \"$3\".4 && test -s \"$3\".3 && cmp \"$3\".3 \"$3\".4 && echo ok: step 4 digests equal step 3"
            sh ${CMAKE_CURRENT_BINARY_DIR}/surf_step3.trace ${CMAKE_CURRENT_BINARY_DIR}/surf_step4.trace
            ${CMAKE_CURRENT_BINARY_DIR}/dma_digests)
  set_tests_properties(trace_dma_same_outputs_step4 PROPERTIES FIXTURES_REQUIRED "trace_step3;trace_step4")
endif()

# Step 7 offloads the detector's Hessian response layers to the FPGA
# accelerator (docs/rtl.md): the same outputs as step 6, every detect stage
# at least twice as fast with the bus and DMA costs included.
if(TEST trace_check_step6 AND TEST trace_check_step7)
  add_test(NAME trace_accel_step7
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_accel_step7.sh
            ${CMAKE_CURRENT_BINARY_DIR}/surf_step6.trace ${CMAKE_CURRENT_BINARY_DIR}/surf_step7.trace
            ${CMAKE_CURRENT_BINARY_DIR}/accel_step7)
  set_tests_properties(trace_accel_step7 PROPERTIES FIXTURES_REQUIRED "trace_step6;trace_step7")
endif()
