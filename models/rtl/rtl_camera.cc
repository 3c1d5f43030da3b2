#include "orgsim/models/rtl/rtl_camera.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "orgsim/bf537.h"
// Verilator's runtime sees SystemC's headers and expects its names global.
using sc_core::sc_time_stamp;
#include "Vcam_ppi.h"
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
  top_->clk = 0;
  top_->eval();
  top_->ppi_rst = 0;
  prev_sample_clk_ = top_->pclk;
  SC_THREAD(run);
}

RtlCameraPpi::~RtlCameraPpi() {
  if (top_) top_->final();
  if (vcd_) std::fclose(vcd_);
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
  // The reset clock takes no time; the PPI's samples of it are ignored.
  top_->clk = 1;
  top_->eval();
  top_->clk = 0;
  top_->eval();
  top_->sensor_rst = 0;
  prev_sample_clk_ = top_->pclk ^ ((top_->ppi_control >> 14) & 1);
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

void RtlCameraPpi::on_sample_edge(bool rising) {
  if (top_->word_valid) {
    const uint16_t w = top_->word;
    chunk_.push_back(uint8_t(w));
    if (!top_->word_half) chunk_.push_back(uint8_t(w >> 8));
    chunk_last_half_ = 2 * cycle_ + (rising ? 0 : 1);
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

void RtlCameraPpi::clock_edge(bool rising) {
  top_->clk = rising;
  top_->eval();
  if (rising) {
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
  }
  const bool sample_clk = top_->pclk ^ ((control_ >> 14) & 1);
  // Most samples output nothing (blanking, the first byte of a packed word).
  if (sample_clk && !prev_sample_clk_ &&
      (top_->word_valid | top_->line_end | top_->ovr | top_->ft_err)) {
    on_sample_edge(rising);
  }
  prev_sample_clk_ = sample_clk;
  if (vcd_) vcd_dump(rising);
}

// One sensor line: from its first master clock to the next line's, with the
// registers as they are now.
void RtlCameraPpi::run_segment() {
  set_sensor_inputs();
  control_ = ppi_.control();
  top_->ppi_count = ppi_.count();
  top_->ppi_delay = ppi_.delay();
  top_->ppi_frame = ppi_.frame();
  // PORT_EN counts from the core's local time of its write.
  enable_cycle_ =
      (control_ & PPI_PORT_EN) ? std::max(cycle_, cycles_until(ppi_.enabled_at())) : kNever;
  top_->ppi_control = cycle_ >= enable_cycle_ ? control_ : uint16_t(control_ & ~PPI_PORT_EN);
  refused_ = false;
  top_->fifo_ready = 1;
  for (;;) {
    if (cycle_ == enable_cycle_) top_->ppi_control = control_;
    clock_edge(true);
    clock_edge(false);
    const bool line_ends = top_->line_next;
    ++cycle_;
    ++clocks_total_;
    if (line_ends) return;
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

void RtlCameraPpi::vcd_dump(bool rising) {
  const sc_core::sc_time t = time_of(2 * cycle_ + (rising ? 0 : 1));
  if (t < vcd_from_ || t >= vcd_until_) return;
  const uint32_t pins = uint32_t(top_->pclk) | uint32_t(top_->href) << 1 |
                        uint32_t(top_->vsync) << 2 | uint32_t(top_->d) << 3 |
                        uint32_t(top_->word_valid) << 11;
  const uint32_t word = top_->word;
  if (pins == vcd_prev_ && word == vcd_prev_word_) return;
  if (vcd_prev_ == ~0u) std::fputs("$dumpvars\n", vcd_);
  const uint64_t ps = uint64_t(std::llround(t.to_seconds() * 1e12));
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

}  // namespace orgsim::models
