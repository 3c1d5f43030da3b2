# Bare-metal C for bfin-elf. Built only by the cross build (cmake/bfin-project).

# Programs that run under the standalone ISS (newlib's simulator support,
# -msim) are the smoke tests of the toolchain and of orgsim-run.
add_executable(hello.elf apps/hello/hello.c)
target_compile_options(hello.elf PRIVATE -O2)
target_link_libraries(hello.elf PRIVATE m)

# The GDB server's batch test (tests/gdb): unoptimised, with debug info.
add_executable(gdb_target.elf apps/gdb_target/gdb_target.c)
target_compile_options(gdb_target.elf PRIVATE -O0 -g)

# The vision kernels on the ISS, compared bit for bit with the host build
# (tests/vision_bfin).
add_executable(vision_check.elf apps/vision_check/vision_check.c apps/vision_check/vc_suite.c)
target_compile_options(vision_check.elf PRIVATE -O2)
target_link_libraries(vision_check.elf PRIVATE orgsim_vision)

# ISS speed benchmark workloads (tools/bench-iss, docs/performance.md): fixed
# programs under newlib's simulator support, each printing a checksum.
foreach(bench control dsp softfloat)
  add_executable(bench_${bench}.elf bench/bench_${bench}.c)
  target_compile_options(bench_${bench}.elf PRIVATE -O2)
  set_target_properties(bench_${bench}.elf PROPERTIES RUNTIME_OUTPUT_DIRECTORY bench)
endforeach()
add_executable(bench_image.elf bench/bench_image.c)
target_compile_options(bench_image.elf PRIVATE -O2)
target_link_libraries(bench_image.elf PRIVATE orgsim_vision)
set_target_properties(bench_image.elf PROPERTIES RUNTIME_OUTPUT_DIRECTORY bench)

# Per-frame cycle counts of the vision kernels (`orgsim bench vision`,
# docs/vision.md "Benchmark"): bare metal in the operating environment (a
# platform module or orgsim-run), with its own start-up and memory layout
# (frames in SDRAM or in L1 data SRAM). -nostdlib: only libc's string
# functions and libgcc; a call into newlib's system-call layer would fail to
# link. vision_bench_rc_fault.elf is the same program with sobel's status
# forced to OSV_ERR_SCRATCH (-3), for the tests of how `orgsim bench vision`
# and `orgsim trace` treat a kernel that returns an error.
set(ORGSIM_VB_DIR ${CMAKE_CURRENT_SOURCE_DIR}/apps/vision_bench)
foreach(vb vision_bench vision_bench_rc_fault)
  add_executable(${vb}.elf ${ORGSIM_VB_DIR}/crt0.S ${ORGSIM_VB_DIR}/vision_bench.c ${ORGSIM_VB_DIR}/vb_scene.c)
  target_compile_options(${vb}.elf PRIVATE $<$<COMPILE_LANGUAGE:C>:-O2>)
  target_link_options(${vb}.elf PRIVATE -nostartfiles -nostdlib -T ${ORGSIM_VB_DIR}/vision_bench.ld)
  target_link_libraries(${vb}.elf PRIVATE orgsim_vision c gcc)
  set_target_properties(${vb}.elf PROPERTIES LINK_DEPENDS ${ORGSIM_VB_DIR}/vision_bench.ld)
endforeach()
target_compile_definitions(vision_bench_rc_fault.elf PRIVATE VB_FORCE_ERROR_KERNEL="sobel")

# The bare-metal runtime for the modelled board (firmware/runtime,
# docs/firmware.md) and its examples, each run by a CTest through `orgsim
# run --firmware` (tests/firmware).
add_subdirectory(runtime)
foreach(example rt_hello pll_change mdma_list pwm_capture emac_loopback camera_capture
                periph_check rt_fault spi_flash)
  orgsim_bare_app(${example}.elf apps/${example}/${example}.c)
endforeach()
# The organism library and the one firmware of every organism module
# (firmware/organism, docs/firmware.md "Organism protocol").
add_subdirectory(organism)
orgsim_bare_app(organism_node.elf apps/organism_node/organism_node.c)
# The load of the RTL camera speed measurement (docs/rtl.md).
orgsim_bare_app(camera_bench.elf apps/camera_bench/camera_bench.c)
target_link_libraries(camera_bench.elf PRIVATE orgsim_vision)
# The RTL camera and the FPGA accelerator of one module
# (testbench/configs/single_rtl_camera_accel.yaml, docs/rtl.md).
orgsim_bare_app(accel_camera.elf apps/accel_camera/accel_camera.c)
target_link_libraries(accel_camera.elf PRIVATE orgsim_vision)
target_link_libraries(organism_node.elf PRIVATE orgsim_organism)

# The vision bench's kernels on two frames captured from the OV7670 model
# (docs/vision.md "Camera frames", tests/firmware): vision_bench.c built
# with VB_CAMERA, on the runtime's TWI/PPI/DMA drivers.
orgsim_bare_app(vision_camera.elf apps/vision_camera/vision_camera.c ${ORGSIM_VB_DIR}/vision_bench.c
                ${ORGSIM_VB_DIR}/vb_scene.c)
target_compile_definitions(vision_camera.elf PRIVATE VB_CAMERA)
target_include_directories(vision_camera.elf PRIVATE ${ORGSIM_VB_DIR})
target_link_libraries(vision_camera.elf PRIVATE orgsim_vision c gcc)
# rt_hello again with SDRAM write-through in the data cache (runtime.ld's
# __rt_dcache_policy switch).
orgsim_bare_app(rt_hello_wt.elf apps/rt_hello/rt_hello.c)
target_link_options(rt_hello_wt.elf PRIVATE -Wl,--defsym=__rt_dcache_policy=1)

# orgsim_fastfp (firmware/lib/fastfp) before the ladder, whose step 2 links it.
add_subdirectory(lib/fastfp)

# The SURF optimisation ladder, one ELF per step (`orgsim trace`, traces/).
add_subdirectory(apps/surf_ladder)

# Fast single-precision float (firmware/lib/fastfp, docs/vision.md "Fast
# floating point (ladder step 2)"): the library, its check against libgcc's
# soft float in one program (tests/fastfp) and a float-heavy benchmark,
# linked with orgsim_fastfp and, for comparison, without.
set(ORGSIM_FFP_DIR ${CMAKE_CURRENT_SOURCE_DIR}/apps/fastfp_check)
add_executable(fastfp_check.elf ${ORGSIM_FFP_DIR}/fastfp_check.c ${ORGSIM_LIBGCC_SF})
target_compile_options(fastfp_check.elf PRIVATE -O2)
target_link_libraries(fastfp_check.elf PRIVATE orgsim_fastfp)
add_dependencies(fastfp_check.elf orgsim_libgcc_sf)
add_executable(fastfp_bench.elf ${ORGSIM_FFP_DIR}/fastfp_bench.c)
target_compile_options(fastfp_bench.elf PRIVATE -O2)
target_link_libraries(fastfp_bench.elf PRIVATE orgsim_fastfp)
add_executable(fastfp_bench_libgcc.elf ${ORGSIM_FFP_DIR}/fastfp_bench.c)
target_compile_options(fastfp_bench_libgcc.elf PRIVATE -O2)

# An LDR init block (firmware/boot, `orgsim ldr --init`, docs/platform.md
# "Boot ROM and LDR streams"): the SDRAM set-up the boot ROM calls before it
# loads the application's SDRAM blocks; linked alone at 0xFFA00000.
add_executable(boot_sdram_init.elf boot/sdram_init.c)
target_compile_options(boot_sdram_init.elf PRIVATE -O2)
target_include_directories(boot_sdram_init.elf PRIVATE ${ORGSIM_SOURCE_DIR}/isa/include)
target_link_options(boot_sdram_init.elf PRIVATE -nostdlib -nostartfiles -Wl,-Ttext=0xFFA00000
                    -Wl,-e,_sdram_init)
