# orgsim vision library: plain C99, integer/fixed-point, no allocation.
# Built twice: for the host (tests, tools) and, through cmake/bfin-project,
# for bfin-elf (CMAKE_SYSTEM_NAME Generic). Host-only parts are guarded.
add_library(orgsim_vision STATIC
  src/util.c
  src/color.c
  src/gradient.c
  src/segment.c
  src/features.c
  src/flow.c
  src/behaviour.c
  src/undistort.c)
target_include_directories(orgsim_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(orgsim_vision PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(orgsim_vision PRIVATE -O2)

if(NOT CMAKE_CROSSCOMPILING)
  # Host tool: calibrate from chessboard images with OpenCV, write the remap table.
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs calib3d)
  if(OpenCV_FOUND)
    add_executable(osv-calibrate tools/osv_calibrate.cc)
    target_link_libraries(osv-calibrate PRIVATE orgsim_vision ${OpenCV_LIBS})
    target_include_directories(osv-calibrate PRIVATE ${OpenCV_INCLUDE_DIRS})
  else()
    message(STATUS "vision: OpenCV not found, osv-calibrate not built")
  endif()
endif()
