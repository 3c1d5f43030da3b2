# Verilog blocks, Verilated into C++ models with Verilator's CMake package
# (docs/rtl.md).
find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
find_program(ORGSIM_VERILATOR verilator REQUIRED)
find_program(ORGSIM_VERILATOR_COVERAGE verilator_coverage)

# Camera timing at QQVGA so the test simulates whole frames quickly; the
# model in models/ instantiates it with the configured geometry.
add_library(orgsim_rtl_cam_timing STATIC)
verilate(orgsim_rtl_cam_timing
  SOURCES camera/cam_timing.v
  TOP_MODULE cam_timing
  PREFIX Vcam_timing
  VERILATOR_ARGS -Wall -GWIDTH=160 -GHEIGHT=120 -GHBLANK=20 -GVSYNC_LINES=2 -GVBLANK_LINES=3)
target_compile_options(orgsim_rtl_cam_timing PRIVATE -w)

# Every block alone, with line coverage, for its unit testbench
# (tests/rtl/); the coverage data goes to docs/rtl.md.
set(ORGSIM_RTL_BLOCKS
  "ov7670_video|camera/ov7670_video.sv"
  "ppi_rx|ppi/ppi_rx.sv ppi/ppi_rx_core.sv"
  "cam_ppi|top/cam_ppi.sv camera/ov7670_video.sv ppi/ppi_rx_core.sv"
  "hessian_accel|accel/hessian_accel.sv")
foreach(block ${ORGSIM_RTL_BLOCKS})
  string(REPLACE "|" ";" parts "${block}")
  list(GET parts 0 top)
  list(GET parts 1 srcs)
  separate_arguments(srcs)
  add_library(orgsim_rtl_${top}_cov STATIC)
  verilate(orgsim_rtl_${top}_cov
    SOURCES ${srcs}
    TOP_MODULE ${top}
    PREFIX V${top}
    COVERAGE
    VERILATOR_ARGS -Wall --coverage-line -Wno-fatal)
  target_compile_options(orgsim_rtl_${top}_cov PRIVATE -w)
endforeach()

# The model the module's RTL camera path runs (models/rtl/): no coverage,
# optimised for speed.
add_library(orgsim_rtl_cam_ppi STATIC)
verilate(orgsim_rtl_cam_ppi
  SOURCES top/cam_ppi.sv camera/ov7670_video.sv ppi/ppi_rx_core.sv
  TOP_MODULE cam_ppi
  PREFIX Vcam_ppi
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast)
target_compile_options(orgsim_rtl_cam_ppi PRIVATE -w -fno-semantic-interposition)
set_target_properties(orgsim_rtl_cam_ppi PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The model's generated files as one translation unit, and no semantic
# interposition (the library is position-independent: without it the
# compiler must keep every extern function callable), so that Verilator's
# scheduling (eval, its trigger and region functions, in different files)
# is inlined into eval() (docs/rtl.md "Speed"). Verilator's runtime stays
# apart.
get_target_property(ORGSIM_RTL_CAM_PPI_SOURCES orgsim_rtl_cam_ppi SOURCES)
foreach(src ${ORGSIM_RTL_CAM_PPI_SOURCES})
  if(src MATCHES "/Vcam_ppi[^/]*\\.cpp$")
    set_source_files_properties(${src} TARGET_DIRECTORY orgsim_rtl_cam_ppi PROPERTIES UNITY_GROUP model)
  endif()
endforeach()
set_target_properties(orgsim_rtl_cam_ppi PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)

# The FPGA Hessian accelerator the module's expansion bus carries
# (module.accel.enabled, models/rtl/rtl_accel.cc): optimised for speed.
add_library(orgsim_rtl_hessian_accel STATIC)
verilate(orgsim_rtl_hessian_accel
  SOURCES accel/hessian_accel.sv
  TOP_MODULE hessian_accel
  PREFIX Vhessian_accel
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast)
target_compile_options(orgsim_rtl_hessian_accel PRIVATE -w)
set_target_properties(orgsim_rtl_hessian_accel PROPERTIES POSITION_INDEPENDENT_CODE ON)
