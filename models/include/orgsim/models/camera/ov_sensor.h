// OmniVision CMOS camera sensors on the module's camera connector: the
// OV7670 of the thesis' organism and the OV9655 and OV7725 of the SRV-1
// swarm robot. Each is an SCCB register file on the TWI bus (the 8-bit
// SCCB IDs 0x42/0x43 of the OV7670 and OV7725 are the 7-bit address 0x21;
// the OV9655's 0x60/0x61 is 0x30) and a video source on the PPI: YUV 4:2:2
// at the resolution and byte order its registers select, with VSYNC, HREF
// and PCLK timing from XCLK and the clock registers (docs/platform.md,
// "Camera").
#pragma once

#include <array>
#include <functional>
#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <utility>
#include <vector>

#include "orgsim/models/camera/frame_source.h"
#include "orgsim/models/camera/video_port.h"
#include "orgsim/models/camera/yuv422.h"
#include "orgsim/models/common/properties.h"
#include "orgsim/models/twi/twi_bus.h"

namespace orgsim::models {

// What a frame looks like on the bus, from the registers at its start.
struct SensorMode {
  uint32_t width = 640, height = 480;  // output pixels and lines
  double pixel_clock_hz = 24e6;        // the clock lines are timed in (before the output divider)
  double pclk_hz = 24e6;               // PCLK on the pin: one data byte per period
  uint32_t line_clocks = 1568;         // pixel clocks per sensor line (784 tP, tP = 2 for YUV)
  uint32_t frame_lines = 510;          // sensor lines per frame
  uint32_t vsync_lines = 3;            // VSYNC pulse width
  uint32_t first_active_line = 20;     // sensor line of the first HREF
  uint32_t array_lines = 480;          // sensor lines the output lines are taken from
  YuvOrder order = YuvOrder::YUYV;
  YuvRange range = YuvRange::Full;
  bool itu656 = false;
  bool raw_or_rgb = false;  // a format the model does not output (it sends YUV)
  bool href_active_high = true, vsync_active_high = true;

  // Sensor line of output line k (down-scaled modes skip lines evenly).
  uint32_t sensor_line(uint32_t k) const {
    return first_active_line + uint32_t(uint64_t(k) * array_lines / height);
  }
  uint64_t frame_clocks() const { return uint64_t(frame_lines) * line_clocks; }
};

class OvSensor : public sc_core::sc_module, public TwiDevice {
 public:
  struct Spec {
    const char* model;                                  // "OV7670"
    uint8_t sccb_address7;                              // 7-bit bus address
    std::vector<std::pair<uint8_t, uint8_t>> defaults;  // register reset values (others 0)
    std::vector<uint8_t> read_only;                     // ID registers
    uint8_t reset_register, reset_bit;                  // COM7 bit 7 on all three
  };

  OvSensor(sc_core::sc_module_name name, Spec spec, std::unique_ptr<FrameSource> source);

  void connect(VideoSink* sink) { sink_ = sink; }
  uint8_t sccb_address() const { return spec_.sccb_address7; }
  const char* model() const { return spec_.model; }
  // The register file without side effects, and a write as by SCCB.
  uint8_t reg(uint8_t addr) const { return regs_[addr]; }
  void write_register(uint8_t addr, uint8_t value);
  // The mode the registers select now (a frame latches it at its start).
  SensorMode mode() const;
  // The bytes of the most recent converted frame and their frame index.
  const std::vector<uint8_t>& last_frame_bytes() const { return frame_bytes_; }
  uint64_t last_converted_frame() const { return converted_frame_; }
  uint64_t frames_started() const { return frame_index_; }
  // The bytes frame `index` carries in `mode`, as the sensor computes them.
  std::vector<uint8_t> render(uint64_t index, const sc_core::sc_time& at, const SensorMode& m);

  // TwiDevice (SCCB: 3-phase write ID, sub-address, data; 2-phase write
  // ID, sub-address then 2-phase read ID, data).
  bool twi_start(bool read) override;
  bool twi_write(uint8_t byte) override;
  uint8_t twi_read() override;
  void twi_stop() override;

  // A power-on reset: every register to its default, the frame in progress
  // abandoned (as the COM7 soft reset does).
  void power_on_reset();

  // For a pin-level model of the output side (models/rtl/): false stops
  // this model's own frame and line events; `on_timing_reset` runs at every
  // COM7 soft reset and power-on reset (the timing restarts then).
  void set_video_output(bool on) { video_output_ = on; }
  std::function<void()> on_timing_reset;
  // The bytes frame `index` (exposure from `at`) carries in mode `m`, with
  // the same conversion cache as the model's own output.
  const std::vector<uint8_t>& frame_bytes(uint64_t index, const sc_core::sc_time& at,
                                          const SensorMode& m);

 protected:
  // The sensor's own decoding of its registers.
  virtual SensorMode decode(double xclk_hz) const = 0;
  std::array<uint8_t, 256> regs_{};

 private:
  SC_HAS_PROCESS(OvSensor);
  void run();
  void reset_registers();
  // Waits until t; false when a reset restarted the timing meanwhile.
  bool wait_until(const sc_core::sc_time& t);

  Spec spec_;
  std::unique_ptr<FrameSource> source_;
  VideoSink* sink_ = nullptr;
  Property<Frequency> xclk_;
  Property<Frequency> pclk_override_;
  Property<uint64_t> line_tp_override_, frame_lines_override_;
  std::array<bool, 256> read_only_{};
  uint8_t pointer_ = 0;
  bool expect_subaddress_ = false;
  sc_core::sc_event reset_ev_;
  bool reset_pending_ = false;
  bool slept_past_ = false;      // woke after the end of the frame it slept in
  sc_core::sc_time last_write_;  // of a register (modes latch at frame starts)
  uint64_t frame_index_ = 0;
  // Conversion cache: the last picture converted and how.
  std::vector<uint8_t> frame_bytes_;
  uint64_t converted_frame_ = ~0ull, cached_id_ = ~0ull;
  uint32_t cached_w_ = 0, cached_h_ = 0;
  YuvOrder cached_order_{};
  YuvRange cached_range_{};
  bool warned_format_ = false;
  bool video_output_ = true;
};

// OV7670 (OmniVision datasheet V1.4 register table; Linux ov7670.c).
class Ov7670 : public OvSensor {
 public:
  Ov7670(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source);

 protected:
  SensorMode decode(double xclk_hz) const override;
};

// OV7725 (the SRV-1's later camera; register use of its firmware ov7725.h).
class Ov7725 : public OvSensor {
 public:
  Ov7725(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source);

 protected:
  SensorMode decode(double xclk_hz) const override;
};

// OV9655 (the SRV-1's camera; register use of its firmware ov9655.h).
class Ov9655 : public OvSensor {
 public:
  Ov9655(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source);

 protected:
  SensorMode decode(double xclk_hz) const override;
};

// "ov7670", "ov9655", "ov7725"; nullptr for "none"; throws
// std::invalid_argument for anything else.
std::unique_ptr<OvSensor> make_sensor(const std::string& kind, sc_core::sc_module_name name,
                                      std::unique_ptr<FrameSource> source);

}  // namespace orgsim::models
