# Host tests. ISA tests assemble snippets with the bfin-elf toolchain.
add_library(orgsim_asm_harness STATIC isa/asm_harness.cc)
target_link_libraries(orgsim_asm_harness PUBLIC orgsim_isa)
target_compile_definitions(orgsim_asm_harness PUBLIC ORGSIM_TOOLCHAIN_DIR="${ORGSIM_TOOLCHAIN_DIR}")
target_include_directories(orgsim_asm_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Every tests/isa/test_*.cc is one GoogleTest executable.
file(GLOB ORGSIM_ISA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/isa/test_*.cc)
foreach(src ${ORGSIM_ISA_TESTS})
  get_filename_component(name ${src} NAME_WE)
  orgsim_gtest(isa_${name} SOURCES ${src} LIBS orgsim_asm_harness)
endforeach()

if(ORGSIM_WITH_SYSTEMC)
  # RTL blocks through Verilator.
  orgsim_gtest(rtl_cam_timing SOURCES rtl/test_cam_timing.cc LIBS orgsim_rtl_cam_timing)
  # Verilator's runtime headers are not -Wextra clean.
  target_compile_options(rtl_cam_timing PRIVATE -Wno-unused-parameter)
  # Unit testbenches of the camera/PPI blocks (docs/rtl.md): one CTest per
  # program so that each writes its line coverage once, for rtl_coverage.
  foreach(block ov7670_video ppi_rx cam_ppi hessian_accel)
    add_executable(rtl_${block} rtl/test_${block}.cc)
    target_link_libraries(rtl_${block} PRIVATE orgsim_rtl_${block}_cov GTest::gtest)
    target_include_directories(rtl_${block} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/rtl)
    target_compile_options(rtl_${block} PRIVATE -Wno-unused-parameter)
    add_test(NAME rtl_${block} COMMAND rtl_${block})
    set_tests_properties(rtl_${block} PROPERTIES
      ENVIRONMENT ORGSIM_RTL_COVERAGE=${CMAKE_CURRENT_BINARY_DIR}/rtl_${block}.coverage.dat
      FIXTURES_SETUP rtl_coverage_data)
  endforeach()
  # The connector's host cost alone, for `valgrind --tool=callgrind`
  # (docs/rtl.md "Speed"); not a test.
  add_executable(rtl_bench_cam_ppi rtl/bench_cam_ppi.cc)
  target_link_libraries(rtl_bench_cam_ppi PRIVATE orgsim_rtl_cam_ppi)
  target_compile_options(rtl_bench_cam_ppi PRIVATE -Wno-unused-parameter)
  # The accelerator's testbench compares with vision's C and shares the
  # firmware driver's register map.
  target_link_libraries(rtl_hessian_accel PRIVATE orgsim_vision)
  target_include_directories(rtl_hessian_accel PRIVATE ${PROJECT_SOURCE_DIR}/firmware/runtime/include)
  # The capture example through the TLM and the RTL camera path, for every
  # output size and both sync polarities (docs/rtl.md "Equivalence").
  add_executable(rtl_camera_equivalence rtl/test_camera_equivalence.cc)
  target_link_libraries(rtl_camera_equivalence PRIVATE orgsim_models GTest::gtest)
  # Declared here as in tests/vision/ (added later), or a first configure
  # would see it empty and leave the equivalence tests out.
  set(ORGSIM_OPENCV_DATA "/usr/share/doc/opencv-doc/examples/data" CACHE PATH
      "opencv-doc sample images (Debian package opencv-doc)")
  set(ORGSIM_RTL_PICTURE ${ORGSIM_OPENCV_DATA}/baboon.jpg)
  if(ORGSIM_CROSS AND EXISTS ${ORGSIM_RTL_PICTURE})
    foreach(size vga qvga qqvga)
      foreach(sync high low)
        add_test(NAME rtl_camera_equivalence_${size}_${sync}
          COMMAND rtl_camera_equivalence ${ORGSIM_BFIN_DIR}/firmware/camera_capture.elf
                  ${ORGSIM_RTL_PICTURE} ${size} ${sync})
        set_tests_properties(rtl_camera_equivalence_${size}_${sync} PROPERTIES TIMEOUT 300
                             ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
      endforeach()
    endforeach()
  endif()
  # One module on the RTL camera and the FPGA accelerator through `orgsim
  # run` (testbench/configs/single_rtl_camera_accel.yaml, docs/rtl.md).
  if(ORGSIM_CROSS)
    add_test(NAME rtl_config_camera_accel
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/rtl/check_camera_accel.sh $<TARGET_FILE:orgsim>
              ${PROJECT_SOURCE_DIR}/testbench/configs/single_rtl_camera_accel.yaml
              ${CMAKE_CURRENT_BINARY_DIR}/camera_accel)
    set_tests_properties(rtl_config_camera_accel PROPERTIES TIMEOUT 600
                         ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
    # Skipping the accelerator's quiet clocks is exact; bad accel properties
    # are refused (tests/rtl/check_accel_runs.sh).
    foreach(check "skip_quiet_exact|skip" "bad_properties|bad")
      string(REPLACE "|" ";" parts "${check}")
      list(GET parts 0 name)
      list(GET parts 1 mode)
      add_test(NAME rtl_accel_${name}
        COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/rtl/check_accel_runs.sh ${mode} $<TARGET_FILE:orgsim>
                ${ORGSIM_BFIN_DIR}/firmware/accel_camera.elf ${CMAKE_CURRENT_BINARY_DIR}/accel_${name})
      set_tests_properties(rtl_accel_${name} PROPERTIES TIMEOUT 600
                           ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
    endforeach()
  endif()
  # verilator --lint-only -Wall of every block and of the top (no waivers
  # beyond the `unused_ok` wires naming the bits a block does not use).
  foreach(lint
      "camera/cam_timing.v"
      "camera/ov7670_video.sv"
      "ppi/ppi_rx.sv ppi/ppi_rx_core.sv"
      "top/cam_ppi.sv camera/ov7670_video.sv ppi/ppi_rx_core.sv"
      "accel/hessian_accel.sv")
    separate_arguments(srcs UNIX_COMMAND "${lint}")
    list(GET srcs 0 first)
    get_filename_component(block ${first} NAME_WE)
    add_test(NAME rtl_lint_${block}
      COMMAND ${ORGSIM_VERILATOR} --lint-only -Wall ${srcs}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/rtl)
  endforeach()
  # Line coverage of the unit testbenches, annotated into the build tree;
  # the summary goes to docs/rtl.md.
  if(ORGSIM_VERILATOR_COVERAGE)
    add_test(NAME rtl_coverage
      COMMAND ${CMAKE_COMMAND} -DCOVERAGE=${ORGSIM_VERILATOR_COVERAGE}
              -DDIR=${CMAKE_CURRENT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}/rtl
              -P ${CMAKE_CURRENT_SOURCE_DIR}/rtl/coverage.cmake)
    set_tests_properties(rtl_coverage PROPERTIES FIXTURES_REQUIRED rtl_coverage_data)
  endif()

  # SystemC models: SystemC owns main() and calls sc_main, so these link
  # gtest without its main and run as one CTest test each.
  file(GLOB ORGSIM_MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/test_*.cc)
  foreach(src ${ORGSIM_MODEL_TESTS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(models_${name} ${src})
    target_link_libraries(models_${name} PRIVATE orgsim_models orgsim_asm_harness GTest::gtest)
    add_test(NAME models_${name} COMMAND models_${name})
    set_tests_properties(models_${name} PROPERTIES ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
  endforeach()
  # The capture test reads its pcapng files with the real tshark (a
  # dependency, tools/bootstrap installs it); without it the test fails.
  find_program(ORGSIM_TSHARK tshark)
  target_compile_definitions(models_test_pcapng PRIVATE ORGSIM_TSHARK="${ORGSIM_TSHARK}")
  # One platform module with the GNU simulator's conventions, for the GNU
  # suite's tests that need platform devices (models_gnu_suite_mdma).
  add_executable(models_platform_run models/platform_run.cc)
  target_link_libraries(models_platform_run PRIVATE orgsim_models)
endif()

# bfin-elf-gdb (built by tools/bootstrap) against `orgsim run --gdb`.
if(ORGSIM_CROSS AND ORGSIM_WITH_SYSTEMC AND Python3_FOUND)
  add_test(NAME gdb_batch
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gdb/gdb_batch.py
            $<TARGET_FILE:orgsim> ${ORGSIM_TOOLCHAIN_DIR}/bin/bfin-elf-gdb
            ${ORGSIM_BFIN_DIR}/firmware/gdb_target.elf)
  set_tests_properties(gdb_batch PROPERTIES TIMEOUT 300)
endif()

# -msim programs on one platform module: the same output as on the ISS.
if(ORGSIM_CROSS AND ORGSIM_WITH_SYSTEMC)
  foreach(prog hello bench/bench_dsp bench/bench_control)
    get_filename_component(name ${prog} NAME)
    add_test(NAME platform_same_as_iss_${name}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/platform/same_as_iss.sh $<TARGET_FILE:orgsim>
              $<TARGET_FILE:orgsim-run> ${ORGSIM_BFIN_DIR}/firmware/${prog}.elf)
    set_tests_properties(platform_same_as_iss_${name} PROPERTIES TIMEOUT 600)
  endforeach()
endif()

# Toolchain and bootstrap acceptance.
add_test(NAME toolchain_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/toolchain_smoke.sh ${ORGSIM_TOOLCHAIN_DIR}
          ${CMAKE_SOURCE_DIR}/firmware/apps/hello/hello.c
          ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/hello.expected)
add_test(NAME bootstrap_warm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/bootstrap_warm.sh ${CMAKE_SOURCE_DIR})
add_test(NAME bootstrap_broken_step
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/bootstrap_broken_step.sh ${CMAKE_SOURCE_DIR})
# Both run apt/dpkg; never at the same time as each other.
set_tests_properties(bootstrap_warm bootstrap_broken_step PROPERTIES RESOURCE_LOCK apt)

# Vision library host tests (OpenCV references).
add_subdirectory(vision)

# Disassembler vs bfin-elf-objdump (tests/isa/objdump_compare).
add_subdirectory(isa/objdump_compare)

# C programs run under orgsim-run and the reference simulator.
add_subdirectory(diff)

# Calibration benchmarks of the cycle model (tests/timing, docs/timing.md).
add_subdirectory(timing)

# The ISS's two execution engines on whole programs (docs/performance.md,
# "Fast engine"): every firmware/bench workload with the cycle model on and
# off, the vision benchmark and a SURF ladder step as `orgsim trace` runs
# them, each under --engine reference and --engine fast with identical
# stdout, exit status and --stats.
if(ORGSIM_CROSS AND Python3_FOUND)
  function(orgsim_engines_agree name)
    add_test(NAME isa_engines_agree_${name}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/isa/engines/engines_agree.py
              $<TARGET_FILE:orgsim-run> ${ARGN})
    set_tests_properties(isa_engines_agree_${name} PROPERTIES TIMEOUT 1800)
  endfunction()
  foreach(workload control dsp image softfloat)
    foreach(timing on off)
      orgsim_engines_agree(bench_${workload}_timing_${timing} --timing ${timing}
        -- ${ORGSIM_BFIN_DIR}/firmware/bench/bench_${workload}.elf)
    endforeach()
  endforeach()
  set(operating --environment operating --caches all --cpu-mhz 500)
  orgsim_engines_agree(vision_bench ${operating} --timing on
    -- ${ORGSIM_BFIN_DIR}/firmware/vision_bench.elf kernels=all sizes=160x120
       placements=sdram,l1 hs_iterations=10)
  foreach(timing on off)
    orgsim_engines_agree(surf_ladder_step5_timing_${timing} ${operating} --timing ${timing}
      -- ${ORGSIM_BFIN_DIR}/firmware/surf_ladder/surf_ladder_step5.elf)
  endforeach()
endif()

# Random code under both engines, compared state for state (docs/fuzzing.md,
# "Engines compared"); the fuzz harness's memory map, without libFuzzer.
add_library(orgsim_engine_diff STATIC fuzz/fuzz_harness.cc fuzz/engine_diff.cc)
target_include_directories(orgsim_engine_diff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
target_link_libraries(orgsim_engine_diff PUBLIC orgsim_isa)
add_executable(isa_engines_random fuzz/engines_random.cc)
target_link_libraries(isa_engines_random PRIVATE orgsim_engine_diff)
add_test(NAME isa_engines_random COMMAND isa_engines_random --programs 3000)
set_tests_properties(isa_engines_random PROPERTIES TIMEOUT 900)

# Bad-input handling of orgsim-run (tests/robustness) and, with
# ORGSIM_FUZZ=ON (clang), the libFuzzer targets and their smoke runs.
add_subdirectory(robustness)
if(ORGSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# The GNU simulator's Blackfin test suite (gdb sim/testsuite/bfin) on
# orgsim-run with the cycle model on, judged by name: only the tests listed in
# isa/gnu_suite/expected_failures.txt (the 4 memory-DMA .c tests, which need
# the platform DMA controller; the suite's 4 xfails) may fail, and they must
# (a listed test that passes is reported and fails the test, so the list stays
# true); also at least --expect-min-pass tests pass (823 of 831). The suite
# comes from design verification with ideal
# memory, and its core-timer tests count cycles between interrupts: with code
# fetched uncached from SDRAM their handlers outlast the timer period, so the
# suite runs with both L1 caches on over external memory (--caches all).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME isa_gnu_suite
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/isa/gnu_suite/run_suite.py
            --sim "$<TARGET_FILE:orgsim-run> --caches all"
            --toolchain-dir ${ORGSIM_TOOLCHAIN_DIR}
            --build-dir ${CMAKE_CURRENT_BINARY_DIR}/gnu-suite
            --jobs 2 --expect-min-pass 823
            --expected-failures ${CMAKE_CURRENT_SOURCE_DIR}/isa/gnu_suite/expected_failures.txt)
  set_tests_properties(isa_gnu_suite PROPERTIES TIMEOUT 3600)
  # The judging itself: an unlisted failure, a listed test that passes and a
  # listed name the suite lacks each fail the run (fake results, then two real
  # tests through --filter).
  add_test(NAME isa_gnu_suite_judging
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/isa/gnu_suite/test_judging.py
            --sim "$<TARGET_FILE:orgsim-run> --caches all"
            --toolchain-dir ${ORGSIM_TOOLCHAIN_DIR}
            --build-dir ${CMAKE_CURRENT_BINARY_DIR}/gnu-suite-judging
            --expected-failures ${CMAKE_CURRENT_SOURCE_DIR}/isa/gnu_suite/expected_failures.txt)
  set_tests_properties(isa_gnu_suite_judging PROPERTIES TIMEOUT 300)
  # The suite's four memory-DMA tests need a DMA controller: on the SystemC
  # platform (one Bf537Module with the DMA model) every one must pass. They
  # stay in expected_failures.txt because isa_gnu_suite runs orgsim-run,
  # which has no DMA.
  if(ORGSIM_WITH_SYSTEMC)
    add_test(NAME models_gnu_suite_mdma
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/isa/gnu_suite/run_suite.py
              --sim "$<TARGET_FILE:models_platform_run>"
              --toolchain-dir ${ORGSIM_TOOLCHAIN_DIR}
              --build-dir ${CMAKE_CURRENT_BINARY_DIR}/gnu-suite-platform
              --jobs 2 --filter "^mdma-" --expect-min-pass 4)
    set_tests_properties(models_gnu_suite_mdma PROPERTIES TIMEOUT 600
                         ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
  endif()
endif()

# The cross-built smoke program on orgsim's own ISS, directly and through the
# `orgsim` front end (the README's main job).
if(ORGSIM_CROSS)
  add_test(NAME firmware_hello_on_iss
    COMMAND sh -c "\"$1\" \"$2\" > out.txt && diff -u \"$3\" out.txt" sh
            $<TARGET_FILE:orgsim-run> ${ORGSIM_BFIN_DIR}/firmware/hello.elf
            ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/hello.expected)
  add_test(NAME orgsim_demo
    COMMAND sh -c "\"$1\" demo > demo.txt && grep -qx 'fib(80) = 23416728348467685' demo.txt && grep -qx 'orgsim demo: program exited with status 0' demo.txt && grep -q '^path_finder  *320x240  *sdram  *[0-9,]*  ' demo.txt" sh
            $<TARGET_FILE:orgsim>)
  add_test(NAME orgsim_cli_rejects_unknown_command
    COMMAND sh -c "\"$1\" frobnicate 2> err.txt; test $? -eq 125 && grep -q \"unknown command 'frobnicate'\" err.txt" sh
            $<TARGET_FILE:orgsim>)
endif()

# The vision kernels cross-built and run on the ISS, bit-identical to the host
# build of the same kernels.
if(ORGSIM_CROSS)
  add_subdirectory(vision_bfin)
endif()

# `orgsim bench vision` (docs/vision.md "Benchmark"): structure of its output,
# deterministic and plausible simulated cycle counts.
if(ORGSIM_CROSS AND Python3_FOUND)
  add_test(NAME orgsim_bench_vision
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_vision/check_bench_vision.py
            --orgsim $<TARGET_FILE:orgsim> --bfin-dir ${ORGSIM_BFIN_DIR}
            --work ${CMAKE_CURRENT_BINARY_DIR}/bench_vision)
  set_tests_properties(orgsim_bench_vision PROPERTIES TIMEOUT 600)
endif()

# orgsim_fastfp, the fast float library: its C model against the host's
# float and, with the cross build, the library against libgcc's soft float.
add_subdirectory(fastfp)

# The organism protocol engine (firmware/organism), host build: frames,
# checksum, command-line keys, engines on a simulated lossy network.
orgsim_gtest(firmware_organism_proto SOURCES firmware/test_organism_proto.cc
             LIBS orgsim_organism_proto)

# The firmware runtime's examples on the modelled BF537 (tests/firmware,
# docs/firmware.md "Examples").
if(ORGSIM_CROSS AND ORGSIM_WITH_SYSTEMC AND Python3_FOUND)
  add_subdirectory(firmware)
endif()

# Trace baselines of the SURF ladder and the vision benchmark (traces/,
# `orgsim trace check`).
if(ORGSIM_CROSS)
  add_subdirectory(trace)
endif()

# The mutation check (docs/testing.md): mutates a copy of the committed tree one
# change at a time and shows that a test fails for each. Slow (a full build and
# several rebuilds), so registered only on request.
option(ORGSIM_MUTATION_CHECK "Register the slow mutation_check CTest (docs/testing.md)" OFF)
if(ORGSIM_MUTATION_CHECK AND ORGSIM_CROSS AND Python3_FOUND)
  add_test(NAME mutation_check
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/mutation-check
            --work ${CMAKE_CURRENT_BINARY_DIR}/mutation --toolchain ${ORGSIM_TOOLCHAIN_DIR})
  set_tests_properties(mutation_check PROPERTIES LABELS slow TIMEOUT 7200)
endif()

# Booting an LDR stream through the boot ROM model (tests/boot).
if(ORGSIM_CROSS AND ORGSIM_WITH_SYSTEMC AND Python3_FOUND)
  add_subdirectory(boot)
endif()

# The organism (testbench/organism): configuration reader, and whole organisms
# of cross-built firmware through `orgsim run CONFIG.yaml`.
if(ORGSIM_WITH_SYSTEMC)
  add_executable(organism_test_config organism/test_config.cc)
  target_link_libraries(organism_test_config PRIVATE orgsim_config GTest::gtest)
  target_compile_definitions(organism_test_config PRIVATE
    ORGSIM_TEST_FIRMWARE_DIR="${ORGSIM_BFIN_DIR}/firmware")
  add_test(NAME organism_config COMMAND organism_test_config)
endif()
if(ORGSIM_CROSS AND ORGSIM_WITH_SYSTEMC AND Python3_FOUND)
  foreach(case discovery power_fault image_loss determinism sync_quantum bad_config sigint plot)
    add_test(NAME organism_${case}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/organism/check_organism.py
              --orgsim $<TARGET_FILE:orgsim>
              --configs ${CMAKE_SOURCE_DIR}/testbench/configs
              --tests ${CMAKE_CURRENT_SOURCE_DIR}/organism/configs
              --firmware ${ORGSIM_BFIN_DIR}/firmware/organism_node.elf
              --work ${CMAKE_CURRENT_BINARY_DIR}/organism ${case})
    set_tests_properties(organism_${case} PROPERTIES TIMEOUT 600 LABELS organism
                         ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
  endforeach()
endif()
if(ORGSIM_CROSS AND ORGSIM_WITH_SYSTEMC AND Python3_FOUND)
  add_test(NAME organism_gdb
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/organism/gdb_organism.py
            $<TARGET_FILE:orgsim> ${ORGSIM_TOOLCHAIN_DIR}/bin/bfin-elf-gdb
            ${CMAKE_SOURCE_DIR}/testbench/configs/organism4.yaml
            ${ORGSIM_BFIN_DIR}/firmware/organism_node.elf ${CMAKE_CURRENT_BINARY_DIR}/organism)
  set_tests_properties(organism_gdb PROPERTIES TIMEOUT 300 LABELS organism
                       ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
endif()
# Organisms over Open MPI ranks (docs/scale.md): byte-identical to one process,
# and a killed rank.
if(ORGSIM_CROSS AND ORGSIM_WITH_SYSTEMC AND Python3_FOUND)
  foreach(cfg organism4 line16)
    add_test(NAME organism_ranks_${cfg}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/organism/check_ranks.py
              --orgsim $<TARGET_FILE:orgsim> --work ${CMAKE_CURRENT_BINARY_DIR}/organism
              same ${CMAKE_SOURCE_DIR}/testbench/configs/${cfg}.yaml 0.25s)
    set_tests_properties(organism_ranks_${cfg} PROPERTIES TIMEOUT 900 LABELS "organism;mpi"
                         RUN_SERIAL TRUE ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
  endforeach()
  # A power fault on one rank seen by the others as in one process.
  add_test(NAME organism_ranks_power_fault
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/organism/check_ranks.py
            --orgsim $<TARGET_FILE:orgsim> --work ${CMAKE_CURRENT_BINARY_DIR}/organism
            same ${CMAKE_CURRENT_SOURCE_DIR}/organism/configs/power_fault.yaml 6s)
  set_tests_properties(organism_ranks_power_fault PROPERTIES TIMEOUT 900 LABELS "organism;mpi"
                       RUN_SERIAL TRUE ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
  add_test(NAME organism_ranks_killed
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/organism/check_ranks.py
            --orgsim $<TARGET_FILE:orgsim> --work ${CMAKE_CURRENT_BINARY_DIR}/organism
            killed ${CMAKE_SOURCE_DIR}/testbench/configs/organism4.yaml)
  set_tests_properties(organism_ranks_killed PROPERTIES TIMEOUT 900 LABELS "organism;mpi"
                       RUN_SERIAL TRUE ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
endif()
