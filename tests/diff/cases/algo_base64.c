/* Base64 encode/decode round trip and hex dump. */
#include <stdio.h>
#include <string.h>

static const char tbl[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static int enc(const unsigned char *in, int n, char *out) {
  int o = 0;
  for (int i = 0; i < n; i += 3) {
    unsigned v = in[i] << 16 | (i + 1 < n ? in[i + 1] << 8 : 0) | (i + 2 < n ? in[i + 2] : 0);
    out[o++] = tbl[v >> 18 & 63]; out[o++] = tbl[v >> 12 & 63];
    out[o++] = i + 1 < n ? tbl[v >> 6 & 63] : '='; out[o++] = i + 2 < n ? tbl[v & 63] : '=';
  }
  out[o] = 0;
  return o;
}
static int dec(const char *in, unsigned char *out) {
  int n = 0, bits = 0;
  unsigned acc = 0;
  for (; *in && *in != '='; in++) {
    const char *p = strchr(tbl, *in);
    if (!p) return -1;
    acc = acc << 6 | (unsigned)(p - tbl);
    bits += 6;
    if (bits >= 8) bits -= 8, out[n++] = (unsigned char)(acc >> bits);
  }
  return n;
}

int main(void) {
  const char *msgs[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar", "Blackfin BF537 differential test"};
  char e[128];
  unsigned char d[128];
  for (int i = 0; i < 8; i++) {
    enc((const unsigned char *)msgs[i], strlen(msgs[i]), e);
    int n = dec(e, d);
    printf("[%s] -> [%s] -> %d ok=%d\n", msgs[i], e, n, n == (int)strlen(msgs[i]) && !memcmp(d, msgs[i], n));
  }
  unsigned char bin[200];
  for (int i = 0; i < 200; i++) bin[i] = (unsigned char)(i * i * 7);
  static char big[300];
  int el = enc(bin, 200, big);
  int dl = dec(big, d);
  printf("bin enc=%d dec=%d ok=%d\n%.76s\n", el, dl, dl == 200 && !memcmp(d, bin, 128), big);
  for (int i = 0; i < 32; i++) printf("%02x%c", bin[i], i % 16 == 15 ? '\n' : ' ');
  return 0;
}
