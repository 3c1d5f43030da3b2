// RGB to YUV 4:2:2 as an OmniVision sensor outputs it, and the scaling of a
// source picture to the sensor's output size. The camera model and host
// tools (expected checksums of firmware captures) use the same functions.
#pragma once

#include <cstdint>
#include <vector>

#include "orgsim/models/camera/frame_source.h"

namespace orgsim::models {

// The byte order of a pixel pair on the data bus (first byte first).
enum class YuvOrder : uint8_t { YUYV, YVYU, UYVY, VYUY };
// ITU-R BT.601 full range (Y, Cb, Cr in 0..255, as JPEG) or limited range
// (Y 16..235, Cb/Cr 16..240).
enum class YuvRange : uint8_t { Full, Limited };

const char* yuv_order_name(YuvOrder order);

// Scales `src` to width x height with OpenCV's area interpolation (box
// averaging when shrinking, as a sensor's binning/down-sampling does);
// returns a copy when the size already matches.
Image scale_image(const Image& src, uint32_t width, uint32_t height);

// YUV 4:2:2 bytes of `rgb` (width must be even), ITU-R BT.601 in integer
// arithmetic with 16-bit coefficients (libjpeg's for full range):
//   Y  = (19595 R + 38470 G + 7471 B + 2^15) >> 16
//   U  = 128 + ((-11059 (R0+R1) - 21709 (G0+G1) + 32768 (B0+B1) + 2^16) >> 17)
//   V  = 128 + ((32768 (R0+R1) - 27439 (G0+G1) - 5329 (B0+B1) + 2^16) >> 17)
// (U and V from the pixel pair's sums, i.e. their mean; shifts are
// arithmetic, rounding half up); limited range uses 16829 33039 6416 with
// Y + 16, and -9714 -19070 28784 / 28784 -24103 -4681 for U/V (the full
// coefficients x 219/255 and x 224/255). Results are clamped to 0..255.
std::vector<uint8_t> rgb_to_yuv422(const Image& rgb, YuvOrder order, YuvRange range);

}  // namespace orgsim::models
