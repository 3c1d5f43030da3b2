/* GPIO ports F, G, H (ADSP-BF537 Hardware Reference, "General-Purpose
 * Ports"): each pin a GPIO unless PORTx_FER gives it to a peripheral. */
#ifndef ORGSIM_RT_GPIO_H
#define ORGSIM_RT_GPIO_H

#include <stdint.h>

enum gpio_port { GPIO_PORT_F = 0, GPIO_PORT_G = 1, GPIO_PORT_H = 2 };

uint32_t gpio_reg(enum gpio_port p, uint32_t offset); /* PORTxIO_BASE + offset */
/* Gives `mask` pins to the peripheral function (1) or to GPIO (0). */
void gpio_set_function(enum gpio_port p, uint16_t mask, int peripheral);
void gpio_set_output(enum gpio_port p, uint16_t mask); /* DIR = 1 */
void gpio_set_input(enum gpio_port p, uint16_t mask);  /* DIR = 0, INEN = 1 */
void gpio_set(enum gpio_port p, uint16_t mask);
void gpio_clear(enum gpio_port p, uint16_t mask);
void gpio_toggle(enum gpio_port p, uint16_t mask);
uint16_t gpio_read(enum gpio_port p);
/* Interrupt A on `mask` pins: edge (1) or level, both edges, polarity
 * (1 = falling/low). */
void gpio_irq_a(enum gpio_port p, uint16_t mask, int edge, int both, int falling);
void gpio_irq_a_ack(enum gpio_port p, uint16_t mask); /* edge: clear the latch */
void gpio_set_mux(uint16_t port_mux);

#endif /* ORGSIM_RT_GPIO_H */
