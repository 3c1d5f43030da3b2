/* The runtime's default exception handler (docs/firmware.md "Events and
 * interrupts"): a misaligned 32-bit load with no handler registered prints
 * EXCAUSE (0x24), RETX (the faulting instruction, in main) and SEQSTAT on
 * the console and ends the run with exit code 0x70. tests/firmware checks
 * the report. */
#include <orgsim/runtime.h>
#include <stdio.h>

int main(void) {
  printf("rt_fault: main at 0x%08lx, misaligned load next\n", (unsigned long)(uintptr_t)main);
  /* In assembly: the compiler would split a load from a known misaligned
   * address into two halfword loads. */
  const uint32_t addr = 0x00101002u;
  uint32_t v;
  __asm__ volatile("%0 = [%1];" : "=d"(v) : "a"(addr) : "memory");
  printf("rt_fault: still running (wrong), read 0x%08lx\n", (unsigned long)v);
  return 0;
}
