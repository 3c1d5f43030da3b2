# The firmware runtime's examples (firmware/apps, docs/firmware.md
# "Examples") on the modelled BF537: `orgsim run --firmware X.elf`, its
# console output checked against a host-computed expectation
# (check_firmware.py).
function(orgsim_firmware_test example)
  add_test(NAME firmware_${example}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py
            --orgsim $<TARGET_FILE:orgsim> --elf ${ORGSIM_BFIN_DIR}/firmware/${example}.elf
            --example ${example} ${ARGN})
  set_tests_properties(firmware_${example} PROPERTIES TIMEOUT 300)
endfunction()

orgsim_firmware_test(rt_hello)
# The same from the chip's reset state (no loader set-up: PLL at MSEL 10,
# SDRAM controller off): the runtime's own PLL relock and SDRAM start-up.
add_test(NAME firmware_rt_hello_cold_boot
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py
          --orgsim $<TARGET_FILE:orgsim> --elf ${ORGSIM_BFIN_DIR}/firmware/rt_hello.elf
          --example rt_hello --set module.boot_preset=false)
set_tests_properties(firmware_rt_hello_cold_boot PROPERTIES TIMEOUT 300)
# With the SDRAM pages write-through (DCPLB WT) instead of write-back.
add_test(NAME firmware_rt_hello_write_through
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py
          --orgsim $<TARGET_FILE:orgsim> --elf ${ORGSIM_BFIN_DIR}/firmware/rt_hello_wt.elf
          --example rt_hello)
set_tests_properties(firmware_rt_hello_write_through PROPERTIES TIMEOUT 300)
# The command line after `--` reaches main() as argc/argv (R0 -> scratch
# SRAM string, split by the runtime).
add_test(NAME firmware_rt_hello_args
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py
          --orgsim $<TARGET_FILE:orgsim> --elf ${ORGSIM_BFIN_DIR}/firmware/rt_hello.elf
          --example rt_hello --arg id=2 --arg role=worker --arg mac=3a:15:02:56:44:42)
set_tests_properties(firmware_rt_hello_args PROPERTIES TIMEOUT 300)
orgsim_firmware_test(rt_fault)
orgsim_firmware_test(pll_change)
orgsim_firmware_test(mdma_list)
# Timer 0's output wired to timer 1's input, as on the carrier board.
orgsim_firmware_test(pwm_capture --set "module.timers.wires=0>1")
orgsim_firmware_test(emac_loopback)
orgsim_firmware_test(periph_check --until 5s)
# Any file will do as the serial flash's contents; the host reads the same.
orgsim_firmware_test(spi_flash --flash-image ${PROJECT_SOURCE_DIR}/docs/firmware.md)

# The camera example needs one still picture (every frame the same) and
# the host's conversion of it.
add_executable(camera_expect camera_expect.cc)
target_link_libraries(camera_expect PRIVATE orgsim_models)
set(ORGSIM_CAMERA_TEST_IMAGE /usr/share/doc/opencv-doc/examples/data/baboon.jpg)
if(EXISTS ${ORGSIM_CAMERA_TEST_IMAGE})
  orgsim_firmware_test(camera_capture --camera ${ORGSIM_CAMERA_TEST_IMAGE}
                       --camera-expect $<TARGET_FILE:camera_expect>)
endif()

# Two modules on one Ethernet cable running organism_node (docs/firmware.md
# "Organism protocol"): discovery, one camera image to the worker with the
# host's CRC, and the same with frames lost (retransmission). One TEST per
# process: a SystemC kernel elaborates once.
add_executable(organism_pair_test organism_pair_test.cc)
target_link_libraries(organism_pair_test PRIVATE orgsim_models GTest::gtest)
foreach(t DiscoveryAndOneImage LostFramesAreRetransmitted)
  add_test(NAME firmware_organism_pair_${t}
    COMMAND organism_pair_test ${ORGSIM_BFIN_DIR}/firmware/organism_node.elf
            --gtest_filter=OrganismPair.${t})
  set_tests_properties(firmware_organism_pair_${t} PROPERTIES TIMEOUT 300
                       ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
endforeach()

# The vision bench's kernels on camera frames (firmware/apps/vision_camera,
# docs/vision.md "Camera frames"): the default camera source (the opencv-doc
# samples), every output digest against the host's run of the same kernels
# (vision_bench.c built for the host) on the host's conversion of the
# pictures the firmware captured.
set(ORGSIM_VB_DIR ${PROJECT_SOURCE_DIR}/firmware/apps/vision_bench)
add_executable(vision_camera_host vision_camera_host.cc ${ORGSIM_VB_DIR}/vision_bench.c
               ${ORGSIM_VB_DIR}/vb_scene.c)
target_compile_definitions(vision_camera_host PRIVATE VB_HOST VB_CAMERA)
target_include_directories(vision_camera_host PRIVATE ${ORGSIM_VB_DIR})
target_link_libraries(vision_camera_host PRIVATE orgsim_models orgsim_vision)
add_test(NAME firmware_vision_camera
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_vision_camera.py
          --orgsim $<TARGET_FILE:orgsim> --elf ${ORGSIM_BFIN_DIR}/firmware/vision_camera.elf
          --host $<TARGET_FILE:vision_camera_host>)
set_tests_properties(firmware_vision_camera PROPERTIES TIMEOUT 600)
