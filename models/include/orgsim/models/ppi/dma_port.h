// The peripheral side of a receive DMA channel as the PPI uses it: the
// peripheral hands over the data it sampled; the channel writes it to
// memory with its own configuration and bus timing. The module connects the
// PPI to DMA channel 0 through this interface (an adapter onto the DMA
// controller); tests connect a fake.
#pragma once

#include <cstdint>
#include <systemc>

namespace orgsim::models {

class DmaRxPort {
 public:
  virtual ~DmaRxPort() = default;
  // `len` bytes in bus order (16-bit words little-endian), the last of them
  // sampled at `at` (which may lie a little before or after the caller's
  // sc_time_stamp()). Returns how many bytes the channel accepted: fewer
  // when it is not running or has finished its work — the peripheral's
  // FIFO then overflows.
  virtual uint32_t dma_receive(const uint8_t* data, uint32_t len, const sc_core::sc_time& at) = 0;
};

}  // namespace orgsim::models
