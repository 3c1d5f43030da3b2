/* The OV7670 camera on the TWI in SCCB mode (7-bit address 0x21, i.e. 0x42
 * write / 0x43 read; OmniVision OV7670 datasheet and implementation guide),
 * for apps that capture through the PPI (rt/ppi.h). */
#ifndef ORGSIM_RT_OV7670_H
#define ORGSIM_RT_OV7670_H

#include <stddef.h>
#include <stdint.h>

#define OV7670_SCCB_ADDR 0x21
/* TSLB values for the YUV 4:2:2 byte order (COM13[0], UV swap, clear). */
#define OV7670_TSLB_YUYV 0x04
#define OV7670_TSLB_UYVY 0x0C

/* Resets the sensor (COM7[7], then >= 1 ms), reads its product and version
 * IDs (PID, VER) into *pid / *ver, and sets QVGA YUV 4:2:2 (COM7 0x10) in
 * the byte order `tslb`, gamma and automatic UV saturation without UV swap
 * (COM13 0xC0) and the full output range 00..FF (COM15 0xC0). The TWI must
 * be set up for SCCB (twi_init(khz, 1)). 0, or -1 when the sensor does not
 * answer. The new mode applies from the sensor's next frame. */
int ov7670_setup_qvga_yuv(uint8_t tslb, uint8_t *pid, uint8_t *ver);

/* CRC-32 (IEEE 802.3, zlib's crc32) of n bytes: checksums of captured
 * frames that a host can compute too. */
uint32_t rt_crc32(const void *data, size_t n);

#endif /* ORGSIM_RT_OV7670_H */
