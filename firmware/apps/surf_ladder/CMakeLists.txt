# The SURF optimisation ladder (docs/vision.md "SURF on the simulated BF537:
# the ladder", traces/README.md): one bare-metal ELF per step, the same
# recogniser (surf_ladder.c) built with the step's configuration, run on the
# platform (one Bf537Module, operating environment, caches on) by
# `orgsim trace`. Steps 1-5 on 320 x 240 frames.
#
#   1  float reference (soft float), no optimisation
#   2  -ffast-math + the fast floating-point library (firmware/lib/fastfp),
#      built when the target orgsim_fastfp exists
#   3  hot paths in fixed point (osv_surf_fixed_*)
#   4  3 + data-flow optimisation (hot buffers in L1 data SRAM, stack in
#      the scratchpad, image rows by memory DMA into L1: the runtime's DMA
#      driver, so steps 4-6 link orgsim_runtime and need the platform)
#   5  4 + half resolution
#   6  5 + Harris windows and resolution switching (surf_pre.h) on
#      640 x 480 frames (mkframes.py --vga)
#   7  6 + FPGA offload: the detector's Hessian response layers on the
#      accelerator of the expansion bus (rt/accel.h, docs/rtl.md); needs
#      module.accel.enabled (orgsim trace sets it for step 7)
#
# The frames are cut from the opencv-doc images at build time (mkframes.py,
# pure Python); without them the ladder is not built.
set(ORGSIM_OPENCV_DATA "/usr/share/doc/opencv-doc/examples/data" CACHE PATH
    "opencv-doc sample images (Debian package opencv-doc)")
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_FOUND OR NOT EXISTS ${ORGSIM_OPENCV_DATA}/box_in_scene.png)
  message(STATUS "surf_ladder: Python 3 or ${ORGSIM_OPENCV_DATA}/box_in_scene.png missing, not built")
  return()
endif()

# (cache variables: surf_ladder_step may run deferred, in another directory)
set(SL_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
set(SL_VISION ${ORGSIM_SOURCE_DIR}/vision CACHE INTERNAL "")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sl_frames.c
  COMMAND ${Python3_EXECUTABLE} ${SL_DIR}/mkframes.py ${ORGSIM_OPENCV_DATA} ${CMAKE_CURRENT_BINARY_DIR}/sl_frames.c
  DEPENDS ${SL_DIR}/mkframes.py ${ORGSIM_OPENCV_DATA}/box.png ${ORGSIM_OPENCV_DATA}/box_in_scene.png
          ${ORGSIM_OPENCV_DATA}/basketball1.png
  COMMENT "surf_ladder: frames from the opencv-doc images"
  VERBATIM)
# The frames once, shared by every step.
add_library(surf_ladder_frames STATIC ${CMAKE_CURRENT_BINARY_DIR}/sl_frames.c)
target_include_directories(surf_ladder_frames PUBLIC ${SL_DIR})
# The 640 x 480 frames of step 6.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sl_frames_vga.c
  COMMAND ${Python3_EXECUTABLE} ${SL_DIR}/mkframes.py ${ORGSIM_OPENCV_DATA} ${CMAKE_CURRENT_BINARY_DIR}/sl_frames_vga.c --vga
  DEPENDS ${SL_DIR}/mkframes.py ${ORGSIM_OPENCV_DATA}/box.png ${ORGSIM_OPENCV_DATA}/box_in_scene.png
  COMMENT "surf_ladder: 640 x 480 frames (step 6)"
  VERBATIM)
add_library(surf_ladder_frames_vga STATIC ${CMAKE_CURRENT_BINARY_DIR}/sl_frames_vga.c)
target_include_directories(surf_ladder_frames_vga PUBLIC ${SL_DIR})

# surf_ladder_step(N [FRAMES lib] [FLAGS flags...] [SOURCES extra...] [LIBS libs...] [LINK flags...])
function(surf_ladder_step n)
  cmake_parse_arguments(S "" "FRAMES" "FLAGS;SOURCES;LIBS;LINK" ${ARGN})
  if(NOT S_FRAMES)
    set(S_FRAMES surf_ladder_frames)
  endif()
  set(t surf_ladder_step${n}.elf)
  add_executable(${t} ${SL_DIR}/crt0.S ${SL_DIR}/surf_ladder.c ${S_SOURCES})
  string(JOIN " " flags -O2 ${S_FLAGS})
  target_compile_definitions(${t} PRIVATE SL_STEP=${n} "SL_CFLAGS=\"${flags}\"")
  target_compile_options(${t} PRIVATE $<$<COMPILE_LANGUAGE:C>:-O2 ${S_FLAGS}>)
  target_include_directories(${t} PRIVATE ${SL_VISION}/include ${SL_VISION}/src)
  target_link_options(${t} PRIVATE -nostartfiles -nostdlib -T ${SL_DIR}/surf_ladder.ld
                      -Wl,--no-warn-rwx-segments ${S_LINK})
  target_link_libraries(${t} PRIVATE ${S_FRAMES} ${S_LIBS} orgsim_vision m c gcc)
  set_target_properties(${t} PROPERTIES LINK_DEPENDS ${SL_DIR}/surf_ladder.ld
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/firmware/surf_ladder)
endfunction()

# Step 2 needs orgsim_fastfp, which may be defined after this directory:
# decided at the end of the cross project's top-level CMakeLists.txt.
function(surf_ladder_step2)
  if(TARGET orgsim_fastfp)
    # The float SURF sources compiled into the step with -ffast-math (their
    # symbols win over the library's copies, which are then never pulled in).
    surf_ladder_step(2 FLAGS -ffast-math
                     SOURCES ${SL_VISION}/src/surf_float.c ${SL_VISION}/src/surf_match_float.c
                     LIBS orgsim_fastfp)
  else()
    message(STATUS "surf_ladder: no target orgsim_fastfp, step 2 not built")
  endif()
endfunction()

surf_ladder_step(1)
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL surf_ladder_step2)
surf_ladder_step(3)
surf_ladder_step(4 LIBS orgsim_runtime LINK -Wl,--defsym=__sl_stack_in_scratch=1)
surf_ladder_step(5 LIBS orgsim_runtime LINK -Wl,--defsym=__sl_stack_in_scratch=1)
surf_ladder_step(6 FRAMES surf_ladder_frames_vga LIBS orgsim_runtime
                 LINK -Wl,--defsym=__sl_stack_in_scratch=1)
surf_ladder_step(7 FRAMES surf_ladder_frames_vga LIBS orgsim_runtime
                 LINK -Wl,--defsym=__sl_stack_in_scratch=1)
