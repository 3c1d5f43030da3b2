/* An LDR init block (`orgsim ldr --init`, docs/platform.md "Boot ROM and
 * LDR streams"): the boot ROM calls it after loading it and before the
 * application's blocks, so that blocks for SDRAM find the controller set
 * up. The SDRAM set-up of the CM-BF537E (U-Boot include/configs/
 * cm-bf537e.h: SDRRC 0x3F8, SDGCTL 0x9111CD) with the SDBCTL of its 32 MB
 * (EBE, EBSZ 32 MB, EBCAW 9 bits), the values `orgsim run --firmware`
 * presets. saveall: the boot ROM expects every register back as it was. */
#include <orgsim/bf537.h>
#include <stdint.h>

#define MMR16(a) (*(volatile uint16_t *)(a))
#define MMR32(a) (*(volatile uint32_t *)(a))

__attribute__((saveall)) void sdram_init(void) {
  MMR16(EBIU_SDRRC) = 0x03F8;
  MMR16(EBIU_SDBCTL) = 0x0013;
  MMR32(EBIU_SDGCTL) = 0x009111CD;
  __builtin_bfin_ssync();
}
