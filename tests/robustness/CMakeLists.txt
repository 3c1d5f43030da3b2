# orgsim-run on bad input: every case must end with the exit status
# documented in isa/run/orgsim_run.cc and a clear report, never a crash.
# The inputs are generated at test time (elfgen.py); no toolchain needed.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(ORGSIM_ROBUSTNESS_CASES
  truncated_header truncated_program_headers truncated_segment empty_file missing_file
  wrong_machine segment_outside_file segment_size_wraps segment_in_unmapped_memory
  random_bytes random_bytes_with_elf_magic random_code jump_to_unmapped load_from_unmapped
  misaligned_load infinite_loop illegal_instruction double_fault bad_command_line)
foreach(case ${ORGSIM_ROBUSTNESS_CASES})
  add_test(NAME robustness_${case}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_robustness.py
            --orgsim-run $<TARGET_FILE:orgsim-run> ${case})
  set_tests_properties(robustness_${case} PROPERTIES TIMEOUT 300)
endforeach()

# `orgsim run --firmware` on bad input: the same promise for the platform.
if(ORGSIM_WITH_SYSTEMC)
  set(ORGSIM_PLATFORM_ROBUSTNESS_CASES
    missing_file truncated_header unknown_option unknown_property bad_property_value bad_until
    missing_camera_source illegal_instruction double_fault idle_forever)
  foreach(case ${ORGSIM_PLATFORM_ROBUSTNESS_CASES})
    add_test(NAME platform_robustness_${case}
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_platform_robustness.py
              --orgsim $<TARGET_FILE:orgsim> ${case})
    set_tests_properties(platform_robustness_${case} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
