// The camera connector at pin level: the Verilated rtl/top/cam_ppi.sv (the
// OV7670's output side driving the BF537 PPI receive front end) in place of
// the transaction-level sensor output and PPI front end of a module
// (module.camera.model = rtl; docs/rtl.md). The OvSensor keeps its SCCB
// register file on the TWI and its frame source and YUV conversion, the Ppi
// its memory-mapped registers, status and interrupt, the DMA controller its
// channel: this model reads the registers, supplies the picture's bytes to
// the RTL as a line buffer would, and hands the PPI's words to the DMA
// channel in 32-byte chunks timed at the sample edge of their last word.
//
// Time: the RTL runs from the sensor's master clock (XCLK after the DBLV
// PLL, or module.camera.pclk times the CLKRC divider). One SystemC wake-up
// per sensor line: at a line's start the register inputs are sampled and
// the RTL runs to the next line's start, its DMA data going out with future
// time stamps as the transaction-level PPI's does. While the PPI does not
// listen and no waveform is due, the model sleeps; woken it skips the whole
// frames slept through and replays the rest of the current one.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/models/camera/ov_sensor.h"
#include "orgsim/models/ppi/ppi.h"

class Vcam_ppi;
class VerilatedContext;

namespace orgsim::models {

class RtlCameraPpi : public sc_core::sc_module {
 public:
  // `sensor` must be an OV7670 (the RTL is its output side).
  RtlCameraPpi(sc_core::sc_module_name name, OvSensor& sensor, Ppi& ppi);
  ~RtlCameraPpi() override;

  // Writes the pins (PCLK, HREF, VSYNC, D7:0) and the PPI's word output to
  // a VCD file for simulated times [from, until). Throws when the file
  // cannot be created.
  void trace_vcd(const std::string& path, const sc_core::sc_time& from,
                 const sc_core::sc_time& until);

  // Statistics for tests: master clocks simulated, frames started.
  uint64_t clocks() const { return clocks_total_; }
  uint64_t frames() const { return frame_index_; }

 private:
  SC_HAS_PROCESS(RtlCameraPpi);
  void run();
  void restart(const sc_core::sc_time& at);
  // The PPI's register inputs of a segment (a sensor line), from its first
  // clock (PORT_EN from the core's write, see run_segment).
  struct PpiInputs {
    uint16_t control = 0, count = 0, delay = 0, frame = 0;
  };
  void set_sensor_inputs();
  void run_segment();
  void apply_ppi_inputs(const PpiInputs& in, bool enabled, bool new_segment);
  void rising_edge();
  void falling_edge();
  void note_sample_phase();
  void take_ppi_sample();
  void on_sample(uint64_t sample_half);
  void flush_chunk();
  void new_frame();
  void sleep_while_idle();
  sc_core::sc_time time_of(uint64_t half_cycles) const;
  uint64_t cycles_until(const sc_core::sc_time& t) const;
  void vcd_pins(uint64_t half);
  void vcd_ppi_sample(uint64_t half);
  void vcd_write(uint64_t until_ps);

  OvSensor& sensor_;
  Ppi& ppi_;
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Vcam_ppi> top_;
  sc_core::sc_event reset_ev_;
  bool reset_requested_ = false;

  // Time base: cycle 0 of the pins at origin_, master clock hz_.
  sc_core::sc_time origin_;
  double hz_ = 24e6;
  uint64_t cycle_ = 0;  // the master clock being simulated
  uint64_t clocks_total_ = 0;
  uint64_t frame_cycles_ = 0;  // master clocks per frame of the latched mode
  sc_core::sc_time frame_start_time_;

  // The picture of the current frame (fetched at its first byte request).
  uint64_t frame_index_ = 0, current_frame_ = 0;
  bool frame_fetched_ = false;
  SensorMode frame_mode_;
  const uint8_t* frame_data_ = nullptr;
  uint32_t frame_line_bytes_ = 0, frame_lines_ = 0;

  // PPI side. The RTL evaluates the sample of a PCLK edge at the master
  // edge that follows it (rtl/top/cam_ppi.sv): `sample_back_` half clocks
  // before the edge evaluated (1 undivided, 0 when the sample edge is the
  // master edge itself, 2 divided, a divided PCLK changing at master
  // edges), as the pins show after the last rising edge.
  unsigned sample_back_ = 1;
  PpiInputs segment_;
  bool segment_enabled_at_end_ = false;  // PORT_EN had reached the segment's last clock
  std::vector<uint8_t> chunk_;
  // The sample edge of the chunk's last word in half clocks of the time
  // base; made a time only when the chunk goes to DMA (or when the time base
  // restarts under a pending chunk), not for every word.
  uint64_t chunk_last_half_ = 0;
  bool chunk_last_fixed_ = false;
  sc_core::sc_time chunk_last_;
  bool refused_ = false;  // the DMA channel took less this segment

  // Waveform. The pins of each half clock wait until the PPI samples of
  // their time have been evaluated (at most two half clocks later), so that
  // the PPI's word shows at its sample edge.
  struct VcdEntry {
    uint64_t ps;
    uint32_t pins, word;
  };
  std::FILE* vcd_ = nullptr;
  sc_core::sc_time vcd_from_, vcd_until_;
  std::vector<VcdEntry> vcd_pending_;
  uint32_t vcd_ppi_ = 0, vcd_word_ = 0;  // the PPI's outputs after its last sample
  uint64_t vcd_last_ps_ = ~0ull;
  uint32_t vcd_prev_ = ~0u;
  uint32_t vcd_prev_word_ = ~0u;
};

}  // namespace orgsim::models
