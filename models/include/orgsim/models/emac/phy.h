// The Ethernet PHY behind the BF537's MII management port: an SMSC
// LAN83C185-style 10/100 transceiver (the BF537-STAMP's Linux config selects
// the SMSC PHY driver; docs/platform.md). IEEE 802.3 clause 22 registers
// (BMCR, BMSR, PHYID1/2, ANAR, ANLPAR, ANER) and the vendor registers Linux's
// smsc driver uses (17 mode control/status, 18 special modes, 29 interrupt
// source, 30 interrupt mask, 31 special control/status), as data in a
// register bank indexed by register number.
//
// The link: up when the cable is connected (set_cable, from C++: the
// organism takes links down), the PHY is powered and, with
// autonegotiation, autoneg_time after a (re)start; the result is the best
// mode both sides advertise (ANAR & the partner's abilities, property).
// Link changes raise the vendor interrupt flags (link down INT4, AN done
// INT6), whose masked OR is the PHY's interrupt output to the MAC.
#pragma once

#include <functional>
#include <systemc>

#include "orgsim/models/common/properties.h"
#include "orgsim/models/common/register_bank.h"

namespace orgsim::models {

class Phy : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Phy);
  explicit Phy(sc_core::sc_module_name name);

  // MII management (clause 22 frame payload): a register read or write of
  // this PHY. Reads of unimplemented registers return 0.
  uint16_t mdio_read(unsigned reg);
  void mdio_write(unsigned reg, uint16_t value);
  unsigned address() const { return unsigned(address_.get()); }

  // The cable (the far end's energy): from C++.
  void set_cable(bool connected);
  bool cable() const { return cable_; }

  bool link_up() const { return link_; }
  unsigned speed_mbps() const;  // the negotiated (or forced) speed: 10 or 100
  bool full_duplex() const;
  bool loopback() const;  // BMCR.LOOPBACK: frames from the MAC return to it
  bool irq() const;       // interrupt output: ISF & IM
  // Called after a change of link_up(), speed or irq().
  std::function<void()> on_change;
  void reset();

 private:
  void restart_autoneg();
  void autoneg_done();
  void update_link(bool up);
  void raise(uint16_t isf_bits);
  uint16_t common_modes() const;

  Property<uint64_t> address_;
  Property<uint64_t> phy_id_;
  Property<uint64_t> partner_ability_;
  Property<sc_core::sc_time> autoneg_time_;
  RegisterBank regs_;
  Register* bmcr_ = nullptr;
  Register* anar_ = nullptr;
  Register* isf_ = nullptr;
  Register* im_ = nullptr;
  bool cable_ = true;
  bool an_done_ = true;  // powered long before the firmware starts
  bool link_ = false;
  bool lstatus_latched_low_ = false;
  sc_core::sc_event an_event_;
};

}  // namespace orgsim::models
