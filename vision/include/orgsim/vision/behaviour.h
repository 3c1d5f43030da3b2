/* Behaviours from the thesis' Ch. 4 (and the Ch. 6 boundary vector) as
 * functions that return decisions. No motor control here. */
#ifndef ORGSIM_VISION_BEHAVIOUR_H
#define ORGSIM_VISION_BEHAVIOUR_H

#include "orgsim/vision/image.h"
#include "orgsim/vision/segment.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  OSV_MOVE_FORWARD = 0,
  OSV_MOVE_TURN_LEFT = 1,
  OSV_MOVE_TURN_RIGHT = 2,
  OSV_MOVE_NONE = 3 /* nothing to act on (e.g. no target found) */
} osv_move;

/* ---- ground map and the 30/80-pixel rule (4.3.1) ---------------------- */

/* heights[x] = number of consecutive pixels, from the bottom row upwards,
 * whose label equals ground_label (the "visible ground" of column x). map
 * (optional) gets 255 on those pixels and 0 above them. */
int osv_ground_map(const osv_u16 *labels, uint16_t ground_label, const osv_u8 *map, int16_t *heights);

/* heights[x] = run of nonzero pixels from the bottom of column x. */
int osv_column_heights(const osv_u8 *map, int16_t *heights);

typedef struct {
  int32_t min_free;   /* go forward only with MORE than this many free pixels (thesis: 30) */
  int32_t band_width; /* width of the band around the centre column (thesis: 80) */
} osv_avoid_params;

typedef struct {
  osv_move move;
  int32_t centre_free;   /* heights[width/2] */
  int32_t band_min_free; /* min of heights over the band */
  int32_t left_free;     /* sum of heights over x < width/2 */
  int32_t right_free;    /* sum of heights over x >= width/2 */
} osv_avoid_result;

/* Forward when every column of the band [w/2 - bw/2, w/2 - bw/2 + bw)
 * (clipped) has more than min_free free pixels; otherwise turn away from
 * the side with less free ground: left_free < right_free -> turn right,
 * else turn left. */
int osv_avoid_decide(const int16_t *heights, int32_t width, const osv_avoid_params *p, osv_avoid_result *r);

/* Segmentation-based obstacle avoidance on a grey frame: region growing
 * (thr), removal of segments smaller than min_segment, ground = region under
 * the middle bottom pixel, ground map, dilation (dilate x dilate, 0/1 = off),
 * column heights, decision. labels/ground are caller outputs of the frame's
 * size; heights has width entries. */
typedef struct {
  int32_t seg_thr;
  uint32_t min_segment;
  int32_t dilate;
  osv_avoid_params rule;
} osv_seg_avoid_params;

size_t osv_seg_avoid_scratch_bytes(int32_t width, int32_t height);
int osv_seg_avoid(const osv_u8 *grey, const osv_seg_avoid_params *p, const osv_u16 *labels, const osv_u8 *ground,
                  int16_t *heights, osv_avoid_result *r, void *scratch, size_t scratch_bytes);

/* Path Finder: segment only the bottom band_rows rows of the frame, take the
 * biggest segment of the band as the ground, heights = run of that segment
 * from the bottom of each column (<= band_rows), then the same decision
 * rule. labels covers the band only (width x band_rows). */
typedef struct {
  int32_t band_rows;
  int32_t seg_thr;
  osv_avoid_params rule;
} osv_path_finder_params;

size_t osv_path_finder_scratch_bytes(int32_t width, int32_t band_rows);
int osv_path_finder(const osv_u8 *grey, const osv_path_finder_params *p, const osv_u16 *labels, int16_t *heights,
                    osv_avoid_result *r, void *scratch, size_t scratch_bytes);

/* Optical-flow obstacle avoidance: obstacle ahead when left + right >
 * threshold; then turn right if left > right (closer on the left), else
 * left. Below the threshold: forward. */
osv_move osv_flow_avoid_decide(uint64_t left, uint64_t right, uint64_t threshold);

/* ---- distance-vector boundary features (6.x) -------------------------- */

/* Boundary vector of the ground region (label under the middle bottom
 * pixel): dist[i] = ground run height of column i * step + step/2 (clamped
 * to the last column), i < ceil(width / step). */
int osv_boundary_vector(const osv_u16 *labels, int32_t step, int16_t *dist, int32_t *n);

/* ---- coloured-LED energy point (4.4) ---------------------------------- */
typedef struct {
  osv_yuv_range range; /* LED colour window, e.g. red: V > 190, U < 200 */
  uint32_t min_area;   /* blobs smaller than this are ignored */
  int32_t dilate;      /* square dilation of the mask before labelling (<= 1: none) */
  int32_t centre_band; /* |cx - width/2| <= centre_band/2 -> forward */
} osv_led_params;

typedef struct {
  int found;
  osv_blob blob; /* largest qualifying blob */
  osv_move move; /* steer towards it (NONE if not found) */
} osv_led_result;

size_t osv_led_scratch_bytes(int32_t width, int32_t height);
int osv_find_led(const osv_u8 *uyvy, const osv_led_params *p, osv_led_result *r, void *scratch, size_t scratch_bytes);

/* ---- docking pattern (4.5) ------------------------------------------- */
typedef struct {
  osv_yuv_range red; /* red window on U/V (Y range usually 0..255) */
  uint8_t y_on;      /* ON LEDs have a bright centre: Y >= y_on */
  int32_t fill_dilate; /* dilation of the red mask that fills the white centres */
  int32_t grow_dilate; /* dilation of the ON-LED mask before labelling */
  uint32_t min_area;
  int32_t min_tb_dy;   /* bottom at least this far below top (thesis: 20 at QVGA) */
  int32_t band;        /* search band across the top/bottom midpoint (thesis: 60) */
  int32_t cone_num, cone_den; /* cone half-slope: |dx| <= dy * num / den */
  int32_t area_ratio;  /* top/bottom areas within this factor */
  int32_t align_tol;   /* |tb - lr| and |lr_dy| tolerance (pixels) for "aligned" */
} osv_dock_params;

typedef enum {
  OSV_DOCK_NOT_FOUND = 0,
  OSV_DOCK_ALIGNED = 1,
  OSV_DOCK_FROM_LEFT = 2, /* right blob at a negative angle to the left blob */
  OSV_DOCK_FROM_RIGHT = 3 /* right blob at a positive angle */
} osv_dock_state;

typedef struct {
  osv_dock_state state;
  osv_blob top, bottom, left, right;
  int32_t tb_dist, lr_dist; /* pixel distances between centroids (rounded) */
  int32_t lr_dx, lr_dy;     /* right minus left centroid, Q8, image axes (y down) */
  int32_t nblobs;           /* ON-LED blobs considered */
} osv_dock_result;

size_t osv_dock_scratch_bytes(int32_t width, int32_t height);
int osv_find_dock(const osv_u8 *uyvy, const osv_dock_params *p, osv_dock_result *r, void *scratch,
                  size_t scratch_bytes);

/* Classification step alone (on blob statistics, e.g. from osv_label). */
int osv_dock_classify(const osv_blob *blobs, int32_t n, const osv_dock_params *p, osv_dock_result *r);

#ifdef __cplusplus
}
#endif

#endif
