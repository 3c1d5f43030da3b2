# orgsim vision library: plain C99, integer/fixed-point, no allocation.
# Built twice: for the host (tests, tools) and, through cmake/bfin-project,
# for bfin-elf (CMAKE_SYSTEM_NAME Generic). Host-only parts are guarded.
set(ORGSIM_VISION_SOURCES
  src/util.c
  src/color.c
  src/gradient.c
  src/segment.c
  src/features.c
  src/flow.c
  src/behaviour.c
  src/undistort.c
  src/surf.c
  src/surf_fixed.c
  src/surf_fixed_layers.c
  src/surf_match.c
  src/surf_pre.c
  src/bow.c)
# Float reference kernels (SURF): plain C float, soft float on the Blackfin;
# kept out of the no-floating-point check below.
set(ORGSIM_VISION_FLOAT_SOURCES
  src/surf_float.c
  src/surf_match_float.c)
add_library(orgsim_vision STATIC ${ORGSIM_VISION_SOURCES} ${ORGSIM_VISION_FLOAT_SOURCES})
target_include_directories(orgsim_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(orgsim_vision PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(orgsim_vision PRIVATE -O2)

if(NOT CMAKE_CROSSCOMPILING)
  find_library(ORGSIM_LIBM m)
  if(ORGSIM_LIBM)
    target_link_libraries(orgsim_vision PUBLIC ${ORGSIM_LIBM})
  endif()
  # Guard: the kernels must not use floating point (the BF537 has no FPU).
  # -mgeneral-regs-only (x86 GCC/Clang) turns any FP operation into a
  # compile error; this object library is built with everything else.
  include(CheckCCompilerFlag)
  check_c_compiler_flag(-mgeneral-regs-only ORGSIM_HAVE_GENERAL_REGS_ONLY)
  if(ORGSIM_HAVE_GENERAL_REGS_ONLY)
    add_library(orgsim_vision_nofp_check OBJECT ${ORGSIM_VISION_SOURCES})
    target_include_directories(orgsim_vision_nofp_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_compile_options(orgsim_vision_nofp_check PRIVATE -mgeneral-regs-only -O2)
    set_target_properties(orgsim_vision_nofp_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                          C_EXTENSIONS OFF)
  endif()

  # Host tool: calibrate from chessboard images with OpenCV, write the remap table.
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs calib3d)
  if(OpenCV_FOUND)
    add_executable(osv-calibrate tools/osv_calibrate.cc)
    target_link_libraries(osv-calibrate PRIVATE orgsim_vision ${OpenCV_LIBS})
    target_include_directories(osv-calibrate PRIVATE ${OpenCV_INCLUDE_DIRS})
  else()
    message(STATUS "vision: OpenCV not found, osv-calibrate not built")
  endif()

  # Host benchmark: our SURF (float, fixed) against OpenCV's SIFT and ORB on
  # the opencv-doc pairs graf1/graf3 and box/box_in_scene (docs/vision.md,
  # "SURF against SIFT and ORB"; CTest vision_surf_compare).
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs calib3d features2d)
  if(OpenCV_FOUND)
    set(ORGSIM_SURF_COMPARE_DATA "/usr/share/doc/opencv-doc/examples/data")
    add_executable(surf-compare tools/surf_compare.cc)
    target_link_libraries(surf-compare PRIVATE orgsim_vision ${OpenCV_LIBS})
    target_include_directories(surf-compare PRIVATE ${OpenCV_INCLUDE_DIRS})
    target_compile_definitions(surf-compare PRIVATE ORGSIM_OPENCV_DATA="${ORGSIM_SURF_COMPARE_DATA}")
  else()
    message(STATUS "vision: OpenCV features2d not found, surf-compare not built")
  endif()
endif()
