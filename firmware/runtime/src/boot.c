/* Boot-time set-up in L1 instruction SRAM (it runs before SDRAM works, on
 * the L1 stack, and so touches no SDRAM data and calls nothing in SDRAM):
 * event vector table, PLL, SDRAM controller, CPLBs and caches
 * (docs/firmware.md "Boot sequence"). */
#include <orgsim/bf537.h>
#include <orgsim/rt/clocks.h>
#include <orgsim/rt/mmio.h>
#include <stdint.h>

#include "internal.h"

/* The CM-BF537E's SDRAM set-up (U-Boot include/configs/cm-bf537e.h):
 * SDGCTL 0x9111CD = SCTLE, CL 3, tRAS 7, tRP 2, tRCD 2, tWR 2, PSS;
 * SDBCTL: enabled, 32 MB, 9 column address bits. */
#define RT_SDGCTL 0x009111CDu
#define RT_SDGCTL_TRAS 7u
#define RT_SDGCTL_TRP 2u
#define RT_SDBCTL (EBIU_SDBCTL_EBE | 1u << EBIU_SDBCTL_EBSZ_SHIFT | 1u << EBIU_SDBCTL_EBCAW_SHIFT)
/* Self-refresh entry is acknowledged within a few SCLK cycles; a
 * controller that never acknowledges must not hang the boot. */
#define RT_SDSRA_POLLS 10000u

/* Handlers in vectors.S / crt0.S. */
extern void _rt_evt2(void), _rt_evt3(void), _rt_evt5(void), _rt_evt6(void), _rt_evt7(void),
    _rt_evt8(void), _rt_evt9(void), _rt_evt10(void), _rt_evt11(void), _rt_evt12(void),
    _rt_evt13(void), _rt_evt14(void), _rt_ivg15_entry(void);

/* Linker-script switches (-Wl,--defsym=...): __rt_dcache_policy 0 write-
 * back, 1 write-through, 2 no data cache; __rt_icache 0 turns the
 * instruction cache off. */
/* The value of a linker symbol, loaded as an address: the compiler may not
 * fold it (it would assume the address of an object is never 0). */
#define RT_LINKER_VALUE(sym)                                 \
  ({                                                         \
    uint32_t v_;                                             \
    __asm__("%0.L = " #sym "; %0.H = " #sym ";" : "=d"(v_)); \
    v_;                                                      \
  })

/* One write per vector: a table in .rodata would sit in SDRAM. */
RT_L1_TEXT static void set_vectors(void) {
  mmr_write32(EVT0 + 4 * 2, (uint32_t)_rt_evt2);
  mmr_write32(EVT0 + 4 * 3, (uint32_t)_rt_evt3);
  mmr_write32(EVT0 + 4 * 5, (uint32_t)_rt_evt5);
  mmr_write32(EVT0 + 4 * 6, (uint32_t)_rt_evt6);
  mmr_write32(EVT0 + 4 * 7, (uint32_t)_rt_evt7);
  mmr_write32(EVT0 + 4 * 8, (uint32_t)_rt_evt8);
  mmr_write32(EVT0 + 4 * 9, (uint32_t)_rt_evt9);
  mmr_write32(EVT0 + 4 * 10, (uint32_t)_rt_evt10);
  mmr_write32(EVT0 + 4 * 11, (uint32_t)_rt_evt11);
  mmr_write32(EVT0 + 4 * 12, (uint32_t)_rt_evt12);
  mmr_write32(EVT0 + 4 * 13, (uint32_t)_rt_evt13);
  mmr_write32(EVT0 + 4 * 14, (uint32_t)_rt_evt14);
  mmr_write32(EVT0 + 4 * 15, (uint32_t)_rt_ivg15_entry);
  rt_csync();
}

RT_L1_TEXT uint32_t rt_sdram_rdiv(uint32_t sclk_hz) {
  /* RDIV = fSCLK * tREF / NRA - (tRAS + tRP), tREF 64 ms, NRA 8192 rows
   * (Hardware Reference, "SDRAM Refresh Rate Control Register"). A
   * shift-and-subtract division: no libgcc call from L1. */
  uint32_t q = 0, r = 0;
  for (int bit = 31; bit >= 0; --bit) {
    r = r << 1 | ((sclk_hz >> bit) & 1);
    if (r >= 128000u) {
      r -= 128000u;
      q |= 1u << bit;
    }
  }
  const uint32_t overhead = RT_SDGCTL_TRAS + RT_SDGCTL_TRP;
  return q > overhead ? (q - overhead) & 0x0FFFu : 1;
}

RT_L1_TEXT static void sdram_self_refresh(int enter) {
  uint32_t g = mmr_read32(EBIU_SDGCTL);
  if (enter) {
    mmr_write32(EBIU_SDGCTL, g | EBIU_SDGCTL_SRFS);
    rt_ssync();
    for (unsigned n = 0; n < RT_SDSRA_POLLS; ++n) {
      if (mmr_read16(EBIU_SDSTAT) & EBIU_SDSTAT_SDSRA) break;
    }
  } else {
    mmr_write32(EBIU_SDGCTL, g & ~EBIU_SDGCTL_SRFS);
    rt_ssync();
  }
}

/* The PLL change of the Hardware Reference ("Dynamic Power Management":
 * the PLL programming sequence) as U-Boot's initcode does it: only the
 * PLL wake-up can end the IDLE (SIC_IWR), interrupts off, SDRAM in self-
 * refresh while SCLK changes. A change of PLL_DIV alone needs no relock. */
RT_L1_TEXT void rt_pll_program(uint16_t pll_ctl, uint16_t pll_div, uint16_t sdrrc) {
  if (mmr_read16(PLL_CTL) == pll_ctl) {
    mmr_write16(PLL_DIV, pll_div);
    rt_ssync();
    if (mmr_read16(EBIU_SDBCTL) & EBIU_SDBCTL_EBE) mmr_write16(EBIU_SDRRC, sdrrc);
    return;
  }
  const uint32_t imask = rt_irq_save();
  const int sdram_on = (mmr_read16(EBIU_SDBCTL) & EBIU_SDBCTL_EBE) != 0;
  if (sdram_on) sdram_self_refresh(1);
  const uint32_t iwr = mmr_read32(SIC_IWR);
  mmr_write32(SIC_IWR, 1u << IRQ_PLL_WAKEUP);
  mmr_write16(PLL_LOCKCNT, PLL_LOCKCNT_RESET);
  mmr_write16(PLL_DIV, pll_div);
  mmr_write16(PLL_CTL, pll_ctl);
  __asm__ volatile("ssync; idle;" ::: "memory");
  mmr_write32(SIC_IWR, iwr);
  if (sdram_on) {
    mmr_write16(EBIU_SDRRC, sdrrc);
    sdram_self_refresh(0);
  }
  rt_irq_restore(imask);
}

RT_L1_TEXT static void sdram_init(uint32_t sclk_hz) {
  const uint16_t rdiv = (uint16_t)rt_sdram_rdiv(sclk_hz);
  if ((mmr_read16(EBIU_SDBCTL) & EBIU_SDBCTL_EBE) && mmr_read32(EBIU_SDGCTL) == RT_SDGCTL &&
      mmr_read16(EBIU_SDBCTL) == RT_SDBCTL) {
    /* Already set up (a loader did it): only the refresh rate may differ. */
    if (mmr_read16(EBIU_SDRRC) != rdiv) mmr_write16(EBIU_SDRRC, rdiv);
    return;
  }
  /* Order of the Hardware Reference and U-Boot: refresh rate, bank
   * control, then global control (whose first write with PSS starts the
   * power-up sequence on the first SDRAM access). */
  mmr_write16(EBIU_SDRRC, rdiv);
  mmr_write16(EBIU_SDBCTL, RT_SDBCTL);
  mmr_write32(EBIU_SDGCTL, RT_SDGCTL);
  rt_ssync();
}

/* CPLBs: 4 MB pages for L1 (0xFF800000-0xFFBFFFFF, not cacheable), the
 * 32 MB of SDRAM (cacheable, write-back unless asked otherwise), the async
 * banks (flash), the boot ROM and the MMR space. */
RT_L1_TEXT static void caches_init(void) {
  const uint32_t dpolicy = RT_LINKER_VALUE(__rt_dcache_policy);
  const int icache = RT_LINKER_VALUE(__rt_icache) != 0;
  const uint32_t rw = CPLB_VALID | CPLB_USER_RD | CPLB_USER_WR | CPLB_SUPV_WR;
  uint32_t sdram_d = rw | PAGE_SIZE_4MB;
  if (dpolicy == 0) sdram_d |= CPLB_L1_CHBL | CPLB_DIRTY;
  if (dpolicy == 1) sdram_d |= CPLB_L1_CHBL | CPLB_WT;
  unsigned d = 0, i = 0;
  mmr_write32(DCPLB_ADDR0 + 4 * d, BF537_L1_DATA_A);
  mmr_write32(DCPLB_DATA0 + 4 * d++, rw | PAGE_SIZE_4MB);
  mmr_write32(ICPLB_ADDR0 + 4 * i, BF537_L1_DATA_A);
  mmr_write32(ICPLB_DATA0 + 4 * i++, CPLB_VALID | CPLB_USER_RD | PAGE_SIZE_4MB);
  for (uint32_t a = BF537_SDRAM_BASE; a < BF537_SDRAM_BASE + (32u << 20); a += 4u << 20) {
    mmr_write32(DCPLB_ADDR0 + 4 * d, a);
    mmr_write32(DCPLB_DATA0 + 4 * d++, sdram_d);
    mmr_write32(ICPLB_ADDR0 + 4 * i, a);
    mmr_write32(ICPLB_DATA0 + 4 * i++,
                CPLB_VALID | CPLB_USER_RD | PAGE_SIZE_4MB | (icache ? CPLB_L1_CHBL : 0));
  }
  mmr_write32(DCPLB_ADDR0 + 4 * d, BF537_ASYNC_BASE);
  mmr_write32(DCPLB_DATA0 + 4 * d++, rw | PAGE_SIZE_4MB);
  mmr_write32(ICPLB_ADDR0 + 4 * i, BF537_ASYNC_BASE);
  mmr_write32(ICPLB_DATA0 + 4 * i++, CPLB_VALID | CPLB_USER_RD | PAGE_SIZE_4MB);
  mmr_write32(DCPLB_ADDR0 + 4 * d, BF537_BOOTROM_BASE);
  mmr_write32(DCPLB_DATA0 + 4 * d++, CPLB_VALID | CPLB_USER_RD | PAGE_SIZE_1MB);
  mmr_write32(ICPLB_ADDR0 + 4 * i, BF537_BOOTROM_BASE);
  mmr_write32(ICPLB_DATA0 + 4 * i++, CPLB_VALID | CPLB_USER_RD | PAGE_SIZE_1MB);
  mmr_write32(DCPLB_ADDR0 + 4 * d, BF537_SYSMMR_BASE);
  mmr_write32(DCPLB_DATA0 + 4 * d++, CPLB_VALID | CPLB_SUPV_WR | PAGE_SIZE_4MB);
  for (; d < CPLB_ENTRIES; ++d) mmr_write32(DCPLB_DATA0 + 4 * d, 0);
  for (; i < CPLB_ENTRIES; ++i) mmr_write32(ICPLB_DATA0 + 4 * i, 0);

  /* Enabling: interrupts off, SSYNC around the control write (Hardware
   * Reference, "Memory": IMEM_CONTROL/DMEM_CONTROL). */
  const uint32_t imask = rt_irq_save();
  rt_ssync();
  uint32_t ctl = mmr_read32(IMEM_CONTROL) | IMEM_ENICPLB;
  if (icache) ctl |= IMEM_IMC;
  mmr_write32(IMEM_CONTROL, ctl);
  rt_ssync();
  ctl = mmr_read32(DMEM_CONTROL) | DMEM_ENDCPLB;
  if (dpolicy < 2) ctl |= DMEM_DMC_ACACHE_BSRAM;
  mmr_write32(DMEM_CONTROL, ctl);
  rt_ssync();
  rt_irq_restore(imask);
}

/* A decimal number at *p, advancing p; -1 when there is none. */
RT_L1_TEXT static int32_t boot_number(const char **p) {
  int32_t v = -1;
  while (**p >= '0' && **p <= '9' && v < 100000) v = (v < 0 ? 0 : v * 10) + (*(*p)++ - '0');
  return v;
}

/* The PLL a loader asks for on the command line: "pll=MSEL:CSEL:SSEL" with
 * CSEL the divider (1, 2, 4 or 8), as the organism passes its modules'
 * configured clocks (docs/config.md "Clocks"). Runs before .bss is cleared
 * and before the C library: plain loops only. Returns 0 and leaves the
 * defaults when the line has no valid pll= key. */
RT_L1_TEXT static int boot_pll_request(uint32_t *msel, uint32_t *csel, uint32_t *ssel) {
  const uint32_t r0 = __rt_boot_r0;
  if (r0 < BF537_L1_SCRATCH || r0 >= BF537_L1_SCRATCH + BF537_L1_SCRATCH_SIZE) return 0;
  const char *p = (const char *)r0;
  const char *end = (const char *)(BF537_L1_SCRATCH + BF537_L1_SCRATCH_SIZE);
  int word_start = 1;
  for (; p + 4 < end && *p; ++p) {
    if (word_start && p[0] == 'p' && p[1] == 'l' && p[2] == 'l' && p[3] == '=') {
      const char *q = p + 4;
      const int32_t m = boot_number(&q);
      if (*q++ != ':') return 0;
      const int32_t c = boot_number(&q);
      if (*q++ != ':') return 0;
      const int32_t s = boot_number(&q);
      if (m < 1 || m > 64 || s < 1 || s > 15) return 0;
      uint32_t code = 0;
      if (c == 1)
        code = 0;
      else if (c == 2)
        code = 1;
      else if (c == 4)
        code = 2;
      else if (c == 8)
        code = 3;
      else
        return 0;
      *msel = (uint32_t)m;
      *csel = code;
      *ssel = (uint32_t)s;
      return 1;
    }
    word_start = *p == ' ';
  }
  return 0;
}

RT_L1_TEXT void rt_reset_init(void) {
  set_vectors();
  uint32_t msel = RT_BOOT_MSEL, csel = RT_BOOT_CSEL, ssel = RT_BOOT_SSEL;
  boot_pll_request(&msel, &csel, &ssel);
  const uint16_t ctl = (uint16_t)((msel & 63u) << PLL_CTL_MSEL_SHIFT);
  const uint16_t div = (uint16_t)(csel << PLL_DIV_CSEL_SHIFT | ssel);
  const uint32_t sclk = RT_CLKIN_HZ * msel / ssel;
  rt_pll_program(ctl, div, (uint16_t)rt_sdram_rdiv(sclk));
  sdram_init(sclk);
  caches_init();
}
