// The EMAC's DMA channels on the module's DMA controller: EmacDma by the
// DmaController's peripheral side (channels mapped to DMA_PMAP_EMAC_RX/TX).
#pragma once

#include "orgsim/models/dma/dma.h"
#include "orgsim/models/emac/emac.h"

namespace orgsim::models {

class EmacDmaPort : public EmacDma {
 public:
  explicit EmacDmaPort(DmaController& dma) : dma_(dma) {}
  bool ready(unsigned pmap, bool to_memory) const override {
    return dma_.peripheral_ready(pmap, to_memory);
  }
  unsigned write(unsigned pmap, const uint8_t* data, unsigned bytes, const sc_core::sc_time& at,
                 sc_core::sc_time* done) override {
    return dma_.peripheral_write(pmap, data, bytes, at, done);
  }
  unsigned read(unsigned pmap, uint8_t* data, unsigned bytes, const sc_core::sc_time& at,
                sc_core::sc_time* done) override {
    return dma_.peripheral_read(pmap, data, bytes, at, done);
  }
  void end_work_unit(unsigned pmap, const sc_core::sc_time& at) override {
    dma_.peripheral_end_work_unit(pmap, at);
  }
  void on_enable(unsigned pmap, std::function<void(const sc_core::sc_time&)> fn) override {
    dma_.on_enable(pmap, std::move(fn));
  }

 private:
  DmaController& dma_;
};

}  // namespace orgsim::models
