// The BF537 parallel peripheral interface in receive modes: PPI_CONTROL,
// PPI_STATUS, PPI_COUNT, PPI_DELAY, PPI_FRAME (ADSP-BF537 Hardware
// Reference chapter "Parallel Peripheral Interface"; bits in orgsim/bf537.h),
// with an image sensor on its data pins, PPI_FS1 (HREF) and PPI_FS2
// (VSYNC). Modes: 1 and 2/3 external frame syncs and ITU-R 656 active
// video; the sampled data goes to DMA channel 0. Errors (FT_ERR, OVR)
// raise the peripheral error interrupt (docs/platform.md, "PPI").
#pragma once

#include <cstdint>
#include <systemc>
#include <vector>

#include "orgsim/models/camera/video_port.h"
#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"
#include "orgsim/models/ppi/dma_port.h"

namespace orgsim::models {

class Ppi : public Peripheral, public VideoSink {
 public:
  Ppi(sc_core::sc_module_name name, Clocks& clocks);

  IrqLine error_irq;  // IRQ_PERIPHERAL_ERROR while an error bit of PPI_STATUS is set

  void set_dma(DmaRxPort* port) { dma_ = port; }

  void video_frame(const VideoFrame& frame) override;
  void video_line(const VideoLine& line) override;
  bool video_listening() const override;
  const sc_core::sc_event* video_listening_changed() const override { return &listening_ev_; }

  // Statistics for tests and traces.
  uint64_t lines_captured() const { return lines_captured_; }
  uint64_t bytes_delivered() const { return bytes_delivered_; }
  sc_core::sc_time last_sample_time() const { return last_sample_; }
  void reset() override;

  // For a pin-level receive front end (models/rtl/) in place of
  // video_frame/video_line: the registers it works from, the core's local
  // time of the write that set PORT_EN, and its output: data to the DMA
  // channel (OVR when the channel does not take all of it; returns what it
  // took), status bits, captured lines.
  uint16_t control() const { return uint16_t(control_->get()); }
  uint16_t count() const { return uint16_t(count_->get()); }
  uint16_t delay() const { return uint16_t(delay_->get()); }
  uint16_t frame() const { return uint16_t(frame_->get()); }
  sc_core::sc_time enabled_at() const { return enabled_at_; }
  uint32_t deliver(const uint8_t* data, uint32_t len, const sc_core::sc_time& at);
  void raise_status(uint16_t bits) { raise(bits); }
  void count_line() { ++lines_captured_; }

 private:
  enum class Mode { Off, OneSync, ExternalSyncs, Itu656Active, NotModelled };
  Mode mode() const;
  void capture(const VideoLine& line, uint32_t delay, uint32_t count);
  void raise(uint16_t status_bits);
  void update_irq();
  void note_once(bool& flag, const char* text);

  Register *control_, *status_, *count_, *delay_, *frame_;
  DmaRxPort* dma_ = nullptr;
  sc_core::sc_event listening_ev_;
  sc_core::sc_time enabled_at_;
  bool synced_ = false;      // a frame start seen since enabling
  uint32_t lines_ = 0;       // lines of the current frame
  uint32_t prev_total_ = 0;  // ITU-656: lines of the frame being tracked
  std::vector<uint8_t> buffer_;
  std::vector<uint64_t> sample_index_;  // per byte of buffer_, its sample on the line
  uint64_t lines_captured_ = 0, bytes_delivered_ = 0;
  sc_core::sc_time last_sample_;
  bool noted_tx_ = false, noted_mode_ = false, noted_polarity_ = false, noted_656_ = false,
       noted_dlen_ = false;
};

}  // namespace orgsim::models
