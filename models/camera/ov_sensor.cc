#include "orgsim/models/camera/ov_sensor.h"

#include <algorithm>
#include <stdexcept>

#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {

// The PLL factor of DBLV[7:6] (OV7670, OV9655) and COM4[7:6] (OV7725):
// bypass, x4, x6, x8.
double pll_factor(uint8_t bits76) {
  static const double kFactor[] = {1, 4, 6, 8};
  return kFactor[(bits76 >> 6) & 3];
}

// No picture from the source: black.
Image black(const SensorMode& m) {
  Image picture;
  picture.width = m.width;
  picture.height = m.height;
  picture.rgb.assign(size_t(m.width) * m.height * 3, 0);
  picture.id = ~0ull - 1;
  return picture;
}

}  // namespace

OvSensor::OvSensor(sc_core::sc_module_name name, Spec spec, std::unique_ptr<FrameSource> source)
    : sc_module(name),
      spec_(std::move(spec)),
      source_(std::move(source)),
      xclk_(this, "xclk", Frequency{24e6}, "XCLK input of the camera (the module's camera clock)"),
      pclk_override_(this, "pclk", Frequency{0},
                     "pixel clock before the output divider; 0: from XCLK and CLKRC/PLL registers"),
      line_tp_override_(this, "line_tp", 0,
                        "pixel times per line; 0: the sensor's (784 on OV7670)"),
      frame_lines_override_(this, "frame_lines", 0,
                            "lines per frame incl. blanking; 0: the sensor's (510 on OV7670)") {
  for (uint8_t a : spec_.read_only) read_only_[a] = true;
  reset_registers();
  SC_THREAD(run);
}

void OvSensor::power_on_reset() {
  reset_registers();
  reset_pending_ = true;
  reset_ev_.notify(sc_core::SC_ZERO_TIME);
  if (on_timing_reset) on_timing_reset();
}

void OvSensor::reset_registers() {
  regs_.fill(0);
  for (const auto& [addr, value] : spec_.defaults) regs_[addr] = value;
}

void OvSensor::write_register(uint8_t addr, uint8_t value) {
  if (read_only_[addr]) return;
  last_write_ = sc_core::sc_time_stamp();
  if (addr == spec_.reset_register && (value & spec_.reset_bit)) {
    // Soft reset: every register to its default; the frame in progress ends
    // and the timing restarts with a new frame.
    reset_registers();
    reset_pending_ = true;
    reset_ev_.notify(sc_core::SC_ZERO_TIME);
    if (on_timing_reset) on_timing_reset();
    return;
  }
  regs_[addr] = value;
}

bool OvSensor::twi_start(bool read) {
  expect_subaddress_ = !read;
  return true;
}

bool OvSensor::twi_write(uint8_t byte) {
  if (expect_subaddress_) {
    pointer_ = byte;
    expect_subaddress_ = false;
  } else {
    write_register(pointer_++, byte);
  }
  return true;
}

uint8_t OvSensor::twi_read() { return regs_[pointer_++]; }

void OvSensor::twi_stop() { expect_subaddress_ = false; }

SensorMode OvSensor::mode() const {
  SensorMode m = decode(xclk_.get().hz);
  if (pclk_override_.get().hz > 0) {
    const double divider = m.pixel_clock_hz / m.pclk_hz;
    m.pixel_clock_hz = pclk_override_.get().hz;
    m.pclk_hz = m.pixel_clock_hz / divider;
  }
  if (line_tp_override_.get()) m.line_clocks = uint32_t(line_tp_override_.get() * 2);
  if (frame_lines_override_.get()) {
    // The vertical layout (VSYNC, first HREF, active lines) scales with the
    // frame, so that the active lines stay inside it.
    const uint32_t lines = std::max<uint32_t>(2, uint32_t(frame_lines_override_.get()));
    const double scale = double(lines) / m.frame_lines;
    auto scaled = [&](uint32_t v) { return std::max<uint32_t>(1, uint32_t(v * scale)); };
    m.vsync_lines = scaled(m.vsync_lines);
    m.first_active_line = std::min(scaled(m.first_active_line), lines - 1);
    m.array_lines = std::min(scaled(m.array_lines), lines - m.first_active_line);
    m.frame_lines = lines;
  }
  return m;
}

std::vector<uint8_t> OvSensor::render(uint64_t index, const sc_core::sc_time& at,
                                      const SensorMode& m) {
  Image picture;
  if (!source_ || !source_->next_frame(index, at, picture)) picture = black(m);
  return rgb_to_yuv422(scale_image(picture, m.width, m.height), m.order, m.range);
}

bool OvSensor::wait_until(const sc_core::sc_time& t) {
  if (reset_pending_) return false;
  if (t > sc_core::sc_time_stamp()) sc_core::wait(t - sc_core::sc_time_stamp(), reset_ev_);
  return !reset_pending_;
}

const std::vector<uint8_t>& OvSensor::frame_bytes(uint64_t index, const sc_core::sc_time& at,
                                                  const SensorMode& m) {
  // Convert once per picture and mode; a still image is reused.
  Image picture;
  if (!source_ || !source_->next_frame(index, at, picture)) picture = black(m);
  const bool same_mode = cached_w_ == m.width && cached_h_ == m.height &&
                         cached_order_ == m.order && cached_range_ == m.range;
  if (picture.id != cached_id_ || !same_mode || frame_bytes_.empty()) {
    frame_bytes_ = rgb_to_yuv422(scale_image(picture, m.width, m.height), m.order, m.range);
    cached_id_ = picture.id;
    cached_w_ = m.width;
    cached_h_ = m.height;
    cached_order_ = m.order;
    cached_range_ = m.range;
  }
  converted_frame_ = index;
  return frame_bytes_;
}

void OvSensor::run() {
  for (;;) {
    reset_pending_ = false;
    if (!video_output_) {
      // Another model drives the pins: only resets matter (their hook).
      sc_core::wait(reset_ev_);
      continue;
    }
    const SensorMode m = mode();
    if (m.raw_or_rgb && !warned_format_) {
      log_warning(this, std::string(spec_.model) +
                            ": RGB/raw output selected; the model outputs YUV 4:2:2");
      warned_format_ = true;
    }
    const sc_core::sc_time start = sc_core::sc_time_stamp();
    auto at = [&](uint64_t clocks) {
      return start + sc_core::sc_time(std::llround(double(clocks) * 1e12 / m.pixel_clock_hz),
                                      sc_core::SC_PS);
    };
    const uint64_t index = frame_index_++;
    VideoFrame f;
    f.index = index;
    f.vsync_start = start;
    f.vsync_end = at(uint64_t(m.vsync_lines) * m.line_clocks);
    f.period = at(m.frame_clocks()) - start;
    f.active_lines = m.height;
    f.total_lines = m.frame_lines;
    f.vsync_active_high = m.vsync_active_high;
    if (sink_) sink_->video_frame(f);
    bool converted = false;
    bool aborted = false;
    const uint32_t line_bytes = m.width * 2;
    const sc_core::sc_time frame_end = at(m.frame_clocks());
    auto line_start = [&](uint32_t k) { return at(uint64_t(m.sensor_line(k)) * m.line_clocks); };
    const sc_core::sc_event* listen_ev = sink_ ? sink_->video_listening_changed() : nullptr;
    for (uint32_t k = 0; k < m.height && !aborted; ++k) {
      if (listen_ev && !sink_->video_listening()) {
        // Nobody listens: no events until that changes (or a reset), so an
        // idle module has nothing pending. Within this frame the lines still
        // to come are sent; past its end the frames slept through are
        // counted and the next one starts on time.
        sc_core::wait(reset_ev_ | *listen_ev);
        if (reset_pending_) {
          aborted = true;
          break;
        }
        if (sc_core::sc_time_stamp() >= frame_end) {
          slept_past_ = true;
          break;
        }
        while (k < m.height && line_start(k) < sc_core::sc_time_stamp()) ++k;
        if (k >= m.height) break;
      }
      VideoLine l;
      l.frame = index;
      l.line = k;
      l.bytes = line_bytes;
      l.href_start = line_start(k);
      l.pclk_hz = m.pclk_hz;
      l.href_active_high = m.href_active_high;
      l.itu656 = m.itu656;
      if (!wait_until(l.href_start)) {
        aborted = true;
        break;
      }
      if (!sink_ || !sink_->video_listening()) continue;
      if (!converted) {
        frame_bytes(index, start, m);
        converted = true;
      }
      l.data = frame_bytes_.data() + size_t(k) * line_bytes;
      sink_->video_line(l);
    }
    if (aborted) continue;
    if (slept_past_) {
      slept_past_ = false;
      // Frame starts after this one: period P of this frame's mode until the
      // first start at or after the last register write, the current mode's
      // from there (intermediate settings while asleep are not replayed).
      sc_core::sc_time next = frame_end, period = f.period;
      if (last_write_ > start) {
        while (next < last_write_) next += period, ++frame_index_;
        const SensorMode now_mode = mode();
        period = sc_core::sc_time(
            std::llround(double(now_mode.frame_clocks()) * 1e12 / now_mode.pixel_clock_hz),
            sc_core::SC_PS);
      }
      while (next < sc_core::sc_time_stamp()) next += period, ++frame_index_;
      wait_until(next);
      continue;
    }
    wait_until(frame_end);
  }
}

// ---- OV7670 ----------------------------------------------------------------

namespace {

// Reset values from the OV7670 datasheet's register table (V1.4);
// registers not listed reset to 0. PID/VER as real parts return them
// (Linux ov7670_detect checks 0x76/0x73).
OvSensor::Spec ov7670_spec() {
  return {"OV7670",
          0x21,
          {{0x01, 0x80}, {0x02, 0x80}, {0x09, 0x01}, {0x0A, 0x76}, {0x0B, 0x73}, {0x0E, 0x01},
           {0x0F, 0x43}, {0x10, 0x40}, {0x11, 0x80}, {0x13, 0x8F}, {0x14, 0x4A}, {0x17, 0x11},
           {0x18, 0x61}, {0x19, 0x03}, {0x1A, 0x7B}, {0x1C, 0x7F}, {0x1D, 0xA2}, {0x20, 0x04},
           {0x21, 0x02}, {0x22, 0x01}, {0x24, 0x75}, {0x25, 0x63}, {0x26, 0xD4}, {0x27, 0x80},
           {0x28, 0x80}, {0x2C, 0x80}, {0x30, 0x08}, {0x31, 0x30}, {0x32, 0x80}, {0x33, 0x08},
           {0x34, 0x11}, {0x37, 0x3F}, {0x38, 0x01}, {0x3A, 0x0C}, {0x3C, 0x40}, {0x3D, 0x88},
           {0x40, 0xC0}, {0x41, 0x08}, {0x4F, 0x40}, {0x50, 0x34}, {0x51, 0x0C}, {0x52, 0x17},
           {0x53, 0x29}, {0x54, 0x40}, {0x56, 0x40}, {0x57, 0x80}, {0x58, 0x1E}, {0x6B, 0x0A},
           {0x70, 0x3A}, {0x71, 0x35}, {0x72, 0x11}, {0x7A, 0x24}, {0x7B, 0x04}, {0x7C, 0x07},
           {0x7D, 0x10}, {0x7E, 0x28}, {0x7F, 0x36}, {0x80, 0x44}, {0x81, 0x52}, {0x82, 0x60},
           {0x83, 0x6C}, {0x84, 0x78}, {0x85, 0x8C}, {0x86, 0x9E}, {0x87, 0xBB}, {0x88, 0xD2},
           {0x89, 0xE5}, {0xA2, 0x02}},
          {0x0A, 0x0B, 0x1C, 0x1D},
          0x12,
          0x80};
}

}  // namespace

Ov7670::Ov7670(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source)
    : OvSensor(name, ov7670_spec(), std::move(source)) {}

SensorMode Ov7670::decode(double xclk_hz) const {
  SensorMode m;
  const uint8_t clkrc = regs_[0x11], com7 = regs_[0x12], com3 = regs_[0x0C], com14 = regs_[0x3E],
                dcw = regs_[0x72], com10 = regs_[0x15];
  // CLKRC[6]: XCLK directly; else XCLK / (CLKRC[5:0] + 1), after the DBLV PLL.
  const double pll = pll_factor(regs_[0x6B]);
  m.pixel_clock_hz = (clkrc & 0x40) ? xclk_hz * pll : xclk_hz * pll / ((clkrc & 0x3F) + 1);
  // COM7 output format bits; DCW down-sampling of VGA (COM3[2] with
  // SCALING_DCWCTR: factor 2^n per direction) gives QVGA and QQVGA as the
  // OmniVision implementation guide programs them.
  if (com7 & 0x20) {
    m.width = 352, m.height = 288;
  } else if (com7 & 0x10) {
    m.width = 320, m.height = 240;
  } else if (com7 & 0x08) {
    m.width = 176, m.height = 144;
  } else {
    m.width = 640, m.height = 480;
    if (com3 & 0x04) {
      m.width >>= (dcw & 3);
      m.height >>= ((dcw >> 4) & 3);
    }
  }
  // COM14[4] enables the output PCLK divider COM14[2:0] (2^n, at most 16).
  m.pclk_hz =
      (com14 & 0x10) ? m.pixel_clock_hz / double(1u << std::min(com14 & 7, 4)) : m.pixel_clock_hz;
  // Byte order: TSLB[3] with COM13[0] (UV swap): YUYV, YVYU, UYVY, VYUY.
  const unsigned order = ((regs_[0x3A] >> 3) & 1) << 1 | (regs_[0x3D] & 1);
  m.order = YuvOrder(order);
  // COM15[7:6]: 0x output range 10..F0 (limited), 1x 01..FE / 00..FF.
  m.range = (regs_[0x40] & 0x80) ? YuvRange::Full : YuvRange::Limited;
  m.itu656 = (regs_[0x04] & 0x40) != 0;
  m.raw_or_rgb = (com7 & 0x05) != 0;
  m.href_active_high = !(com10 & 0x08);
  m.vsync_active_high = !(com10 & 0x02);
  return m;
}

// ---- OV7725 ----------------------------------------------------------------

namespace {

// OV7725: IDs 0x77/0x21; output size HOutSize (0x29) x4 and VOutSize (0x2C)
// x2 plus low bits in HREF (0x32) and EXHCH (0x2A), reset VGA.
OvSensor::Spec ov7725_spec() {
  return {"OV7725",
          0x21,
          {{0x0A, 0x77},
           {0x0B, 0x21},
           {0x0C, 0x10},
           {0x0D, 0x41},
           {0x11, 0x80},
           {0x17, 0x23},
           {0x18, 0xA0},
           {0x19, 0x07},
           {0x1A, 0xF0},
           {0x1C, 0x7F},
           {0x1D, 0xA2},
           {0x29, 0xA0},
           {0x2C, 0xF0},
           {0x13, 0x8F}},
          {0x0A, 0x0B, 0x1C, 0x1D},
          0x12,
          0x80};
}

}  // namespace

Ov7725::Ov7725(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source)
    : OvSensor(name, ov7725_spec(), std::move(source)) {}

SensorMode Ov7725::decode(double xclk_hz) const {
  SensorMode m;
  const uint8_t clkrc = regs_[0x11];
  // Internal clock = XCLK x PLL(COM4[7:6]) / (2 (CLKRC[5:0] + 1)), or XCLK
  // directly with CLKRC[6]: the SRV-1's 00/01/03/07 for 60/30/15/7.5 fps.
  const double pll = pll_factor(regs_[0x0D]);
  m.pixel_clock_hz = (clkrc & 0x40) ? xclk_hz : xclk_hz * pll / (2.0 * ((clkrc & 0x3F) + 1));
  m.pclk_hz = m.pixel_clock_hz;
  m.width = std::max<uint32_t>(2, (uint32_t(regs_[0x29]) << 2 | (regs_[0x32] & 3)) & ~1u);
  m.height = std::max<uint32_t>(1, uint32_t(regs_[0x2C]) << 1 | ((regs_[0x32] >> 2) & 1));
  m.width = std::min<uint32_t>(m.width, 640);
  m.height = std::min<uint32_t>(m.height, 480);
  // COM3[4] set: YUYV; clear: UYVY (the SRV-1's "flip Y with UV");
  // DSP_Ctrl3 (0x66) bit 7 swaps U and V (its "invert").
  const bool y_first = (regs_[0x0C] & 0x10) != 0, uv_swap = (regs_[0x66] & 0x80) != 0;
  m.order = y_first ? (uv_swap ? YuvOrder::YVYU : YuvOrder::YUYV)
                    : (uv_swap ? YuvOrder::VYUY : YuvOrder::UYVY);
  m.range = YuvRange::Full;
  m.itu656 = (regs_[0x12] & 0x20) != 0;
  m.href_active_high = !(regs_[0x15] & 0x08);
  m.vsync_active_high = !(regs_[0x15] & 0x02);
  return m;
}

// ---- OV9655 ----------------------------------------------------------------

namespace {

// OV9655: IDs 0x96/0x57 (SRV-1 ov9655.h writes VER 0x57), SCCB 0x60/0x61.
OvSensor::Spec ov9655_spec() {
  return {"OV9655",
          0x30,
          {{0x0A, 0x96},
           {0x0B, 0x57},
           {0x11, 0x80},
           {0x1C, 0x7F},
           {0x1D, 0xA2},
           {0x3A, 0x0C},
           {0x13, 0x8F},
           {0x6B, 0x0A}},
          {0x0A, 0x0B, 0x1C, 0x1D},
          0x12,
          0x80};
}

}  // namespace

Ov9655::Ov9655(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source)
    : OvSensor(name, ov9655_spec(), std::move(source)) {}

SensorMode Ov9655::decode(double xclk_hz) const {
  SensorMode m;
  const uint8_t clkrc = regs_[0x11], com7 = regs_[0x12], dcw = regs_[0x72];
  const double pll = pll_factor(regs_[0x6B]);
  m.pixel_clock_hz = (clkrc & 0x40) ? xclk_hz * pll : xclk_hz * pll / ((clkrc & 0x3F) + 1);
  m.pclk_hz = m.pixel_clock_hz;
  if (((com7 >> 4) & 7) == 6) {
    // VGA (the SRV-1 programs COM7 = 0x62: VGA, YUV); DCW (0x72) [1:0]
    // horizontal and [5:4] vertical down-sampling by 2^n: QVGA 0x11,
    // QQVGA 0x22. Frame timing assumed 800 x 500 tP (docs/timing.md).
    m.width = 640 >> std::min(dcw & 3, 2);
    m.height = 480 >> std::min((dcw >> 4) & 3, 2);
    m.line_clocks = 1600;
    m.frame_lines = 500;
    m.array_lines = 480;
  } else {
    // SXGA, assumed 1520 x 1050 tP.
    m.width = 1280, m.height = 1024;
    m.line_clocks = 3040;
    m.frame_lines = 1050;
    m.first_active_line = 20;
    m.array_lines = 1024;
  }
  // TSLB[3:2]: 11 UYVY (the SRV-1's "restore" 0x8C), 10 VYUY ("invert"
  // 0x88), 01 YUYV, 00 YVYU.
  static const YuvOrder kOrder[] = {YuvOrder::YVYU, YuvOrder::YUYV, YuvOrder::VYUY, YuvOrder::UYVY};
  m.order = kOrder[(regs_[0x3A] >> 2) & 3];
  m.range = YuvRange::Full;
  m.itu656 = (regs_[0x04] & 0x40) != 0;
  m.href_active_high = !(regs_[0x15] & 0x08);
  m.vsync_active_high = !(regs_[0x15] & 0x02);
  return m;
}

std::unique_ptr<OvSensor> make_sensor(const std::string& kind, sc_core::sc_module_name name,
                                      std::unique_ptr<FrameSource> source) {
  if (kind == "none") return nullptr;
  if (kind == "ov7670") return std::make_unique<Ov7670>(name, std::move(source));
  if (kind == "ov7725") return std::make_unique<Ov7725>(name, std::move(source));
  if (kind == "ov9655") return std::make_unique<Ov9655>(name, std::move(source));
  throw std::invalid_argument("camera sensor '" + kind +
                              "': expected ov7670, ov9655, ov7725 or none");
}

}  // namespace orgsim::models
