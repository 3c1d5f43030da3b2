// The eight BF537 general-purpose timers (TIMER0-7 at 0xFFC00600 + n * 0x10,
// TIMER_ENABLE/DISABLE/STATUS at 0xFFC00680): PWM_OUT (period and width,
// PULSE_HI, PERIOD_CNT: continuous or single pulse, OUT_DIS), WDTH_CAP
// (period and width of the TMRx input) and EXT_CLK (edges of the input),
// all counting SCLK cycles. Event-driven: the model computes the time of the
// next output edge or interrupt and sleeps until then, never ticking per
// cycle. PWM_OUT state (TIMIL, TRUN, COUNTER, the period reload) is brought
// up to the accessing initiator's local time on every register access, as a
// core running ahead of the kernel sees it; the output pin itself changes at
// the exact kernel times of its edges (a queue of edges), so that what reads
// the pin (a capture timer, a motor model) stays exact.
//
// The PWM outputs are sc_signal<bool>s a motor model can read. The TMRx
// inputs are connectable: connect_input() wires any bool signal (another
// timer's PWM output, a sensor model) and drive_input() sets a level from
// C++. On the chip these connections go through the pin multiplexer
// (PORTx_FER, PORT_MUX) and a board connection; the property `wires`
// ("0>1,2>3") makes such connections at construction.
//
// Interrupts: timer n on SIC input IRQ_TIMER0 + n (19-26), a level line held
// while TIMILn (or TOVF_ERRn with IRQ_ENA) is set.
#pragma once

#include <array>
#include <deque>
#include <utility>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"
#include "orgsim/models/common/properties.h"

namespace orgsim::models {

class GpTimers : public Peripheral {
 public:
  static constexpr unsigned kTimers = 8;
  SC_HAS_PROCESS(GpTimers);
  GpTimers(sc_core::sc_module_name name, Clocks& clocks);

  sc_core::sc_vector<sc_core::sc_signal<bool>> pwm_out;
  std::array<IrqLine, kTimers> irq;

  // The TMRn input follows `signal` (elaboration only).
  void connect_input(unsigned n, const sc_core::sc_signal_in_if<bool>& signal);
  // Drives the TMRn input to `level` at the current simulated time.
  void drive_input(unsigned n, bool level);

  bool running(unsigned n) const { return t_[n].running; }
  void reset() override;

 private:
  // Carrier-board wires from timer outputs to timer inputs ("0>1": TMR0's
  // PWM output drives TMR1's input), made at construction.
  Property<std::string> wires_;
  void connect_wires();
  enum class Phase : uint8_t { Idle, Start, Width, Rest };
  struct Timer {
    Register* config = nullptr;
    Register* counter = nullptr;
    Register* period = nullptr;
    Register* width = nullptr;
    uint16_t mode = 0;  // CONFIG latched at enable
    bool running = false;
    // PWM_OUT
    Phase phase = Phase::Idle;
    sc_core::sc_time period_start, next;
    uint32_t cur_period = 0, cur_width = 0;
    bool stop_requested = false;
    bool out = false;  // the timer's output (before OUT_DIS)
    bool pin = false;  // the pin level of the last queued edge
    std::deque<std::pair<sc_core::sc_time, bool>> pin_edges;  // not yet on the signal
    // WDTH_CAP, EXT_CLK
    bool in = false;
    bool seen_lead = false;
    sc_core::sc_time lead;
    uint32_t buffered_width = 0;
    uint32_t edges = 0;
    sc_core::sc_event event;
  };

  void enable(unsigned n, const sc_core::sc_time& t);
  void disable(unsigned n);
  void stop(unsigned n, bool clear_enable, const sc_core::sc_time& at);
  void set_out(unsigned n, bool level, const sc_core::sc_time& at);
  void advance(unsigned n, const sc_core::sc_time& until);
  void catch_up();
  void schedule(unsigned n);
  void error(unsigned n, uint32_t err_typ);
  void interrupt(unsigned n);
  void run();
  void process(unsigned n);
  void input_edge(unsigned n, bool level, const sc_core::sc_time& t);
  void update_irq(unsigned n);
  uint32_t counter_at(unsigned n, const sc_core::sc_time& t) const;
  uint64_t cycles(const sc_core::sc_time& from, const sc_core::sc_time& to) const;
  sc_core::sc_time align(const sc_core::sc_time& t) const;
  bool asserted_level(unsigned n) const;

  std::array<Timer, kTimers> t_;
  Register* enable_ = nullptr;
  Register* status_ = nullptr;
};

}  // namespace orgsim::models
