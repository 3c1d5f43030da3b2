// One ADSP-BF537 module (a CM-BF537E-style core module on its carrier):
// the core, its L1 memories, the system bus, the EBIU with SDRAM and flash,
// and the system peripherals, wired as the Hardware Reference's block
// diagram shows (docs/platform.md). The organism (testbench/) is made of
// these; `orgsim run --firmware` runs one.
#pragma once

#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "memory/ram.h"
#include "orgsim/isa/cpu.h"
#include "orgsim/isa/elf.h"
#include "orgsim/isa/syscalls.h"
#include "orgsim/models/bus/router.h"
#include "orgsim/models/common/clocks.h"
#include "orgsim/models/common/properties.h"
#include "orgsim/models/core/core.h"
#include "orgsim/models/camera/ov_sensor.h"
#include "orgsim/models/ctl/sim_control.h"
#include "orgsim/models/dma/dma.h"
#include "orgsim/models/ebiu/ebiu.h"
#include "orgsim/models/emac/emac.h"
#include "orgsim/models/emac/emac_dma.h"
#include "orgsim/models/gpio/gpio.h"
#include "orgsim/models/pll/pll.h"
#include "orgsim/models/rtc/rtc.h"
#include "orgsim/models/rtl/rtl_accel.h"
#include "orgsim/models/rtl/rtl_camera.h"
#include "orgsim/models/ppi/ppi.h"
#include "orgsim/models/ppi/ppi_dma.h"
#include "orgsim/models/sic/sic.h"
#include "orgsim/models/bootrom/boot_rom.h"
#include "orgsim/models/spi/spi.h"
#include "orgsim/models/spi/spi_flash.h"
#include "orgsim/models/twi/twi.h"
#include "orgsim/models/timer/gp_timers.h"
#include "orgsim/models/uart/uart.h"
#include "orgsim/models/wdog/watchdog.h"

namespace orgsim::models {

class Bf537Module : public sc_core::sc_module {
 public:
  explicit Bf537Module(sc_core::sc_module_name name);
  ~Bf537Module() override;

  // Loads an ELF as a debugger would, with the memory set up (PLL and SDRAM
  // controller programmed as the board's boot loader leaves them, unless
  // the boot_preset property is off). virtual_env: a -msim program whose
  // libgloss system calls the host serves (stdout, exit) as orgsim-run does;
  // argv[0] is the program name.
  void load_elf(const isa::ElfImage& image, bool virtual_env,
                const std::vector<std::string>& argv = {});
  const isa::ElfImage* elf() const { return elf_.get(); }

  // Host bytes behind [addr, addr + len) when they are RAM or flash of this
  // module, else nullptr.
  uint8_t* host_pointer(uint32_t addr, uint32_t len);
  bool debug_read(uint32_t addr, void* out, uint32_t len);
  bool debug_write(uint32_t addr, const void* in, uint32_t len);

  Clocks clocks;
  Router bus;
  Core core;
  Ram l1_data_a, l1_data_b, l1_code, l1_code_cache, scratch, boot_rom;
  Ebiu ebiu;
  Sic sic;
  Pll pll;
  SimControl simctl;
  // Exit status of a run the watchdog ended with its reset event.
  static constexpr int kWatchdogResetExit = 3;
  Uart uart0, uart1;
  GpTimers timers;
  GpioPort gpio_f, gpio_g, gpio_h;
  PortControl port_control;
  Rtc rtc;
  Watchdog wdog;
  DmaController dma;
  // The TWI with its bus, the PPI on DMA channel 0, and the camera on both
  // (module.camera.sensor: ov7670, ov9655, ov7725; nullptr for none).
  TwiBus twi_bus;
  Twi twi;
  Ppi ppi;
  std::unique_ptr<OvSensor> camera;
  // module.camera.model=rtl: the sensor's output side and the PPI's receive
  // front end as Verilated RTL (docs/rtl.md); nullptr for the TLM path.
  std::unique_ptr<RtlCameraPpi> rtl_camera;
  // module.accel.enabled: the FPGA Hessian accelerator (Verilated
  // rtl/accel/hessian_accel.sv) on async bank module.accel.bank, its
  // interrupt on GPIO module.accel.irq_pin (docs/rtl.md); nullptr without.
  std::unique_ptr<RtlAccel> accel;
  // The PPI's source on the shared peripheral error input (UARTs 5/6, EMAC 4).
  static constexpr unsigned kPpiErrorIrqSource = 3;
  Emac emac;
  // SPI with the M25P32-style serial flash on SPISSEL1 (the SRV-1's boot
  // flash), and the boot ROM that reads an LDR stream from it or from the
  // parallel flash per module.bmode (docs/platform.md "SPI", "Boot ROM").
  SpiBus spi_bus;
  Spi spi;
  SpiFlash spi_flash;
  BootRom bootrom;
  // Boots through the boot ROM instead of loading an ELF: the LDR stream
  // goes into the flash module.bmode selects (spi: the serial flash, flash:
  // the parallel flash from offset 0). Throws when it does not fit.
  void boot(const std::vector<uint8_t>& ldr_image);

  // Power (the organism's power faults). Off: the core stops, every
  // peripheral goes to its reset state (timers, DMA and the EMAC fall
  // silent) and the PHY loses its link. On: a cold start of the ELF loaded
  // last, with the same command line, as a power-on reset and the boot
  // loader would give it. Called from a SystemC process.
  void power_off();
  void power_on();
  bool powered() const { return core.powered(); }
  // Every memory-mapped peripheral of the module.
  std::vector<Peripheral*> peripherals();

 private:
  Property<bool> boot_preset_;
  Property<std::string> camera_sensor_, camera_source_, camera_model_, camera_vcd_;
  Property<sc_core::sc_time> camera_vcd_from_, camera_vcd_until_;
  PpiDmaPort ppi_dma_{dma};
  void wire_camera();
  EmacDmaPort emac_dma_{dma};
  Property<std::string> flash_page_pin_;
  Property<bool> accel_enabled_;
  Property<Frequency> accel_clock_;
  Property<uint64_t> accel_bank_;
  Property<std::string> accel_irq_pin_;
  Property<bool> accel_skip_quiet_;
  void wire_accel();
  void wire_system_peripherals();
  void wire_spi_and_boot();
  std::unique_ptr<isa::ElfImage> elf_;
  bool virtual_env_ = false;
  std::vector<std::string> argv_;
  std::unique_ptr<isa::HostSyscalls> syscalls_;
};

}  // namespace orgsim::models
