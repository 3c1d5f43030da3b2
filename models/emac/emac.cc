#include "orgsim/models/emac/emac.h"

#include <algorithm>

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = EMAC_BASE;
constexpr uint32_t off(uint32_t addr) { return addr - kBase; }
constexpr uint32_t kSize = 0x200;  // to 0xFFC031FF; port muxing follows at 0xFFC03200
constexpr unsigned kRx = DMA_PMAP_EMAC_RX, kTx = DMA_PMAP_EMAC_TX;
constexpr unsigned kMinDataBytes = 60;  // minimum frame without FCS
constexpr uint32_t kOpmodeBits = 0x1FFF1FF3;
// SYSTAT bits firmware clears (W1C); the others reflect other registers.
constexpr uint32_t kSystatW1C =
    EMAC_SYSTAT_PHYINT | EMAC_SYSTAT_RXDMAERR | EMAC_SYSTAT_TXDMAERR | EMAC_SYSTAT_STMDONE;
constexpr uint32_t kRxErrors = EMAC_RX_LONG | EMAC_RX_ALIGN | EMAC_RX_CRC | EMAC_RX_LEN |
                               EMAC_RX_FRAG | EMAC_RX_ADDR | EMAC_RX_DMAO | EMAC_RX_PHY |
                               EMAC_RX_LATE | EMAC_RX_RANGE;
constexpr uint16_t kTypeMacControl = 0x8808;

// MMC counters, in register order (U-Boot BF536_def.h); bit n of
// MMC_RIRQS/TIRQS belongs to counter n.
const char* const kRxCounterNames[] = {
    "RXC_OK",     "RXC_FCS",   "RXC_ALIGN",  "RXC_OCTET",  "RXC_DMAOVF", "RXC_UNICST",
    "RXC_MULTI",  "RXC_BROAD", "RXC_LNERRI", "RXC_LNERRO", "RXC_LONG",   "RXC_MACCTL",
    "RXC_OPCODE", "RXC_PAUSE", "RXC_ALLFRM", "RXC_ALLOCT", "RXC_TYPED",  "RXC_SHORT",
    "RXC_EQ64",   "RXC_LT128", "RXC_LT256",  "RXC_LT512",  "RXC_LT1024", "RXC_GE1024"};
const char* const kTxCounterNames[] = {
    "TXC_OK",     "TXC_1COL",   "TXC_GT1COL", "TXC_OCTET",  "TXC_DEFER", "TXC_LATECL",
    "TXC_XS_COL", "TXC_DMAUND", "TXC_CRSERR", "TXC_UNICST", "TXC_MULTI", "TXC_BROAD",
    "TXC_XS_DFR", "TXC_MACCTL", "TXC_ALLFRM", "TXC_ALLOCT", "TXC_EQ64",  "TXC_LT128",
    "TXC_LT256",  "TXC_LT512",  "TXC_LT1024", "TXC_GE1024", "TXC_ABORT"};
constexpr uint32_t kRxCounters = off(EMAC_RXC_OK), kTxCounters = off(EMAC_TXC_OK);

bool is_broadcast(const uint8_t* d) {
  return std::all_of(d, d + 6, [](uint8_t b) { return b == 0xFF; });
}
uint16_t be16(const std::vector<uint8_t>& f, size_t at) {
  return at + 1 < f.size() ? uint16_t(f[at] << 8 | f[at + 1]) : 0;
}
// 16-bit one's-complement sum of little-endian halfwords (as the core's
// csum_partial reads them from memory); an odd last byte is a low byte.
uint16_t ones_sum(const std::vector<uint8_t>& f, size_t from, size_t to) {
  uint32_t sum = 0;
  for (size_t i = from; i < to; i += 2) {
    sum += f[i] | (i + 1 < to ? f[i + 1] << 8 : 0);
  }
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  return uint16_t(sum);
}
}  // namespace

Emac::Emac(sc_core::sc_module_name name, Clocks& clocks)
    : Peripheral(name, kBase, kSize, clocks),
      phy("phy"),
      port(std::string(this->name()) + ".port"),
      loopback_origin_(std::string(this->name()) + ".loopback") {
  add_registers();
  phy.on_change = [this] {
    if (phy.irq()) systat_->set_bits(EMAC_SYSTAT_PHYINT);
    update_irq();
  };
  port.set_receiver([this](const EthFrame& f) { frame_from_wire(f); });
  SC_THREAD(tx_thread);
  SC_THREAD(rx_thread);
  SC_METHOD(mdio_method);
  sensitive << mdio_event_;
  dont_initialize();
}

// Reset values: the GNU simulator's dv-bfin_emac.c (ADDRLO/HI all ones,
// VLAN1/2 0xFFFF, SYSCTL MDCDIV 0x3F, MMC_CTL CROLL|MMCE); all others 0.
void Emac::add_registers() {
  regs_.add({
      {"EMAC_OPMODE", off(EMAC_OPMODE), 4, 0, Access::ReadWrite, kOpmodeBits},
      {"EMAC_ADDRLO", off(EMAC_ADDRLO), 4, 0xFFFFFFFF},
      {"EMAC_ADDRHI", off(EMAC_ADDRHI), 4, 0x0000FFFF, Access::ReadWrite, 0xFFFF},
      {"EMAC_HASHLO", off(EMAC_HASHLO), 4, 0},
      {"EMAC_HASHHI", off(EMAC_HASHHI), 4, 0},
      {"EMAC_STAADD", off(EMAC_STAADD), 4, 0, Access::ReadWrite, 0xFFCF},
      {"EMAC_STADAT", off(EMAC_STADAT), 4, 0, Access::ReadWrite, 0xFFFF},
      {"EMAC_FLC", off(EMAC_FLC), 4, 0, Access::ReadWrite, 0xFFFF000F},
      {"EMAC_VLAN1", off(EMAC_VLAN1), 4, 0xFFFF, Access::ReadWrite, 0xFFFF},
      {"EMAC_VLAN2", off(EMAC_VLAN2), 4, 0xFFFF, Access::ReadWrite, 0xFFFF},
      {"EMAC_WKUP_CTL", off(EMAC_WKUP_CTL), 4, 0, Access::ReadWrite, 0x000F},
      {"EMAC_WKUP_FFMSK0", off(EMAC_WKUP_FFMSK0), 4, 0},
      {"EMAC_WKUP_FFMSK1", off(EMAC_WKUP_FFMSK0) + 4, 4, 0},
      {"EMAC_WKUP_FFMSK2", off(EMAC_WKUP_FFMSK0) + 8, 4, 0},
      {"EMAC_WKUP_FFMSK3", off(EMAC_WKUP_FFMSK0) + 12, 4, 0},
      {"EMAC_WKUP_FFCMD", off(EMAC_WKUP_FFCMD), 4, 0, Access::ReadWrite, 0x09090909},
      {"EMAC_WKUP_FFOFF", off(EMAC_WKUP_FFOFF), 4, 0},
      {"EMAC_WKUP_FFCRC0", off(EMAC_WKUP_FFCRC0), 4, 0},
      {"EMAC_WKUP_FFCRC1", off(EMAC_WKUP_FFCRC1), 4, 0},
      {"EMAC_SYSCTL", off(EMAC_SYSCTL), 4, 0x3F00, Access::ReadWrite, 0x3F07},
      {"EMAC_SYSTAT", off(EMAC_SYSTAT), 4, 0, Access::W1C, kSystatW1C},
      {"EMAC_RX_STAT", off(EMAC_RX_STAT), 4, 0, Access::ReadOnly},
      {"EMAC_RX_STKY", off(EMAC_RX_STKY), 4, 0, Access::W1C, 0xFFFFF800},
      {"EMAC_RX_IRQE", off(EMAC_RX_IRQE), 4, 0, Access::ReadWrite, 0xFFFFF800},
      {"EMAC_TX_STAT", off(EMAC_TX_STAT), 4, 0, Access::ReadOnly},
      {"EMAC_TX_STKY", off(EMAC_TX_STKY), 4, 0, Access::W1C, 0x0000F0FF},
      {"EMAC_TX_IRQE", off(EMAC_TX_IRQE), 4, 0, Access::ReadWrite, 0x0000F0FF},
      {"EMAC_MMC_CTL", off(EMAC_MMC_CTL), 4, EMAC_MMC_CROLL | EMAC_MMC_MMCE, Access::ReadWrite,
       0x000F},
      {"EMAC_MMC_RIRQS", off(EMAC_MMC_RIRQS), 4, 0, Access::W1C, 0x00FFFFFF},
      {"EMAC_MMC_RIRQE", off(EMAC_MMC_RIRQE), 4, 0, Access::ReadWrite, 0x00FFFFFF},
      {"EMAC_MMC_TIRQS", off(EMAC_MMC_TIRQS), 4, 0, Access::W1C, 0x007FFFFF},
      {"EMAC_MMC_TIRQE", off(EMAC_MMC_TIRQE), 4, 0, Access::ReadWrite, 0x007FFFFF},
  });
  for (unsigned k = 0; k < 24; ++k) {
    regs_.add({kRxCounterNames[k], kRxCounters + 4 * k, 4, 0, Access::ReadOnly});
  }
  for (unsigned k = 0; k < 23; ++k) {
    regs_.add({kTxCounterNames[k], kTxCounters + 4 * k, 4, 0, Access::ReadOnly});
  }
  opmode_ = regs_.find(off(EMAC_OPMODE));
  addrlo_ = regs_.find(off(EMAC_ADDRLO));
  addrhi_ = regs_.find(off(EMAC_ADDRHI));
  hashlo_ = regs_.find(off(EMAC_HASHLO));
  hashhi_ = regs_.find(off(EMAC_HASHHI));
  staadd_ = regs_.find(off(EMAC_STAADD));
  stadat_ = regs_.find(off(EMAC_STADAT));
  flc_ = regs_.find(off(EMAC_FLC));
  vlan1_ = regs_.find(off(EMAC_VLAN1));
  vlan2_ = regs_.find(off(EMAC_VLAN2));
  sysctl_ = regs_.find(off(EMAC_SYSCTL));
  systat_ = regs_.find(off(EMAC_SYSTAT));
  rx_stat_ = regs_.find(off(EMAC_RX_STAT));
  rx_stky_ = regs_.find(off(EMAC_RX_STKY));
  rx_irqe_ = regs_.find(off(EMAC_RX_IRQE));
  tx_stat_ = regs_.find(off(EMAC_TX_STAT));
  tx_stky_ = regs_.find(off(EMAC_TX_STKY));
  tx_irqe_ = regs_.find(off(EMAC_TX_IRQE));
  mmc_ctl_ = regs_.find(off(EMAC_MMC_CTL));
  mmc_rirqs_ = regs_.find(off(EMAC_MMC_RIRQS));
  mmc_rirqe_ = regs_.find(off(EMAC_MMC_RIRQE));
  mmc_tirqs_ = regs_.find(off(EMAC_MMC_TIRQS));
  mmc_tirqe_ = regs_.find(off(EMAC_MMC_TIRQE));

  opmode_->on_write = [this](uint32_t old, uint32_t) {
    const uint32_t v = opmode_->get();
    // A new enable starts a new frame status (as dv-bfin_emac.c does).
    if (!(old & EMAC_OPMODE_RE) && (v & EMAC_OPMODE_RE)) rx_stat_->clear_bits(EMAC_RX_COMP);
    if (!(old & EMAC_OPMODE_TE) && (v & EMAC_OPMODE_TE)) tx_stat_->clear_bits(EMAC_TX_COMP);
    if (v & EMAC_OPMODE_TE) kick_tx(now());
  };
  staadd_->on_raw_write = [this](uint32_t v) { start_mdio(v); };
  staadd_->on_read = [this] {
    complete_mdio(now());
    return (staadd_->get() & ~uint32_t(EMAC_STAADD_STABUSY)) |
           (mdio_busy(now()) ? EMAC_STAADD_STABUSY : 0u);
  };
  stadat_->on_read = [this] {
    complete_mdio(now());
    return stadat_->get();
  };
  // Flow-control (PAUSE) frames are not modelled: a send request completes
  // at once.
  flc_->on_write = [this](uint32_t, uint32_t) { flc_->clear_bits(EMAC_FLC_FLCBUSY); };
  systat_->on_read = [this] {
    complete_mdio(now());
    return systat_value();
  };
  systat_->on_write = [this](uint32_t, uint32_t) {
    // The PHY's interrupt is a level: its status stays while the PHY asserts it.
    if (phy.irq()) systat_->set_bits(EMAC_SYSTAT_PHYINT);
    update_irq();
  };
  for (Register* r : {rx_stky_, rx_irqe_, tx_stky_, tx_irqe_, mmc_rirqs_, mmc_rirqe_, mmc_tirqs_,
                      mmc_tirqe_, sysctl_}) {
    r->on_write = [this](uint32_t, uint32_t) { update_irq(); };
  }
  mmc_ctl_->on_write = [this](uint32_t, uint32_t) {
    if (mmc_ctl_->get() & EMAC_MMC_RSTC) {
      for (unsigned k = 0; k < 24; ++k) regs_[kRxCounters + 4 * k].set(0);
      for (unsigned k = 0; k < 23; ++k) regs_[kTxCounters + 4 * k].set(0);
      mmc_ctl_->clear_bits(EMAC_MMC_RSTC);  // self-clearing
    }
  };
  // Clear-on-read counters (MMC_CTL.CCOR).
  for (unsigned k = 0; k < 47; ++k) {
    Register& r = regs_[k < 24 ? kRxCounters + 4 * k : kTxCounters + 4 * (k - 24)];
    r.on_read = [this, &r] {
      const uint32_t v = r.get();
      if (mmc_ctl_->get() & EMAC_MMC_CCOR) r.set(0);
      return v;
    };
  }
}

void Emac::connect_dma(EmacDma* dma) {
  dma_ = dma;
  if (!dma_) return;
  dma_->on_enable(kTx, [this](const sc_core::sc_time& at) { kick_tx(at); });
}

void Emac::reset() {
  Peripheral::reset();
  mdio_pending_ = false;
  mdio_event_.cancel();
  rx_queue_.clear();
  phy.reset();
  update_irq();
}

std::vector<uint8_t> Emac::station_address() const {
  const uint32_t lo = addrlo_->get(), hi = addrhi_->get();
  return {uint8_t(lo),       uint8_t(lo >> 8), uint8_t(lo >> 16),
          uint8_t(lo >> 24), uint8_t(hi),      uint8_t(hi >> 8)};
}

// ---- MII management -----------------------------------------------------

void Emac::start_mdio(uint32_t v) {
  const sc_core::sc_time t = now();
  complete_mdio(t);
  if (mdio_busy(t)) {
    log_warning(this, "EMAC_STAADD written while a station management transfer is busy: ignored");
    return;
  }
  staadd_->set(v & 0xFFCF);
  if (!(v & EMAC_STAADD_STABUSY)) return;
  // 32 preamble bits (unless STADISPRE) and the 32-bit management frame,
  // one per MDC period of 2 (MDCDIV + 1) SCLK cycles (Hardware Reference,
  // EMAC_SYSCTL; Linux's mii_probe derives MDCDIV the same way).
  const uint32_t mdcdiv = (sysctl_->get() & EMAC_SYSCTL_MDCDIV_MASK) >> EMAC_SYSCTL_MDCDIV_SHIFT;
  const uint64_t bits = v & EMAC_STAADD_STADISPRE ? 32 : 64;
  mdio_pending_ = true;
  mdio_op_ = v;
  mdio_data_ = uint16_t(stadat_->get());
  mdio_done_ = t + clocks_.sclks(bits * 2 * (mdcdiv + 1));
  mdio_event_.notify(delay_to(mdio_done_));
}

void Emac::complete_mdio(const sc_core::sc_time& t) {
  if (!mdio_pending_ || t < mdio_done_) return;
  mdio_pending_ = false;
  const unsigned phyad = (mdio_op_ & EMAC_STAADD_PHYAD_MASK) >> EMAC_STAADD_PHYAD_SHIFT;
  const unsigned regad = (mdio_op_ & EMAC_STAADD_REGAD_MASK) >> EMAC_STAADD_REGAD_SHIFT;
  const bool present = phyad == phy.address();
  if (mdio_op_ & EMAC_STAADD_STAOP) {
    if (present) phy.mdio_write(regad, mdio_data_);
  } else {
    // No PHY drives MDIO: its pull-up reads as all ones.
    stadat_->set(present ? phy.mdio_read(regad) : 0xFFFF);
  }
  staadd_->clear_bits(EMAC_STAADD_STABUSY);
  systat_->set_bits(EMAC_SYSTAT_STMDONE);
  update_irq();
}

void Emac::mdio_method() { complete_mdio(sc_core::sc_time_stamp()); }

// ---- status and interrupts ----------------------------------------------

uint32_t Emac::systat_value() const {
  uint32_t v = systat_->get() & kSystatW1C;
  if ((mmc_rirqs_->get() & mmc_rirqe_->get()) || (mmc_tirqs_->get() & mmc_tirqe_->get())) {
    v |= EMAC_SYSTAT_MMCINT;
  }
  if (rx_stky_->get() & rx_irqe_->get()) v |= EMAC_SYSTAT_RXFSINT;
  if (tx_stky_->get() & tx_irqe_->get()) v |= EMAC_SYSTAT_TXFSINT;
  return v;
}

void Emac::update_irq() {
  const uint32_t s = systat_value();
  bool level = (s & (EMAC_SYSTAT_MMCINT | EMAC_SYSTAT_RXFSINT | EMAC_SYSTAT_TXFSINT |
                     EMAC_SYSTAT_RXDMAERR | EMAC_SYSTAT_TXDMAERR)) != 0;
  if ((s & EMAC_SYSTAT_PHYINT) && (sysctl_->get() & EMAC_SYSCTL_PHYIE)) level = true;
  if ((s & EMAC_SYSTAT_STMDONE) && (staadd_->get() & EMAC_STAADD_STAIE)) level = true;
  status_irq.set(level);
}

void Emac::count(uint32_t offset, uint64_t by) {
  if (!(mmc_ctl_->get() & EMAC_MMC_MMCE)) return;
  Register& r = regs_[offset];
  const uint64_t sum = uint64_t(r.get()) + by;
  // Without CROLL a counter stops at its maximum.
  const uint32_t v =
      sum > 0xFFFFFFFFu && !(mmc_ctl_->get() & EMAC_MMC_CROLL) ? 0xFFFFFFFFu : uint32_t(sum);
  // The counter's interrupt status: its top bit became set (assumption:
  // "half full", docs/platform.md).
  if ((v & 0x80000000u) && !(r.get() & 0x80000000u)) {
    if (offset >= kTxCounters) {
      mmc_tirqs_->set_bits(1u << ((offset - kTxCounters) / 4));
    } else {
      mmc_rirqs_->set_bits(1u << ((offset - kRxCounters) / 4));
    }
  }
  r.set(v);
}

// EQ64, LT128, LT256, LT512, LT1024, GE1024 follow each other from `base`.
void Emac::count_size(uint32_t base, size_t n) {
  unsigned k = n <= 64 ? 0 : n < 128 ? 1 : n < 256 ? 2 : n < 512 ? 3 : n < 1024 ? 4 : 5;
  count(base + 4 * k);
}

// ---- transmit -------------------------------------------------------------

bool Emac::tx_enabled() const { return opmode_->get() & EMAC_OPMODE_TE; }

void Emac::kick_tx(const sc_core::sc_time& at) { tx_kick_.notify(delay_to(at)); }

void Emac::tx_thread() {
  for (;;) {
    while (!tx_enabled() || !dma_ || !dma_->ready(kTx, false)) {
      if (tx_enabled() && dma_ && dma_->ready(kTx, true)) {
        // The channel would write memory where the EMAC expects a frame.
        systat_->set_bits(EMAC_SYSTAT_TXDMAERR);
        update_irq();
        log_warning(this,
                    "TX DMA direction error: channel 2 runs a memory write (WNR) work unit "
                    "where a frame is expected");
      }
      wait(tx_kick_);
    }
    sc_core::sc_time t = sc_core::sc_time_stamp();
    uint8_t head[4] = {};
    sc_core::sc_time done = t;
    unsigned got = dma_->read(kTx, head, 4, t, &done);
    t = done;
    const unsigned len = (head[0] | head[1] << 8) & EMAC_RX_FRLEN_MASK;
    const unsigned total = (2 + len + 3) & ~3u;
    std::vector<uint8_t> buf(std::max(total, 4u), 0);
    std::copy(head, head + 4, buf.begin());
    if (got == 4 && total > 4) {
      got += dma_->read(kTx, buf.data() + 4, total - 4, t, &done);
      t = done;
    }
    dma_->end_work_unit(kTx, t);
    uint32_t status = EMAC_TX_COMP;
    size_t sent_bytes = 0;
    const bool underrun = got < total || len == 0;
    if (underrun) {
      log_warning(this, "TX frame of " + std::to_string(len) + " bytes: DMA delivered " +
                            std::to_string(got) + " of " + std::to_string(total) +
                            " bytes (underrun), frame not sent");
      status |= EMAC_TX_DMAU;
      count(off(EMAC_TXC_OK) + 4 * 7);  // TXC_DMAUND
      count(off(EMAC_TXC_ABORT));
    } else {
      std::vector<uint8_t> frame(buf.begin() + 2, buf.begin() + 2 + len);
      const uint32_t op = opmode_->get();
      if (!(op & EMAC_OPMODE_DTXPAD) && frame.size() < kMinDataBytes)
        frame.resize(kMinDataBytes, 0);
      if (!(op & EMAC_OPMODE_DTXCRC)) ethernet::append_fcs(frame);
      const sc_core::sc_time start = std::max(t, tx_free_);
      wait(delay_to(start));
      const unsigned mbps = phy.speed_mbps();
      EthFrame f;
      f.bytes = frame;
      f.start = start;
      f.serialization = ethernet::serialization(frame.size(), mbps);
      f.origin = loopback_origin_;
      ++stats_.tx_frames;
      if (on_transmit) on_transmit(f);
      if ((op & EMAC_OPMODE_LB) || phy.loopback()) {
        // Internal loopback: TX returns to RX inside the MAC (OPMODE.LB) or
        // in the PHY (BMCR.LOOPBACK); nothing reaches the wire.
        queue_rx(f);
      } else if (phy.link_up()) {
        port.send(f);
      } else {
        ++stats_.tx_lost;
      }
      wait(f.serialization);
      tx_free_ = start + f.serialization + ethernet::byte_time(mbps) * double(ethernet::kIfgBytes);
      t = sc_core::sc_time_stamp();
      sent_bytes = frame.size();
      status |= EMAC_TX_OK | uint32_t(frame.size()) << EMAC_TX_FRLEN_SHIFT;
      const uint8_t* dest = frame.data();
      const bool bcast = frame.size() >= 6 && is_broadcast(dest);
      const bool mcast = frame.size() >= 6 && (dest[0] & 1) && !bcast;
      if (bcast) status |= EMAC_TX_BROAD;
      if (mcast) status |= EMAC_TX_MULTI;
      count(off(EMAC_TXC_OK));
      count(off(EMAC_TXC_OCTET), frame.size());
      count(bcast ? off(EMAC_TXC_BROAD) : mcast ? off(EMAC_TXC_MULTI) : off(EMAC_TXC_UNICST));
      count_size(off(EMAC_TXC_EQ64), frame.size());
    }
    count(off(EMAC_TXC_ALLFRM));
    count(off(EMAC_TXC_ALLOCT), sent_bytes);
    tx_stat_->set(status);
    tx_stky_->set_bits(status & 0x0000F0FF);
    update_irq();
    // The status word goes to the next work unit, which writes memory.
    if (dma_->ready(kTx, true)) {
      uint8_t word[4] = {uint8_t(status), uint8_t(status >> 8), uint8_t(status >> 16),
                         uint8_t(status >> 24)};
      dma_->write(kTx, word, 4, t, &done);
      dma_->end_work_unit(kTx, done);
      wait(delay_to(done));
    } else if (dma_->ready(kTx, false)) {
      systat_->set_bits(EMAC_SYSTAT_TXDMAERR);
      update_irq();
      log_warning(this, "TX DMA direction error: no status work unit (WNR) after the frame");
    }
  }
}

// ---- receive --------------------------------------------------------------

void Emac::frame_from_wire(const EthFrame& f) {
  // The PHY passes frames only with a link (evaluated when the frame is
  // taken in, below).
  EthFrame g = f;
  if (g.end() < sc_core::sc_time_stamp()) {
    log_warning(this, "frame from " + g.origin + " arrived after its end time: taken in now");
    g.start = sc_core::sc_time_stamp() - g.serialization;
  }
  queue_rx(g);
}

void Emac::queue_rx(const EthFrame& f) {
  rx_queue_.emplace(RxKey{f.end(), f.origin, rx_seq_++}, f);
  rx_event_.notify(delay_to(rx_queue_.begin()->first.end));
}

void Emac::rx_thread() {
  for (;;) {
    if (rx_queue_.empty()) {
      wait(rx_event_);
      continue;
    }
    const sc_core::sc_time end = rx_queue_.begin()->first.end;
    if (end > sc_core::sc_time_stamp()) {
      wait(end - sc_core::sc_time_stamp(), rx_event_);
      continue;
    }
    EthFrame f = std::move(rx_queue_.begin()->second);
    rx_queue_.erase(rx_queue_.begin());
    receive_frame(f, end);
  }
}

unsigned Emac::hash_bin(const uint8_t* dest) {
  // The upper 6 bits of the destination's CRC-32 taken MSB first, as
  // Linux's bfin_mac_multicast_hash computes the bin (ether_crc >> 26):
  // the low 6 bits of the reflected CRC register, reversed.
  const uint32_t reg = ~ethernet::crc32(dest, 6);
  unsigned bin = 0;
  for (unsigned i = 0; i < 6; ++i) bin |= ((reg >> i) & 1u) << (5 - i);
  return bin;
}

bool Emac::address_ok(const std::vector<uint8_t>& frame) const {
  const uint32_t op = opmode_->get();
  if (op & EMAC_OPMODE_PR) return true;
  const uint8_t* d = frame.data();
  if (is_broadcast(d)) return !(op & EMAC_OPMODE_DBF);
  const unsigned bin = hash_bin(d);
  const bool hash_hit = (bin & 32 ? hashhi_->get() : hashlo_->get()) >> (bin & 31) & 1u;
  bool ok;
  if (d[0] & 1) {
    ok = (op & EMAC_OPMODE_PAM) || ((op & EMAC_OPMODE_HM) && hash_hit);
  } else {
    const std::vector<uint8_t> me = station_address();
    ok = std::equal(me.begin(), me.end(), d) || ((op & EMAC_OPMODE_HU) && hash_hit);
  }
  return op & EMAC_OPMODE_IFE ? !ok : ok;
}

void Emac::rx_checksums(const std::vector<uint8_t>& frame, uint16_t* header, uint16_t* payload) {
  *header = frame.size() >= 34 ? ones_sum(frame, 14, 34) : 0;
  *payload = frame.size() > 34 ? ones_sum(frame, 34, frame.size()) : 0;
}

void Emac::receive_frame(const EthFrame& f, sc_core::sc_time t) {
  const uint32_t op = opmode_->get();
  if (!(op & EMAC_OPMODE_RE)) {
    ++stats_.rx_disabled;
    return;
  }
  if (f.origin != loopback_origin_ && !phy.link_up()) {
    ++stats_.rx_no_link;
    return;
  }
  const std::vector<uint8_t>& b = f.bytes;
  const size_t n = b.size();
  if (n < 14) {
    ++stats_.rx_errors;
    return;  // not even a header: the MAC sees a fragment and discards it
  }
  const bool crc_ok = !f.fcs_error && ethernet::fcs_ok(b);
  const bool bcast = is_broadcast(b.data());
  const bool mcast = (b[0] & 1) && !bcast;
  const bool addr_ok = address_ok(b);
  const uint16_t type = be16(b, 12);
  uint32_t status = uint32_t(std::min<size_t>(n, EMAC_RX_FRLEN_MASK)) | EMAC_RX_COMP;
  size_t max_len = kMaxFrame;
  if (type == (vlan1_->get() & 0xFFFF)) {
    status |= EMAC_RX_VLAN1;
    max_len += 4;
    if (be16(b, 16) == (vlan2_->get() & 0xFFFF)) {
      status |= EMAC_RX_VLAN2;
      max_len += 4;
    }
  }
  if (!crc_ok) status |= EMAC_RX_CRC;
  if (n < ethernet::kMinFrameBytes) status |= EMAC_RX_FRAG;
  if (n > max_len) status |= EMAC_RX_LONG;
  if (bcast) status |= EMAC_RX_BROAD;
  if (mcast) status |= EMAC_RX_MULTI;
  if (type >= 0x0600) status |= EMAC_RX_TYPE;
  if (type == kTypeMacControl) status |= EMAC_RX_CTL;
  status |= addr_ok ? EMAC_RX_ACCEPT : EMAC_RX_ADDR;

  count(off(EMAC_RXC_ALLFRM));
  count(off(EMAC_RXC_ALLOCT), n);
  if (!crc_ok) count(off(EMAC_RXC_FCS));
  if (n < ethernet::kMinFrameBytes) count(off(EMAC_RXC_SHORT));
  if (n > max_len) count(off(EMAC_RXC_LONG));

  if (!addr_ok && !(op & EMAC_OPMODE_RAF)) {
    ++stats_.rx_filtered;  // not for this station: discarded without status
    return;
  }
  const bool bad = (status & (EMAC_RX_CRC | EMAC_RX_LONG)) && !(op & EMAC_OPMODE_PBF);
  const bool runt = (status & EMAC_RX_FRAG) && !(op & EMAC_OPMODE_PSF);
  const bool control = (status & EMAC_RX_CTL) && !(flc_->get() & EMAC_FLC_PCF);
  auto publish = [this, &f, t](uint32_t s) {
    if (!(s & kRxErrors)) s |= EMAC_RX_OK;
    rx_stat_->set(s);
    rx_stky_->set_bits(s & 0xFFFFF800u);
    update_irq();
    if (on_receive) on_receive(f, s, t);
    return s;
  };
  if (bad || runt || control) {
    // Dropped as the hardware does: the status registers and counters tell,
    // memory does not.
    if (control) count(off(EMAC_RXC_MACCTL));
    ++stats_.rx_errors;
    publish(status);
    return;
  }
  if (!dma_ || !dma_->ready(kRx, true)) {
    if (dma_ && dma_->ready(kRx, false)) {
      systat_->set_bits(EMAC_SYSTAT_RXDMAERR);
      log_warning(this, "RX DMA direction error: channel 1 runs a memory read work unit");
    }
    ++stats_.rx_overruns;
    count(off(EMAC_RXC_DMAOVF));
    publish(status | EMAC_RX_DMAO);
    return;
  }
  const uint32_t sysctl = sysctl_->get();
  std::vector<uint8_t> data;
  data.reserve(n + 6);
  if (sysctl & EMAC_SYSCTL_RXDWA) data.insert(data.end(), {0, 0});
  data.insert(data.end(), b.begin(), b.end());
  data.resize((data.size() + 3) & ~size_t(3), 0);
  sc_core::sc_time done = t;
  const unsigned written = dma_->write(kRx, data.data(), unsigned(data.size()), t, &done);
  t = done;
  if (written < data.size()) status |= EMAC_RX_DMAO;
  dma_->end_work_unit(kRx, t);
  status = publish(status);
  if (status & EMAC_RX_DMAO) {
    ++stats_.rx_overruns;
    count(off(EMAC_RXC_DMAOVF));
  } else {
    ++stats_.rx_frames;
    count(off(EMAC_RXC_OK));
    count(off(EMAC_RXC_OCTET), n);
    count(bcast ? off(EMAC_RXC_BROAD) : mcast ? off(EMAC_RXC_MULTI) : off(EMAC_RXC_UNICST));
    if (status & EMAC_RX_TYPE) count(off(EMAC_RXC_TYPED));
    count_size(off(EMAC_RXC_EQ64), n);
  }
  std::vector<uint8_t> area;
  if (sysctl & EMAC_SYSCTL_RXCKS) {
    uint16_t hdr = 0, pay = 0;
    rx_checksums(b, &hdr, &pay);
    area = {uint8_t(hdr), uint8_t(hdr >> 8), uint8_t(pay), uint8_t(pay >> 8)};
  }
  for (int k = 0; k < 4; ++k) area.push_back(uint8_t(status >> (8 * k)));
  if (dma_->ready(kRx, true)) {
    dma_->write(kRx, area.data(), unsigned(area.size()), t, &done);
    t = done;
    dma_->end_work_unit(kRx, t);
  } else {
    log_warning(this, "RX: no status work unit after the frame; status not written");
  }
  wait(delay_to(t));
}

}  // namespace orgsim::models
