/* memcpy/memmove/memset/memcmp/memchr at every alignment and overlapping ranges. */
#include <stdio.h>
#include <string.h>

static unsigned char src[300], dst[300];

static unsigned sum(const unsigned char *p, int n) {
  unsigned s = 0;
  for (int i = 0; i < n; i++) s = s * 31 + p[i];
  return s;
}

int main(void) {
  for (int i = 0; i < 300; i++) src[i] = (unsigned char)(i * 7 + 3);
  unsigned h = 0;
  for (int so = 0; so < 8; so++)
    for (int d = 0; d < 8; d++)
      for (int len = 0; len < 70; len += 3) {
        memset(dst, 0xee, sizeof dst);
        memcpy(dst + d, src + so, len);
        h = h * 7 + sum(dst, 100);
      }
  printf("memcpy %08x\n", h);
  for (int off = -20; off <= 20; off += 5) {
    for (int i = 0; i < 300; i++) dst[i] = (unsigned char)i;
    memmove(dst + 100 + off, dst + 100, 60);
    printf("memmove %d %08x\n", off, sum(dst, 300));
  }
  for (int a = 0; a < 8; a++) {
    memset(dst, 0, sizeof dst);
    memset(dst + a, 0x5a, 37 + a);
    printf("memset %d %08x\n", a, sum(dst, 100));
  }
  memcpy(dst, src, 300);
  dst[150] ^= 1;
  printf("memcmp %d %d %d\n", memcmp(dst, src, 150), memcmp(dst, src, 151) > 0,
         memcmp(src, dst, 300) < 0);
  unsigned char *p = memchr(src, src[222], 300);
  printf("memchr %d\n", p ? (int)(p - src) : -1);
  return 0;
}
