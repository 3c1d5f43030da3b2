#include "orgsim/models/ppi/ppi.h"

#include <algorithm>

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = PPI_CONTROL;
// Bytes handed to DMA at a time: one 32-byte burst of the DMA controller
// (an assumption standing for the PPI FIFO's drain, docs/timing.md).
constexpr uint32_t kChunkBytes = 32;
constexpr uint16_t kErrorBits =
    PPI_LT_ERR_OVR | PPI_LT_ERR_UNDR | PPI_FT_ERR | PPI_OVR | PPI_UNDR | PPI_ERR_DET | PPI_ERR_NCOR;
}  // namespace

Ppi::Ppi(sc_core::sc_module_name name, Clocks& clocks) : Peripheral(name, kBase, 0x100, clocks) {
  // All PPI registers are 16 bits and reset to 0; PPI_STATUS is write-1-
  // to-clear on the BF537 (Hardware Reference; Linux ppi.c).
  regs_.add({
      {"PPI_CONTROL", PPI_CONTROL - kBase, 2, 0, Access::ReadWrite, 0xFFFF},
      {"PPI_STATUS", PPI_STATUS - kBase, 2, 0, Access::W1C, 0xFF00},
      {"PPI_COUNT", PPI_COUNT - kBase, 2, 0},
      {"PPI_DELAY", PPI_DELAY - kBase, 2, 0},
      {"PPI_FRAME", PPI_FRAME - kBase, 2, 0},
  });
  control_ = &regs_[PPI_CONTROL - kBase];
  status_ = &regs_[PPI_STATUS - kBase];
  count_ = &regs_[PPI_COUNT - kBase];
  delay_ = &regs_[PPI_DELAY - kBase];
  frame_ = &regs_[PPI_FRAME - kBase];
  control_->on_write = [this](uint32_t old, uint32_t v) {
    if ((old ^ v) & (PPI_PORT_EN | PPI_PORT_DIR | PPI_XFR_TYPE_MASK | PPI_PORT_CFG_MASK)) {
      listening_ev_.notify(now() - sc_core::sc_time_stamp());
    }
    if (!(old & PPI_PORT_EN) && (v & PPI_PORT_EN)) {
      // Enabling: the port waits for the next frame start; events on the
      // pins before the write (the initiator's local time) do not count.
      enabled_at_ = now();
      synced_ = false;
      lines_ = 0;
      if (v & PPI_PORT_DIR) note_once(noted_tx_, "PPI transmit modes are not modelled");
      if (mode() == Mode::NotModelled) {
        note_once(noted_mode_,
                  "PPI mode not modelled (internal or no frame syncs, ITU-656 blanking/entire "
                  "field): no data");
      }
    }
  };
  status_->on_write = [this](uint32_t, uint32_t) { update_irq(); };
}

void Ppi::reset() {
  Peripheral::reset();
  synced_ = false;
  lines_ = 0;
  update_irq();
}

void Ppi::note_once(bool& flag, const char* text) {
  if (flag) return;
  flag = true;
  log_warning(this, text);
}

Ppi::Mode Ppi::mode() const {
  const uint32_t c = control_->get();
  if (!(c & PPI_PORT_EN) || (c & PPI_PORT_DIR)) return Mode::Off;
  const uint32_t xfr = (c & PPI_XFR_TYPE_MASK) >> PPI_XFR_TYPE_SHIFT;
  const uint32_t cfg = (c & PPI_PORT_CFG_MASK) >> PPI_PORT_CFG_SHIFT;
  if (xfr == 3) {
    // Non-656 receive: PORT_CFG 00 one external frame sync, 10 two or
    // three external frame syncs (01 internal, 11 none: not modelled).
    if (cfg == 0) return Mode::OneSync;
    if (cfg == 2) return Mode::ExternalSyncs;
    return Mode::NotModelled;
  }
  return xfr == 0 ? Mode::Itu656Active : Mode::NotModelled;
}

bool Ppi::video_listening() const {
  const Mode m = mode();
  return m == Mode::OneSync || m == Mode::ExternalSyncs || m == Mode::Itu656Active;
}

void Ppi::raise(uint16_t status_bits) {
  status_->set_bits(status_bits);
  update_irq();
}

void Ppi::update_irq() { error_irq.set((status_->get() & kErrorBits) != 0); }

void Ppi::video_frame(const VideoFrame& f) {
  const Mode m = mode();
  if (m == Mode::ExternalSyncs) {
    // FS2 frame start: the asserting edge as POLS sees it (POLS = 1: syncs
    // active low). A sensor with the other polarity still starts a frame,
    // at the end of its VSYNC pulse, before the first HREF.
    const bool pols_low = (control_->get() & PPI_POLS) != 0;
    const sc_core::sc_time edge = (f.vsync_active_high != pols_low) ? f.vsync_start : f.vsync_end;
    if (edge < enabled_at_) return;
    // Frame track error: the previous frame had another number of lines
    // than PPI_FRAME.
    if (synced_ && lines_ != frame_->get()) raise(PPI_FT_ERR);
    synced_ = true;
    lines_ = 0;
  } else if (m == Mode::Itu656Active) {
    // 656: synchronisation at the start of field 1 (a progressive sensor's
    // every frame); PPI_FRAME holds all lines, active plus blanking.
    if (f.vsync_start < enabled_at_) return;
    if (synced_ && prev_total_ != frame_->get()) raise(PPI_FT_ERR);
    synced_ = true;
    lines_ = 0;
    prev_total_ = f.total_lines;
  }
}

void Ppi::video_line(const VideoLine& l) {
  const Mode m = mode();
  if (l.href_start < enabled_at_) return;
  const uint32_t count = count_->get() + 1;  // samples per line
  switch (m) {
    case Mode::OneSync:
      // Each FS1 starts a block of PPI_COUNT + 1 samples after PPI_DELAY.
      capture(l, delay_->get(), count);
      break;
    case Mode::ExternalSyncs:
      if (!synced_) return;
      // Lines beyond PPI_FRAME are not taken; the next frame start flags
      // the mismatch.
      if (lines_ >= frame_->get()) {
        ++lines_;
        return;
      }
      ++lines_;
      capture(l, delay_->get(), count);
      break;
    case Mode::Itu656Active:
      if (!synced_) return;
      if (!l.itu656) {
        note_once(noted_656_, "PPI in ITU-656 mode but the sensor sends no SAV/EAV codes");
        return;
      }
      ++lines_;
      // Active video is what lies between SAV and EAV; PPI_COUNT unused.
      capture(l, 0, l.bytes);
      break;
    default: break;
  }
}

void Ppi::capture(const VideoLine& l, uint32_t delay, uint32_t count) {
  const uint32_t c = control_->get();
  // FS1 with the other polarity than POLS expects: the PPI's line starts
  // when HREF ends and it samples the blanking that follows.
  const bool pols_low = (c & PPI_POLS) != 0;
  const bool inverted = (l.href_active_high == pols_low) && !l.itu656;
  if (inverted) {
    note_once(noted_polarity_,
              "PPI POLS does not match the sensor's HREF polarity: blanking sampled");
  }
  const uint64_t first = inverted ? l.bytes + delay : delay;
  const uint32_t dlen = (c & PPI_DLEN_MASK) >> PPI_DLEN_SHIFT;
  bool pack = (c & PPI_PACK_EN) != 0;
  if (pack && dlen != 0) {
    note_once(noted_dlen_, "PPI PACK_EN with DLEN above 8 bits: not packed");
    pack = false;
  }
  const bool skip = (c & PPI_SKIP_EN) != 0;
  const bool skip_even = (c & PPI_SKIP_EO) != 0;
  buffer_.clear();
  sample_index_.clear();
  buffer_.reserve(size_t(count) * (pack ? 1 : 2));
  for (uint32_t k = 0; k < count; ++k) {
    // SKIP_EN drops every other sample: the odd ones (SKIP_EO = 0) or the
    // even ones, counting the first sample of the line as element 0.
    if (skip && ((k & 1) == 0) == skip_even) continue;
    const uint64_t i = first + k;
    // The sensor drives D[7:0] only; PPI8-15 read as 0.
    const uint8_t sample = i < l.bytes ? l.data[i] : 0;
    buffer_.push_back(sample);
    sample_index_.push_back(i);
    if (!pack) {
      buffer_.push_back(0);
      sample_index_.push_back(i);
    }
  }
  if (buffer_.empty()) return;
  ++lines_captured_;
  // The PPI FIFO drains into DMA while the line comes in: the data goes in
  // chunks, each when its last sample is in (the line event comes at HREF's
  // start, so these times lie ahead).
  const uint32_t n = uint32_t(buffer_.size());
  for (uint32_t from = 0; from < n;) {
    const uint32_t len = std::min(kChunkBytes, n - from);
    const sc_core::sc_time at = l.byte_time(sample_index_[from + len - 1]);
    if (deliver(buffer_.data() + from, len, at) < len) break;
    from += len;
  }
}

uint32_t Ppi::deliver(const uint8_t* data, uint32_t len, const sc_core::sc_time& at) {
  last_sample_ = at;
  const uint32_t taken = dma_ ? dma_->dma_receive(data, len, at) : 0;
  bytes_delivered_ += taken;
  // Data the DMA channel did not take overflows the PPI FIFO.
  if (taken < len) raise(PPI_OVR);
  return taken;
}

}  // namespace orgsim::models
