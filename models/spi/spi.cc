#include "orgsim/models/spi/spi.h"

#include <algorithm>

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"
#include "orgsim/models/dma/dma.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = SPI_CTL;
// SPI_STAT bits firmware clears by writing 1 (Hardware Reference, SPI_STAT).
constexpr uint16_t kStatW1C = SPI_STAT_MODF | SPI_STAT_TXE | SPI_STAT_RBSY | SPI_STAT_TXCOL;

uint32_t reverse_bits(uint32_t v, unsigned bits) {
  uint32_t r = 0;
  for (unsigned k = 0; k < bits; ++k) r |= ((v >> k) & 1u) << (bits - 1 - k);
  return r;
}
}  // namespace

Spi::Spi(sc_core::sc_module_name name, Clocks& clocks, SpiBus& bus)
    : Peripheral(name, kBase, 0x100, clocks), bus_(bus) {
  // Reset values per the Hardware Reference's SPI register descriptions:
  // SPI_CTL 0x0400 (CPHA), SPI_FLG 0xFF00 (every select high, none
  // enabled), SPI_STAT 0x0001 (SPIF).
  regs_.add({
      {"SPI_CTL", SPI_CTL - kBase, 2, 0x0400, Access::ReadWrite, 0x7F3F},
      {"SPI_FLG", SPI_FLG - kBase, 2, 0xFF00, Access::ReadWrite, 0xFEFE},
      {"SPI_STAT", SPI_STAT - kBase, 2, 0x0001, Access::W1C, kStatW1C},
      {"SPI_TDBR", SPI_TDBR - kBase, 2, 0},
      {"SPI_RDBR", SPI_RDBR - kBase, 2, 0, Access::ReadOnly},
      {"SPI_BAUD", SPI_BAUD - kBase, 2, 0},
      {"SPI_SHADOW", SPI_SHADOW - kBase, 2, 0, Access::ReadOnly},
  });
  ctl_ = &regs_[SPI_CTL - kBase];
  flg_ = &regs_[SPI_FLG - kBase];
  stat_ = &regs_[SPI_STAT - kBase];
  tdbr_ = &regs_[SPI_TDBR - kBase];
  rdbr_ = &regs_[SPI_RDBR - kBase];
  baud_ = &regs_[SPI_BAUD - kBase];
  shadow_ = &regs_[SPI_SHADOW - kBase];

  ctl_->on_write = [this](uint32_t old, uint32_t v) {
    advance(now());
    update_selects(now(), false);
    if ((v & SPI_SPE) && !(old & SPI_SPE) && (v & 3u) == SPI_TIMOD_TX && tdbr_full_ && !shifting_ &&
        enabled()) {
      start(now());  // a word written before the enable goes out now
    }
    if ((v & SPI_SPE) && (v & 2u)) dma_kick_.notify(now() - sc_core::sc_time_stamp());
    update_irq();
  };
  flg_->on_write = [this](uint32_t, uint32_t) {
    advance(now());
    update_selects(now(), false);
  };
  stat_->on_read = [this] {
    advance(now());
    uint32_t v = stat_->get() & kStatW1C;
    if (!shifting_) v |= SPI_STAT_SPIF;
    if (tdbr_full_) v |= SPI_STAT_TXS;
    if (rxs_) v |= SPI_STAT_RXS;
    return v;
  };
  tdbr_->on_write = [this](uint32_t, uint32_t) {
    advance(now());
    // A write while TDBR is still full overwrites the word waiting there.
    tdbr_full_ = true;
    if (timod() == SPI_TIMOD_TX && enabled() && !shifting_) start(now());
    update_irq();
  };
  rdbr_->on_read = [this] {
    advance(now());
    const uint32_t v = rdbr_->get();
    rxs_ = false;
    if (timod() == SPI_TIMOD_RX && enabled() && !shifting_) start(now());
    update_irq();
    return v;
  };
  shadow_->on_read = [this] {
    advance(now());
    return rdbr_->get();  // RDBR without clearing RXS or starting a transfer
  };

  SC_METHOD(irq_method);
  sensitive << irq_event_;
  dont_initialize();
  SC_THREAD(dma_thread);
}

bool Spi::enabled() const { return (ctl_->get() & (SPI_SPE | SPI_MSTR)) == (SPI_SPE | SPI_MSTR); }

void Spi::connect_dma(DmaController* dma) {
  dma_ = dma;
  if (dma_) {
    dma_->on_enable(DMA_PMAP_SPI, [this](const sc_core::sc_time& at) {
      dma_kick_.notify(at > sc_core::sc_time_stamp() ? at - sc_core::sc_time_stamp()
                                                     : sc_core::SC_ZERO_TIME);
    });
  }
}

void Spi::reset() {
  Peripheral::reset();
  tdbr_full_ = rxs_ = shifting_ = false;
  shift_in_ = last_sent_ = 0;
  selected_ = 0;
  update_irq();
}

sc_core::sc_time Spi::sck_period() const {
  // SCK = SCLK / (2 * SPI_BAUD); 0 and 1 switch the clock off (Hardware
  // Reference, SPI_BAUD).
  const uint32_t baud = baud_->get();
  if (baud < 2) return sc_core::SC_ZERO_TIME;
  return clocks_.sclks(2u * baud);
}

sc_core::sc_time Spi::word_time() const {
  const unsigned bits = (ctl_->get() & SPI_SIZE16) ? 16 : 8;
  return sck_period() * double(bits);
}

void Spi::update_selects(const sc_core::sc_time& at, bool in_word) {
  // SPISSELn is driven while the controller is an enabled master and FLSn
  // is set: with CPHA 1 at the level FLGn gives (0 asserts), with CPHA 0
  // by the hardware, asserted for each word and released between words.
  unsigned want = 0;
  if (enabled()) {
    const uint32_t f = flg_->get();
    const bool cpha = (ctl_->get() & SPI_CPHA) != 0;
    for (unsigned n = 1; n <= SpiBus::kSelects; ++n) {
      if (!(f & SPI_FLG_FLS(n))) continue;
      if (cpha ? !(f & SPI_FLG_FLG(n)) : in_word) want |= 1u << n;
    }
  }
  const unsigned changed = want ^ selected_;
  selected_ = want;
  for (unsigned n = 1; n <= SpiBus::kSelects; ++n) {
    if (!(changed & (1u << n))) continue;
    if (SpiDevice* d = bus_.device(n)) d->spi_select((want >> n) & 1u, at);
  }
}

uint32_t Spi::exchange(uint32_t word, const sc_core::sc_time& start) {
  const bool size16 = (ctl_->get() & SPI_SIZE16) != 0;
  const unsigned bits = size16 ? 16 : 8;
  const bool lsbf = (ctl_->get() & SPI_LSBF) != 0;
  const bool cpha0 = !(ctl_->get() & SPI_CPHA);
  if (cpha0) update_selects(start, true);
  uint32_t wire = (lsbf ? reverse_bits(word, bits) : word) & ((1u << bits) - 1);
  uint32_t in = 0;
  const sc_core::sc_time byte_time = sck_period() * 8.0;
  for (unsigned b = 0; b < bits / 8; ++b) {
    const uint8_t out = uint8_t(wire >> (bits - 8 - 8 * b));
    const sc_core::sc_time at = start + byte_time * double(b + 1);
    uint8_t miso = 0xFF;  // MISO pulled up when no device drives it
    for (unsigned n = 1; n <= SpiBus::kSelects; ++n) {
      if (!(selected_ & (1u << n))) continue;
      if (SpiDevice* d = bus_.device(n)) miso &= d->spi_exchange(out, at);
    }
    in = in << 8 | miso;
  }
  if (cpha0) update_selects(start + byte_time * double(bits / 8), false);
  ++words_;
  return lsbf ? reverse_bits(in, bits) : in;
}

void Spi::start(const sc_core::sc_time& t) {
  uint32_t word;
  if (tdbr_full_) {
    word = tdbr_->get();
    tdbr_full_ = false;
  } else {
    // No new data in TDBR: TXE, and zeros (SZ) or the last word again.
    stat_->set_bits(SPI_STAT_TXE);
    word = (ctl_->get() & SPI_SZ) ? 0 : last_sent_;
  }
  last_sent_ = word;
  shifting_ = true;
  const sc_core::sc_time wt = word_time();
  if (wt == sc_core::SC_ZERO_TIME) {
    if (!clock_off_warned_) {
      log_warning(this, "transfer started with SPI_BAUD " + std::to_string(baud_->get()) +
                            " (< 2: SCK is off): the word never completes");
      clock_off_warned_ = true;
    }
    shift_end_ = sc_core::sc_max_time();
    return;
  }
  shift_end_ = t + wt;
  shift_in_ = exchange(word, t);
  irq_event_.notify(shift_end_ > sc_core::sc_time_stamp() ? shift_end_ - sc_core::sc_time_stamp()
                                                          : sc_core::SC_ZERO_TIME);
}

void Spi::complete() {
  shifting_ = false;
  if (rxs_) {
    // RDBR still full: RBSY; GM keeps the new word, else it is lost.
    stat_->set_bits(SPI_STAT_RBSY);
    if (ctl_->get() & SPI_GM) rdbr_->set(shift_in_);
  } else {
    rdbr_->set(shift_in_);
    rxs_ = true;
  }
  shadow_->set(rdbr_->get());
}

void Spi::advance(const sc_core::sc_time& t) {
  while (shifting_ && shift_end_ <= t) {
    const sc_core::sc_time end = shift_end_;
    complete();
    // TIMOD 01: the next word waiting in TDBR follows back to back.
    if (timod() == SPI_TIMOD_TX && tdbr_full_ && enabled()) start(end);
  }
}

void Spi::update_irq() {
  bool level = false;
  if (ctl_->get() & SPI_SPE) {
    if (timod() == SPI_TIMOD_RX) level = rxs_;
    if (timod() == SPI_TIMOD_TX) level = !tdbr_full_;
  }
  irq.set(level);
}

void Spi::irq_method() {
  advance(sc_core::sc_time_stamp());
  update_irq();
}

uint32_t Spi::master_transfer(uint32_t word, const sc_core::sc_time& at, sc_core::sc_time* done) {
  advance(at);
  const sc_core::sc_time wt = word_time();
  const uint32_t in = exchange(word, at);
  rdbr_->set(in);
  shadow_->set(in);
  if (done) *done = at + wt;
  return in;
}

void Spi::dma_thread() {
  // TIMOD 10 (receive: each word received goes to the DMA channel, TDBR or
  // zeros go out) and 11 (transmit: words come from the channel, received
  // data is dropped), one word at a time while SPE and the channel run.
  for (;;) {
    sc_core::wait(dma_kick_);
    while (dma_ && enabled() && (timod() & 2u)) {
      const bool rx = timod() == SPI_TIMOD_DMA_RX;
      if (!dma_->peripheral_ready(DMA_PMAP_SPI, rx)) break;
      const unsigned bytes = (ctl_->get() & SPI_SIZE16) ? 2 : 1;
      const sc_core::sc_time wt = word_time();
      if (wt == sc_core::SC_ZERO_TIME) {
        log_warning(this, "DMA transfer with SPI_BAUD < 2 (SCK off): stopped");
        break;
      }
      uint8_t buf[2] = {0, 0};
      uint32_t word = (ctl_->get() & SPI_SZ) ? 0 : tdbr_->get();
      if (!rx) {
        sc_core::sc_time fetched;
        if (dma_->peripheral_read(DMA_PMAP_SPI, buf, bytes, sc_core::sc_time_stamp(), &fetched) <
            bytes) {
          break;
        }
        word = buf[0] | (bytes == 2 ? uint32_t(buf[1]) << 8 : 0u);
        if (fetched > sc_core::sc_time_stamp()) sc_core::wait(fetched - sc_core::sc_time_stamp());
      }
      const uint32_t in = exchange(word, sc_core::sc_time_stamp());
      sc_core::wait(wt);
      if (rx) {
        buf[0] = uint8_t(in);
        buf[1] = uint8_t(in >> 8);
        rdbr_->set(in);
        shadow_->set(in);
        if (dma_->peripheral_write(DMA_PMAP_SPI, buf, bytes, sc_core::sc_time_stamp()) < bytes) {
          stat_->set_bits(SPI_STAT_RBSY);  // the channel took nothing: overrun
        }
      }
    }
  }
}

}  // namespace orgsim::models
