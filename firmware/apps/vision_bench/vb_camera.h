/* vision_bench.c built with -DVB_CAMERA: the kernels run on frames a camera
 * delivered instead of the synthetic scene of vb_scene.c. The program that
 * links it provides the memory the benchmark allocates from and the
 * frames: firmware/apps/vision_camera (captured from the OV7670 on the
 * modelled board) and tests/firmware/vision_camera_host.cc (the host's
 * conversion of the same pictures, for the expected outputs). */
#ifndef ORGSIM_VISION_BENCH_CAMERA_H
#define ORGSIM_VISION_BENCH_CAMERA_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Where vb_main allocates: the frames and SDRAM placements from the heap,
 * the "l1" placement from the two L1 regions (32-byte aligned bounds). */
typedef struct {
  uintptr_t heap_start, heap_end;
  uintptr_t l1_a_start, l1_a_end, l1_b_start, l1_b_end;
} vb_memory_map;
extern vb_memory_map vb_memory;

/* Fills uyvy0 (and uyvy1 unless NULL: the next frame, for the flow
 * kernels) with w x h UYVY frames, 2 w bytes per row. 0 on success. */
int vb_camera_frames(int32_t w, int32_t h, uint8_t *uyvy0, uint8_t *uyvy1);

/* The benchmark's command line in both programs: every kernel on the
 * camera's QVGA frames, buffers in SDRAM; 2 Horn-Schunck iterations (the
 * flow kernels are the longest; 2 exercise the iteration as well as 10). */
#define VB_CAMERA_CMDLINE "kernels=all sizes=320x240 placements=sdram hs_iterations=2"

/* vision_bench.c's entry: the benchmark's command line (see there). */
int vb_main(const char *cmdline);

#ifdef __cplusplus
}
#endif

#endif
