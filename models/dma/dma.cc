#include "orgsim/models/dma/dma.h"

#include <algorithm>
#include <cstring>

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {

using sc_core::sc_time;

constexpr uint32_t kBase = DMA_TC_PER - 0x0Cu;  // the traffic-control block's page
constexpr uint32_t kSize = MDMA_S1_BASE + DMA_CHANNEL_STRIDE - kBase;  // to the end of MDMA_S1
constexpr uint16_t kFlowMask = 0x7000;
constexpr uint16_t kNdsizeMask = 0x0F00;
constexpr uint16_t kWdsizeMask = 0x000C;

// SIC input of each peripheral a channel can be mapped to (PMAP 0-11):
// Hardware Reference, "System Interrupt Controller", peripheral interrupt
// table (the DMA interrupt of a peripheral is its own interrupt ID).
constexpr unsigned kPmapIrq[DmaController::kPeripheralChannels] = {
    IRQ_PPI,       IRQ_MAC_RX, IRQ_MAC_TX,   IRQ_SPORT0_RX, IRQ_SPORT0_TX, IRQ_SPORT1_RX,
    IRQ_SPORT1_TX, IRQ_SPI,    IRQ_UART0_RX, IRQ_UART0_TX,  IRQ_UART1_RX,  IRQ_UART1_TX};

const char* const kMdmaNames[4] = {"MDMA_D0", "MDMA_S0", "MDMA_D1", "MDMA_S1"};

unsigned word_size(uint32_t config) {
  switch (config & kWdsizeMask) {
    case WDSIZE_16: return 2;
    case WDSIZE_32: return 4;
    default: return 1;  // WDSIZE_8; 0b11 is reserved (checked at start)
  }
}

std::string hex16(uint32_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%04x", unsigned(v & 0xFFFF));
  return b;
}

}  // namespace

uint32_t DmaController::channel_base(unsigned n) { return DMA0_BASE + n * DMA_CHANNEL_STRIDE; }

DmaController::DmaController(sc_core::sc_module_name name, Clocks& clocks)
    : Peripheral(name, kBase, kSize, clocks),
      mem("mem"),
      burst_bytes_(this, "burst_bytes", 32,
                   "most bytes one DMA bus transaction moves (DMA FIFO depth; docs/timing.md)"),
      word_sclk_(this, "word_sclk", 1,
                 "SCLK cycles per word on the DMA buses at least (docs/timing.md)") {
  if (burst_bytes_.get() < 4 || burst_bytes_.get() > 4096 || (burst_bytes_.get() & 3)) {
    throw std::invalid_argument(burst_bytes_.key() + ": a multiple of 4 from 4 to 4096");
  }
  regs_.add({
      {"DMA_TC_PER", DMA_TC_PER - kBase, 2, 0x0000},
      {"DMA_TC_CNT", DMA_TC_CNT - kBase, 2, 0x0000, Access::ReadOnly},
  });
  for (unsigned n = 0; n < kChannels; ++n) add_channel_registers(n);
  streams_[0].dst = &ch_[12];
  streams_[0].src = &ch_[13];
  streams_[1].dst = &ch_[14];
  streams_[1].src = &ch_[15];
  SC_METHOD(apply_pending);
  sensitive << pending_event_;
  dont_initialize();
  for (unsigned s = 0; s < 2; ++s) {
    sc_core::sc_spawn_options opts;
    sc_core::sc_spawn([this, s] { stream_thread(s); },
                      (std::string("mdma") + std::to_string(s)).c_str(), &opts);
  }
}

void DmaController::add_channel_registers(unsigned n) {
  Channel& c = ch_[n];
  c.index = n;
  c.name = n < kPeripheralChannels ? "DMA" + std::to_string(n) : kMdmaNames[n - 12];
  const uint32_t off = channel_base(n) - kBase;
  auto reg = [&](const char* field, uint32_t o, uint8_t width, uint32_t reset,
                 Access access = Access::ReadWrite, uint32_t writable = 0xFFFFFFFF) {
    reg_names_.push_back(c.name + "_" + field);
    return &regs_.add({reg_names_.back().c_str(), off + o, width, reset, access, writable});
  };
  // Widths: Hardware Reference, DMA register descriptions (pointers and
  // addresses 32-bit, the rest 16-bit).
  c.next_desc = reg("NEXT_DESC_PTR", DMA_NEXT_DESC_PTR, 4, 0);
  c.start_addr = reg("START_ADDR", DMA_START_ADDR, 4, 0);
  c.config = reg("CONFIG", DMA_CONFIG, 2, 0);
  c.x_count = reg("X_COUNT", DMA_X_COUNT, 2, 0);
  c.x_modify = reg("X_MODIFY", DMA_X_MODIFY, 2, 0);
  c.y_count = reg("Y_COUNT", DMA_Y_COUNT, 2, 0);
  c.y_modify = reg("Y_MODIFY", DMA_Y_MODIFY, 2, 0);
  c.curr_desc = reg("CURR_DESC_PTR", DMA_CURR_DESC_PTR, 4, 0);
  c.curr_addr = reg("CURR_ADDR", DMA_CURR_ADDR, 4, 0);
  c.irq_status = reg("IRQ_STATUS", DMA_IRQ_STATUS, 2, 0, Access::W1C, DMA_DONE | DMA_ERR);
  // Reset: PMAP = channel number, CTYPE clear (peripheral channels); MDMA
  // channels read CTYPE with PMAP 0 (GNU sim dv-bfin_dmac.c; HRM reset
  // values). Only PMAP of a peripheral channel is writable.
  const bool mdma = n >= kPeripheralChannels;
  c.pmap = reg("PERIPHERAL_MAP", DMA_PERIPHERAL_MAP, 2, mdma ? CTYPE : n << PMAP_SHIFT,
               mdma ? Access::ReadOnly : Access::ReadWrite, mdma ? 0 : 0xF000);
  c.curr_x = reg("CURR_X_COUNT", DMA_CURR_X_COUNT, 2, 0);
  c.curr_y = reg("CURR_Y_COUNT", DMA_CURR_Y_COUNT, 2, 0);

  c.config->on_raw_write = [this, &c](uint32_t v) { config_written(c, c.config->get(), v); };
  c.irq_status->on_write = [this, &c](uint32_t, uint32_t) { update_irqs(c); };
  // The current-state registers follow the engine while the channel runs;
  // a write then is discarded (as the GNU simulator does).
  for (Register* r : {c.curr_desc, c.curr_addr, c.curr_x, c.curr_y}) {
    r->on_raw_write = [this, &c, r](uint32_t v) {
      if (c.irq_status->get() & DMA_RUN) {
        log_warning(this, c.name + ": write to " + r->name() + " while the channel runs ignored");
        return;
      }
      r->set(v);
      if (r == c.curr_x) c.x_left = v;
      if (r == c.curr_y) c.y_left = v;
    };
  }
  if (!mdma) {
    c.pmap->on_raw_write = [this, &c](uint32_t v) {
      if (c.irq_status->get() & DMA_RUN) {
        log_warning(this, c.name + ": PERIPHERAL_MAP written while the channel runs ignored");
        return;
      }
      const bool level = c.done_irq.level();
      c.done_irq.set(false);
      c.pmap->set((c.pmap->get() & ~0xF000u) | (v & 0xF000u));
      const unsigned p = (c.pmap->get() >> PMAP_SHIFT) & 0xF;
      // PMAP 12-15 names no peripheral: the channel's interrupt goes nowhere.
      if (sic_)
        c.done_irq.connect(p < kPeripheralChannels ? sic_ : nullptr,
                           p < kPeripheralChannels ? kPmapIrq[p] : 0, kIrqSourceBase + c.index);
      c.done_irq.set(level);
    };
  }
}

void DmaController::connect_irqs(IrqSink* sic) {
  sic_ = sic;
  for (Channel& c : ch_) {
    unsigned id = 0;
    if (is_mdma(c)) {
      id = c.index < 14 ? IRQ_MDMA0 : IRQ_MDMA1;
    } else {
      const unsigned p = (c.pmap->get() >> PMAP_SHIFT) & 0xF;
      id = p < kPeripheralChannels ? kPmapIrq[p] : 0;
    }
    c.done_irq.connect(sic, id, kIrqSourceBase + c.index);
    c.err_irq.connect(sic, IRQ_DMA_ERROR, c.index);
  }
}

void DmaController::reset() {
  Peripheral::reset();
  pending_.clear();
  for (Channel& c : ch_) {
    c.active = c.start_pending = false;
    c.x_left = c.y_left = 0;
    c.busy_until = sc_core::SC_ZERO_TIME;
    update_irqs(c);
  }
  for (Stream& s : streams_) {
    s.fifo.clear();
    s.read_free = s.write_free = sc_core::SC_ZERO_TIME;
  }
}

uint32_t DmaController::irq_status(unsigned channel) const {
  return channel < kChannels ? ch_[channel].irq_status->get() : 0;
}

DmaController::Stream* DmaController::stream_of(Channel& c) {
  if (!is_mdma(c)) return nullptr;
  return &streams_[(c.index - 12) / 2];
}

// ---- registers -------------------------------------------------------------

void DmaController::config_written(Channel& c, uint32_t old, uint32_t value) {
  const sc_time t = now();
  if (c.irq_status->get() & DMA_RUN) {
    if (value & DMAEN) {
      // Hardware Reference: software must not write CONFIG of a running
      // channel (it causes a DMA error); the channel stops.
      c.config->set(old);
      error(c, c.curr_addr->get(), "CONFIG " + hex16(value) + " written while the channel runs", t);
      return;
    }
    // Clearing DMAEN stops the channel at once (data in flight is dropped).
    c.config->set(value);
    c.active = c.start_pending = false;
    c.irq_status->clear_bits(DMA_RUN | DFETCH);
    if (Stream* s = stream_of(c)) {
      if (s->dst == &c) s->fifo.clear();
      s->kick.notify(delay_from_now(t));
    }
    return;
  }
  c.config->set(value);
  if (!(value & DMAEN)) {
    // Disabling a stream's destination discards what its FIFO still holds.
    if (Stream* s = stream_of(c); s && s->dst == &c) s->fifo.clear();
    return;
  }
  c.irq_status->set_bits(DMA_RUN);
  if (Stream* s = stream_of(c)) {
    c.start_pending = true;
    s->kick.notify(delay_from_now(t));
    return;
  }
  sc_time at = std::max(t, c.busy_until);
  start_work_unit(c, at);
  c.busy_until = at;
  notify_enable(c, at);
}

void DmaController::notify_enable(Channel& c, const sc_time& t) {
  for (auto& fn : c.enable_listeners) fn(t);
}

// ---- status and interrupts -------------------------------------------------

void DmaController::update_irqs(Channel& c) {
  const uint32_t st = c.irq_status->get();
  c.done_irq.set(st & DMA_DONE);
  c.err_irq.set(st & DMA_ERR);
}

void DmaController::set_status_at(Channel& c, const sc_time& t, uint16_t set, uint16_t clear,
                                  bool stop) {
  if (t <= sc_core::sc_time_stamp()) {
    c.irq_status->set((c.irq_status->get() & ~uint32_t(clear)) | set);
    update_irqs(c);
    (void)stop;
    return;
  }
  pending_.push_back({t, c.index, set, clear, stop});
  pending_event_.notify(t - sc_core::sc_time_stamp());
}

void DmaController::apply_pending() {
  const sc_time now_t = sc_core::sc_time_stamp();
  sc_time next = sc_core::SC_ZERO_TIME;
  bool more = false;
  // In order of their times (stable for equal times: the order they were
  // raised in).
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Pending& a, const Pending& b) { return a.when < b.when; });
  size_t k = 0;
  for (; k < pending_.size() && pending_[k].when <= now_t; ++k) {
    const Pending& p = pending_[k];
    Channel& c = ch_[p.channel];
    uint32_t v = (c.irq_status->get() & ~uint32_t(p.clear_bits)) | p.set_bits;
    // A channel software restarted meanwhile keeps running.
    if (p.stop && c.active) v |= DMA_RUN;
    c.irq_status->set(v);
    update_irqs(c);
  }
  pending_.erase(pending_.begin(), pending_.begin() + long(k));
  if (!pending_.empty()) {
    next = pending_.front().when;
    more = true;
  }
  if (more) pending_event_.notify(next - now_t);
}

void DmaController::error(Channel& c, uint32_t addr, const std::string& why, const sc_time& t) {
  ++errors_;
  c.active = c.start_pending = false;
  log_warning(this, c.name + ": DMA error at " + hex32(addr) + ": " + why + " (CONFIG " +
                        hex16(c.config->get()) + ")");
  set_status_at(c, t, DMA_ERR, DMA_RUN | DFETCH, true);
}

// ---- work units --------------------------------------------------------------

bool DmaController::legal_flow(Channel& c, const sc_time& t) {
  const uint32_t cfg = c.config->get();
  const uint32_t flow = cfg & kFlowMask;
  const unsigned nd = (cfg & kNdsizeMask) >> NDSIZE_SHIFT;
  // Legal FLOW/NDSIZE combinations (Hardware Reference, DMAx_CONFIG): stop
  // and autobuffer take no descriptor; an array element holds at most 7
  // halfwords (SAL..YMOD), a small descriptor 8, a large one 9.
  bool legal = false;
  switch (flow) {
    case FLOW_STOP:
    case FLOW_AUTO: legal = nd == 0; break;
    case FLOW_ARRAY: legal = nd >= 1 && nd <= 7; break;
    case FLOW_SMALL: legal = nd >= 1 && nd <= 8; break;
    case FLOW_LARGE: legal = nd >= 1 && nd <= 9; break;
    default: legal = false; break;
  }
  if (!legal) {
    error(c, flow == FLOW_ARRAY ? c.curr_desc->get() : c.next_desc->get(),
          "FLOW " + std::to_string(flow >> FLOW_SHIFT) + " with NDSIZE " + std::to_string(nd) +
              " is not allowed",
          t);
  }
  return legal;
}

bool DmaController::start_work_unit(Channel& c, sc_time& t) {
  if (!legal_flow(c, t)) return false;
  const uint32_t flow = c.config->get() & kFlowMask;
  if (flow != FLOW_STOP && flow != FLOW_AUTO && !fetch_descriptor(c, t)) return false;
  return load_work_unit(c, t);
}

bool DmaController::fetch_descriptor(Channel& c, sc_time& t) {
  const uint32_t cfg = c.config->get();
  const uint32_t flow = cfg & kFlowMask;
  const unsigned nd = (cfg & kNdsizeMask) >> NDSIZE_SHIFT;
  // Arrays are read from CURR_DESC_PTR on; lists from NEXT_DESC_PTR, which
  // becomes the current descriptor.
  if (flow != FLOW_ARRAY) c.curr_desc->set(c.next_desc->get());
  const uint32_t addr = c.curr_desc->get();
  if (addr & 1) {
    error(c, addr, "descriptor address not 16-bit aligned", t);
    return false;
  }
  uint8_t raw[18] = {};
  sc_time took;
  set_status_at(c, t, DFETCH, 0, false);
  if (!bus_access(c, addr, raw, 2 * nd, false, t, &took, "descriptor fetch")) return false;
  took = std::max(took, clocks_.sclks(nd * word_sclk_.get()));
  t += took;
  set_status_at(c, t, 0, DFETCH, false);
  uint16_t half[9] = {};
  for (unsigned k = 0; k < nd; ++k) half[k] = uint16_t(raw[2 * k] | raw[2 * k + 1] << 8);
  // The element order of a large descriptor; small ones start at NDPL,
  // arrays at SAL.
  for (unsigned k = 0; k < nd; ++k) {
    const uint16_t v = half[k];
    const unsigned field = flow == FLOW_LARGE ? k : flow == FLOW_SMALL ? (k ? k + 1 : 0) : k + 2;
    switch (field) {
      case 0: c.next_desc->set((c.next_desc->get() & 0xFFFF0000u) | v); break;
      case 1: c.next_desc->set((c.next_desc->get() & 0x0000FFFFu) | uint32_t(v) << 16); break;
      case 2: c.start_addr->set((c.start_addr->get() & 0xFFFF0000u) | v); break;
      case 3: c.start_addr->set((c.start_addr->get() & 0x0000FFFFu) | uint32_t(v) << 16); break;
      case 4: c.config->set(v); break;
      case 5: c.x_count->set(v); break;
      case 6: c.x_modify->set(v); break;
      case 7: c.y_count->set(v); break;
      case 8: c.y_modify->set(v); break;
      default: break;
    }
  }
  c.curr_desc->set(addr + 2 * nd);
  return true;
}

bool DmaController::load_work_unit(Channel& c, sc_time& t) {
  const uint32_t cfg = c.config->get();
  if (!(cfg & DMAEN)) {
    // A descriptor whose CONFIG has DMAEN clear ends the chain.
    c.active = false;
    set_status_at(c, t, 0, DMA_RUN, true);
    return false;
  }
  if ((cfg & kWdsizeMask) == kWdsizeMask) {
    error(c, c.start_addr->get(), "reserved WDSIZE", t);
    return false;
  }
  c.esize = word_size(cfg);
  const uint32_t start = c.start_addr->get();
  if (start & (c.esize - 1)) {
    error(c, start,
          "start address not aligned to the " + std::to_string(8 * c.esize) + "-bit word size", t);
    return false;
  }
  // A modify that is not a multiple of the word size misaligns the next
  // element: the channel faults when it gets there (checked in move()).
  c.curr_addr->set(start);
  c.x_left = c.x_count->get() ? c.x_count->get() : 0x10000;
  c.y_left = (cfg & DMA2D) ? (c.y_count->get() ? c.y_count->get() : 0x10000) : 1;
  c.curr_x->set(c.x_left);
  c.curr_y->set((cfg & DMA2D) ? c.y_left : c.y_count->get());
  c.active = true;
  // RESTART purges the memory-DMA FIFO before the work unit.
  if ((cfg & RESTART) && c.index == 12) streams_[0].fifo.clear();
  if ((cfg & RESTART) && c.index == 14) streams_[1].fifo.clear();
  return true;
}

bool DmaController::next_work_unit(Channel& c, sc_time& t) {
  const uint32_t cfg = c.config->get();
  switch (cfg & kFlowMask) {
    case FLOW_STOP:
      c.active = false;
      set_status_at(c, t, 0, DMA_RUN, true);
      return false;
    case FLOW_AUTO: return load_work_unit(c, t);
    default:
      if (!legal_flow(c, t) || !fetch_descriptor(c, t)) return false;
      return load_work_unit(c, t);
  }
}

void DmaController::advance(Channel& c, uint32_t n, sc_time& t) {
  const uint32_t cfg = c.config->get();
  const int32_t xmod = int16_t(c.x_modify->get());
  const int32_t ymod = int16_t(c.y_modify->get());
  c.x_left -= n;
  bytes_moved_ += uint64_t(n) * c.esize;
  if (c.x_left > 0) {
    c.curr_addr->set(c.curr_addr->get() + uint32_t(int32_t(n) * xmod));
    c.curr_x->set(c.x_left);
    return;
  }
  const bool two_d = cfg & DMA2D;
  const bool row_irq = (cfg & DI_EN) && two_d && (cfg & DI_SEL);
  if (row_irq) set_status_at(c, t, DMA_DONE, 0, false);
  if (two_d && c.y_left > 1) {
    // The last element of a row steps by Y_MODIFY instead of X_MODIFY.
    c.curr_addr->set(c.curr_addr->get() + uint32_t(int32_t(n - 1) * xmod + ymod));
    --c.y_left;
    c.x_left = c.x_count->get() ? c.x_count->get() : 0x10000;
    c.curr_x->set(c.x_left);
    c.curr_y->set(c.y_left);
    return;
  }
  // The work unit is done: its data is in memory at t.
  c.curr_addr->set(c.curr_addr->get() + uint32_t(int32_t(n) * xmod));
  end_work_unit(c, t);
}

void DmaController::end_work_unit(Channel& c, sc_time& t) {
  const uint32_t cfg = c.config->get();
  const bool two_d = cfg & DMA2D;
  const bool row_irq = (cfg & DI_EN) && two_d && (cfg & DI_SEL);
  c.x_left = 0;
  c.curr_x->set(0);
  if (two_d) c.curr_y->set(0);
  c.active = false;
  // With DI_SEL the last row's end has raised it already.
  if ((cfg & DI_EN) && !row_irq) set_status_at(c, t, DMA_DONE, 0, false);
  for (auto& fn : c.done_listeners) fn(t);
  next_work_unit(c, t);
}

bool DmaController::peripheral_end_work_unit(unsigned pmap, const sc_time& at) {
  Channel* c = by_pmap(pmap);
  if (!c || !c->active) return false;
  sc_time t = std::max({at, sc_core::sc_time_stamp(), c->busy_until});
  const uint32_t cfg = c->config->get();
  // A unit ended by the peripheral mid-row still counts as its last row.
  if ((cfg & DI_EN) && (cfg & DMA2D) && (cfg & DI_SEL) && c->x_left > 0) {
    set_status_at(*c, t, DMA_DONE, 0, false);
  }
  end_work_unit(*c, t);
  c->busy_until = t;
  return true;
}

// ---- memory traffic ----------------------------------------------------------

bool DmaController::reachable(uint32_t addr, unsigned len) const {
  const uint32_t last = addr + len - 1;
  if (last < addr) return false;
  // DMA reaches no MMRs (system or core) and not the scratchpad (Hardware
  // Reference, "Memory": scratchpad SRAM is core-only).
  if (last >= BF537_SYSMMR_BASE) return false;
  if (last >= BF537_L1_SCRATCH && addr < BF537_L1_SCRATCH + BF537_L1_SCRATCH_SIZE) return false;
  if (is_cache && (is_cache(addr) || is_cache(last))) return false;
  return true;
}

bool DmaController::bus_access(Channel& c, uint32_t addr, uint8_t* data, unsigned len, bool write,
                               const sc_time& at, sc_time* took, const char* what) {
  if (!reachable(addr, len)) {
    error(c, addr, std::string(what) + ": no memory DMA can reach", at);
    return false;
  }
  tlm::tlm_generic_payload tx;
  tx.set_address(addr);
  tx.set_data_ptr(data);
  tx.set_data_length(len);
  tx.set_streaming_width(len);
  tx.set_byte_enable_ptr(nullptr);
  tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  const sc_time before = delay_from_now(at);
  sc_time delay = before;
  mem->b_transport(tx, delay);
  if (tx.is_response_error()) {
    error(c, addr, std::string(what) + ": no memory at this address", at);
    return false;
  }
  *took = delay > before ? delay - before : sc_core::SC_ZERO_TIME;
  return true;
}

bool DmaController::move(Channel& c, uint8_t* buf, uint32_t n, bool write, const sc_time& at,
                         sc_time* took) {
  const int32_t xmod = int16_t(c.x_modify->get());
  const unsigned es = c.esize;
  const uint32_t addr = c.curr_addr->get();
  const char* what = write ? "data write" : "data read";
  const sc_time floor = clocks_.sclks(uint64_t(n) * word_sclk_.get());
  if (addr & (es - 1)) {
    error(c, addr, "address not aligned to the " + std::to_string(8 * es) + "-bit word size", at);
    return false;
  }
  if (xmod == int32_t(es) || xmod == -int32_t(es) || n == 1) {
    // Contiguous words: one transaction over the block; a descending run is
    // the same block with the words in reverse order.
    const uint32_t low = xmod < 0 ? addr - (n - 1) * es : addr;
    std::vector<uint8_t> tmp;
    uint8_t* p = buf;
    if (xmod < 0 && n > 1) {
      tmp.resize(size_t(n) * es);
      p = tmp.data();
      if (write) {
        for (uint32_t k = 0; k < n; ++k) std::memcpy(&p[(n - 1 - k) * es], &buf[k * es], es);
      }
    }
    if (!bus_access(c, low, p, n * es, write, at, took, what)) return false;
    if (xmod < 0 && n > 1 && !write) {
      for (uint32_t k = 0; k < n; ++k) std::memcpy(&buf[k * es], &p[(n - 1 - k) * es], es);
    }
    *took = std::max(*took, floor);
    return true;
  }
  // Strided words: one transaction each, back to back.
  sc_time t = at, one;
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t a = addr + uint32_t(int32_t(k) * xmod);
    if (!bus_access(c, a, &buf[k * es], es, write, t, &one, what)) return false;
    t += std::max(one, clocks_.sclks(word_sclk_.get()));
  }
  *took = t - at;
  return true;
}

// ---- peripheral side ---------------------------------------------------------

DmaController::Channel* DmaController::by_pmap(unsigned pmap) {
  for (unsigned n = 0; n < kPeripheralChannels; ++n) {
    if (((ch_[n].pmap->get() >> PMAP_SHIFT) & 0xF) == pmap) return &ch_[n];
  }
  return nullptr;
}

const DmaController::Channel* DmaController::by_pmap(unsigned pmap) const {
  return const_cast<DmaController*>(this)->by_pmap(pmap);
}

bool DmaController::peripheral_ready(unsigned pmap, bool to_memory) const {
  const Channel* c = by_pmap(pmap);
  return c && c->active && bool(c->config->get() & WNR) == to_memory;
}

unsigned DmaController::peripheral_word_size(unsigned pmap) const {
  const Channel* c = by_pmap(pmap);
  return c ? word_size(c->config->get()) : 1;
}

void DmaController::on_work_unit_done(unsigned pmap, std::function<void(const sc_time&)> fn) {
  if (pmap < kPeripheralChannels) ch_[pmap].done_listeners.push_back(std::move(fn));
}

void DmaController::on_enable(unsigned pmap, std::function<void(const sc_time&)> fn) {
  if (pmap < kPeripheralChannels) ch_[pmap].enable_listeners.push_back(std::move(fn));
}

unsigned DmaController::peripheral_write(unsigned pmap, const uint8_t* data, unsigned bytes,
                                         const sc_time& at, sc_time* done) {
  return peripheral_transfer(pmap, const_cast<uint8_t*>(data), bytes, true, at, done);
}

unsigned DmaController::peripheral_read(unsigned pmap, uint8_t* data, unsigned bytes,
                                        const sc_time& at, sc_time* done) {
  return peripheral_transfer(pmap, data, bytes, false, at, done);
}

unsigned DmaController::peripheral_transfer(unsigned pmap, uint8_t* data, unsigned bytes,
                                            bool to_memory, const sc_time& at, sc_time* done) {
  Channel* c = by_pmap(pmap);
  sc_time t = std::max(at, sc_core::sc_time_stamp());
  if (done) *done = t;
  if (!c || !c->active || bool(c->config->get() & WNR) != to_memory) return 0;
  t = std::max(t, c->busy_until);
  const uint32_t burst_words = uint32_t(burst_bytes_.get());
  unsigned moved = 0;
  while (c->active && bytes - moved >= c->esize) {
    const unsigned es = c->esize;
    const uint32_t n = std::min({c->x_left, (bytes - moved) / es, burst_words / es});
    sc_time took;
    // A receive channel writes memory (the peripheral's data moves once the
    // word is in); a transmit channel reads it.
    if (!move(*c, data + moved, n, to_memory, t, &took)) break;
    t += took;
    moved += n * es;
    advance(*c, n, t);
  }
  c->busy_until = t;
  if (done) *done = t;
  return moved;
}

// ---- memory DMA --------------------------------------------------------------

void DmaController::stream_thread(unsigned s) {
  Stream& st = streams_[s];
  Channel& src = *st.src;
  Channel& dst = *st.dst;
  const size_t burst = size_t(burst_bytes_.get());
  const size_t capacity = 2 * burst;
  std::vector<uint8_t> buf(burst);
  sc_time data_ready;
  for (;;) {
    const sc_time now_t = sc_core::sc_time_stamp();
    for (Channel* c : {&src, &dst}) {
      if (!c->start_pending) continue;
      c->start_pending = false;
      sc_time& side = c == &src ? st.read_free : st.write_free;
      sc_time t = std::max(now_t, side);
      start_work_unit(*c, t);
      side = t;
    }
    bool moved = false;
    // Source side: read a burst into the FIFO.
    if (src.active && capacity - st.fifo.size() >= src.esize) {
      const unsigned es = src.esize;
      const uint32_t n = uint32_t(
          std::min<size_t>({size_t(src.x_left), (capacity - st.fifo.size()) / es, burst / es}));
      sc_time t = std::max(now_t, st.read_free), took;
      if (move(src, buf.data(), n, false, t, &took)) {
        st.fifo.insert(st.fifo.end(), buf.begin(), buf.begin() + long(n * es));
        t += took;
        data_ready = t;
        advance(src, n, t);
      }
      st.read_free = t;
      moved = true;
    }
    // Destination side: write what the FIFO holds, once it has arrived.
    if (dst.active && st.fifo.size() >= dst.esize) {
      const unsigned es = dst.esize;
      const uint32_t n =
          uint32_t(std::min<size_t>({size_t(dst.x_left), st.fifo.size() / es, burst / es}));
      sc_time t = std::max({now_t, st.write_free, data_ready}), took;
      std::copy(st.fifo.begin(), st.fifo.begin() + long(n * es), buf.begin());
      st.fifo.erase(st.fifo.begin(), st.fifo.begin() + long(n * es));
      if (move(dst, buf.data(), n, true, t, &took)) {
        t += took;
        advance(dst, n, t);
      }
      st.write_free = t;
      moved = true;
    }
    const bool src_can = src.active && capacity - st.fifo.size() >= src.esize;
    const bool dst_can = dst.active && st.fifo.size() >= dst.esize;
    if (!moved || (!src_can && !dst_can)) {
      wait(st.kick);
      continue;
    }
    // Sleep until the side that goes next is free: one scheduled step per
    // burst, never per word.
    sc_time next = sc_core::sc_max_time();
    if (src_can) next = std::min(next, st.read_free);
    if (dst_can) next = std::min(next, std::max(st.write_free, data_ready));
    if (next > now_t) wait(next - now_t, st.kick);
  }
}

}  // namespace orgsim::models
