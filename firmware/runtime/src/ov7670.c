#include <orgsim/rt/ov7670.h>
#include <orgsim/runtime.h>

int ov7670_setup_qvga_yuv(uint8_t tslb, uint8_t *pid, uint8_t *ver) {
  const uint8_t regs[][2] = {
      {0x12, 0x10}, /* COM7: QVGA, YUV */
      {0x3A, tslb}, /* TSLB: byte order */
      {0x3D, 0xC0}, /* COM13: gamma, UV saturation auto, no UV swap */
      {0x40, 0xC0}, /* COM15: output range 00..FF */
  };
  if (sccb_write(OV7670_SCCB_ADDR, 0x12, 0x80)) return -1; /* COM7 reset */
  rt_delay_us(2000);                                       /* >= 1 ms after reset */
  if (sccb_read(OV7670_SCCB_ADDR, 0x0A, pid) || sccb_read(OV7670_SCCB_ADDR, 0x0B, ver)) return -1;
  for (unsigned k = 0; k < sizeof regs / sizeof regs[0]; ++k) {
    if (sccb_write(OV7670_SCCB_ADDR, regs[k][0], regs[k][1])) return -1;
  }
  return 0;
}

uint32_t rt_crc32(const void *data, size_t n) {
  const uint8_t *p = data;
  uint32_t c = 0xFFFFFFFFu;
  while (n--) {
    c ^= *p++;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1)));
  }
  return ~c;
}
