// Interrupt request lines from peripherals to the system interrupt
// controller. A line is level-sensitive: the peripheral holds it while its
// status asks for service. Lines that share a SIC input (MAC RX with port H
// interrupt A, ...) are OR'ed there; each source has its own bit.
#pragma once

#include <cstdint>

namespace orgsim::models {

class IrqSink {
 public:
  virtual ~IrqSink() = default;
  // Source `source` (0-7) of peripheral interrupt `id` (0-31) changes level.
  virtual void set_irq(unsigned id, unsigned source, bool level) = 0;
};

class IrqLine {
 public:
  IrqLine() = default;
  IrqLine(IrqSink* sink, unsigned id, unsigned source = 0)
      : sink_(sink), id_(id), source_(source) {}
  void connect(IrqSink* sink, unsigned id, unsigned source = 0) {
    sink_ = sink;
    id_ = id;
    source_ = source;
  }
  void set(bool level) {
    if (level == level_) return;
    level_ = level;
    if (sink_) sink_->set_irq(id_, source_, level);
  }
  bool level() const { return level_; }
  unsigned id() const { return id_; }

 private:
  IrqSink* sink_ = nullptr;
  unsigned id_ = 0, source_ = 0;
  bool level_ = false;
};

}  // namespace orgsim::models
