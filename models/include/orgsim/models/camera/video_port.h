// The parallel video bus between an image sensor and the PPI: PCLK, the
// 8-bit data bus, HREF (on the PPI's FS1) and VSYNC (on FS2). To keep the
// simulation fast the sensor reports one event per frame (VSYNC) and one
// per active line (HREF, carrying the line's bytes), not per pixel; the
// receiver computes the time of each byte from PCLK.
#pragma once

#include <cmath>
#include <cstdint>
#include <systemc>

namespace orgsim::models {

struct VideoFrame {
  uint64_t index = 0;
  sc_core::sc_time vsync_start, vsync_end;  // the VSYNC pulse
  sc_core::sc_time period;                  // to the next VSYNC
  uint32_t active_lines = 0;                // HREF lines that follow
  uint32_t total_lines = 0;                 // lines per frame incl. vertical blanking
  bool vsync_active_high = true;            // VSYNC polarity on the pin
};

struct VideoLine {
  uint64_t frame = 0;
  uint32_t line = 0;              // 0-based active line
  const uint8_t* data = nullptr;  // the bytes on D[7:0] while HREF is asserted
  uint32_t bytes = 0;
  sc_core::sc_time href_start;  // the first byte's PCLK edge
  double pclk_hz = 0;           // output PCLK: one byte per period
  bool href_active_high = true;
  // ITU-R 656 embedded codes (COM1.CCIR656): SAV before, EAV after the
  // active bytes instead of relying on HREF/VSYNC.
  bool itu656 = false;

  // The PCLK edge of byte i (i may run past the active bytes into blanking).
  sc_core::sc_time byte_time(uint64_t i) const {
    return href_start + sc_core::sc_time(std::llround(double(i) * 1e12 / pclk_hz), sc_core::SC_PS);
  }
  // HREF deasserts one PCLK after the last byte.
  sc_core::sc_time href_end() const { return byte_time(bytes); }
};

class VideoSink {
 public:
  virtual ~VideoSink() = default;
  // At the start of the VSYNC pulse.
  virtual void video_frame(const VideoFrame& frame) = 0;
  // At HREF's start (the first byte's PCLK edge), with all of the line's
  // bytes: a receiver times what it does with byte i from byte_time(i).
  virtual void video_line(const VideoLine& line) = 0;
  // False: the receiver ignores lines now (the sensor then skips the
  // conversion of its picture, not its timing).
  virtual bool video_listening() const { return true; }
  // Notified when video_listening() may have changed (nullptr: never), so
  // that a sensor nobody listens to sleeps through its frames.
  virtual const sc_core::sc_event* video_listening_changed() const { return nullptr; }
};

}  // namespace orgsim::models
