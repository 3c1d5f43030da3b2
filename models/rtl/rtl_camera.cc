#include "orgsim/models/rtl/rtl_camera.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "orgsim/bf537.h"
// Verilator's runtime sees SystemC's headers and expects its names global.
using sc_core::sc_time_stamp;
#include "Vcam_ppi.h"
#include "Vcam_ppi___024root.h"
#include "verilated.h"

namespace orgsim::models {

namespace {

// A line's samples go to DMA in bursts of 32 bytes, as the transaction-level
// PPI hands them over (docs/timing.md: the PPI FIFO drain, an assumption).
constexpr uint32_t kChunkBytes = 32;
constexpr uint64_t kNever = std::numeric_limits<uint64_t>::max();

// OV7670 registers the output side decodes (datasheet V1.4 register table).
enum : uint8_t {
  kClkrc = 0x11,
  kCom3 = 0x0C,
  kCom7 = 0x12,
  kCom10 = 0x15,
  kCom14 = 0x3E,
  kDcw = 0x72,
  kHstart = 0x17,
  kHstop = 0x18,
  kHref = 0x32,
  kVstrt = 0x19,
  kVstop = 0x1A,
  kVref = 0x03,
};

// The OV7670's frame in lines (datasheet "VGA Frame Timing"); the RTL has
// this layout built in, so the test property that rescales it cannot apply.
constexpr uint32_t kFrameLines = 510;

uint32_t clkrc_divider(uint8_t clkrc) { return (clkrc & 0x40) ? 1 : (clkrc & 0x3F) + 1u; }

// Nothing in rtl/top/cam_ppi.sv runs on the master clock's falling edge: an
// evaluation there only lets Verilator's edge detection see the clock low
// (and recomputes PCLK, the inverted clock, for the waveform). Verilator
// 5.006 keeps the clock's last evaluated level in the model's root; setting
// it is what that evaluation would do, at a fifth of a clock's host time
// (docs/rtl.md "Speed"). A Verilator with another scheduler has no such
// member and gets the evaluation.
template <class Root>
bool note_clock_low(Root& root) {
  if constexpr (requires { root.__Vtrigrprev__TOP__clk = 0; }) {
    root.__Vtrigrprev__TOP__clk = 0;
    return true;
  } else {
    return false;
  }
}

}  // namespace

RtlCameraPpi::RtlCameraPpi(sc_core::sc_module_name name, OvSensor& sensor, Ppi& ppi)
    : sc_module(name),
      sensor_(sensor),
      ppi_(ppi),
      context_(std::make_unique<VerilatedContext>()),
      top_(std::make_unique<Vcam_ppi>(context_.get(), "cam_ppi")) {
  if (std::string(sensor.model()) != "OV7670") {
    throw std::invalid_argument(
        std::string("the RTL camera is the OV7670's output side, not the ") + sensor.model() +
        "'s (set module.camera.sensor=ov7670)");
  }
  if (sensor.mode().frame_lines != kFrameLines) {
    throw std::invalid_argument(
        "module.camera.frame_lines does not apply to the RTL camera (its frame is 510 lines)");
  }
  sensor_.set_video_output(false);
  sensor_.on_timing_reset = [this] {
    reset_requested_ = true;
    reset_ev_.notify(sc_core::SC_ZERO_TIME);
  };
  chunk_.reserve(kChunkBytes);
  top_->clk = 0;
  top_->fifo_ready = 1;
  top_->sensor_rst = 0;
  top_->ppi_rst = 1;
  top_->ppi_control = 0;
  set_sensor_inputs();
  // Verilator's first evaluation initialises its edge detection; the PPI
  // leaves reset with the first clock.
  top_->eval();
  top_->clk = 1;
  top_->eval();
  note_sample_phase();
  top_->clk = 0;
  top_->eval();
  top_->ppi_rst = 0;
  SC_THREAD(run);
}

RtlCameraPpi::~RtlCameraPpi() {
  if (top_) top_->final();
  if (vcd_) {
    vcd_write(~0ull);
    std::fclose(vcd_);
  }
}

void RtlCameraPpi::trace_vcd(const std::string& path, const sc_core::sc_time& from,
                             const sc_core::sc_time& until) {
  if (vcd_) std::fclose(vcd_);
  vcd_ = std::fopen(path.c_str(), "w");
  if (!vcd_) throw std::runtime_error("cannot create the waveform file '" + path + "'");
  vcd_from_ = from;
  vcd_until_ = until;
  std::fprintf(vcd_,
               "$comment orgsim RTL camera connector (rtl/top/cam_ppi.sv) $end\n"
               "$timescale 1ps $end\n"
               "$scope module camera $end\n"
               "$var wire 1 ! PCLK $end\n$var wire 1 \" HREF $end\n$var wire 1 # VSYNC $end\n"
               "$var wire 8 $ D $end\n"
               "$upscope $end\n"
               "$scope module ppi $end\n"
               "$var wire 1 %% word_valid $end\n$var wire 16 & word $end\n"
               "$upscope $end\n$enddefinitions $end\n");
}

sc_core::sc_time RtlCameraPpi::time_of(uint64_t half_cycles) const {
  return origin_ +
         sc_core::sc_time(double(std::llround(double(half_cycles) * 0.5e12 / hz_)), sc_core::SC_PS);
}

// The first clock whose rising edge is at or after t.
uint64_t RtlCameraPpi::cycles_until(const sc_core::sc_time& t) const {
  if (t <= origin_) return 0;
  const double c = std::ceil((t - origin_).to_seconds() * hz_ - 1e-6);
  return uint64_t(std::max(0.0, c));
}

void RtlCameraPpi::set_sensor_inputs() {
  top_->reg_clkrc = sensor_.reg(kClkrc);
  top_->reg_com3 = sensor_.reg(kCom3);
  top_->reg_com7 = sensor_.reg(kCom7);
  top_->reg_com10 = sensor_.reg(kCom10);
  top_->reg_com14 = sensor_.reg(kCom14);
  top_->reg_dcw = sensor_.reg(kDcw);
  top_->reg_hstart = sensor_.reg(kHstart);
  top_->reg_hstop = sensor_.reg(kHstop);
  top_->reg_href = sensor_.reg(kHref);
  top_->reg_vstrt = sensor_.reg(kVstrt);
  top_->reg_vstop = sensor_.reg(kVstop);
  top_->reg_vref = sensor_.reg(kVref);
  top_->line_tp = sensor_.mode().line_clocks / 2;
  top_->frame_lines = kFrameLines;
}

// A new frame on the pins from `at`: the sensor's timing restarts (COM7
// reset, power-on, or the end of a sleep).
void RtlCameraPpi::restart(const sc_core::sc_time& at) {
  set_sensor_inputs();
  top_->sensor_rst = 1;
  // The reset clock takes no time; the PPI's samples of it are ignored. Its
  // edge evaluates the sample of the last clock before, in the old time base.
  top_->clk = 1;
  top_->eval();
  take_ppi_sample();
  note_sample_phase();
  top_->clk = 0;
  top_->eval();
  top_->sensor_rst = 0;
  chunk_.clear();
  origin_ = at;
  cycle_ = 0;
}

void RtlCameraPpi::new_frame() {
  // The pins show the frame's first clock now (cycle_, after its rising
  // edge): the time base restarts here with the latched mode's clock.
  if (!chunk_.empty() && !chunk_last_fixed_) {
    chunk_last_ = time_of(chunk_last_half_);
    chunk_last_fixed_ = true;
  }
  frame_start_time_ = time_of(2 * cycle_);
  origin_ = frame_start_time_;
  cycle_ = 0;
  frame_mode_ = sensor_.mode();
  const uint32_t divider = clkrc_divider(sensor_.reg(kClkrc));
  hz_ = frame_mode_.pixel_clock_hz * divider;
  frame_cycles_ = uint64_t(kFrameLines) * frame_mode_.line_clocks * divider;
  current_frame_ = frame_index_++;
  frame_fetched_ = false;
  frame_data_ = nullptr;
}

// The PPI's outputs of a sample taken at half clock `sample_half`.
void RtlCameraPpi::on_sample(uint64_t sample_half) {
  if (top_->word_valid) {
    const uint16_t w = top_->word;
    chunk_.push_back(uint8_t(w));
    if (!top_->word_half) chunk_.push_back(uint8_t(w >> 8));
    chunk_last_half_ = sample_half;
    chunk_last_fixed_ = false;
    if (chunk_.size() >= kChunkBytes) flush_chunk();
  }
  if (top_->line_end) {
    flush_chunk();
    ppi_.count_line();
  }
  if (top_->ovr) ppi_.raise_status(PPI_OVR);
  if (top_->ft_err) ppi_.raise_status(PPI_FT_ERR);
}

void RtlCameraPpi::flush_chunk() {
  if (chunk_.empty()) return;
  if (!refused_) {
    const uint32_t n = uint32_t(chunk_.size());
    const sc_core::sc_time last = chunk_last_fixed_ ? chunk_last_ : time_of(chunk_last_half_);
    if (ppi_.deliver(chunk_.data(), n, last) < n) {
      // The channel stopped taking data: the PPI's FIFO fills, and the rest
      // of this line overruns (as the transaction-level PPI drops it).
      refused_ = true;
      top_->fifo_ready = 0;
    }
  }
  chunk_.clear();
}

// Where the PPI's sample of the next master edge lies (see sample_back_),
// from the pins after a rising edge: undivided, PCLK ^ POLC high in the
// clock's first half means the sample edge is the rising master edge.
void RtlCameraPpi::note_sample_phase() {
  const bool polc = (top_->ppi_control >> 14) & 1;
  sample_back_ = top_->pclk_undivided ? ((top_->pclk ^ polc) & 1 ? 0 : 1) : 2;
}

// The PPI's outputs after an edge where it sampled; a sample before the
// time base's clock 0 is of the reset clock, which takes no time (ignored).
void RtlCameraPpi::take_ppi_sample() {
  if (!top_->ppi_sampled || 2 * cycle_ < sample_back_) return;
  const uint64_t sample_half = 2 * cycle_ - sample_back_;
  if (top_->word_valid | top_->line_end | top_->ovr | top_->ft_err) on_sample(sample_half);
  if (vcd_) vcd_ppi_sample(sample_half);
}

void RtlCameraPpi::rising_edge() {
  top_->clk = 1;
  top_->eval();
  // The PPI's sample of the half clock before (or of this edge) first, in
  // the time base it belongs to.
  take_ppi_sample();
  note_sample_phase();
  if (top_->frame_start) new_frame();
  if (top_->rd_en) {
    if (!frame_fetched_) {
      const std::vector<uint8_t>& bytes =
          sensor_.frame_bytes(current_frame_, frame_start_time_, frame_mode_);
      frame_data_ = bytes.data();
      frame_line_bytes_ = frame_mode_.width * 2;
      frame_lines_ = frame_mode_.height;
      frame_fetched_ = true;
    }
    const uint32_t line = top_->rd_line, col = top_->rd_col;
    top_->rd_data = (line < frame_lines_ && col < frame_line_bytes_)
                        ? frame_data_[line * frame_line_bytes_ + col]
                        : 0;
  }
  if (vcd_) vcd_pins(2 * cycle_);
}

void RtlCameraPpi::falling_edge() {
  top_->clk = 0;
  if (vcd_) {
    top_->eval();
    vcd_pins(2 * cycle_ + 1);
  } else if (!note_clock_low(*top_->rootp)) {
    top_->eval();
  }
}

// The RTL's PPI inputs; a new segment also resets the DMA side's refusal.
void RtlCameraPpi::apply_ppi_inputs(const PpiInputs& in, bool enabled, bool new_segment) {
  top_->ppi_control = enabled ? in.control : uint16_t(in.control & ~PPI_PORT_EN);
  top_->ppi_count = in.count;
  top_->ppi_delay = in.delay;
  top_->ppi_frame = in.frame;
  if (new_segment) {
    refused_ = false;
    top_->fifo_ready = 1;
  }
}

// One sensor line: from its first master clock to the next line's, with the
// registers as they are now. The PPI's inputs count from the line's first
// clock, as the samples' times do: they reach the RTL at the edge that
// evaluates that clock's sample (one edge later when sample_back_ > 0, the
// edge before still evaluating the last line's sample with its inputs).
// Clocks count within the segment: the time base restarts at a frame's
// first clock.
void RtlCameraPpi::run_segment() {
  set_sensor_inputs();
  const PpiInputs previous = segment_;
  segment_.control = ppi_.control();
  segment_.count = ppi_.count();
  segment_.delay = ppi_.delay();
  segment_.frame = ppi_.frame();
  // PORT_EN counts from the core's local time of its write.
  const uint64_t enable_k = (segment_.control & PPI_PORT_EN)
                                ? std::max(cycle_, cycles_until(ppi_.enabled_at())) - cycle_
                                : kNever;
  const uint64_t lag = sample_back_ ? 1 : 0;
  if (lag) {
    apply_ppi_inputs(previous, segment_enabled_at_end_, false);
  } else {
    apply_ppi_inputs(segment_, enable_k == 0, true);
  }
  const uint64_t enable_at = (enable_k != kNever && enable_k > 0) ? enable_k + lag : kNever;
  for (uint64_t k = 0;; ++k) {
    if (lag && k == 1) apply_ppi_inputs(segment_, enable_k == 0, true);
    if (k == enable_at) apply_ppi_inputs(segment_, true, false);
    rising_edge();
    falling_edge();
    const bool line_ends = top_->line_next;
    ++cycle_;
    ++clocks_total_;
    if (line_ends) {
      segment_enabled_at_end_ = enable_k <= k;
      return;
    }
  }
}

void RtlCameraPpi::sleep_while_idle() {
  auto waveform_due = [this] { return vcd_ && sc_core::sc_time_stamp() < vcd_until_; };
  if (ppi_.video_listening() || waveform_due()) return;
  while (!ppi_.video_listening() && !reset_requested_) {
    sc_core::wait(*ppi_.video_listening_changed() | reset_ev_);
  }
  if (reset_requested_) return;
  // Whole frames slept through are skipped: the timing restarts at the
  // last frame start before now, and the rest of that frame is replayed.
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  if (frame_cycles_ == 0 || now <= frame_start_time_) return;
  const sc_core::sc_time period(double(std::llround(double(frame_cycles_) * 1e12 / hz_)),
                                sc_core::SC_PS);
  const uint64_t frames = uint64_t((now - frame_start_time_) / period);
  if (frames == 0) return;
  frame_index_ += frames - 1;  // the restart's frame start counts itself
  restart(frame_start_time_ + period * double(frames));
}

void RtlCameraPpi::run() {
  restart(sc_core::SC_ZERO_TIME);
  for (;;) {
    if (reset_requested_) {
      reset_requested_ = false;
      restart(sc_core::sc_time_stamp());
    }
    sleep_while_idle();
    if (reset_requested_) continue;
    const sc_core::sc_time t = time_of(2 * cycle_);
    if (t > sc_core::sc_time_stamp()) {
      sc_core::wait(t - sc_core::sc_time_stamp(), reset_ev_);
      if (reset_requested_) continue;
    }
    run_segment();
  }
}

void RtlCameraPpi::vcd_pins(uint64_t half) {
  const sc_core::sc_time t = time_of(half);
  if (t < vcd_from_ || t >= vcd_until_) return;
  const uint64_t ps = uint64_t(std::llround(t.to_seconds() * 1e12));
  const uint32_t pins = uint32_t(top_->pclk) | uint32_t(top_->href) << 1 |
                        uint32_t(top_->vsync) << 2 | uint32_t(top_->d) << 3 | vcd_ppi_;
  vcd_pending_.push_back({ps, pins, vcd_word_});
  // A half clock is complete when the next rising edge's sample is known:
  // the one evaluated there lies at most two half clocks back.
  if (half % 2 == 0) vcd_write(ps);
}

// The PPI's outputs change at the sample's time, already among the pending
// half clocks.
void RtlCameraPpi::vcd_ppi_sample(uint64_t half) {
  const uint64_t ps = uint64_t(std::llround(time_of(half).to_seconds() * 1e12));
  vcd_ppi_ = uint32_t(top_->word_valid) << 11;
  vcd_word_ = top_->word;
  for (VcdEntry& e : vcd_pending_) {
    if (e.ps >= ps) {
      e.pins = (e.pins & ~(1u << 11)) | vcd_ppi_;
      e.word = vcd_word_;
    }
  }
}

// Writes the pending half clocks before `until_ps`.
void RtlCameraPpi::vcd_write(uint64_t until_ps) {
  size_t n = 0;
  for (; n < vcd_pending_.size() && vcd_pending_[n].ps < until_ps; ++n) {
    const uint32_t pins = vcd_pending_[n].pins, word = vcd_pending_[n].word;
    const uint64_t ps = vcd_pending_[n].ps;
    if (pins == vcd_prev_ && word == vcd_prev_word_) continue;
    if (vcd_prev_ == ~0u) std::fputs("$dumpvars\n", vcd_);
    if (ps != vcd_last_ps_) std::fprintf(vcd_, "#%llu\n", static_cast<unsigned long long>(ps));
    vcd_last_ps_ = ps;
    // The first change written carries every signal's value.
    const bool first = vcd_prev_ == ~0u;
    const uint32_t changed = first ? ~0u : pins ^ vcd_prev_;
    if (changed & 1) std::fprintf(vcd_, "%u!\n", pins & 1);
    if (changed & 2) std::fprintf(vcd_, "%u\"\n", (pins >> 1) & 1);
    if (changed & 4) std::fprintf(vcd_, "%u#\n", (pins >> 2) & 1);
    if (changed & 0x7F8) {
      std::fputc('b', vcd_);
      for (int b = 7; b >= 0; --b) std::fputc('0' + ((pins >> (3 + b)) & 1), vcd_);
      std::fputs(" $\n", vcd_);
    }
    if (changed & 0x800) std::fprintf(vcd_, "%u%%\n", (pins >> 11) & 1);
    if (first || word != vcd_prev_word_) {
      std::fputc('b', vcd_);
      for (int b = 15; b >= 0; --b) std::fputc('0' + ((word >> b) & 1), vcd_);
      std::fputs(" &\n", vcd_);
    }
    if (first) std::fputs("$end\n", vcd_);
    vcd_prev_ = pins;
    vcd_prev_word_ = word;
  }
  vcd_pending_.erase(vcd_pending_.begin(), vcd_pending_.begin() + long(n));
}

}  // namespace orgsim::models
