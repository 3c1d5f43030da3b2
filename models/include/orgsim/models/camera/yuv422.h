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

// YUV 4:2:2 bytes of `rgb` (width must be even): per pixel
//   Y  =       0.299 R + 0.587 G + 0.114 B
//   Cb = 128 - 0.168736 R - 0.331264 G + 0.5 B
//   Cr = 128 + 0.5 R - 0.418688 G - 0.081312 B
// (BT.601, full range); limited range scales Y by 219/255 plus 16 and Cb/Cr
// by 224/255 around 128. Each value is rounded to the nearest integer (half
// away from zero) and clamped; the pair's U and V are the rounded means of
// the two pixels' unrounded Cb and Cr.
std::vector<uint8_t> rgb_to_yuv422(const Image& rgb, YuvOrder order, YuvRange range);

}  // namespace orgsim::models
