/* Pointer walking idioms (post-increment/decrement loads and stores of bytes, halves
   and words, strided access, reverse copies, pointer differences and comparisons). */
#include <stdint.h>
#include <stdio.h>

static uint8_t b8[256];
static uint16_t b16[128];
static uint32_t b32[64];

int main(void) {
  uint8_t *p8 = b8;
  for (int i = 0; i < 256; i++) *p8++ = (uint8_t)(255 - i);
  uint16_t *p16 = b16 + 128;
  for (int i = 0; i < 128; i++) *--p16 = (uint16_t)(i * 513);
  uint32_t *p32 = b32;
  for (int i = 0; i < 64; i++) *p32++ = 0x01010101u * (uint32_t)i ^ 0x80000000u;
  uint32_t s = 0;
  const uint8_t *q8 = b8 + 255;
  while (q8 >= b8 + 128) s = s * 3 + *q8--;
  const int16_t *q16 = (const int16_t *)b16;
  for (int i = 0; i < 128; i += 3) s += (uint32_t)(int32_t)q16[i];
  const int8_t *qs = (const int8_t *)b8;
  int32_t ss = 0;
  for (const int8_t *e = qs + 256; qs < e; qs += 5) ss += *qs;
  uint32_t w = 0;
  for (uint32_t *p = b32, *e = b32 + 64; p != e; p += 2) w ^= *p + (uint32_t)(e - p);
  uint8_t tmp[64];
  const uint8_t *src = b8 + 64;
  uint8_t *dst = tmp + 64;
  while (dst > tmp) *--dst = *src++;
  uint32_t t = 0;
  for (int i = 0; i < 64; i++) t = t * 7 + tmp[i];
  printf("s=%08x ss=%d w=%08x t=%08x diff=%d\n", s, ss, w, t, (int)(&b32[40] - &b32[3]));
  return 0;
}
