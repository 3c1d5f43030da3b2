// The BF537 boot ROM, modelled behaviourally in C++ (not as Blackfin code):
// after reset it reads the LDR boot stream (orgsim/models/bootrom/ldr.h)
// from the device the BMODE pins select, writes each block into memory,
// calls INIT blocks on the core (which return into a two-instruction stub
// in the boot ROM's memory at 0xEF000000), and after the FINAL block starts
// the program at 0xFFA00000 (RESVECT; 0xFFA08000 without it), with EVT1
// pointing there (ADSP-BF537 Hardware Reference, "System Reset and
// Booting"; docs/platform.md "Boot ROM and LDR streams").
//
//   bypass: no boot, the core starts at 0x20000000 (async bank 0 flash).
//   flash:  8/16-bit parallel flash in async bank 0 (EBIU), read with the
//           EBIU's async timing; the leading ignore block gives the width.
//   spi:    SPI master boot from a serial flash on SPISSEL1 (PF10), 24-bit
//           addressing: READ (03) from address 0 through the SPI controller
//           at SPI_BAUD = spi_baud (the ROM's 0x85), every byte timed at SCK.
//
// A stream the ROM cannot follow (a block past memory, a stream that ends
// inside a block, a compressed block, no FINAL within the device) ends the
// run with kBootErrorExit and a log line naming the block and its offset.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <systemc>

#include "orgsim/models/bootrom/ldr.h"
#include "orgsim/models/common/properties.h"

namespace orgsim::models {

class Core;
class Ebiu;
class Spi;

class BootRom : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(BootRom);
  static constexpr int kBootErrorExit = 4;
  enum class Mode { Bypass, Flash, Spi };

  // bmode_owner: the module, whose property "bmode" selects the mode.
  BootRom(sc_core::sc_module_name name, const sc_core::sc_object* bmode_owner, Core& core, Spi& spi,
          Ebiu& ebiu, uint8_t* rom, uint32_t rom_base);

  // Host writes to memory the boot ROM loads into (false: no memory there).
  std::function<bool(uint32_t addr, const uint8_t* data, uint32_t len)> write_memory;
  // Serial flash contents, for the end of the SPI stream (its size).
  uint32_t spi_device_size = 4u << 20;
  // Length of the stream written into the device (0: the whole device): a
  // block beyond it is reported as running past the image.
  uint32_t image_size = 0;

  // Boot at the start of simulation instead of an ELF load: holds the core
  // until the program starts. Call before sc_start.
  void arm();
  bool armed() const { return armed_; }
  Mode mode() const { return mode_; }
  static Mode parse_mode(const std::string& text);
  // The core entered IDLE (Bf537Module chains it to Core::on_idle).
  void core_idle();

  // After the boot: where the program started, when, blocks loaded, errors.
  bool started() const { return started_; }
  uint32_t start_address() const { return start_address_; }
  sc_core::sc_time start_time() const { return start_time_; }
  unsigned blocks() const { return blocks_; }
  unsigned init_calls() const { return init_calls_; }
  const std::string& error() const { return error_; }
  // Where the INIT blocks return to.
  uint32_t return_stub() const { return rom_base_ + kStubOffset; }

 private:
  static constexpr uint32_t kStubOffset = 0x20;
  void boot_thread();
  // Reads n bytes of the stream at the cursor, charging their time to t_.
  bool read(uint8_t* out, uint32_t n);
  void spi_begin(uint32_t offset);
  void spi_end();
  bool run_stream();
  void call_init(uint32_t address);
  void start_program(uint32_t address);
  void fail(const std::string& why);
  void wait_core_held();

  Property<std::string> bmode_;
  Property<uint64_t> spi_baud_;
  Core& core_;
  Spi& spi_;
  Ebiu& ebiu_;
  uint8_t* rom_;
  uint32_t rom_base_;
  Mode mode_ = Mode::Spi;
  bool armed_ = false;
  bool in_init_ = false;
  bool started_ = false;
  unsigned flash_width_ = 8;
  uint32_t cursor_ = 0;  // offset in the boot device
  sc_core::sc_time t_;   // the ROM's own time, ahead of the kernel within a block
  sc_core::sc_event init_returned_;
  uint32_t start_address_ = 0;
  sc_core::sc_time start_time_;
  unsigned blocks_ = 0, init_calls_ = 0;
  std::string error_;
};

}  // namespace orgsim::models
