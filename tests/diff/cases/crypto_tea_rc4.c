/* Block/stream ciphers: XTEA encrypt/decrypt, RC4 keystream, a 64-bit Feistel toy. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static void xtea_enc(uint32_t v[2], const uint32_t k[4]) {
  uint32_t v0 = v[0], v1 = v[1], sum = 0, delta = 0x9e3779b9;
  for (int i = 0; i < 32; i++) {
    v0 += (((v1 << 4) ^ (v1 >> 5)) + v1) ^ (sum + k[sum & 3]);
    sum += delta;
    v1 += (((v0 << 4) ^ (v0 >> 5)) + v0) ^ (sum + k[(sum >> 11) & 3]);
  }
  v[0] = v0, v[1] = v1;
}
static void xtea_dec(uint32_t v[2], const uint32_t k[4]) {
  uint32_t v0 = v[0], v1 = v[1], delta = 0x9e3779b9, sum = delta * 32;
  for (int i = 0; i < 32; i++) {
    v1 -= (((v0 << 4) ^ (v0 >> 5)) + v0) ^ (sum + k[(sum >> 11) & 3]);
    sum -= delta;
    v0 -= (((v1 << 4) ^ (v1 >> 5)) + v1) ^ (sum + k[sum & 3]);
  }
  v[0] = v0, v[1] = v1;
}

int main(void) {
  const uint32_t key[4] = {0x01234567, 0x89abcdef, 0xfedcba98, 0x76543210};
  for (uint32_t i = 0; i < 6; i++) {
    uint32_t v[2] = {i * 0x11111111u, ~i}, o[2] = {v[0], v[1]};
    xtea_enc(v, key);
    printf("xtea %08x%08x -> %08x%08x", o[0], o[1], v[0], v[1]);
    xtea_dec(v, key);
    printf(" back ok=%d\n", v[0] == o[0] && v[1] == o[1]);
  }
  unsigned char S[256];
  const char *k = "Key";
  for (int i = 0; i < 256; i++) S[i] = (unsigned char)i;
  for (int i = 0, j = 0; i < 256; i++) { j = (j + S[i] + k[i % 3]) & 255; unsigned char t = S[i]; S[i] = S[j]; S[j] = t; }
  const char *pt = "Plaintext";
  printf("rc4:");
  for (int n = 0, i = 0, j = 0; n < (int)strlen(pt); n++) {
    i = (i + 1) & 255; j = (j + S[i]) & 255;
    unsigned char t = S[i]; S[i] = S[j]; S[j] = t;
    printf(" %02X", (unsigned char)(pt[n] ^ S[(S[i] + S[j]) & 255]));
  }
  printf("\n");
  uint64_t blk = 0x0123456789abcdefULL;
  for (int r = 0; r < 16; r++) {
    uint32_t L = (uint32_t)(blk >> 32), R = (uint32_t)blk;
    uint32_t f = (R * 0x9e3779b1u) ^ (R >> 7) ^ (uint32_t)r;
    blk = ((uint64_t)R << 32) | (L ^ f);
  }
  printf("feistel %016llx\n", (unsigned long long)blk);
  return 0;
}
