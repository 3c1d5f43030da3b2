/* fastfp_bench: a float-heavy loop for the speed of orgsim_fastfp against
 * libgcc's soft float (docs/vision.md "Fast floating point"). The same
 * source is linked twice, fastfp_bench.elf with orgsim_fastfp and
 * fastfp_bench_libgcc.elf without; tests/fastfp/run_speed.sh runs both
 * under `orgsim-run --stats` and compares their cycle counts.
 *
 * Kernels over 1000-element float arrays, 10 passes each: multiply-add
 * (dot products: 10k __mulsf3 + 10k __addsf3), divide (10k __divsf3),
 * and compare + convert (10k each of __gtsf2, __fixsfsi, __floatsisf,
 * __subsf3, __mulsf3). Then one kernel per operation, 10k calls each over
 * the same arrays: op_add (__addsf3), op_mul (__mulsf3), op_lt (__ltsf2),
 * op_f2i (__fixsfsi), op_i2f (__floatsisf); `divide` is the one of __divsf3.
 * Prints the CYCLES delta of each kernel and bit patterns of the results
 * (which may differ between the two builds in the last bit: ties round
 * differently). */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define N 1000
#define PASSES 10

static float x[N], y[N], z[N];
static int32_t q[N];

static void enable_cycles(void) {
  __asm__ volatile("R0 = SYSCFG; BITSET(R0, 1); SYSCFG = R0; CSYNC;" ::: "R0");
}

static uint64_t read_cycles(void) {
  uint32_t lo, hi;
  __asm__ volatile("%0 = CYCLES; %1 = CYCLES2;" : "=d"(lo), "=d"(hi));
  return ((uint64_t)hi << 32) | lo;
}

static uint32_t bits(float f) {
  uint32_t u;
  memcpy(&u, &f, 4);
  return u;
}

static float muladd(void) {
  float total = 0.0f;
  for (int p = 0; p < PASSES; ++p) {
    float s = 0.0f;
    for (int i = 0; i < N; ++i) s += x[i] * y[i];
    total += s;
  }
  return total;
}

static float divide(void) {
  for (int p = 0; p < PASSES; ++p)
    for (int i = 0, j = p; i < N; ++i, j = j + 1 < N ? j + 1 : 0) z[i] = x[i] / y[j];
  return z[N / 2];
}

static int32_t compare_convert(void) {
  int32_t h = 0;
  for (int p = 0; p < PASSES; ++p)
    for (int i = 0; i < N; ++i) {
      const float v = x[i] - (float)(i - N / 2) * 0.125f;
      if (v > y[i]) h += (int32_t)(v * 16.0f);
    }
  return h;
}

static float op_add(void) {
  for (int p = 0; p < PASSES; ++p)
    for (int i = 0; i < N; ++i) z[i] = x[i] + y[i];
  return z[N / 2];
}

static float op_mul(void) {
  for (int p = 0; p < PASSES; ++p)
    for (int i = 0; i < N; ++i) z[i] = x[i] * y[i];
  return z[N / 2];
}

static int32_t op_lt(void) {
  int32_t n = 0;
  for (int p = 0; p < PASSES; ++p)
    for (int i = 0; i < N; ++i) n += x[i] < y[i];
  return n;
}

static int32_t op_f2i(void) {
  for (int p = 0; p < PASSES; ++p)
    for (int i = 0; i < N; ++i) q[i] = (int32_t)x[i];
  return q[N / 2];
}

static float op_i2f(void) {
  for (int p = 0; p < PASSES; ++p)
    for (int i = 0; i < N; ++i) z[i] = (float)q[i];
  return z[N / 2];
}

/* One per-operation kernel: its name, CYCLES delta and result bits. */
static void print_op(const char *name, uint64_t cycles, uint32_t result) {
  printf("%-15s %8lu cycles  (%lu per operation)       result %08lx\n", name, (unsigned long)cycles,
         (unsigned long)(cycles / (N * PASSES)), (unsigned long)result);
}

int main(void) {
  uint32_t s = 12345;
  for (int i = 0; i < N; ++i) {
    s = s * 1103515245u + 12345u;
    x[i] = (float)(int32_t)(s >> 8) / 65536.0f - 128.0f; /* -128 .. 128 */
    s = s * 1103515245u + 12345u;
    y[i] = (float)(int32_t)(s >> 12) / 4096.0f + 0.5f; /* 0.5 .. 1024.5 */
  }
  enable_cycles();
  uint64_t t0 = read_cycles();
  const float m = muladd();
  uint64_t t1 = read_cycles();
  const float d = divide();
  uint64_t t2 = read_cycles();
  const int32_t c = compare_convert();
  uint64_t t3 = read_cycles();
  printf("muladd          %8lu cycles  (%lu per multiply-add)  result %08lx\n",
         (unsigned long)(t1 - t0), (unsigned long)((t1 - t0) / (N * PASSES)),
         (unsigned long)bits(m));
  printf("divide          %8lu cycles  (%lu per divide)        result %08lx\n",
         (unsigned long)(t2 - t1), (unsigned long)((t2 - t1) / (N * PASSES)),
         (unsigned long)bits(d));
  printf("compare_convert %8lu cycles  (%lu per element)       result %ld\n",
         (unsigned long)(t3 - t2), (unsigned long)((t3 - t2) / (N * PASSES)), (long)c);
  uint64_t t = read_cycles();
  const float ra = op_add();
  uint64_t u = read_cycles();
  print_op("op_add", u - t, bits(ra));
  t = read_cycles();
  const float rm = op_mul();
  u = read_cycles();
  print_op("op_mul", u - t, bits(rm));
  t = read_cycles();
  const int32_t rl = op_lt();
  u = read_cycles();
  print_op("op_lt", u - t, (uint32_t)rl);
  t = read_cycles();
  const int32_t rf = op_f2i();
  u = read_cycles();
  print_op("op_f2i", u - t, (uint32_t)rf);
  t = read_cycles();
  const float ri = op_i2f();
  u = read_cycles();
  print_op("op_i2f", u - t, bits(ri));
  return 0;
}
