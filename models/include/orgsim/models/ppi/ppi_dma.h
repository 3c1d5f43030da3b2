// The PPI's receive data into the DMA channel PERIPHERAL_MAP names PPI
// (channel 0 by default), through the controller's peripheral port.
#pragma once

#include "orgsim/bf537.h"
#include "orgsim/models/dma/dma.h"
#include "orgsim/models/ppi/dma_port.h"

namespace orgsim::models {

class PpiDmaPort : public DmaRxPort {
 public:
  explicit PpiDmaPort(DmaController& dma) : dma_(dma) {}
  uint32_t dma_receive(const uint8_t* data, uint32_t len, const sc_core::sc_time& at) override {
    return dma_.peripheral_write(DMA_PMAP_PPI, data, len, at);
  }

 private:
  DmaController& dma_;
};

}  // namespace orgsim::models
