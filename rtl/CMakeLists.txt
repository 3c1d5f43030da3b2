# Verilog blocks, Verilated into C++ models with Verilator's CMake package.
find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)

# Camera timing at QQVGA so the test simulates whole frames quickly; the
# model in models/ instantiates it with the configured geometry.
add_library(orgsim_rtl_cam_timing STATIC)
verilate(orgsim_rtl_cam_timing
  SOURCES camera/cam_timing.v
  TOP_MODULE cam_timing
  PREFIX Vcam_timing
  VERILATOR_ARGS -Wall -GWIDTH=160 -GHEIGHT=120 -GHBLANK=20 -GVSYNC_LINES=2 -GVBLANK_LINES=3)
target_compile_options(orgsim_rtl_cam_timing PRIVATE -w)
