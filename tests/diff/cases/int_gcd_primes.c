/* GCD/LCM, modular exponentiation and Miller-Rabin primality (64-bit mulmod). */
#include <stdint.h>
#include <stdio.h>

static uint32_t gcd(uint32_t a, uint32_t b) {
  while (b) {
    uint32_t t = a % b;
    a = b;
    b = t;
  }
  return a;
}

static uint32_t powmod(uint32_t b, uint32_t e, uint32_t m) {
  uint64_t r = 1, x = b % m;
  while (e) {
    if (e & 1) r = r * x % m;
    x = x * x % m;
    e >>= 1;
  }
  return (uint32_t)r;
}

static int is_prime(uint32_t n) {
  if (n < 2) return 0;
  static const uint32_t bases[] = {2, 3, 5, 7};
  for (int i = 0; i < 4; i++)
    if (n % bases[i] == 0) return n == bases[i];
  uint32_t d = n - 1;
  int s = 0;
  while (!(d & 1)) d >>= 1, s++;
  for (int i = 0; i < 4; i++) {
    uint64_t x = powmod(bases[i], d, n);
    if (x == 1 || x == n - 1) continue;
    int comp = 1;
    for (int r = 1; r < s; r++) {
      x = x * x % n;
      if (x == n - 1) {
        comp = 0;
        break;
      }
    }
    if (comp) return 0;
  }
  return 1;
}

int main(void) {
  printf("gcd %u %u %u\n", gcd(1071, 462), gcd(0xffffffffu, 0x10001u), gcd(832040, 514229));
  printf("lcm %u\n", 4u * 6u / gcd(4, 6));
  printf("pow %u %u %u\n", powmod(2, 1000000, 1000000007u), powmod(3, 0xffffffffu, 4294967291u),
         powmod(12345, 6789, 65521));
  int count = 0;
  uint32_t last = 0;
  for (uint32_t n = 4294967000u; n < 4294967295u; n++)
    if (is_prime(n)) count++, last = n;
  printf("primes near 2^32: %d last %u\n", count, last);
  count = 0;
  for (uint32_t n = 0; n < 2000; n++) count += is_prime(n);
  printf("primes < 2000: %d\n", count);
  return 0;
}
