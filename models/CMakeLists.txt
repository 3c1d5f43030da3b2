# SystemC TLM-2.0 models. SystemC 2.3.4 (Debian) ships pkg-config files only.
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_package(Threads REQUIRED)
# Debian built libsystemc as C++17; SystemC's link-time API check must see the
# same language level, while our own code stays C++20.
add_library(orgsim_systemc INTERFACE)
target_link_libraries(orgsim_systemc INTERFACE PkgConfig::SYSTEMC Threads::Threads)
target_compile_definitions(orgsim_systemc INTERFACE SC_CPLUSPLUS=201703L)

add_library(orgsim_models STATIC
  memory/ram.cc
  common/properties.cc
  common/peripheral.cc
  common/clocks.cc
  common/log.cc
  bus/router.cc
  core/core.cc
  sic/sic.cc
  pll/pll.cc
  ebiu/ebiu.cc
  ctl/sim_control.cc
  twi/twi.cc
  camera/frame_source.cc
  camera/yuv422.cc
  camera/ov_sensor.cc
  ppi/ppi.cc
  emac/ethernet_port.cc
  emac/phy.cc
  emac/emac.cc
  ethernet/ethernet_link.cc
  ethernet/ethernet_switch.cc
  ethernet/pcapng.cc
  dma/dma.cc
  module/bf537_module.cc
  spi/spi.cc
  spi/spi_flash.cc
  bootrom/ldr.cc
  bootrom/boot_rom.cc
  wdog/watchdog.cc
  rtc/rtc.cc
  gpio/gpio.cc
  uart/uart.cc
  uart/uart_backend.cc
  timer/gp_timers.cc
  profile/profiler.cc
  gdb/gdb_server.cc
  rtl/rtl_camera.cc
  rtl/rtl_accel.cc
)
target_include_directories(orgsim_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orgsim_models PUBLIC orgsim_systemc orgsim_isa)
# The camera connector at pin level (module.camera.model=rtl): the Verilated
# rtl/top/cam_ppi.sv; Verilator's headers are not -Wextra clean.
target_link_libraries(orgsim_models PRIVATE orgsim_rtl_cam_ppi)
set_source_files_properties(rtl/rtl_camera.cc PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
# The FPGA accelerator on the expansion bus (module.accel.enabled).
target_link_libraries(orgsim_models PRIVATE orgsim_rtl_hessian_accel)
set_source_files_properties(rtl/rtl_accel.cc PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
# Camera frame sources: image files and videos read with OpenCV, in a
# library of their own that camera/frame_source.cc loads with dlopen when a
# source is first opened (camera/opencv_backend.h): programs that show the
# camera no picture do not load OpenCV at start-up (docs/performance.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(orgsim_camera_opencv MODULE camera/opencv_backend.cc)
target_include_directories(orgsim_camera_opencv PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/include ${OpenCV_INCLUDE_DIRS})
target_link_libraries(orgsim_camera_opencv PRIVATE orgsim_systemc ${OpenCV_LIBS})
set_target_properties(orgsim_camera_opencv PROPERTIES CXX_VISIBILITY_PRESET hidden)
add_dependencies(orgsim_models orgsim_camera_opencv)
set_source_files_properties(camera/frame_source.cc PROPERTIES COMPILE_DEFINITIONS
  "ORGSIM_CAMERA_BACKEND_PATH=\"$<TARGET_FILE:orgsim_camera_opencv>\"")
target_link_libraries(orgsim_models PUBLIC ${CMAKE_DL_LIBS})
