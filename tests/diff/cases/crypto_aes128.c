/* AES-128 encryption of the FIPS-197 test vector, with computed S-box (GF(2^8) math). */
#include <stdint.h>
#include <stdio.h>

static uint8_t sbox[256];
static uint8_t xt(uint8_t x) { return (uint8_t)((x << 1) ^ ((x & 0x80) ? 0x1b : 0)); }
static uint8_t gmul(uint8_t a, uint8_t b) { uint8_t p = 0; while (b) { if (b & 1) p ^= a; a = xt(a); b >>= 1; } return p; }

static void make_sbox(void) {
  for (int i = 0; i < 256; i++) {
    uint8_t inv = 0;
    if (i) for (int j = 1; j < 256; j++) if (gmul((uint8_t)i, (uint8_t)j) == 1) { inv = (uint8_t)j; break; }
    uint8_t s = inv, x = inv;
    for (int k = 0; k < 4; k++) { x = (uint8_t)((x << 1) | (x >> 7)); s ^= x; }
    sbox[i] = s ^ 0x63;
  }
}

int main(void) {
  make_sbox();
  printf("sbox[0]=%02x sbox[0x53]=%02x sbox[0xff]=%02x\n", sbox[0], sbox[0x53], sbox[0xff]);
  uint8_t key[16], st[16], rk[176];
  for (int i = 0; i < 16; i++) key[i] = (uint8_t)i, st[i] = (uint8_t)(i * 0x11);
  for (int i = 0; i < 16; i++) rk[i] = key[i];
  uint8_t rcon = 1;
  for (int i = 16; i < 176; i += 4) {
    uint8_t t[4] = {rk[i - 4], rk[i - 3], rk[i - 2], rk[i - 1]};
    if (i % 16 == 0) { uint8_t u = t[0]; t[0] = sbox[t[1]] ^ rcon; t[1] = sbox[t[2]]; t[2] = sbox[t[3]]; t[3] = sbox[u]; rcon = xt(rcon); }
    for (int k = 0; k < 4; k++) rk[i + k] = rk[i - 16 + k] ^ t[k];
  }
  for (int i = 0; i < 16; i++) st[i] ^= rk[i];
  for (int r = 1; r <= 10; r++) {
    uint8_t t[16];
    for (int i = 0; i < 16; i++) t[i] = sbox[st[(i + 4 * (i % 4)) % 16]];
    for (int c = 0; c < 4 && r < 10; c++) {
      uint8_t *col = t + 4 * c, a0 = col[0], a1 = col[1], a2 = col[2], a3 = col[3];
      col[0] = xt(a0) ^ (xt(a1) ^ a1) ^ a2 ^ a3;
      col[1] = a0 ^ xt(a1) ^ (xt(a2) ^ a2) ^ a3;
      col[2] = a0 ^ a1 ^ xt(a2) ^ (xt(a3) ^ a3);
      col[3] = (xt(a0) ^ a0) ^ a1 ^ a2 ^ xt(a3);
    }
    for (int i = 0; i < 16; i++) st[i] = t[i] ^ rk[16 * r + i];
  }
  printf("ct=");
  for (int i = 0; i < 16; i++) printf("%02x", st[i]);
  printf("\n");
  return 0;
}
