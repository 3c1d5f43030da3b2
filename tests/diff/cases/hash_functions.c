/* FNV-1a, djb2, murmur3 finalizer, jenkins one-at-a-time, xorshift/PCG generators. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static uint32_t fnv1a(const char *s) { uint32_t h = 2166136261u; while (*s) h = (h ^ (uint8_t)*s++) * 16777619u; return h; }
static uint32_t djb2(const char *s) { uint32_t h = 5381; while (*s) h = h * 33 + (uint8_t)*s++; return h; }
static uint32_t oaat(const char *s) {
  uint32_t h = 0;
  while (*s) h += (uint8_t)*s++, h += h << 10, h ^= h >> 6;
  h += h << 3; h ^= h >> 11; h += h << 15;
  return h;
}
static uint32_t fmix32(uint32_t h) { h ^= h >> 16; h *= 0x85ebca6bu; h ^= h >> 13; h *= 0xc2b2ae35u; h ^= h >> 16; return h; }
static uint64_t fmix64(uint64_t k) { k ^= k >> 33; k *= 0xff51afd7ed558ccdULL; k ^= k >> 33; k *= 0xc4ceb9fe1a85ec53ULL; k ^= k >> 33; return k; }
static uint32_t pcg(uint64_t *st) {
  uint64_t old = *st;
  *st = old * 6364136223846793005ULL + 1442695040888963407ULL;
  uint32_t xs = (uint32_t)(((old >> 18) ^ old) >> 27), rot = (uint32_t)(old >> 59);
  return (xs >> rot) | (xs << ((-rot) & 31));
}

int main(void) {
  const char *keys[] = {"", "a", "abc", "blackfin", "The quick brown fox", "0123456789abcdef"};
  for (int i = 0; i < 6; i++)
    printf("%-20s fnv=%08x djb2=%08x oaat=%08x fmix=%08x\n", keys[i], fnv1a(keys[i]),
           djb2(keys[i]), oaat(keys[i]), fmix32((uint32_t)strlen(keys[i]) * 0x9e3779b9u));
  for (uint64_t k = 0; k < 5; k++) printf("fmix64 %016llx\n", (unsigned long long)fmix64(k * 0x123456789ULL));
  uint64_t st = 42;
  for (int i = 0; i < 10; i++) printf("pcg %08x\n", pcg(&st));
  uint32_t x = 2463534242u;
  for (int i = 0; i < 1000; i++) x ^= x << 13, x ^= x >> 17, x ^= x << 5;
  printf("xorshift %u\n", x);
  /* open-addressing hash table */
  static uint32_t tab[512];
  int collisions = 0;
  for (uint32_t i = 1; i <= 300; i++) {
    uint32_t h = fmix32(i * 7919) & 511;
    while (tab[h]) h = (h + 1) & 511, collisions++;
    tab[h] = i;
  }
  printf("collisions=%d\n", collisions);
  return 0;
}
