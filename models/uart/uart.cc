#include "orgsim/models/uart/uart.h"

#include <cstdio>

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
constexpr uint16_t kLineErrors = UART_LSR_OE | UART_LSR_PE | UART_LSR_FE | UART_LSR_BI;
}

// Register map: ADSP-BF537 Hardware Reference, "UART Port Controllers"
// (all registers 16 bits wide, 8 bits used; DLL resets to 1, LSR to 0x60:
// THR and the shift register empty; IIR to 0x01: no interrupt pending).
Uart::Uart(sc_core::sc_module_name name, uint32_t base, Clocks& clocks,
           const std::string& default_backend)
    : Peripheral(name, base, 0x28, clocks),
      backend_spec_(this, "backend", default_backend,
                    "serial line on the host: stdout, none, file:PATH, pty, tcp:PORT"),
      poll_period_(this, "poll_period", sc_core::sc_time(1, sc_core::SC_MS),
                   "simulated interval at which host input (pty, tcp) is read") {
  regs_.add({
      {"UART_THR/RBR/DLL", UART_THR, 2, 0x0001},
      {"UART_IER/DLH", UART_IER, 2, 0x0000},
      {"UART_IIR", UART_IIR, 2, 0x0001, Access::ReadOnly},
      {"UART_LCR", UART_LCR, 2, 0x0000, Access::ReadWrite, 0x00FF},
      {"UART_MCR", UART_MCR, 2, 0x0000, Access::ReadWrite, UART_MCR_LOOP_ENA},
      {"UART_LSR", UART_LSR, 2, 0x0060, Access::ReadOnly},
      {"UART_MSR", UART_MSR, 2, 0x0000, Access::ReadOnly},
      {"UART_SCR", UART_SCR, 2, 0x0000, Access::ReadWrite, 0x00FF},
      {"UART_GCTL", UART_GCTL, 2, 0x0000, Access::ReadWrite, 0x003F},
  });
  lcr_ = regs_.find(UART_LCR);
  mcr_ = regs_.find(UART_MCR);
  gctl_ = regs_.find(UART_GCTL);

  Register& data = regs_[UART_THR];
  data.on_read = [this] {
    advance(now());
    return uint32_t(dlab() ? dll_ : read_rbr());
  };
  data.on_raw_write = [this](uint32_t v) {
    advance(now());
    if (dlab()) {
      dll_ = uint16_t(v & 0xFF);
    } else {
      write_thr(uint8_t(v), now());
    }
    update_irqs();
  };
  Register& ier = regs_[UART_IER];
  ier.on_read = [this] { return uint32_t(dlab() ? dlh_ : ier_); };
  ier.on_raw_write = [this](uint32_t v) {
    advance(now());
    if (dlab()) {
      dlh_ = uint16_t(v & 0xFF);
    } else {
      // Enabling ETBEI with THR empty asks for service at once (16550).
      if ((v & UART_IER_ETBEI) && !(ier_ & UART_IER_ETBEI)) thre_acked_ = false;
      ier_ = uint16_t(v & (UART_IER_ERBFI | UART_IER_ETBEI | UART_IER_ELSI));
    }
    update_irqs();
  };
  regs_[UART_IIR].on_read = [this] {
    advance(now());
    const uint16_t v = iir_value();
    // Reading IIR while it reports THR empty clears that request.
    if (v == UART_IIR_THRE) {
      thre_acked_ = true;
      update_irqs();
    }
    return uint32_t(v);
  };
  regs_[UART_LSR].on_read = [this] {
    advance(now());
    const uint16_t v = lsr_value();
    line_errors_ = 0;  // OE, PE, FE, BI clear when LSR is read
    update_irqs();
    return uint32_t(v);
  };
  lcr_->on_write = [this](uint32_t, uint32_t) { update_irqs(); };
  gctl_->on_write = [this](uint32_t old, uint32_t) {
    if (!(old & UART_GCTL_UCEN) && (gctl_->get() & UART_GCTL_UCEN)) {
      advance(now());
      start_tx(now());
      update_irqs();
    }
  };

  try {
    backend_ = make_uart_backend(backend_spec_.get());
  } catch (const std::exception& e) {
    throw std::invalid_argument(backend_spec_.key() + ": " + e.what());
  }
  if (backend_->interactive()) {
    std::fprintf(stderr, "%s: %s\n", this->name(), backend_->describe().c_str());
  }
  if (poll_period_.get() <= sc_core::SC_ZERO_TIME) {
    throw std::invalid_argument(poll_period_.key() + ": must be positive");
  }
  SC_METHOD(on_event);
  sensitive << event_;
  dont_initialize();
  SC_METHOD(poll);
  sensitive << poll_event_;
}

Uart::~Uart() = default;

bool Uart::dlab() const { return (lcr_->get() & UART_LCR_DLAB) != 0; }

uint32_t Uart::divisor() const {
  const uint32_t d = uint32_t(dlh_) << 8 | dll_;
  return d == 0 ? 65536 : d;  // a divisor of 0 divides by 65536
}

sc_core::sc_time Uart::frame_time() const {
  const uint32_t lcr = lcr_->get();
  const uint32_t data = 5 + (lcr & UART_LCR_WLS_MASK);
  const uint32_t parity = (lcr & UART_LCR_PEN) ? 1 : 0;
  // In sixteenths of a bit: the UART samples at 16 times the baud rate.
  uint32_t stop16 = 16;
  if (lcr & UART_LCR_STB) stop16 = data == 5 ? 24 : 32;
  const uint64_t sixteenths = 16ull * (1 + data + parity) + stop16;
  return clocks_.sclks(sixteenths * divisor());
}

uint16_t Uart::lsr_value() const {
  uint16_t v = line_errors_;
  if (dr_) v |= UART_LSR_DR;
  if (!thr_full_) v |= UART_LSR_THRE;
  if (!thr_full_ && !tsr_busy_) v |= UART_LSR_TEMT;
  return v;
}

uint16_t Uart::iir_value() const {
  if ((ier_ & UART_IER_ELSI) && line_errors_) return UART_IIR_RLS;
  if ((ier_ & UART_IER_ERBFI) && dr_) return UART_IIR_RDR;
  if ((ier_ & UART_IER_ETBEI) && !thr_full_ && !thre_acked_) return UART_IIR_THRE;
  return UART_IIR_NINT;
}

void Uart::update_irqs() {
  rx_irq.set((ier_ & UART_IER_ERBFI) && dr_);
  tx_irq.set((ier_ & UART_IER_ETBEI) && !thr_full_ && !thre_acked_);
  status_irq.set((ier_ & UART_IER_ELSI) && line_errors_);
  // Stored values follow the model state, for debuggers (transport_dbg).
  regs_[UART_THR].set(dlab() ? dll_ : rbr_);
  regs_[UART_IER].set(dlab() ? dlh_ : ier_);
  regs_[UART_IIR].set(iir_value());
  regs_[UART_LSR].set(lsr_value());
}

uint8_t Uart::read_rbr() {
  dr_ = false;
  update_irqs();
  return rbr_;
}

void Uart::write_thr(uint8_t byte, const sc_core::sc_time& t) {
  thre_acked_ = false;
  if (thr_full_) {
    log_warning(this, "THR written while full: character " + std::to_string(thr_) + " lost");
  }
  thr_ = byte;
  thr_full_ = true;
  start_tx(t);
  update_irqs();
  schedule();
}

// THR to the shift register when the shift register is free. The transfer
// is modelled as immediate (the Hardware Reference gives no latency).
void Uart::start_tx(const sc_core::sc_time& t) {
  if (!thr_full_ || tsr_busy_ || !(gctl_->get() & UART_GCTL_UCEN)) return;
  tsr_ = thr_;
  thr_full_ = false;
  thre_acked_ = false;
  tsr_busy_ = true;
  tsr_done_ = t + frame_time();
  if (on_dma_request) on_dma_request();
}

void Uart::rx_complete(uint8_t byte) {
  if (!(gctl_->get() & UART_GCTL_UCEN)) return;  // receiver not clocked: lost
  if (dr_) line_errors_ |= UART_LSR_OE;          // the unread character is overwritten
  rbr_ = byte;
  dr_ = true;
  if (on_dma_request) on_dma_request();
}

void Uart::advance(const sc_core::sc_time& t) {
  for (;;) {
    const bool tx_due = tsr_busy_ && tsr_done_ <= t;
    const bool rx_due = rx_busy_ && rx_done_ <= t;
    if (!tx_due && !rx_due) break;
    if (tx_due && (!rx_due || tsr_done_ <= rx_done_)) {
      const sc_core::sc_time at = tsr_done_;
      tsr_busy_ = false;
      transmitted_ += char(tsr_);
      tx_times_.push_back(at);
      if (mcr_->get() & UART_MCR_LOOP_ENA) {
        rx_complete(tsr_);  // loopback: TX feeds RX, nothing leaves the chip
      } else {
        backend_->write(tsr_);
      }
      start_tx(at);
    } else {
      const sc_core::sc_time at = rx_done_;
      rx_busy_ = false;
      // In loopback the receiver listens to the transmitter, not the pin.
      if (!(mcr_->get() & UART_MCR_LOOP_ENA)) rx_complete(rx_char_);
      rx_line_free_ = at;
      if (!rx_waiting_.empty()) {
        rx_char_ = rx_waiting_.front();
        rx_waiting_.pop_front();
        rx_busy_ = true;
        rx_done_ = at + frame_time();
      }
    }
  }
  update_irqs();
}

void Uart::schedule() {
  bool any = false;
  sc_core::sc_time next;
  if (tsr_busy_) {
    next = tsr_done_;
    any = true;
  }
  if (rx_busy_ && (!any || rx_done_ < next)) {
    next = rx_done_;
    any = true;
  }
  if (!any) return;
  const sc_core::sc_time stamp = sc_core::sc_time_stamp();
  event_.notify(next > stamp ? next - stamp : sc_core::SC_ZERO_TIME);
}

void Uart::on_event() {
  advance(sc_core::sc_time_stamp());
  schedule();
}

void Uart::receive(const std::string& bytes) {
  const sc_core::sc_time t = now();
  advance(t);
  for (char c : bytes) rx_waiting_.push_back(uint8_t(c));
  if (!rx_busy_ && !rx_waiting_.empty()) {
    rx_char_ = rx_waiting_.front();
    rx_waiting_.pop_front();
    rx_busy_ = true;
    rx_done_ = (rx_line_free_ > t ? rx_line_free_ : t) + frame_time();
  }
  schedule();
}

void Uart::poll() {
  if (!backend_->interactive()) return;
  uint8_t buffer[256];
  const size_t n = backend_->read(buffer, sizeof buffer);
  if (n) receive(std::string(reinterpret_cast<char*>(buffer), n));
  poll_event_.notify(poll_period_.get());
}

bool Uart::rx_ready() {
  advance(now());
  return dr_;
}

uint8_t Uart::take_rx() {
  advance(now());
  return read_rbr();
}

bool Uart::tx_ready() {
  advance(now());
  return !thr_full_;
}

void Uart::put_tx(uint8_t byte) {
  advance(now());
  write_thr(byte, now());
}

void Uart::reset() {
  Peripheral::reset();
  dll_ = 1;
  dlh_ = 0;
  ier_ = 0;
  thr_full_ = tsr_busy_ = thre_acked_ = false;
  dr_ = rx_busy_ = false;
  line_errors_ = 0;
  rx_waiting_.clear();
  update_irqs();
}

}  // namespace orgsim::models
