#include "orgsim/models/emac/phy.h"

#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
// IEEE 802.3 clause 22 register numbers and bits (Linux include/uapi/linux/mii.h
// names them alike).
constexpr unsigned kBmcr = 0, kBmsr = 1, kPhyId1 = 2, kPhyId2 = 3, kAnar = 4, kAnlpar = 5,
                   kAner = 6;
// LAN83C185 vendor registers (Linux include/linux/smscphy.h).
constexpr unsigned kModeCtrl = 17, kSpecialModes = 18, kIndication = 27, kIsf = 29, kIm = 30,
                   kSpecialCtrl = 31;
constexpr uint16_t kBmcrReset = 0x8000, kBmcrLoopback = 0x4000, kBmcrSpeed100 = 0x2000,
                   kBmcrAnEnable = 0x1000, kBmcrPowerDown = 0x0800, kBmcrIsolate = 0x0400,
                   kBmcrAnRestart = 0x0200, kBmcrFullDuplex = 0x0100;
// 100BASE-TX FD/HD, 10BASE-T FD/HD, AN ability, extended registers.
constexpr uint16_t kBmsrAbilities = 0x7809, kBmsrAnComplete = 0x0020, kBmsrLink = 0x0004;
constexpr uint16_t kAdv100Full = 0x0100, kAdv100Half = 0x0080, kAdv10Full = 0x0040,
                   kAdv10Half = 0x0020, kAdvModes = 0x01E0, kAdvSelector = 0x0001, kLpaAck = 0x4000;
constexpr uint16_t kIsfLinkDown = 0x0010, kIsfAnDone = 0x0040, kIsfEnergyOn = 0x0080;
constexpr uint16_t kModeCtrlEnergyOn = 0x0002, kAutodone = 0x1000;
}  // namespace

// Reset values: IEEE 802.3 clause 22 and the LAN83C185 defaults with its
// MODE pins strapped "all capable, autonegotiation" (docs/platform.md).
Phy::Phy(sc_core::sc_module_name name)
    : sc_module(name),
      address_(this, "address", 1, "MII address (U-Boot's CONFIG_PHY_ADDR default: 1)"),
      phy_id_(this, "id", 0x0007C0A1,
              "PHYID1:PHYID2 (SMSC OUI 0x0007C0A, LAN83C185 model, revision 1)"),
      partner_ability_(this, "partner_ability", 0x01E1,
                       "the link partner's advertised modes as ANLPAR bits (100/10 full/half)"),
      autoneg_time_(this, "autoneg_time", sc_core::sc_time(1, sc_core::SC_MS),
                    "autonegotiation duration (assumption, docs/timing.md)"),
      regs_(std::string(this->name())) {
  regs_.add({
      {"BMCR", kBmcr, 2, kBmcrSpeed100 | kBmcrAnEnable | kBmcrFullDuplex},
      {"BMSR", kBmsr, 2, kBmsrAbilities, Access::ReadOnly},
      {"PHYID1", kPhyId1, 2, uint32_t(phy_id_.get() >> 16) & 0xFFFF, Access::ReadOnly},
      {"PHYID2", kPhyId2, 2, uint32_t(phy_id_.get()) & 0xFFFF, Access::ReadOnly},
      {"ANAR", kAnar, 2, 0x01E1, Access::ReadWrite, 0x2DE0},
      {"ANLPAR", kAnlpar, 2, 0, Access::ReadOnly},
      {"ANER", kAner, 2, 0, Access::ReadOnly},
      {"MODE_CTRL_STATUS", kModeCtrl, 2, 0, Access::ReadWrite, 0x2000},
      {"SPECIAL_MODES", kSpecialModes, 2, 0x00E0 | (uint32_t(address_.get()) & 0x1F),
       Access::ReadWrite, 0x00FF},
      {"INDICATION", kIndication, 2, 0, Access::ReadWrite, 0x0000},
      {"ISF", kIsf, 2, 0, Access::ReadOnly},
      {"IM", kIm, 2, 0, Access::ReadWrite, 0x00FE},
      {"SPECIAL_CTRL_STATUS", kSpecialCtrl, 2, 0, Access::ReadOnly},
  });
  bmcr_ = regs_.find(kBmcr);
  anar_ = regs_.find(kAnar);
  isf_ = regs_.find(kIsf);
  im_ = regs_.find(kIm);
  SC_METHOD(autoneg_done);
  sensitive << an_event_;
  dont_initialize();
  link_ = cable_;
}

uint16_t Phy::common_modes() const {
  return uint16_t(anar_->get() & partner_ability_.get() & kAdvModes);
}

unsigned Phy::speed_mbps() const {
  const uint16_t bmcr = uint16_t(bmcr_->get());
  if (!(bmcr & kBmcrAnEnable) || !an_done_) return bmcr & kBmcrSpeed100 ? 100 : 10;
  const uint16_t c = common_modes();
  return c & (kAdv100Full | kAdv100Half) ? 100 : 10;
}

bool Phy::full_duplex() const {
  const uint16_t bmcr = uint16_t(bmcr_->get());
  if (!(bmcr & kBmcrAnEnable) || !an_done_) return bmcr & kBmcrFullDuplex;
  const uint16_t c = common_modes();
  if (c & kAdv100Full) return true;
  if (c & kAdv100Half) return false;
  return c & kAdv10Full;
}

bool Phy::loopback() const { return bmcr_->get() & kBmcrLoopback; }

bool Phy::irq() const { return (isf_->get() & im_->get()) != 0; }

uint16_t Phy::mdio_read(unsigned reg) {
  Register* r = regs_.find(reg & 31);
  if (!r) return 0;
  const bool an = bmcr_->get() & kBmcrAnEnable;
  switch (reg & 31) {
    case kBmsr: {
      uint16_t v = kBmsrAbilities;
      // Link status latches low (clause 22.2.4.2.13): a drop is seen once.
      if (link_ && !lstatus_latched_low_) v |= kBmsrLink;
      lstatus_latched_low_ = false;
      if (an && an_done_) v |= kBmsrAnComplete;
      return v;
    }
    case kAnlpar: return an && an_done_ && cable_ ? uint16_t(partner_ability_.get() | kLpaAck) : 0;
    case kAner: return an && an_done_ && cable_ ? 0x0001 : 0;
    case kModeCtrl: return uint16_t(r->get() | (cable_ ? kModeCtrlEnergyOn : 0));
    case kIsf: {
      // Read to clear (LAN83C185 datasheet, register 29).
      const uint16_t v = uint16_t(isf_->get());
      isf_->set(0);
      if (v && on_change) on_change();
      return v;
    }
    case kSpecialCtrl: {
      // Speed indication b4:2: 001 10HD, 101 10FD, 010 100HD, 110 100FD.
      uint16_t v = speed_mbps() == 100 ? 0x0008 : 0x0004;
      if (full_duplex()) v |= 0x0010;
      if (an && an_done_) v |= kAutodone;
      return v;
    }
    default: return uint16_t(r->get());
  }
}

void Phy::mdio_write(unsigned reg, uint16_t value) {
  Register* r = regs_.find(reg & 31);
  if (!r) return;
  if ((reg & 31) == kBmcr) {
    if (value & kBmcrReset) {
      // Self-clearing; the registers return to their defaults and
      // autonegotiation restarts (assumption: the reset takes no time).
      reset();
      return;
    }
    const uint16_t old = uint16_t(bmcr_->get());
    bmcr_->set(value & ~(kBmcrReset | kBmcrAnRestart));
    const bool an = value & kBmcrAnEnable;
    const bool was_down = old & (kBmcrPowerDown | kBmcrIsolate);
    const bool down = value & (kBmcrPowerDown | kBmcrIsolate);
    if (down) {
      an_done_ = false;
      an_event_.cancel();
      update_link(false);
    } else if (an && ((value & kBmcrAnRestart) || !(old & kBmcrAnEnable) || was_down)) {
      restart_autoneg();
    } else if (!an) {
      an_event_.cancel();
      update_link(cable_);
    } else if (on_change) {
      on_change();
    }
    return;
  }
  r->bus_write(value);
  if (on_change) on_change();
}

void Phy::set_cable(bool connected) {
  if (connected == cable_) return;
  cable_ = connected;
  if (!connected) {
    an_done_ = false;
    an_event_.cancel();
    update_link(false);
    return;
  }
  raise(kIsfEnergyOn);
  if (bmcr_->get() & (kBmcrPowerDown | kBmcrIsolate)) return;
  if (bmcr_->get() & kBmcrAnEnable) {
    restart_autoneg();
  } else {
    update_link(true);
  }
}

void Phy::restart_autoneg() {
  an_done_ = false;
  update_link(false);
  if (cable_) an_event_.notify(autoneg_time_.get());
}

void Phy::autoneg_done() {
  if (!cable_ || (bmcr_->get() & (kBmcrPowerDown | kBmcrIsolate))) return;
  an_done_ = true;
  if (!common_modes()) {
    log_warning(this, "autonegotiation: no mode in common with the link partner");
    return;
  }
  raise(kIsfAnDone);
  update_link(true);
}

void Phy::update_link(bool up) {
  if (up == link_) {
    if (on_change) on_change();
    return;
  }
  link_ = up;
  if (!up) {
    lstatus_latched_low_ = true;
    raise(kIsfLinkDown);
  }
  if (on_change) on_change();
}

void Phy::raise(uint16_t isf_bits) { isf_->set_bits(isf_bits); }

void Phy::reset() {
  regs_.reset();
  if (cable_) {
    restart_autoneg();
  } else {
    an_done_ = false;
    update_link(false);
  }
}

}  // namespace orgsim::models
