#include "orgsim/models/twi/twi.h"

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = TWI_BASE;
constexpr uint32_t kFifoDepth = 2;  // bytes, each direction (Hardware Reference)
constexpr uint16_t kMasterStatW1C = TWI_LOSTARB | TWI_ANAK | TWI_DNAK | TWI_BUFRDERR | TWI_BUFWRERR;
}  // namespace

Twi::Twi(sc_core::sc_module_name name, Clocks& clocks, TwiBus& bus)
    : Peripheral(name, kBase, 0x100, clocks), bus_(bus) {
  // All TWI registers are 16 bits wide and reset to 0 (Hardware Reference,
  // TWI register descriptions).
  regs_.add({
      {"TWI_CLKDIV", TWI_CLKDIV - kBase, 2, 0},
      {"TWI_CONTROL", TWI_CONTROL - kBase, 2, 0, Access::ReadWrite, 0x02FF},
      {"TWI_SLAVE_CTL", TWI_SLAVE_CTL - kBase, 2, 0, Access::ReadWrite, 0x001F},
      {"TWI_SLAVE_STAT", TWI_SLAVE_STAT - kBase, 2, 0, Access::ReadOnly},
      {"TWI_SLAVE_ADDR", TWI_SLAVE_ADDR - kBase, 2, 0, Access::ReadWrite, 0x007F},
      {"TWI_MASTER_CTL", TWI_MASTER_CTL - kBase, 2, 0, Access::ReadWrite, 0xFFFF},
      {"TWI_MASTER_STAT", TWI_MASTER_STAT - kBase, 2, 0, Access::W1C, kMasterStatW1C},
      {"TWI_MASTER_ADDR", TWI_MASTER_ADDR - kBase, 2, 0, Access::ReadWrite, 0x007F},
      {"TWI_INT_STAT", TWI_INT_STAT - kBase, 2, 0, Access::W1C, 0x00FF},
      {"TWI_INT_MASK", TWI_INT_MASK - kBase, 2, 0, Access::ReadWrite, 0x00FF},
      {"TWI_FIFO_CTL", TWI_FIFO_CTL - kBase, 2, 0, Access::ReadWrite, 0x000F},
      {"TWI_FIFO_STAT", TWI_FIFO_STAT - kBase, 2, 0, Access::ReadOnly},
      {"TWI_XMT_DATA8", TWI_XMT_DATA8 - kBase, 2, 0, Access::WriteOnly, 0x00FF},
      {"TWI_XMT_DATA16", TWI_XMT_DATA16 - kBase, 2, 0, Access::WriteOnly},
      {"TWI_RCV_DATA8", TWI_RCV_DATA8 - kBase, 2, 0, Access::ReadOnly},
      {"TWI_RCV_DATA16", TWI_RCV_DATA16 - kBase, 2, 0, Access::ReadOnly},
  });
  clkdiv_ = &regs_[TWI_CLKDIV - kBase];
  control_ = &regs_[TWI_CONTROL - kBase];
  mctl_ = &regs_[TWI_MASTER_CTL - kBase];
  mstat_ = &regs_[TWI_MASTER_STAT - kBase];
  maddr_ = &regs_[TWI_MASTER_ADDR - kBase];
  istat_ = &regs_[TWI_INT_STAT - kBase];
  imask_ = &regs_[TWI_INT_MASK - kBase];
  fctl_ = &regs_[TWI_FIFO_CTL - kBase];
  fstat_ = &regs_[TWI_FIFO_STAT - kBase];

  control_->on_write = [this](uint32_t old, uint32_t v) {
    if ((old & TWI_ENA) && !(v & TWI_ENA)) {
      // Disabling the TWI empties the FIFOs and abandons a transfer.
      xmt_.clear();
      rcv_.clear();
      update_fifo_stat();
      ctl_ev_.notify(now() - sc_core::sc_time_stamp());
    }
  };
  mctl_->on_write = [this](uint32_t, uint32_t v) {
    const sc_core::sc_time delay = now() - sc_core::sc_time_stamp();
    if (in_transfer_ || start_pending_) {
      // STOP, RSTART, MDIR and DCNT updates of the transfer in flight, or
      // the write that continues after a repeated-start MCOMP.
      ctl_written_ = true;
      ctl_ev_.notify(delay);
      return;
    }
    if (!(v & TWI_MEN)) return;
    if (!(control_->get() & TWI_ENA)) {
      log_warning(this, "TWI_MASTER_CTL.MEN set while TWI_CONTROL.TWI_ENA is 0: no transfer");
      return;
    }
    // MPROG is visible from the write on: firmware polls it.
    mstat_->set_bits(TWI_MPROG);
    start_pending_ = true;
    start_ev_.notify(delay);
  };
  istat_->on_write = [this](uint32_t, uint32_t) { update_irq(); };
  imask_->on_write = [this](uint32_t, uint32_t) { update_irq(); };
  fctl_->on_write = [this](uint32_t, uint32_t v) {
    if (v & TWI_XMTFLUSH) xmt_.clear();
    if (v & TWI_RCVFLUSH) rcv_.clear();
    update_fifo_stat();
    fifo_ev_.notify(now() - sc_core::sc_time_stamp());
  };
  regs_[TWI_XMT_DATA8 - kBase].on_write = [this](uint32_t, uint32_t v) { push_xmt(uint8_t(v)); };
  regs_[TWI_XMT_DATA16 - kBase].on_write = [this](uint32_t, uint32_t v) {
    if (xmt_.size() != 0) {
      log_warning(this, "TWI_XMT_DATA16 written with the transmit FIFO not empty: dropped");
      return;
    }
    push_xmt(uint8_t(v));  // the low byte goes out first
    push_xmt(uint8_t(v >> 8));
  };
  regs_[TWI_RCV_DATA8 - kBase].on_read = [this] { return uint32_t(pop_rcv()); };
  regs_[TWI_RCV_DATA16 - kBase].on_read = [this] {
    if (rcv_.size() < 2) {
      log_warning(this, "TWI_RCV_DATA16 read with fewer than two bytes in the receive FIFO");
    }
    const uint32_t lo = pop_rcv();  // the first byte received is the low byte
    return lo | uint32_t(pop_rcv()) << 8;
  };

  SC_THREAD(master_thread);
}

void Twi::reset() {
  Peripheral::reset();
  xmt_.clear();
  rcv_.clear();
  start_pending_ = in_transfer_ = awaiting_restart_ = ctl_written_ = false;
  update_irq();
}

sc_core::sc_time Twi::bit_time() const {
  // The reference clock is SCLK / PRESCALE (about 10 MHz when firmware
  // follows the Hardware Reference); one SCL period is CLKLOW + CLKHI of its
  // periods. Zero fields count as 1 (the hardware's behaviour is not
  // documented; a log line says so at the start of a transfer).
  const uint32_t prescale = control_->get() & TWI_CONTROL_PRESCALE_MASK;
  const uint32_t lo = clkdiv_->get() & 0xFF, hi = clkdiv_->get() >> 8;
  const uint64_t ref_sclks = prescale ? prescale : 1;
  return clocks_.sclks(ref_sclks * ((lo ? lo : 1) + (hi ? hi : 1)));
}

void Twi::wait_bits(unsigned bits) { sc_core::wait(bit_time() * double(bits)); }

uint32_t Twi::dcnt() const { return (mctl_->get() & TWI_DCNT_MASK) >> TWI_DCNT_SHIFT; }

void Twi::set_dcnt(uint32_t n) {
  mctl_->set((mctl_->get() & ~TWI_DCNT_MASK) | (n << TWI_DCNT_SHIFT & TWI_DCNT_MASK));
}

void Twi::push_xmt(uint8_t byte) {
  if (fctl_->get() & TWI_XMTFLUSH) return;  // held empty while flushing
  if (xmt_.size() >= kFifoDepth) {
    log_warning(this, "TWI transmit FIFO full: byte dropped");
    return;
  }
  xmt_.push_back(byte);
  update_fifo_stat();
  fifo_ev_.notify(now() - sc_core::sc_time_stamp());
}

uint8_t Twi::pop_rcv() {
  if (rcv_.empty()) {
    log_warning(this, "TWI receive FIFO read while empty: reads 0");
    return 0;
  }
  const uint8_t b = rcv_.front();
  rcv_.pop_front();
  update_fifo_stat();
  fifo_ev_.notify(now() - sc_core::sc_time_stamp());
  return b;
}

void Twi::update_fifo_stat() {
  // 00 empty, 01 one byte, 11 full (Hardware Reference, TWI_FIFO_STAT).
  auto code = [](size_t n) -> uint32_t { return n == 0 ? 0 : n == 1 ? 1 : 3; };
  fstat_->set(code(xmt_.size()) | code(rcv_.size()) << TWI_RCVSTAT_SHIFT);
}

void Twi::set_int(uint16_t bits) {
  if (bits & (TWI_INT_MCOMP | TWI_INT_MERR)) last_status_ = sc_core::sc_time_stamp();
  istat_->set_bits(bits);
  update_irq();
}

void Twi::update_irq() { irq.set((istat_->get() & imask_->get()) != 0); }

void Twi::finish(uint16_t int_bits) {
  // MEN clears at the end of every transfer, also one ended by an error.
  mctl_->clear_bits(TWI_MEN);
  mstat_->clear_bits(TWI_MPROG | TWI_BUSBUSY);
  in_transfer_ = false;
  ++transfers_;
  last_completion_ = sc_core::sc_time_stamp();
  set_int(int_bits);
}

void Twi::master_thread() {
  for (;;) {
    while (!start_pending_) sc_core::wait(start_ev_);
    transfer();
  }
}

void Twi::transfer() {
  in_transfer_ = true;
  start_pending_ = false;
  mstat_->set_bits(TWI_MPROG | TWI_BUSBUSY);
  if ((clkdiv_->get() & 0xFF) == 0 || (clkdiv_->get() >> 8) == 0 ||
      (control_->get() & TWI_CONTROL_PRESCALE_MASK) == 0) {
    log_warning(this, "TWI transfer with a zero CLKDIV field or PRESCALE: counted as 1");
  }
  auto enabled = [this] { return (control_->get() & TWI_ENA) != 0; };
  auto abandon = [this] {
    // TWI_ENA cleared mid-transfer: the bus is released without status.
    mctl_->clear_bits(TWI_MEN);
    mstat_->clear_bits(TWI_MPROG | TWI_BUSBUSY);
    in_transfer_ = false;
  };
  TwiDevice* dev = nullptr;
  uint16_t result = TWI_INT_MCOMP;
  for (;;) {
    wait_bits(1);  // START or repeated START
    if (!enabled()) return abandon();
    const bool read = (mctl_->get() & TWI_MDIR) != 0;
    const bool sccb = (control_->get() & TWI_SCCB) != 0;
    dev = bus_.find(uint8_t(maddr_->get()));
    const bool addr_ack = dev && dev->twi_start(read);
    wait_bits(9);  // 7 address bits, R/W, acknowledge
    if (!enabled()) return abandon();
    // SCCB: the 9th bit is "don't care"; the master ignores it.
    if (!addr_ack && !sccb) {
      mstat_->set_bits(TWI_ANAK);
      result = TWI_INT_MERR;
      break;
    }
    for (;;) {
      const uint32_t n = dcnt();
      if (n == 0) break;
      // DCNT = 0xFF: no count; the transfer runs until firmware sets STOP.
      if (n == 0xFF && (mctl_->get() & TWI_STOP)) break;
      if (!read) {
        // An empty FIFO stalls the master (SCL held low) until data or STOP.
        while (xmt_.empty() && !(mctl_->get() & TWI_STOP) && enabled()) {
          sc_core::wait(fifo_ev_ | ctl_ev_);
        }
        if (!enabled()) return abandon();
        if (xmt_.empty()) break;  // STOP requested
        const uint8_t byte = xmt_.front();
        xmt_.pop_front();
        update_fifo_stat();
        const bool intlen2 = (fctl_->get() & TWI_XMTINTLEN) != 0;
        if (intlen2 ? xmt_.empty() : xmt_.size() < kFifoDepth) set_int(TWI_INT_XMTSERV);
        wait_bits(9);
        if (!enabled()) return abandon();
        const bool ack = dev && dev->twi_write(byte);
        if (!ack && !sccb) {
          mstat_->set_bits(TWI_DNAK);
          result = TWI_INT_MERR;
          break;
        }
      } else {
        // A full receive FIFO stalls the master before the next byte.
        while (rcv_.size() >= kFifoDepth && enabled()) sc_core::wait(fifo_ev_ | ctl_ev_);
        if (!enabled()) return abandon();
        const uint8_t byte = dev ? dev->twi_read() : 0xFF;  // nobody drives SDA: 1s
        wait_bits(9);  // 8 data bits, the master's ACK (NAK on the last byte)
        if (!enabled()) return abandon();
        rcv_.push_back(byte);
        update_fifo_stat();
        const bool intlen2 = (fctl_->get() & TWI_RCVINTLEN) != 0;
        if (!intlen2 || rcv_.size() == kFifoDepth) set_int(TWI_INT_RCVSERV);
      }
      if (n != 0xFF) set_dcnt(n - 1);
    }
    if (result != TWI_INT_MCOMP || !(mctl_->get() & TWI_RSTART)) break;
    // Repeated start: this transfer completes without a stop; the next one
    // starts when firmware writes TWI_MASTER_CTL (new DCNT/MDIR, RSTART
    // cleared for the last part). A write without MEN ends with a stop.
    set_int(TWI_INT_MCOMP);
    awaiting_restart_ = true;
    ctl_written_ = false;
    while (!ctl_written_ && enabled()) sc_core::wait(ctl_ev_);
    awaiting_restart_ = false;
    if (!enabled()) return abandon();
    if (!(mctl_->get() & TWI_MEN)) break;
  }
  wait_bits(1);  // STOP
  if (dev) dev->twi_stop();
  finish(result);
}

}  // namespace orgsim::models
