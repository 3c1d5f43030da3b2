# Booting through the boot ROM model (docs/platform.md "Boot ROM and LDR
# streams"): an LDR stream of a runtime example from `orgsim ldr`, booted
# from the serial and the parallel flash, against `orgsim run --firmware`;
# malformed streams end with the boot ROM's error.
add_test(NAME boot_ldr_rt_hello
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_boot.py
          --orgsim $<TARGET_FILE:orgsim> --elf ${ORGSIM_BFIN_DIR}/firmware/rt_hello.elf
          --init ${ORGSIM_BFIN_DIR}/firmware/boot_sdram_init.elf)
set_tests_properties(boot_ldr_rt_hello PROPERTIES TIMEOUT 600)
