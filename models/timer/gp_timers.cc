// sc_spawn (one method per connected input) needs the dynamic processes.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "orgsim/models/timer/gp_timers.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = TIMER0_CONFIG;
constexpr uint32_t kErrOverflow = 1, kErrPeriod = 2, kErrWidth = 3;
// Register names as data: TIMERn_CONFIG, _COUNTER, _PERIOD, _WIDTH.
const char* const kNames[GpTimers::kTimers][4] = {
    {"TIMER0_CONFIG", "TIMER0_COUNTER", "TIMER0_PERIOD", "TIMER0_WIDTH"},
    {"TIMER1_CONFIG", "TIMER1_COUNTER", "TIMER1_PERIOD", "TIMER1_WIDTH"},
    {"TIMER2_CONFIG", "TIMER2_COUNTER", "TIMER2_PERIOD", "TIMER2_WIDTH"},
    {"TIMER3_CONFIG", "TIMER3_COUNTER", "TIMER3_PERIOD", "TIMER3_WIDTH"},
    {"TIMER4_CONFIG", "TIMER4_COUNTER", "TIMER4_PERIOD", "TIMER4_WIDTH"},
    {"TIMER5_CONFIG", "TIMER5_COUNTER", "TIMER5_PERIOD", "TIMER5_WIDTH"},
    {"TIMER6_CONFIG", "TIMER6_COUNTER", "TIMER6_PERIOD", "TIMER6_WIDTH"},
    {"TIMER7_CONFIG", "TIMER7_COUNTER", "TIMER7_PERIOD", "TIMER7_WIDTH"},
};
// PWM_OUT programming errors (ERR_TYP): PERIOD < 2, then WIDTH 0 or not
// below PERIOD; a single pulse needs a WIDTH only.
uint32_t pwm_error(uint32_t period, uint32_t width, bool continuous) {
  if (!continuous) return width == 0 ? kErrWidth : 0;
  if (period < 2) return kErrPeriod;
  return (width == 0 || width >= period) ? kErrWidth : 0;
}
}  // namespace

// Register map: ADSP-BF537 Hardware Reference, "General-Purpose Timers"
// (CONFIG 16 bits with ERR_TYP b15:14 set by the timer; COUNTER read-only;
// TIMER_ENABLE W1S and TIMER_DISABLE W1C over TIMEN7-0, both reading the
// enables; TIMER_STATUS 32 bits: TIMIL and TOVF_ERR W1C, TRUN W1C stops the
// timer at once). All reset to 0.
GpTimers::GpTimers(sc_core::sc_module_name name, Clocks& clocks)
    : Peripheral(name, kBase, 0x8C, clocks),
      pwm_out("pwm_out", kTimers),
      wires_(this, "wires", std::string(),
             "wires from timer outputs to timer inputs on the carrier board, comma-separated "
             "OUT>IN pairs (e.g. 0>1: TMR0 drives TMR1's input)") {
  for (unsigned n = 0; n < kTimers; ++n) {
    const uint32_t o = n * TIMER_STRIDE;
    Timer& t = t_[n];
    t.config = &regs_.add({kNames[n][0], o + TIMER_CONFIG, 2, 0, Access::ReadWrite, 0x03FF});
    t.counter = &regs_.add({kNames[n][1], o + TIMER_COUNTER, 4, 0, Access::ReadOnly});
    t.period = &regs_.add({kNames[n][2], o + TIMER_PERIOD, 4, 0});
    t.width = &regs_.add({kNames[n][3], o + TIMER_WIDTH, 4, 0});
    t.counter->on_read = [this, n] {
      catch_up();
      return counter_at(n, now());
    };
    // A new PERIOD/WIDTH applies from the next period: periods that ended
    // before the access (on the initiator's clock) used the old value.
    for (Register* r : {t.period, t.width}) {
      r->on_raw_write = [this, r](uint32_t v) {
        catch_up();
        r->set(v);
      };
    }
  }
  enable_ = &regs_.add({"TIMER_ENABLE", TIMER_ENABLE - kBase, 2, 0, Access::ReadWrite, 0x00FF});
  Register& dis = regs_.add({"TIMER_DISABLE", TIMER_DISABLE - kBase, 2, 0});
  status_ = &regs_.add({"TIMER_STATUS", TIMER_STATUS - kBase, 4, 0});
  status_->on_read = [this] {
    catch_up();
    return status_->get();
  };
  enable_->on_raw_write = [this](uint32_t v) {
    catch_up();
    for (unsigned n = 0; n < kTimers; ++n) {
      if (v & (1u << n)) enable(n, now());
    }
  };
  dis.on_read = [this] { return enable_->get(); };
  dis.on_raw_write = [this](uint32_t v) {
    catch_up();
    for (unsigned n = 0; n < kTimers; ++n) {
      if (v & (1u << n)) disable(n);
    }
  };
  status_->on_raw_write = [this](uint32_t v) {
    catch_up();
    for (unsigned n = 0; n < kTimers; ++n) {
      const uint32_t w1c = TIMER_STATUS_TIMIL(n) | TIMER_STATUS_TOVF(n);
      status_->clear_bits(v & w1c);
      if ((v & TIMER_STATUS_TRUN(n)) && t_[n].running) stop(n, true, now());
      update_irq(n);
    }
  };
  SC_METHOD(run);
  for (Timer& t : t_) sensitive << t.event;
  dont_initialize();
  connect_wires();
}

void GpTimers::connect_wires() {
  const std::string& spec = wires_.get();
  size_t pos = 0;
  while (pos < spec.size()) {
    size_t end = spec.find(',', pos);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(pos, end - pos);
    pos = end + 1;
    unsigned out = 0, in = 0;
    char extra = 0;
    if (std::sscanf(item.c_str(), "%u>%u%c", &out, &in, &extra) != 2 || out >= kTimers ||
        in >= kTimers || out == in) {
      throw std::invalid_argument(wires_.key() + ": '" + item +
                                  "' is not OUT>IN with two different timers 0-7");
    }
    connect_input(in, pwm_out[out]);
  }
}

void GpTimers::connect_input(unsigned n, const sc_core::sc_signal_in_if<bool>& signal) {
  sc_core::sc_spawn_options opt;
  opt.spawn_method();
  opt.set_sensitivity(&signal.value_changed_event());
  opt.dont_initialize();
  const sc_core::sc_signal_in_if<bool>* s = &signal;
  sc_core::sc_spawn([this, n, s] { input_edge(n, s->read(), sc_core::sc_time_stamp()); },
                    (std::string("tmr") + std::to_string(n) + "_in").c_str(), &opt);
}

void GpTimers::drive_input(unsigned n, bool level) { input_edge(n, level, now()); }

uint64_t GpTimers::cycles(const sc_core::sc_time& from, const sc_core::sc_time& to) const {
  if (to <= from) return 0;
  return (to - from).value() / clocks_.sclk_period().value();
}

sc_core::sc_time GpTimers::align(const sc_core::sc_time& t) const {
  const uint64_t p = clocks_.sclk_period().value();
  const uint64_t v = (t.value() + p - 1) / p * p;
  return sc_core::sc_time::from_value(v);
}

bool GpTimers::asserted_level(unsigned n) const { return (t_[n].mode & TIMER_PULSE_HI) != 0; }

uint32_t GpTimers::counter_at(unsigned n, const sc_core::sc_time& at) const {
  const Timer& t = t_[n];
  if (!t.running) return t.counter->get();
  switch (t.mode & TIMER_TMODE_MASK) {
    case TMODE_PWM_OUT:
      if (t.phase == Phase::Width || t.phase == Phase::Rest) {
        return uint32_t(1 + cycles(t.period_start, at) % (t.cur_period ? t.cur_period : 1));
      }
      return t.counter->get();
    case TMODE_WDTH_CAP: return t.seen_lead ? uint32_t(cycles(t.lead, at)) : 0;
    case TMODE_EXT_CLK: return t.edges;
  }
  return t.counter->get();
}

void GpTimers::error(unsigned n, uint32_t err_typ) {
  Timer& t = t_[n];
  t.config->set((t.config->get() & ~TIMER_ERR_TYP_MASK) | err_typ << TIMER_ERR_TYP_SHIFT);
  status_->set_bits(TIMER_STATUS_TOVF(n));
  log_info(this, std::string(kNames[n][0]) + ": error type " + std::to_string(err_typ));
}

void GpTimers::interrupt(unsigned n) {
  if (t_[n].mode & TIMER_IRQ_ENA) status_->set_bits(TIMER_STATUS_TIMIL(n));
  update_irq(n);
}

void GpTimers::update_irq(unsigned n) {
  const uint32_t s = status_->get();
  irq[n].set((s & TIMER_STATUS_TIMIL(n)) ||
             ((t_[n].mode & TIMER_IRQ_ENA) && (s & TIMER_STATUS_TOVF(n))));
}

void GpTimers::enable(unsigned n, const sc_core::sc_time& at) {
  Timer& t = t_[n];
  if (t.running) {
    t.stop_requested = false;  // re-enabled before a pending PWM stop
    enable_->set_bits(1u << n);
    return;
  }
  t.mode = uint16_t(t.config->get());
  const uint32_t mode = t.mode & TIMER_TMODE_MASK;
  if (mode == 0) return;  // TMODE 00: reset state, the timer does nothing
  const uint32_t period = t.period->get(), width = t.width->get();
  uint32_t err = 0;
  if (mode == TMODE_PWM_OUT) {
    err = pwm_error(period, width, (t.mode & TIMER_PERIOD_CNT) != 0);
  } else if (mode == TMODE_EXT_CLK && period == 0) {
    err = kErrPeriod;
  }
  if (err) {
    error(n, err);  // the timer does not start
    update_irq(n);
    return;
  }
  if (mode == TMODE_PWM_OUT) {
    t.cur_period = period;
    t.cur_width = width;
    t.phase = Phase::Start;
    t.next = align(at);
    t.stop_requested = false;
  } else if (mode == TMODE_WDTH_CAP) {
    t.seen_lead = false;
  } else {
    t.edges = 0;
  }
  t.running = true;
  enable_->set_bits(1u << n);
  status_->set_bits(TIMER_STATUS_TRUN(n));
  schedule(n);
}

void GpTimers::disable(unsigned n) {
  Timer& t = t_[n];
  enable_->clear_bits(1u << n);
  if (!t.running) return;
  // PWM_OUT finishes the period (or the pulse) it is in; the other modes
  // stop at once.
  if ((t.mode & TIMER_TMODE_MASK) == TMODE_PWM_OUT) {
    t.stop_requested = true;
  } else {
    stop(n, false, now());
  }
}

void GpTimers::stop(unsigned n, bool clear_enable, const sc_core::sc_time& at) {
  Timer& t = t_[n];
  t.counter->set(counter_at(n, at));
  t.running = false;
  t.phase = Phase::Idle;
  t.stop_requested = false;
  status_->clear_bits(TIMER_STATUS_TRUN(n));
  if (clear_enable) enable_->clear_bits(1u << n);
  set_out(n, false, at);
  schedule(n);
}

// The output changes at `at`: the pin follows at that kernel time.
void GpTimers::set_out(unsigned n, bool level, const sc_core::sc_time& at) {
  Timer& t = t_[n];
  t.out = level;
  const bool pin = level && !(t.mode & TIMER_OUT_DIS);
  if (pin == t.pin) return;
  t.pin = pin;
  t.pin_edges.push_back({at, pin});
}

// The PWM_OUT state machine up to `until` (the kernel's time, or an
// initiator's local time ahead of it).
void GpTimers::advance(unsigned n, const sc_core::sc_time& until) {
  Timer& t = t_[n];
  const bool hi = asserted_level(n);
  while (t.running && t.phase != Phase::Idle && t.next <= until) {
    const sc_core::sc_time at = t.next;
    switch (t.phase) {
      case Phase::Start:
        t.period_start = at;
        set_out(n, hi, at);
        t.phase = Phase::Width;
        t.next = t.period_start + clocks_.sclks(t.cur_width);
        break;
      case Phase::Width:
        set_out(n, !hi, at);
        if (!(t.mode & TIMER_PERIOD_CNT)) {  // single pulse: done
          interrupt(n);
          stop(n, true, at);
          break;
        }
        t.phase = Phase::Rest;
        t.next = t.period_start + clocks_.sclks(t.cur_period);
        break;
      case Phase::Rest: {
        interrupt(n);
        if (t.stop_requested) {
          stop(n, false, at);
          break;
        }
        // PERIOD and WIDTH written during a period take effect at the next.
        const uint32_t period = t.period->get(), width = t.width->get();
        if (const uint32_t err = pwm_error(period, width, true)) {
          error(n, err);
          stop(n, true, at);
          break;
        }
        t.cur_period = period;
        t.cur_width = width;
        t.period_start = at;
        set_out(n, hi, at);
        t.phase = Phase::Width;
        t.next = t.period_start + clocks_.sclks(t.cur_width);
        break;
      }
      case Phase::Idle: break;
    }
  }
  update_irq(n);
}

void GpTimers::catch_up() {
  const sc_core::sc_time t = now();
  for (unsigned n = 0; n < kTimers; ++n) {
    if (t_[n].running && t_[n].phase != Phase::Idle && t_[n].next <= t) {
      advance(n, t);
      schedule(n);
    }
  }
}

// The next kernel instant timer n needs: its next state change or the next
// queued pin edge.
void GpTimers::schedule(unsigned n) {
  Timer& t = t_[n];
  bool any = false;
  sc_core::sc_time when;
  if (t.running && t.phase != Phase::Idle) {
    when = t.next;
    any = true;
  }
  if (!t.pin_edges.empty() && (!any || t.pin_edges.front().first < when)) {
    when = t.pin_edges.front().first;
    any = true;
  }
  if (!any) return;
  const sc_core::sc_time stamp = sc_core::sc_time_stamp();
  t.event.notify(when > stamp ? when - stamp : sc_core::SC_ZERO_TIME);
}

void GpTimers::process(unsigned n) {
  Timer& t = t_[n];
  const sc_core::sc_time stamp = sc_core::sc_time_stamp();
  advance(n, stamp);
  while (!t.pin_edges.empty() && t.pin_edges.front().first <= stamp) {
    const bool level = t.pin_edges.front().second;
    t.pin_edges.pop_front();
    if (pwm_out[n].read() != level) pwm_out[n].write(level);
  }
  schedule(n);
}

void GpTimers::run() {
  for (unsigned n = 0; n < kTimers; ++n) process(n);
}

void GpTimers::input_edge(unsigned n, bool level, const sc_core::sc_time& at) {
  Timer& t = t_[n];
  if (level == t.in) return;
  t.in = level;
  if (!t.running) return;
  const uint32_t mode = t.mode & TIMER_TMODE_MASK;
  const bool leading = level == asserted_level(n);
  if (mode == TMODE_WDTH_CAP) {
    if (leading) {
      if (t.seen_lead) {
        const uint64_t c = cycles(t.lead, at);
        if (c > 0xFFFFFFFFull) {
          error(n, kErrOverflow);
        } else {
          t.period->set(uint32_t(c));
          if (t.mode & TIMER_PERIOD_CNT) {
            t.width->set(t.buffered_width);
            interrupt(n);
          }
        }
      }
      t.lead = at;
      t.seen_lead = true;
    } else if (t.seen_lead) {
      const uint32_t w = uint32_t(cycles(t.lead, at));
      if (t.mode & TIMER_PERIOD_CNT) {
        t.buffered_width = w;
      } else {
        t.width->set(w);
        interrupt(n);
      }
    }
  } else if (mode == TMODE_EXT_CLK && leading) {
    if (++t.edges >= t.period->get()) {
      t.edges = 0;
      interrupt(n);
    }
  }
  update_irq(n);
}

void GpTimers::reset() {
  for (unsigned n = 0; n < kTimers; ++n) {
    if (t_[n].running) stop(n, true, now());
  }
  Peripheral::reset();
  for (unsigned n = 0; n < kTimers; ++n) update_irq(n);
}

}  // namespace orgsim::models
