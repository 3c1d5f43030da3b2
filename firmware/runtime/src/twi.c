/* TWI master driver (all TWI registers 16-bit), polled through the FIFO
 * status; MCOMP / MERR end a transfer. */
#include <orgsim/bf537.h>
#include <orgsim/rt/clocks.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/twi.h>

/* Polls before a transfer counts as hung (a byte at 100 kHz is ~90 us). */
#define TWI_POLLS 2000000u

void twi_init(uint32_t khz, int sccb) {
  /* PRESCALE: SCLK / 10 MHz (the TWI's internal reference). */
  uint32_t prescale = (rt_sclk_hz() + 5000000u) / 10000000u;
  if (prescale == 0) prescale = 1;
  if (prescale > 127) prescale = 127;
  if (khz == 0) khz = 100;
  uint32_t ticks = 10000u / khz; /* internal ticks per SCL period */
  if (ticks < 2) ticks = 2;
  if (ticks > 510) ticks = 510;
  mmr_write16(TWI_CONTROL, 0);
  mmr_write16(TWI_CLKDIV, (uint16_t)(TWI_CLKHI(ticks / 2) | TWI_CLKLOW(ticks - ticks / 2)));
  mmr_write16(TWI_CONTROL, (uint16_t)(TWI_ENA | prescale | (sccb ? TWI_SCCB : 0)));
  mmr_write16(TWI_INT_MASK, 0);
  rt_ssync();
}

static void start(uint8_t addr) {
  mmr_write16(TWI_FIFO_CTL, TWI_XMTFLUSH | TWI_RCVFLUSH);
  rt_ssync();
  mmr_write16(TWI_FIFO_CTL, 0);
  mmr_write16(TWI_INT_STAT, 0xFFFF);
  mmr_write16(TWI_MASTER_STAT, 0xFFFF);
  mmr_write16(TWI_MASTER_ADDR, addr & 0x7F);
}

static int finish(void) {
  uint32_t n = 0;
  uint16_t s;
  while (!((s = mmr_read16(TWI_INT_STAT)) & (TWI_INT_MCOMP | TWI_INT_MERR))) {
    if (++n > TWI_POLLS) return TWI_ERR_TIMEOUT;
  }
  const uint16_t ms = mmr_read16(TWI_MASTER_STAT);
  mmr_write16(TWI_INT_STAT, TWI_INT_MCOMP | TWI_INT_MERR | TWI_INT_XMTSERV | TWI_INT_RCVSERV);
  mmr_write16(TWI_MASTER_STAT, 0xFFFF);
  rt_ssync();
  if (s & TWI_INT_MERR) {
    if (ms & TWI_ANAK) return TWI_ERR_ADDR_NAK;
    if (ms & TWI_DNAK) return TWI_ERR_DATA_NAK;
    if (ms & TWI_LOSTARB) return TWI_ERR_LOST_ARB;
    return TWI_ERR_DATA_NAK;
  }
  return TWI_OK;
}

int twi_write(uint8_t addr, const uint8_t *data, unsigned len) {
  if (len == 0 || len > 254) return TWI_ERR_DATA_NAK;
  start(addr);
  unsigned k = 0;
  mmr_write16(TWI_XMT_DATA8, data[k++]); /* the first byte before the start */
  mmr_write16(TWI_MASTER_CTL, (uint16_t)(len << TWI_DCNT_SHIFT | TWI_MEN));
  rt_ssync();
  uint32_t n = 0;
  while (k < len) {
    if ((mmr_read16(TWI_FIFO_STAT) & TWI_XMTSTAT_MASK) != TWI_XMTSTAT_MASK) {
      mmr_write16(TWI_XMT_DATA8, data[k++]);
      n = 0;
    } else if (mmr_read16(TWI_INT_STAT) & TWI_INT_MERR) {
      break;
    } else if (++n > TWI_POLLS) {
      return TWI_ERR_TIMEOUT;
    }
  }
  return finish();
}

int twi_read(uint8_t addr, uint8_t *data, unsigned len) {
  if (len == 0 || len > 254) return TWI_ERR_DATA_NAK;
  start(addr);
  mmr_write16(TWI_MASTER_CTL, (uint16_t)(len << TWI_DCNT_SHIFT | TWI_MDIR | TWI_MEN));
  rt_ssync();
  unsigned k = 0;
  uint32_t n = 0;
  while (k < len) {
    if (mmr_read16(TWI_FIFO_STAT) & TWI_RCVSTAT_MASK) {
      data[k++] = (uint8_t)mmr_read16(TWI_RCV_DATA8);
      n = 0;
    } else if (mmr_read16(TWI_INT_STAT) & TWI_INT_MERR) {
      break;
    } else if (++n > TWI_POLLS) {
      return TWI_ERR_TIMEOUT;
    }
  }
  return finish();
}

int sccb_write(uint8_t addr, uint8_t reg, uint8_t value) {
  const uint8_t b[2] = {reg, value};
  return twi_write(addr, b, 2);
}

int sccb_read(uint8_t addr, uint8_t reg, uint8_t *value) {
  const int r = twi_write(addr, &reg, 1);
  if (r) return r;
  return twi_read(addr, value, 1);
}
