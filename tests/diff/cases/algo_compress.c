/* Run-length encoding and a small LZ77 compressor/decompressor; round trips verified. */
#include <stdio.h>
#include <string.h>

static int rle(const unsigned char *in, int n, unsigned char *out) {
  int o = 0;
  for (int i = 0; i < n;) {
    int j = i;
    while (j < n && j - i < 255 && in[j] == in[i]) j++;
    out[o++] = (unsigned char)(j - i);
    out[o++] = in[i];
    i = j;
  }
  return o;
}
static int unrle(const unsigned char *in, int n, unsigned char *out) {
  int o = 0;
  for (int i = 0; i < n; i += 2) for (int k = 0; k < in[i]; k++) out[o++] = in[i + 1];
  return o;
}
static int lz(const unsigned char *in, int n, unsigned char *out) {
  int o = 0;
  for (int i = 0; i < n;) {
    int bl = 0, bo = 0;
    for (int j = i > 255 ? i - 255 : 0; j < i; j++) {
      int l = 0;
      while (l < 255 && i + l < n && in[j + l] == in[i + l]) l++;
      if (l > bl) bl = l, bo = i - j;
    }
    if (bl >= 3) out[o++] = 1, out[o++] = (unsigned char)bo, out[o++] = (unsigned char)bl, i += bl;
    else out[o++] = 0, out[o++] = in[i++];
  }
  return o;
}
static int unlz(const unsigned char *in, int n, unsigned char *out) {
  int o = 0;
  for (int i = 0; i < n;) {
    if (in[i] == 0) out[o++] = in[i + 1], i += 2;
    else { int off = in[i + 1], l = in[i + 2]; for (int k = 0; k < l; k++, o++) out[o] = out[o - off]; i += 3; }
  }
  return o;
}

int main(void) {
  static unsigned char data[3000], c[9000], d[3000];
  int n = 0;
  const char *words[] = {"the ", "blackfin ", "sim ", "runs ", "the ", "test ", "aaaaaaa", "\n"};
  unsigned s = 9;
  while (n < 2900) { s = s * 69069 + 1; const char *w = words[(s >> 20) % 8]; int l = strlen(w); memcpy(data + n, w, l); n += l; }
  int cl = rle(data, n, c), dl = unrle(c, cl, d);
  printf("rle %d -> %d -> %d ok=%d\n", n, cl, dl, dl == n && !memcmp(d, data, n));
  cl = lz(data, n, c);
  dl = unlz(c, cl, d);
  printf("lz %d -> %d -> %d ok=%d\n", n, cl, dl, dl == n && !memcmp(d, data, n));
  unsigned h = 0;
  for (int i = 0; i < cl; i++) h = h * 31 + c[i];
  printf("lz digest %08x\n", h);
  return 0;
}
