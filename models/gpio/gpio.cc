// sc_spawn (a method per connected input pin) needs the dynamic processes.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "orgsim/models/gpio/gpio.h"

#include <cctype>
#include <stdexcept>
#include <string>

#include "orgsim/bf537.h"

namespace orgsim::models {

// Register map: ADSP-BF537 Hardware Reference, "General-Purpose Ports"
// (all 16 bits, reset 0; reads of the clear/set/toggle aliases return the
// register they act on).
GpioPort::GpioPort(sc_core::sc_module_name name, char letter, uint32_t base, Clocks& clocks)
    : Peripheral(name, base, 0x44, clocks), letter_(letter) {
  regs_.add({
      {"PORTxIO", PORTIO_DATA, 2, 0},
      {"PORTxIO_CLEAR", PORTIO_CLEAR, 2, 0},
      {"PORTxIO_SET", PORTIO_SET, 2, 0},
      {"PORTxIO_TOGGLE", PORTIO_TOGGLE, 2, 0},
      {"PORTxIO_MASKA", PORTIO_MASKA, 2, 0},
      {"PORTxIO_MASKA_CLEAR", PORTIO_MASKA_CLEAR, 2, 0},
      {"PORTxIO_MASKA_SET", PORTIO_MASKA_SET, 2, 0},
      {"PORTxIO_MASKA_TOGGLE", PORTIO_MASKA_TOGGLE, 2, 0},
      {"PORTxIO_MASKB", PORTIO_MASKB, 2, 0},
      {"PORTxIO_MASKB_CLEAR", PORTIO_MASKB_CLEAR, 2, 0},
      {"PORTxIO_MASKB_SET", PORTIO_MASKB_SET, 2, 0},
      {"PORTxIO_MASKB_TOGGLE", PORTIO_MASKB_TOGGLE, 2, 0},
      {"PORTxIO_DIR", PORTIO_DIR, 2, 0},
      {"PORTxIO_POLAR", PORTIO_POLAR, 2, 0},
      {"PORTxIO_EDGE", PORTIO_EDGE, 2, 0},
      {"PORTxIO_BOTH", PORTIO_BOTH, 2, 0},
      {"PORTxIO_INEN", PORTIO_INEN, 2, 0},
  });
  data_ = regs_.find(PORTIO_DATA);
  maska_ = regs_.find(PORTIO_MASKA);
  maskb_ = regs_.find(PORTIO_MASKB);
  dir_ = regs_.find(PORTIO_DIR);
  polar_ = regs_.find(PORTIO_POLAR);
  edge_ = regs_.find(PORTIO_EDGE);
  both_ = regs_.find(PORTIO_BOTH);
  inen_ = regs_.find(PORTIO_INEN);

  data_->on_read = [this] { return uint32_t(data()); };
  data_->on_raw_write = [this](uint32_t v) { write_latch(uint16_t(v)); };
  regs_[PORTIO_CLEAR].on_read = [this] { return uint32_t(data()); };
  regs_[PORTIO_CLEAR].on_raw_write = [this](uint32_t v) { write_latch(latch_ & ~v); };
  regs_[PORTIO_SET].on_read = [this] { return uint32_t(data()); };
  regs_[PORTIO_SET].on_raw_write = [this](uint32_t v) { write_latch(latch_ | v); };
  regs_[PORTIO_TOGGLE].on_read = [this] { return uint32_t(data()); };
  regs_[PORTIO_TOGGLE].on_raw_write = [this](uint32_t v) { write_latch(latch_ ^ v); };
  // The mask registers and their aliases: offset of the register, +4 clear,
  // +8 set, +12 toggle.
  for (Register* mask : {maska_, maskb_}) {
    const uint32_t o = mask->offset();
    mask->on_write = [this](uint32_t, uint32_t) { update(); };
    regs_[o + 4].on_read = [mask] { return mask->get(); };
    regs_[o + 4].on_raw_write = [this, mask](uint32_t v) {
      mask->clear_bits(v);
      update();
    };
    regs_[o + 8].on_read = [mask] { return mask->get(); };
    regs_[o + 8].on_raw_write = [this, mask](uint32_t v) {
      mask->set_bits(v);
      update();
    };
    regs_[o + 12].on_read = [mask] { return mask->get(); };
    regs_[o + 12].on_raw_write = [this, mask](uint32_t v) {
      mask->set(mask->get() ^ v);
      update();
    };
  }
  for (Register* r : {dir_, polar_, edge_, both_, inen_}) {
    r->on_write = [this](uint32_t, uint32_t) { update(); };
  }
}

uint16_t GpioPort::data() const {
  const uint16_t dir = this->dir();
  const uint16_t edge = uint16_t(edge_->get());
  const uint16_t inen = uint16_t(inen_->get());
  const uint16_t level_in = uint16_t((pins_in_ ^ polar_->get()) & inen & ~edge & ~dir);
  return uint16_t((latch_ & (dir | edge)) | level_in);
}

void GpioPort::write_latch(uint16_t v) {
  latch_ = v;
  update();
}

void GpioPort::set_input(unsigned pin, bool level) {
  const uint16_t bit = uint16_t(1u << (pin & 15));
  const bool old = (pins_in_ & bit) != 0;
  if (old == level) return;
  pins_in_ = level ? uint16_t(pins_in_ | bit) : uint16_t(pins_in_ & ~bit);
  const bool sensing = (inen_->get() & bit) && !(dir() & bit);
  if (sensing && (edge_->get() & bit)) {
    const bool rising = level;
    const bool active = (both_->get() & bit) || (rising != ((polar_->get() & bit) != 0));
    if (active) latch_ |= bit;
  }
  update();
}

void GpioPort::connect_input(unsigned pin, const sc_core::sc_signal_in_if<bool>& signal) {
  sc_core::sc_spawn_options opt;
  opt.spawn_method();
  opt.set_sensitivity(&signal.value_changed_event());
  opt.dont_initialize();
  const sc_core::sc_signal_in_if<bool>* s = &signal;
  sc_core::sc_spawn([this, pin, s] { set_input(pin, s->read()); },
                    (std::string("p") + letter_ + std::to_string(pin) + "_in").c_str(), &opt);
}

void GpioPort::set_function_enable(uint16_t fer) {
  fer_ = fer;
  update();
}

void GpioPort::update() {
  const uint16_t d = data();
  data_->set(d);  // the stored value follows, for debuggers
  irq_a.set((d & maska_->get()) != 0);
  irq_b.set((d & maskb_->get()) != 0);
  const uint16_t out = driven() & latch_;
  const uint16_t changed = out ^ last_out_;
  last_out_ = out;
  if (!changed) return;
  for (unsigned pin = 0; pin < 16; ++pin) {
    if (!(changed & (1u << pin))) continue;
    for (auto& f : listeners_) f(pin, (out >> pin) & 1);
  }
}

void GpioPort::reset() {
  Peripheral::reset();
  latch_ = 0;
  fer_ = 0;
  update();
}

// PORTx_FER and PORT_MUX: ADSP-BF537 Hardware Reference, "General-Purpose
// Ports" (16 bits, reset 0: every pin a GPIO).
PortControl::PortControl(sc_core::sc_module_name name, Clocks& clocks, GpioPort& f, GpioPort& g,
                         GpioPort& h)
    : Peripheral(name, PORTF_FER, 0x10, clocks), ports_{&f, &g, &h} {
  regs_.add({
      {"PORTF_FER", PORTF_FER - PORTF_FER, 2, 0},
      {"PORTG_FER", PORTG_FER - PORTF_FER, 2, 0},
      {"PORTH_FER", PORTH_FER - PORTF_FER, 2, 0},
      {"PORT_MUX", PORT_MUX - PORTF_FER, 2, 0},
  });
  for (unsigned k = 0; k < 3; ++k) {
    Register& r = regs_[4 * k];
    r.on_write = [this, k, &r](uint32_t, uint32_t) {
      ports_[k]->set_function_enable(uint16_t(r.get()));
    };
  }
}

void PortControl::reset() {
  Peripheral::reset();
  for (GpioPort* p : ports_) p->set_function_enable(0);
}

void parse_gpio_pin(const std::string& text, char* port, unsigned* pin) {
  const auto bad = [&] {
    return std::invalid_argument("'" + text + "' is not a GPIO pin (PF0-PF15, PG0-PG15, PH0-PH15)");
  };
  if (text.size() < 3 || text.size() > 4 || (text[0] != 'P' && text[0] != 'p')) throw bad();
  const char c = char(std::toupper(static_cast<unsigned char>(text[1])));
  if (c != 'F' && c != 'G' && c != 'H') throw bad();
  unsigned n = 0;
  for (size_t k = 2; k < text.size(); ++k) {
    if (!std::isdigit(static_cast<unsigned char>(text[k]))) throw bad();
    n = n * 10 + unsigned(text[k] - '0');
  }
  if (n > 15) throw bad();
  *port = c;
  *pin = n;
}

}  // namespace orgsim::models
