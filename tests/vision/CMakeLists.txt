# Host tests of the vision library: each kernel against OpenCV (where OpenCV
# has the operation) or a plain double-precision reference.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

set(ORGSIM_OPENCV_DATA "/usr/share/doc/opencv-doc/examples/data" CACHE PATH
    "opencv-doc sample images (Debian package opencv-doc)")

file(GLOB ORGSIM_VISION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cc)
foreach(src ${ORGSIM_VISION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(vision_${name} ${src})
  target_link_libraries(vision_${name} PRIVATE orgsim_vision ${OpenCV_LIBS} GTest::gtest_main)
  target_include_directories(vision_${name} PRIVATE ${OpenCV_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/vision/tools)
  target_compile_definitions(vision_${name} PRIVATE ORGSIM_OPENCV_DATA="${ORGSIM_OPENCV_DATA}"
                             ORGSIM_VISION_TABLE="${CMAKE_CURRENT_BINARY_DIR}/left_undistort.bin")
  include(GoogleTest)
  if(name STREQUAL "test_undistort")
    gtest_discover_tests(vision_${name} DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED vision_calibration)
  else()
    gtest_discover_tests(vision_${name} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The calibration tool run on the opencv-doc chessboards (left01..left14; there
# is no left10) writes the table the undistortion tests check.
set(ORGSIM_CHESSBOARDS)
foreach(i 01 02 03 04 05 06 07 08 09 11 12 13 14)
  list(APPEND ORGSIM_CHESSBOARDS ${ORGSIM_OPENCV_DATA}/left${i}.jpg)
endforeach()
add_test(NAME vision_osv_calibrate
         COMMAND osv-calibrate --board 9x6 -o ${CMAKE_CURRENT_BINARY_DIR}/left_undistort.bin ${ORGSIM_CHESSBOARDS})
set_tests_properties(vision_osv_calibrate PROPERTIES FIXTURES_SETUP vision_calibration)

# Our SURF (float, fixed) against OpenCV's SIFT and ORB (docs/vision.md,
# "SURF against SIFT and ORB"); --check asserts the facts listed there.
# Without OpenCV's features2d (vision/CMakeLists.txt) surf-compare is not built;
# the test then does not vanish: configure warns and the test fails, saying why.
if(TARGET surf-compare)
  add_test(NAME vision_surf_compare COMMAND surf-compare --data ${ORGSIM_OPENCV_DATA} --check)
  set_tests_properties(vision_surf_compare PROPERTIES TIMEOUT 120)
else()
  message(WARNING "OpenCV features2d not found: surf-compare is not built and the CTest "
                  "vision_surf_compare fails (install libopencv-dev, or tools/bootstrap)")
  add_test(NAME vision_surf_compare
    COMMAND sh -c "echo 'vision_surf_compare: surf-compare was not built (OpenCV features2d not found at configure time)'; exit 1")
endif()
