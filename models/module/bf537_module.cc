#include "orgsim/models/module/bf537_module.h"

#include <cstring>

#include "orgsim/bf537.h"
#include "orgsim/isa/memory.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
const sc_core::sc_time kZero = sc_core::SC_ZERO_TIME;
// The boot ROM occupies 2 KB; the rest of its 4 KB page reads as zero.
constexpr uint32_t kBootRomPage = 0x1000;
}  // namespace

Bf537Module::Bf537Module(sc_core::sc_module_name name)
    : sc_module(name),
      bus("bus"),
      core("core", clocks),
      l1_data_a("l1_data_a", BF537_L1_DATA_SIZE, kZero, kZero, BF537_L1_DATA_A),
      l1_data_b("l1_data_b", BF537_L1_DATA_SIZE, kZero, kZero, BF537_L1_DATA_B),
      l1_code("l1_code", BF537_L1_CODE_SIZE, kZero, kZero, BF537_L1_CODE),
      l1_code_cache("l1_code_cache", BF537_L1_CODE_CACHE_SIZE, kZero, kZero, BF537_L1_CODE_CACHE),
      scratch("scratch", BF537_L1_SCRATCH_SIZE, kZero, kZero, BF537_L1_SCRATCH),
      boot_rom("boot_rom", kBootRomPage, kZero, kZero, BF537_BOOTROM_BASE),
      ebiu("ebiu", clocks),
      sic("sic", clocks),
      pll("pll", clocks),
      simctl("simctl", clocks),
      uart0("uart0", UART0_BASE, clocks, "stdout"),
      uart1("uart1", UART1_BASE, clocks, "none"),
      timers("timers", clocks),
      gpio_f("gpio_f", 'F', PORTFIO_BASE, clocks),
      gpio_g("gpio_g", 'G', PORTGIO_BASE, clocks),
      gpio_h("gpio_h", 'H', PORTHIO_BASE, clocks),
      port_control("port_control", clocks, gpio_f, gpio_g, gpio_h),
      rtc("rtc", clocks),
      wdog("wdog", clocks),
      dma("dma", clocks),
      twi("twi", clocks, twi_bus),
      ppi("ppi", clocks),
      emac("emac", clocks),
      spi("spi", clocks, spi_bus),
      spi_flash("spi_flash"),
      bootrom("bootrom", this, core, spi, ebiu, boot_rom.data(), BF537_BOOTROM_BASE),
      boot_preset_(this, "boot_preset", true,
                   "ELF loading programs PLL and SDRAM as the boot loader would"),
      camera_sensor_(this, "camera.sensor", std::string("ov7670"),
                     "camera on the PPI and TWI: ov7670, ov9655, ov7725 or none"),
      camera_source_(this, "camera.source", default_camera_source(),
                     "camera pictures: an image, a comma list, a glob or a video file"),
      camera_model_(this, "camera.model", std::string("tlm"),
                    "camera output and PPI front end: tlm, or rtl (Verilated pins, docs/rtl.md)"),
      camera_vcd_(this, "camera.vcd", std::string(),
                  "with camera.model=rtl: VCD file of the camera pins and PPI words"),
      camera_vcd_from_(this, "camera.vcd_from", sc_core::SC_ZERO_TIME,
                       "start of the waveform's time window"),
      camera_vcd_until_(this, "camera.vcd_until", sc_core::sc_time(100, sc_core::SC_MS),
                        "end of the waveform's time window"),
      flash_page_pin_(this, "flash_page_pin", std::string("PF4"),
                      "GPIO selecting the flash's upper 2 MB (CM-BF537E: PF4)"),
      accel_enabled_(this, "accel.enabled", false,
                     "the FPGA Hessian accelerator on the expansion bus (docs/rtl.md)"),
      accel_clock_(this, "accel.clock", Frequency{100e6}, "the accelerator's own clock"),
      accel_bank_(this, "accel.bank", 3, "async memory bank of the accelerator: 2 or 3"),
      accel_irq_pin_(this, "accel.irq_pin", std::string("PF6"),
                     "GPIO input the accelerator's interrupt drives"),
      accel_skip_quiet_(this, "accel.skip_quiet", true,
                        "skip the accelerator's quiet clocks (off: evaluate every one, a check)") {
  core.socket.bind(bus.target);
  bus.map(l1_data_a.socket, BF537_L1_DATA_A, BF537_L1_DATA_SIZE, "L1 data bank A");
  bus.map(l1_data_b.socket, BF537_L1_DATA_B, BF537_L1_DATA_SIZE, "L1 data bank B");
  bus.map(l1_code.socket, BF537_L1_CODE, BF537_L1_CODE_SIZE, "L1 instruction SRAM");
  bus.map(l1_code_cache.socket, BF537_L1_CODE_CACHE, BF537_L1_CODE_CACHE_SIZE,
          "L1 instruction SRAM/cache");
  bus.map(scratch.socket, BF537_L1_SCRATCH, BF537_L1_SCRATCH_SIZE, "scratchpad");
  bus.map(boot_rom.socket, BF537_BOOTROM_BASE, kBootRomPage, "boot ROM");
  bus.map(ebiu.mem_socket, BF537_SDRAM_BASE, ebiu.sdram_size(), "SDRAM");
  bus.map(ebiu.mem_socket, BF537_ASYNC_BASE, 4 * BF537_ASYNC_BANK_SIZE, "async memory");
  for (Peripheral* p : std::initializer_list<Peripheral*>{&ebiu, &sic, &pll, &simctl}) {
    bus.map(p->socket, p->base(), p->size(), p->name());
  }

  core.add_dmi_region(BF537_L1_DATA_A, BF537_L1_DATA_SIZE, true, "L1 data bank A");
  core.add_dmi_region(BF537_L1_DATA_B, BF537_L1_DATA_SIZE, true, "L1 data bank B");
  core.add_dmi_region(BF537_L1_CODE, BF537_L1_CODE_SIZE, true, "L1 instruction SRAM");
  core.add_dmi_region(BF537_L1_CODE_CACHE, BF537_L1_CODE_CACHE_SIZE, true,
                      "L1 instruction SRAM/cache");
  core.add_dmi_region(BF537_L1_SCRATCH, BF537_L1_SCRATCH_SIZE, true, "scratchpad");
  core.add_dmi_region(BF537_BOOTROM_BASE, kBootRomPage, false, "boot ROM");
  core.add_dmi_region(BF537_SDRAM_BASE, ebiu.sdram_size(), true, "SDRAM");
  core.add_dmi_region(BF537_ASYNC_BASE, Ebiu::kFlashWindow, false, "flash");
  core.connect_sic(&sic);
  core.set_external_latency(
      [this](uint32_t addr, unsigned bytes, bool write, bool fill, const sc_core::sc_time& at) {
        return ebiu.core_latency(addr, bytes, write, fill, at);
      });
  core.on_idle = [this] {
    pll.core_idle();
    bootrom.core_idle();
  };
  pll.wakeup_irq.connect(&sic, IRQ_PLL_WAKEUP);
  // Bus masters other than the core write RAM behind its decoded code.
  for (Ram* r : {&l1_code, &l1_code_cache, &l1_data_a, &l1_data_b, &scratch}) {
    r->on_bus_write = [this](uint64_t addr, unsigned len) {
      core.memory().note_external_write(uint32_t(addr), len);
    };
  }
  ebiu.on_bus_write = [this](uint32_t addr, unsigned len) {
    core.memory().note_external_write(addr, len);
  };
  simctl.read_string = [this](uint32_t addr) {
    std::string s;
    char c = 0;
    while (s.size() < 127 && debug_read(addr + uint32_t(s.size()), &c, 1) && c) s += c;
    return s;
  };
  simctl.on_exit = [this](int code) { core.finish(isa::StopReason::Exited, code); };
  wire_camera();
  wire_system_peripherals();
  // DMA: its registers on the peripheral bus, its traffic through the same
  // router as the core's (L1 RAMs, EBIU), its interrupts to the SIC.
  bus.map(dma.socket, dma.base(), dma.size(), dma.name());
  dma.mem.bind(bus.target);
  dma.connect_irqs(&sic);
  dma.is_cache = [this](uint32_t addr) {
    const isa::Cpu& cpu = core.cpu();
    const uint32_t imem = cpu.mmu[isa::Cpu::kImemControlIndex];
    const uint32_t dmc = cpu.mmu[isa::Cpu::kDmemControlIndex] & DMEM_DMC_AB_CACHE;
    auto in = [addr](uint32_t base, uint32_t size) { return addr >= base && addr - base < size; };
    if ((imem & IMEM_IMC) && in(BF537_L1_CODE_CACHE, BF537_L1_CODE_CACHE_SIZE)) return true;
    const uint32_t half = BF537_L1_DATA_CACHE_OFFSET;
    if (dmc == DMEM_DMC_ACACHE_BSRAM || dmc == DMEM_DMC_AB_CACHE) {
      if (in(BF537_L1_DATA_A + half, half)) return true;
    }
    return dmc == DMEM_DMC_AB_CACHE && in(BF537_L1_DATA_B + half, half);
  };
  // EMAC: frames over DMA channels 1 (RX) and 2 (TX), whose DMA_DONE lines
  // are IRQ_MAC_RX/TX; its own status (SYSTAT) on IRQ_PERIPHERAL_ERROR.
  bus.map(emac.socket, emac.base(), emac.size(), emac.name());
  emac.connect_dma(&emac_dma_);
  emac.status_irq.connect(&sic, IRQ_PERIPHERAL_ERROR, Emac::kStatusIrqSource);
  wire_spi_and_boot();
  wire_accel();
}

// The accelerator on its async bank (the EBIU routes the bank's accesses to
// it) and its interrupt on a GPIO input, whose interrupt A/B the firmware
// routes to the SIC.
void Bf537Module::wire_accel() {
  if (!accel_enabled_.get()) return;
  char port = 0;
  unsigned pin = 0;
  try {
    parse_gpio_pin(accel_irq_pin_.get(), &port, &pin);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(accel_irq_pin_.key() + ": " + e.what());
  }
  if (accel_irq_pin_.get() == flash_page_pin_.get())
    throw std::invalid_argument(accel_irq_pin_.key() + ": " + accel_irq_pin_.get() +
                                " is the flash page pin");
  const uint64_t bank = accel_bank_.get();
  if (bank != 2 && bank != 3)
    throw std::invalid_argument(accel_bank_.key() +
                                ": 2 or 3 (banks 0-1 hold the CM-BF537E's flash)");
  GpioPort& g = port == 'F' ? gpio_f : port == 'G' ? gpio_g : gpio_h;
  try {
    accel = std::make_unique<RtlAccel>("accel", clocks, ebiu, unsigned(bank), accel_clock_.get().hz,
                                       accel_skip_quiet_.get());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(accel_clock_.key() + ": " + e.what());
  }
  accel->on_irq = [&g, pin](bool level) { g.set_input(pin, level); };
}

// SPI on IRQ_SPI and DMA channel 7 (PMAP SPI), the serial flash on
// SPISSEL1 (PF10, the select the SPI master boot uses), and the boot ROM's
// writes into memory.
void Bf537Module::wire_spi_and_boot() {
  bus.map(spi.socket, spi.base(), spi.size(), spi.name());
  spi.irq.connect(&sic, IRQ_SPI);
  spi.connect_dma(&dma);
  spi_bus.attach(1, &spi_flash);
  bootrom.spi_device_size = spi_flash.size();
  bootrom.write_memory = [this](uint32_t addr, const uint8_t* data, uint32_t len) {
    return debug_write(addr, data, len);
  };
}

void Bf537Module::boot(const std::vector<uint8_t>& ldr_image) {
  const uint32_t len = uint32_t(ldr_image.size());
  switch (bootrom.mode()) {
    case BootRom::Mode::Spi:
      if (ldr_image.size() > spi_flash.size() || !spi_flash.write(0, ldr_image.data(), len)) {
        throw std::invalid_argument("the boot image (" + std::to_string(ldr_image.size()) +
                                    " bytes) does not fit the 4 MB serial flash");
      }
      break;
    case BootRom::Mode::Flash:
    case BootRom::Mode::Bypass:
      if (ldr_image.size() > Ebiu::kFlashWindow) {
        throw std::invalid_argument("the boot image (" + std::to_string(ldr_image.size()) +
                                    " bytes) does not fit the 2 MB flash window");
      }
      std::memcpy(ebiu.flash(), ldr_image.data(), len);
      break;
  }
  bootrom.image_size = len;
  bootrom.arm();
}

// TWI, PPI and camera (docs/platform.md, "Camera", "PPI", "TWI"): the
// sensor's SCCB port on the TWI bus, its video port on the PPI, the PPI's
// data into DMA channel 0; IRQ_TWI, and the PPI's errors on the peripheral
// error input. A camera source that cannot be read ends the set-up with a
// message naming it; only the default (the opencv-doc samples) may be
// missing, the camera then shows black.
void Bf537Module::wire_camera() {
  for (Peripheral* p : std::initializer_list<Peripheral*>{&twi, &ppi}) {
    bus.map(p->socket, p->base(), p->size(), p->name());
  }
  twi.irq.connect(&sic, IRQ_TWI);
  ppi.error_irq.connect(&sic, IRQ_PERIPHERAL_ERROR, kPpiErrorIrqSource);
  ppi.set_dma(&ppi_dma_);
  const std::string& model = camera_model_.get();
  if (model != "tlm" && model != "rtl") {
    throw std::invalid_argument(camera_model_.key() + ": '" + model + "': expected tlm or rtl");
  }
  if (model != "rtl" && !camera_vcd_.get().empty()) {
    throw std::invalid_argument(camera_vcd_.key() +
                                ": the waveform is of the RTL camera's pins (set " +
                                camera_model_.key() + "=rtl)");
  }
  if (camera_sensor_.get() == "none") {
    if (model == "rtl") {
      throw std::invalid_argument(camera_model_.key() + "=rtl needs a camera (" +
                                  camera_sensor_.key() + " is none)");
    }
    return;
  }
  std::unique_ptr<FrameSource> source;
  if (camera_source_.get() == default_camera_source()) {
    // Opened at the first frame the sensor outputs: a run that never
    // starts the camera does not load OpenCV (camera/opencv_backend.h).
    source = open_frame_source_when_needed(camera_source_.get(), [this](const std::string& e) {
      log_warning(this, e + ": the camera shows black");
    });
  } else {
    try {
      source = open_frame_source(camera_source_.get());
    } catch (const std::exception& e) {
      throw std::runtime_error(camera_source_.key() + ": " + e.what());
    }
  }
  try {
    camera = make_sensor(camera_sensor_.get(), "camera", std::move(source));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(camera_sensor_.key() + ": " + e.what());
  }
  twi_bus.attach(camera->sccb_address(), camera.get());
  if (model == "rtl") {
    try {
      rtl_camera = std::make_unique<RtlCameraPpi>("rtl_camera", *camera, ppi);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(camera_model_.key() + "=rtl: " + e.what());
    }
    if (!camera_vcd_.get().empty()) {
      if (camera_vcd_until_.get() <= camera_vcd_from_.get()) {
        throw std::invalid_argument(camera_vcd_until_.key() + " must lie after " +
                                    camera_vcd_from_.key());
      }
      rtl_camera->trace_vcd(camera_vcd_.get(), camera_vcd_from_.get(), camera_vcd_until_.get());
    }
    return;
  }
  camera->connect(&ppi);
}

Bf537Module::~Bf537Module() = default;

// UARTs, GP timers, GPIO with the port control block, RTC and watchdog
// (docs/platform.md). SIC inputs and their shared lines per the Hardware
// Reference's peripheral interrupt table (as Linux's mach-bf537 irq.h and
// the GNU simulator's bf537 port wiring): port F interrupt B shares the
// watchdog's input 31, port G interrupt A port F's input 27, port H the MAC
// inputs 17/18 (the DMA channels use sources 8 and up there); the UARTs'
// line status goes to the peripheral error input 2.
void Bf537Module::wire_system_peripherals() {
  for (Peripheral* p : std::initializer_list<Peripheral*>{&uart0, &uart1, &timers, &gpio_f, &gpio_g,
                                                          &gpio_h, &port_control, &rtc, &wdog}) {
    bus.map(p->socket, p->base(), p->size(), p->name());
  }
  constexpr unsigned kUart0StatusSource = 5, kUart1StatusSource = 6;
  uart0.rx_irq.connect(&sic, IRQ_UART0_RX);
  uart0.tx_irq.connect(&sic, IRQ_UART0_TX);
  uart0.status_irq.connect(&sic, IRQ_PERIPHERAL_ERROR, kUart0StatusSource);
  uart1.rx_irq.connect(&sic, IRQ_UART1_RX);
  uart1.tx_irq.connect(&sic, IRQ_UART1_TX);
  uart1.status_irq.connect(&sic, IRQ_PERIPHERAL_ERROR, kUart1StatusSource);
  for (unsigned n = 0; n < GpTimers::kTimers; ++n) timers.irq[n].connect(&sic, IRQ_TIMER0 + n);
  gpio_f.irq_a.connect(&sic, IRQ_PORTFG_A, 0);
  gpio_g.irq_a.connect(&sic, IRQ_PORTFG_A, 1);
  gpio_f.irq_b.connect(&sic, IRQ_WATCHDOG, 1);
  gpio_g.irq_b.connect(&sic, IRQ_PORTG_B, 0);
  gpio_h.irq_a.connect(&sic, IRQ_MAC_RX, 1);
  gpio_h.irq_b.connect(&sic, IRQ_MAC_TX, 1);
  rtc.irq.connect(&sic, IRQ_RTC);
  wdog.irq.connect(&sic, IRQ_WATCHDOG, 0);
  wdog.on_nmi = [this] { core.raise_nmi(); };
  wdog.on_reset = [this] {
    // A core reset would restart the boot ROM, which is not modelled: the
    // run ends here, with the reason in the log.
    log(LogLevel::Error, this,
        "watchdog reset at PC " + hex32(core.cpu().pc()) +
            ": the run ends (reset through the boot ROM is not modelled)");
    core.finish(isa::StopReason::HostRequest, kWatchdogResetExit);
  };
  // The flash page GPIO: high selects the upper 2 MB half of the 4 MB flash
  // in the 2 MB window at 0x20000000 (Linux's cm_bf537e.c: "gpio-addr-flash"
  // on GPIO_PF4); the core re-fetches its DMI pointers to the flash.
  char port = 'F';
  unsigned pin = 4;
  try {
    parse_gpio_pin(flash_page_pin_.get(), &port, &pin);
  } catch (const std::exception& e) {
    throw std::invalid_argument(flash_page_pin_.key() + ": " + e.what());
  }
  GpioPort& page = port == 'F' ? gpio_f : port == 'G' ? gpio_g : gpio_h;
  page.add_output_listener([this, pin](unsigned p, bool level) {
    if (p == pin) ebiu.set_flash_upper_half(level);
  });
  ebiu.on_flash_window_change = [this] { core.invalidate_dmi(); };
}

uint8_t* Bf537Module::host_pointer(uint32_t addr, uint32_t len) {
  for (Ram* r : {&l1_data_a, &l1_data_b, &l1_code, &l1_code_cache, &scratch, &boot_rom}) {
    if (addr >= r->base() && addr - r->base() < r->size() &&
        len <= r->size() - (addr - r->base())) {
      return r->data() + (addr - r->base());
    }
  }
  if (addr < ebiu.sdram_size() && len <= ebiu.sdram_size() - addr) return ebiu.sdram() + addr;
  const uint32_t off = addr - BF537_ASYNC_BASE;
  if (addr >= BF537_ASYNC_BASE && off < Ebiu::kFlashWindow && len <= Ebiu::kFlashWindow - off) {
    return ebiu.flash_window() + off;
  }
  return nullptr;
}

bool Bf537Module::debug_read(uint32_t addr, void* out, uint32_t len) {
  auto* o = static_cast<uint8_t*>(out);
  for (uint32_t k = 0; k < len; ++k) {
    const uint8_t* p = host_pointer(addr + k, 1);
    if (!p) return false;
    o[k] = *p;
  }
  return true;
}

bool Bf537Module::debug_write(uint32_t addr, const void* in, uint32_t len) {
  const auto* b = static_cast<const uint8_t*>(in);
  for (uint32_t k = 0; k < len; ++k) {
    uint8_t* p = host_pointer(addr + k, 1);
    if (!p) return false;
    *p = b[k];
  }
  core.memory().note_external_write(addr, len);
  return true;
}

void Bf537Module::load_elf(const isa::ElfImage& image, bool virtual_env,
                           const std::vector<std::string>& argv) {
  if (elf_.get() != &image) elf_ = std::make_unique<isa::ElfImage>(image);
  virtual_env_ = virtual_env;
  if (&argv != &argv_) argv_ = argv;
  // The loader writes through a memory map of the same host storage the core
  // will reach by DMI.
  isa::Memory loader;
  for (Ram* r : {&l1_data_a, &l1_data_b, &l1_code, &l1_code_cache, &scratch}) {
    loader.map_direct(uint32_t(r->base()), uint32_t(r->size()), r->data());
  }
  loader.map_direct(0, ebiu.sdram_size(), ebiu.sdram());
  loader.map_direct(BF537_ASYNC_BASE, Ebiu::kFlashWindow, ebiu.flash_window());
  std::string error;
  if (!isa::load_elf(image, loader, &error)) throw std::runtime_error(error);
  if (boot_preset_.get()) {
    // 25 MHz CLKIN, MSEL 20, CSEL 0, SSEL 5: CCLK 500 MHz, SCLK 100 MHz (the
    // SRV-1's 500 MHz core), and the board's SDRAM set-up.
    pll.preset(20 << PLL_CTL_MSEL_SHIFT, 0x0005);
    ebiu.preset_board_setup();
  }
  isa::Cpu& cpu = core.cpu();
  cpu.set_environment(virtual_env ? isa::Environment::Virtual : isa::Environment::Operating);
  cpu.reset(image.entry);
  if (virtual_env) {
    // As orgsim-run: the stack at the top of SDRAM, caches on over all of
    // external memory (such programs cannot set them up).
    cpu.s.sp() = ebiu.sdram_size();
    cpu.ksp = ebiu.sdram_size();
    cpu.s.usp = ebiu.sdram_size();
    cpu.timing().set_cache_mode(isa::CacheMode::AllCached);
    std::vector<std::string> args = argv;
    if (args.empty()) args.push_back("program");
    syscalls_ = std::make_unique<isa::HostSyscalls>(args, std::string());
    syscalls_->attach(cpu);
  } else {
    // Bare metal gets its arguments as one string in scratch SRAM with R0
    // pointing at it, as orgsim-run passes them (and Linux expects from a
    // boot loader).
    std::string cmdline;
    for (size_t k = 1; k < argv.size(); ++k) cmdline += argv[k] + " ";
    if (cmdline.size() >= BF537_L1_SCRATCH_SIZE) cmdline.resize(BF537_L1_SCRATCH_SIZE - 1);
    debug_write(BF537_L1_SCRATCH, cmdline.c_str(), uint32_t(cmdline.size() + 1));
    cpu.s.r(0) = BF537_L1_SCRATCH;
  }
}

}  // namespace orgsim::models

namespace orgsim::models {

std::vector<Peripheral*> Bf537Module::peripherals() {
  return {&ebiu,   &sic,          &pll, &simctl, &uart0, &uart1, &timers, &gpio_f, &gpio_g,
          &gpio_h, &port_control, &rtc, &wdog,   &dma,   &twi,   &ppi,    &emac,   &spi};
}

void Bf537Module::power_off() {
  core.power_off();
  for (Peripheral* p : peripherals()) p->reset();
  emac.phy.set_cable(false);
}

void Bf537Module::power_on() {
  if (!elf_) throw std::logic_error(std::string(name()) + ": power on without a program");
  for (Peripheral* p : peripherals()) p->reset();
  if (camera) camera->power_on_reset();
  load_elf(*elf_, virtual_env_, argv_);
  core.power_on();
}

}  // namespace orgsim::models
