/* Grey and colour gradients: Sobel, magnitude, Canny, colour gradient. */
#ifndef ORGSIM_VISION_GRADIENT_H
#define ORGSIM_VISION_GRADIENT_H

#include "orgsim/vision/image.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 3x3 Sobel on a grey view. gx = [-1 0 1; -2 0 2; -1 0 1] (right minus left),
 * gy = its transpose (bottom minus top). Border: replicate (pixels outside
 * the view repeat the nearest edge pixel, so nothing outside is read).
 * Either output may be NULL. Range |g| <= 1020. */
int osv_sobel(const osv_u8 *src, const osv_s16 *gx, const osv_s16 *gy);

/* Gradient magnitude: L1 = |gx| + |gy| (exact), L2 = round(sqrt(gx^2 + gy^2))
 * (exact integer rounding). */
int osv_grad_mag_l1(const osv_s16 *gx, const osv_s16 *gy, const osv_u16 *dst);
int osv_grad_mag_l2(const osv_s16 *gx, const osv_s16 *gy, const osv_u16 *dst);

/* Canny edge detector: 3x3 Sobel (replicate border), L1 magnitude (or
 * squared L2 with l2 != 0, thresholds squared internally), non-maximum
 * suppression along the gradient direction quantised to 0/45/90/135 degrees
 * (tan 22.5 deg in Q15), hysteresis with 8-connectivity: a pixel is an edge
 * if it survives NMS with magnitude > low and is 8-connected through such
 * pixels to one with magnitude > high. Magnitudes outside the view count as
 * 0 in NMS. dst: 255 edge, 0 otherwise. */
size_t osv_canny_scratch_bytes(int32_t width, int32_t height);
int osv_canny(const osv_u8 *src, const osv_u8 *dst, int32_t low, int32_t high, int l2,
              void *scratch, size_t scratch_bytes);

/* Colour gradient (thesis eqs. 4.8-4.12, Di Zenzo): Sobel on R, G, B;
 * Gxx = sum gx^2, Gyy = sum gy^2, Gxy = sum gx*gy; the magnitude at the
 * orientation theta that maximises
 *   F(theta) = 1/2 [(Gxx+Gyy) + (Gxx-Gyy) cos 2theta + 2 Gxy sin 2theta],
 * i.e. sqrt(F_max) with F_max = ((Gxx+Gyy) + sqrt((Gxx-Gyy)^2 + 4Gxy^2)) / 2,
 * evaluated in 64-bit integers with integer square roots. Eq. 4.11's
 * arctan alone can land on the minimising orientation (theta + 90 deg); the
 * closed form always gives the maximum. dst values <= 2499. */
int osv_color_gradient(const osv_u8 *rgb, const osv_u16 *dst);

/* The same plus the orientation of eq. 4.11 taken at the maximum,
 * theta = 1/2 atan2(2 Gxy, Gxx - Gyy), in centidegrees (-9000, 9000],
 * measured from +x towards +y (image rows grow downwards); 0 where the
 * structure tensor is isotropic (Gxx = Gyy, Gxy = 0). mag or dir may be NULL. */
int osv_color_gradient_dir(const osv_u8 *rgb, const osv_u16 *mag, const osv_s16 *dir);

/* Integer atan2 (CORDIC, 22 iterations after normalising the vector to
 * 2^28..2^29): angle of (x, y) in centidegrees, (-18000, 18000], rounded;
 * within 1 centidegree of the exact value. atan2(0, 0) = 0. */
int32_t osv_atan2_cdeg(int64_t y, int64_t x);

#ifdef __cplusplus
}
#endif

#endif
