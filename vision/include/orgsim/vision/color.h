/* Pixel-format conversions and downscaling. */
#ifndef ORGSIM_VISION_COLOR_H
#define ORGSIM_VISION_COLOR_H

#include "orgsim/vision/image.h"

#ifdef __cplusplus
extern "C" {
#endif

/* UYVY (U0 Y0 V0 Y1 per pixel pair, as the OV7670 delivers it) to RGB888.
 * ITU-R BT.601 "studio swing" (Y 16..235, U/V 16..240, centred on 128):
 *   R = 1.164(Y-16) + 1.596(V-128)
 *   G = 1.164(Y-16) - 0.391(U-128) - 0.813(V-128)
 *   B = 1.164(Y-16) + 2.018(U-128)
 * Coefficients in Q14 (16-bit, one MAC each), Y-16 clamped at 0, rounded,
 * saturated to 0..255. src width must be even; dst same size (3 B/pixel). */
int osv_uyvy_to_rgb(const osv_u8 *src, const osv_u8 *dst);

/* UYVY to grey: the luma byte Y of every pixel, unchanged. */
int osv_uyvy_to_grey(const osv_u8 *src, const osv_u8 *dst);

/* RGB888 to grey, grey = round_half_up(0.30 R + 0.59 G + 0.11 B), computed
 * exactly in integers: ((30R + 59G + 11B + 50) * 41944) >> 22. */
int osv_rgb_to_grey(const osv_u8 *src, const osv_u8 *dst);

/* Downscale by 2 with a 2x2 box: dst = (a + b + c + d + 2) >> 2. dst must be
 * (src.width / 2) x (src.height / 2); an odd last column/row is ignored. */
int osv_downscale2_grey(const osv_u8 *src, const osv_u8 *dst);
int osv_downscale2_rgb(const osv_u8 *src, const osv_u8 *dst);
/* UYVY to half-size UYVY (e.g. VGA camera frames to QVGA): every Y is the
 * rounded mean of its 2x2 block, U and V the rounded mean of the 2 x 2
 * chroma samples of the 4x2 input block behind each output pixel pair.
 * src width must be a multiple of 4. */
int osv_downscale2_uyvy(const osv_u8 *src, const osv_u8 *dst);

#ifdef __cplusplus
}
#endif

#endif
