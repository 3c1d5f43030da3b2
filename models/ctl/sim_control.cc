#include "orgsim/models/ctl/sim_control.h"

#include "orgsim/bf537.h"

namespace orgsim::models {

SimControl::SimControl(sc_core::sc_module_name name, Clocks& clocks)
    : Peripheral(name, ORGSIM_CTL_BASE, 0x10, clocks) {
  constexpr uint32_t kBase = ORGSIM_CTL_BASE;
  regs_.add({
      {"MARKER", ORGSIM_CTL_MARKER - kBase, 4, 0, Access::WriteOnly},
      {"VALUE", ORGSIM_CTL_VALUE - kBase, 4, 0, Access::WriteOnly},
      {"EXIT", ORGSIM_CTL_EXIT - kBase, 4, 0, Access::WriteOnly},
  });
  regs_[ORGSIM_CTL_VALUE - kBase].on_write = [this](uint32_t, uint32_t v) { value_ = v; };
  regs_[ORGSIM_CTL_MARKER - kBase].on_write = [this](uint32_t, uint32_t addr) {
    Marker m{now(), read_string ? read_string(addr) : std::string(), value_};
    value_ = 0;
    markers_.push_back(m);
    if (on_marker) on_marker(markers_.back());
  };
  regs_[ORGSIM_CTL_EXIT - kBase].on_write = [this](uint32_t, uint32_t code) {
    if (on_exit) on_exit(int(code));
  };
}

}  // namespace orgsim::models
