#include "orgsim/vision/image.h"

uint32_t osv_isqrt64(uint64_t n) {
  uint64_t res = 0, bit = (uint64_t)1 << 62;
  while (bit > n) bit >>= 2;
  while (bit) {
    if (n >= res + bit) {
      n -= res + bit;
      res = (res >> 1) + bit;
    } else {
      res >>= 1;
    }
    bit >>= 2;
  }
  return (uint32_t)res;
}

uint32_t osv_isqrt32(uint32_t n) {
  uint32_t res = 0, bit = (uint32_t)1 << 30;
  while (bit > n) bit >>= 2;
  while (bit) {
    if (n >= res + bit) {
      n -= res + bit;
      res = (res >> 1) + bit;
    } else {
      res >>= 1;
    }
    bit >>= 2;
  }
  return res;
}

/* round(sqrt(n)): r = floor(sqrt(n)); sqrt(n) >= r + 1/2 iff n >= r^2 + r + 1/4,
 * i.e. (integers) n > r^2 + r. */
uint32_t osv_isqrt64_round(uint64_t n) {
  uint64_t r = osv_isqrt64(n);
  return (uint32_t)(n > r * r + r ? r + 1 : r);
}
