#include "orgsim/models/bootrom/boot_rom.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"
#include "orgsim/models/core/core.h"
#include "orgsim/models/ebiu/ebiu.h"
#include "orgsim/models/spi/spi.h"

namespace orgsim::models {

namespace {
// The INIT blocks' return stub: IDLE; JUMP.S -2 (the core parks there; the
// model sees the IDLE at this address and takes over again).
constexpr uint16_t kStub[2] = {0x0020, 0x2FFF};
// The ROM gives init code a stack at the top of the scratchpad
// (assumption: the Hardware Reference leaves the ROM's SP unspecified).
constexpr uint32_t kInitStack = BF537_L1_SCRATCH + BF537_L1_SCRATCH_SIZE - 4;
std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}
}  // namespace

BootRom::BootRom(sc_core::sc_module_name name, const sc_core::sc_object* bmode_owner, Core& core,
                 Spi& spi, Ebiu& ebiu, uint8_t* rom, uint32_t rom_base)
    : sc_module(name),
      bmode_(bmode_owner, "bmode", std::string("spi"),
             "BMODE pins for --boot: bypass (run from flash at 0x20000000), flash (8/16-bit "
             "parallel flash), spi (SPI master boot from the serial flash)"),
      spi_baud_(this, "spi_baud", 0x85,
                "SPI_BAUD of the SPI master boot (the boot ROM's 0x85: SCK = SCLK / 266)"),
      core_(core),
      spi_(spi),
      ebiu_(ebiu),
      rom_(rom),
      rom_base_(rom_base) {
  mode_ = parse_mode(bmode_.get());
  for (unsigned k = 0; k < 2; ++k) {
    rom_[kStubOffset + 2 * k] = uint8_t(kStub[k]);
    rom_[kStubOffset + 2 * k + 1] = uint8_t(kStub[k] >> 8);
  }
  SC_THREAD(boot_thread);
}

BootRom::Mode BootRom::parse_mode(const std::string& text) {
  if (text == "bypass") return Mode::Bypass;
  if (text == "flash") return Mode::Flash;
  if (text == "spi") return Mode::Spi;
  throw std::invalid_argument("module.bmode: '" + text + "' is not bypass, flash or spi");
}

void BootRom::arm() {
  armed_ = true;
  isa::Cpu& cpu = core_.cpu();
  cpu.set_environment(isa::Environment::Operating);
  cpu.reset(rom_base_);
  core_.hold();
}

void BootRom::core_idle() {
  if (!in_init_) return;
  const uint32_t pc = core_.cpu().pc();
  if (pc >= return_stub() && pc < return_stub() + 4) {
    in_init_ = false;
    core_.hold();
    init_returned_.notify(sc_core::SC_ZERO_TIME);
  }
}

void BootRom::wait_core_held() {
  while (!core_.held() && !core_.finished()) sc_core::wait(sc_core::SC_ZERO_TIME);
}

void BootRom::fail(const std::string& why) {
  error_ = why;
  log(LogLevel::Error, this, "boot failed: " + why);
  core_.finish(isa::StopReason::HostRequest, kBootErrorExit);
  core_.release();
}

bool BootRom::read(uint8_t* out, uint32_t n) {
  uint32_t device = mode_ == Mode::Spi ? spi_device_size : Ebiu::kFlashWindow;
  if (image_size && image_size < device) device = image_size;
  if (cursor_ > device || n > device - cursor_) return false;
  if (mode_ == Mode::Spi) {
    // Each byte is one 8-bit word through the SPI controller: 8 SCK periods.
    for (uint32_t k = 0; k < n; ++k) {
      sc_core::sc_time done;
      out[k] = uint8_t(spi_.master_transfer(0x00, t_, &done));
      t_ = done;
    }
  } else {
    // The boot ROM's reads of the async bank, timed by the EBIU (its
    // AMBCTL0 reset wait states unless an init block changed them).
    const uint8_t* flash = ebiu_.flash();
    const unsigned width = flash_width_ / 8;
    for (uint32_t k = 0; k < n; ++k) {
      const uint32_t a = cursor_ + k;
      if (a % width == 0) t_ += ebiu_.dma_access(BF537_ASYNC_BASE + a, width, false, t_);
      out[k] = flash[a];
    }
  }
  cursor_ += n;
  return true;
}

void BootRom::spi_begin(uint32_t offset) {
  // As the ROM: SPI_BAUD, SPISSEL1 driven low, master, CPOL/CPHA 1 (mode 3,
  // select by SPI_FLG), 8-bit words, then READ (03) and the 24-bit address.
  RegisterBank& r = spi_.registers();
  r[SPI_BAUD - SPI_CTL].bus_write(uint32_t(spi_baud_.get()));
  r[SPI_FLG - SPI_CTL].bus_write((0xFF00 & ~SPI_FLG_FLG(1)) | SPI_FLG_FLS(1));
  r[SPI_CTL - SPI_CTL].bus_write(SPI_SPE | SPI_MSTR | SPI_CPOL | SPI_CPHA | SPI_TIMOD_TX);
  for (uint8_t b : {uint8_t(0x03), uint8_t(offset >> 16), uint8_t(offset >> 8), uint8_t(offset)}) {
    sc_core::sc_time done;
    spi_.master_transfer(b, t_, &done);
    t_ = done;
  }
}

void BootRom::spi_end() {
  // The select goes high and the controller back to its reset set-up.
  if (t_ > sc_core::sc_time_stamp()) sc_core::wait(t_ - sc_core::sc_time_stamp());
  RegisterBank& r = spi_.registers();
  r[SPI_FLG - SPI_CTL].bus_write(0xFF00);
  r[SPI_CTL - SPI_CTL].bus_write(0x0400);
}

void BootRom::call_init(uint32_t address) {
  // CALL (address) with RETS at the stub: the init code runs on the core
  // from here and returns into the stub, where core_idle() sees it.
  if (t_ > sc_core::sc_time_stamp()) sc_core::wait(t_ - sc_core::sc_time_stamp());
  isa::Cpu& cpu = core_.cpu();
  cpu.s.pc = address;
  cpu.s.rets = return_stub();
  cpu.s.sp() = kInitStack;
  cpu.s.fp() = kInitStack;
  cpu.wake();
  ++init_calls_;
  in_init_ = true;
  core_.release();
  sc_core::wait(init_returned_);
  wait_core_held();
  cpu.wake();
  t_ = sc_core::sc_time_stamp();
}

void BootRom::start_program(uint32_t address) {
  if (t_ > sc_core::sc_time_stamp()) sc_core::wait(t_ - sc_core::sc_time_stamp());
  isa::Cpu& cpu = core_.cpu();
  cpu.evt[1] = address;
  cpu.s.pc = address;
  cpu.wake();
  started_ = true;
  start_address_ = address;
  start_time_ = sc_core::sc_time_stamp();
  log_info(this, std::to_string(blocks_) + " blocks loaded, " + std::to_string(init_calls_) +
                     " init call(s); the program starts at " + hex(address));
  core_.release();
}

bool BootRom::run_stream() {
  std::vector<uint8_t> payload;
  for (unsigned n = 1;; ++n) {
    const uint32_t at = cursor_;
    uint8_t raw[ldr::kHeaderBytes];
    if (!read(raw, sizeof raw)) {
      fail("block " + std::to_string(n) + ": the stream ends inside its header at offset " +
           hex(at) + " (no FINAL block)");
      return false;
    }
    const ldr::BlockHeader h = ldr::parse_header(raw);
    if (h.address == 0xFFFFFFFFu && h.count == 0xFFFFFFFFu && h.flags == 0xFFFF) {
      fail("block " + std::to_string(n) + ": erased flash (all 0xFF) at offset " + hex(at) +
           " where its header should be: the stream has no FINAL block");
      return false;
    }
    const std::string where = "block " + std::to_string(n) + " at offset " + hex(at) + " (" +
                              hex(h.address) + ", " + std::to_string(h.count) + " bytes, flags " +
                              ldr::flag_names(h.flags) + ")";
    if (n == 1 && mode_ == Mode::Flash && (h.flags & ldr::kIgnore)) {
      // The first header's address says the flash width (lfd_bf537.c).
      const uint32_t code = h.address & 0x60;
      flash_width_ = (code == 0x20 || code == 0x60) ? 16 : 8;
    }
    if (h.flags & ldr::kCompressed) {
      fail(where + ": compressed blocks are not supported");
      return false;
    }
    ++blocks_;
    if (h.flags & ldr::kIgnore) {
      payload.resize(h.count);
      if (!read(payload.data(), h.count)) {
        fail(where + ": the stream ends inside the block");
        return false;
      }
    } else if (h.flags & ldr::kZeroFill) {
      // Zero fill: the ROM writes zeros (its time is not charged, an
      // assumption: a memory DMA at one word per SCLK would be ~2% of the
      // SPI time of the same bytes).
      payload.assign(h.count, 0);
      if (!write_memory || !write_memory(h.address, payload.data(), h.count)) {
        fail(where + ": the fill lies outside memory");
        return false;
      }
    } else {
      if (uint64_t(h.address) + h.count > (uint64_t(1) << 32)) {
        fail(where + ": the block runs past the end of the address space");
        return false;
      }
      payload.resize(h.count);
      if (!read(payload.data(), h.count)) {
        fail(where + ": the block runs past the end of the boot image");
        return false;
      }
      if (!write_memory || !write_memory(h.address, payload.data(), h.count)) {
        fail(where + ": the block lies outside memory");
        return false;
      }
    }
    if (h.flags & ldr::kInit) {
      if (mode_ == Mode::Spi) spi_end();
      call_init(h.address);
      if (core_.finished()) return false;
      if (mode_ == Mode::Spi) spi_begin(cursor_);  // a new READ at the next block
    }
    if (h.flags & ldr::kFinal) {
      if (mode_ == Mode::Spi) spi_end();
      start_program((h.flags & ldr::kResVect) ? ldr::kStartResVect : ldr::kStartNoResVect);
      return true;
    }
    // Kernel time follows the ROM block by block.
    if (t_ > sc_core::sc_time_stamp()) sc_core::wait(t_ - sc_core::sc_time_stamp());
  }
}

void BootRom::boot_thread() {
  if (!armed_) return;
  wait_core_held();
  t_ = sc_core::sc_time_stamp();
  switch (mode_) {
    case Mode::Bypass: start_program(BF537_ASYNC_BASE); return;
    case Mode::Flash:
      flash_width_ = 8;
      cursor_ = 0;
      run_stream();
      return;
    case Mode::Spi:
      cursor_ = 0;
      spi_begin(0);
      run_stream();
      return;
  }
}

}  // namespace orgsim::models
