/* GPIO driver: all port registers are 16-bit; the SET/CLEAR/TOGGLE
 * registers act on the bits written as 1. */
#include <orgsim/bf537.h>
#include <orgsim/rt/gpio.h>
#include <orgsim/rt/mmio.h>

uint32_t gpio_reg(enum gpio_port p, uint32_t offset) {
  static const uint32_t bases[3] = {PORTFIO_BASE, PORTGIO_BASE, PORTHIO_BASE};
  return bases[p] + offset;
}

void gpio_set_function(enum gpio_port p, uint16_t mask, int peripheral) {
  static const uint32_t fer[3] = {PORTF_FER, PORTG_FER, PORTH_FER};
  if (peripheral) {
    mmr_set16(fer[p], mask);
  } else {
    mmr_clear16(fer[p], mask);
  }
  rt_ssync();
}

void gpio_set_output(enum gpio_port p, uint16_t mask) {
  mmr_clear16(gpio_reg(p, PORTIO_INEN), mask);
  mmr_set16(gpio_reg(p, PORTIO_DIR), mask);
}

void gpio_set_input(enum gpio_port p, uint16_t mask) {
  mmr_clear16(gpio_reg(p, PORTIO_DIR), mask);
  mmr_set16(gpio_reg(p, PORTIO_INEN), mask);
}

void gpio_set(enum gpio_port p, uint16_t mask) { mmr_write16(gpio_reg(p, PORTIO_SET), mask); }
void gpio_clear(enum gpio_port p, uint16_t mask) { mmr_write16(gpio_reg(p, PORTIO_CLEAR), mask); }
void gpio_toggle(enum gpio_port p, uint16_t mask) { mmr_write16(gpio_reg(p, PORTIO_TOGGLE), mask); }
uint16_t gpio_read(enum gpio_port p) { return mmr_read16(gpio_reg(p, PORTIO_DATA)); }

void gpio_irq_a(enum gpio_port p, uint16_t mask, int edge, int both, int falling) {
  uint16_t v = mmr_read16(gpio_reg(p, PORTIO_EDGE));
  mmr_write16(gpio_reg(p, PORTIO_EDGE), edge ? v | mask : v & (uint16_t)~mask);
  v = mmr_read16(gpio_reg(p, PORTIO_BOTH));
  mmr_write16(gpio_reg(p, PORTIO_BOTH), both ? v | mask : v & (uint16_t)~mask);
  v = mmr_read16(gpio_reg(p, PORTIO_POLAR));
  mmr_write16(gpio_reg(p, PORTIO_POLAR), falling ? v | mask : v & (uint16_t)~mask);
  mmr_write16(gpio_reg(p, PORTIO_MASKA_SET), mask);
  rt_ssync();
}

void gpio_irq_a_ack(enum gpio_port p, uint16_t mask) {
  mmr_write16(gpio_reg(p, PORTIO_CLEAR), mask);
  rt_ssync();
}

void gpio_set_mux(uint16_t port_mux) {
  mmr_write16(PORT_MUX, port_mux);
  rt_ssync();
}
