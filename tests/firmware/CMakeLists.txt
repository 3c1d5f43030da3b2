# The firmware runtime's examples (firmware/apps, docs/firmware.md
# "Examples") on the modelled BF537: `orgsim run --firmware X.elf`, its
# console output checked against a host-computed expectation
# (check_firmware.py).
foreach(example rt_hello pll_change mdma_list)
  add_test(NAME firmware_${example}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py
            --orgsim $<TARGET_FILE:orgsim> --elf ${ORGSIM_BFIN_DIR}/firmware/${example}.elf
            --example ${example})
  set_tests_properties(firmware_${example} PROPERTIES TIMEOUT 300)
endforeach()
