// Timing of core accesses that leave the core: SDRAM and asynchronous memory behind the BF537
// EBIU, and system MMRs on the peripheral bus. Only timing; the data stays in Memory. The model
// keeps the SDRAM row state (one open row per internal bank) and when the EBIU is busy, so
// back-to-back accesses queue and streaming reads get row hits. Every number has a row in
// docs/timing.md ("External memory (SDRAM)").
#pragma once

#include <array>
#include <cstdint>

#include "orgsim/bf537.h"

namespace orgsim::isa {

// SDRAM controller settings, times in SCLK cycles.
struct SdramConfig {
  uint32_t cas_latency = 3;         // EBIU_SDGCTL CL
  uint32_t trcd = 2;                // ACTIVATE -> READ/WRITE
  uint32_t trp = 2;                 // PRECHARGE -> ACTIVATE
  uint32_t tras = 5;                // ACTIVATE -> PRECHARGE
  uint32_t twr = 2;                 // last write data -> PRECHARGE
  uint32_t size_bytes = 64u << 20;  // EBIU_SDBCTL EBSZ
  uint32_t column_bits = 10;        // EBIU_SDBCTL EBCAW
  uint32_t bus_bytes = 2;           // BF537: 16-bit SDRAM data bus
  // Auto-refresh: every refresh_period_sclk (EBIU_SDRRC RDIV + tRAS + tRP) all banks are
  // precharged and the controller is busy refresh_busy_sclk. 0 turns refresh off.
  uint32_t refresh_period_sclk = 0x306 + 5 + 2;
  uint32_t refresh_busy_sclk = 2 + 5 + 2;  // tRP + tRAS + tRP
  bool operator==(const SdramConfig&) const = default;
};

// One asynchronous bank (EBIU_AMBCTLx half-word), SCLK cycles.
struct AsyncBankConfig {
  uint32_t setup = 3;         // ST
  uint32_t read_access = 11;  // RAT
  uint32_t write_access = 7;  // WAT
  uint32_t hold = 2;          // HT
  uint32_t transition = 4;    // TT: after a read, before a write or an access to another bank
  bool operator==(const AsyncBankConfig&) const = default;
};

struct ExtMemoryConfig {
  uint32_t cclk_per_sclk = 4;  // 500 MHz core, 125 MHz system clock (BF537-STAMP)
  SdramConfig sdram{};
  // Banks 0-2: EBIU_AMBCTL 0x7BB0; bank 3: 0xFFC2 (ST 4, RAT 15, WAT 15, HT 3, TT 4).
  std::array<AsyncBankConfig, 4> async{{{}, {}, {}, {4, 15, 15, 3, 4}}};
  uint32_t async_bus_bytes = 2;
  // Core <-> EBIU path: SCLK cycles from the core's request to the first SDRAM/async command,
  // and from the last read data beat back to the core.
  uint32_t path_in_sclk = 2;
  uint32_t path_out_sclk = 1;
  uint32_t system_mmr_sclk = 4;  // one core access to a system MMR (peripheral bus)
  bool operator==(const ExtMemoryConfig&) const = default;
};

// Field decoders. Reserved encodings are clamped to the nearest legal value.
void decode_sdgctl(uint32_t sdgctl, SdramConfig& c);  // CL, tRAS, tRP, tRCD, tWR
void decode_sdbctl(uint32_t sdbctl, SdramConfig& c);  // EBSZ, EBCAW
void decode_sdrrc(uint32_t sdrrc, SdramConfig& c);    // refresh period (RDIV 0: refresh off)
AsyncBankConfig decode_ambctl_bank(uint16_t half);
// A full configuration from the EBIU registers.
ExtMemoryConfig ext_memory_config_from_mmrs(uint32_t cclk_per_sclk, uint32_t sdgctl,
                                            uint32_t sdbctl, uint32_t sdrrc, uint32_t ambctl0,
                                            uint32_t ambctl1);
// The BF537-STAMP settings (U-Boot include/configs/bf537-stamp.h): CCLK/SCLK = 4,
// SDGCTL 0x0091114D, SDBCTL EBE|EBSZ_64|EBCAW_10, SDRRC 0x306, AMBCTL0 0x7BB07BB0,
// AMBCTL1 0xFFC27BB0. Equal to a default-constructed ExtMemoryConfig.
ExtMemoryConfig bf537_stamp_ext_memory_config();

enum class RowState : uint8_t { Hit, Closed, Conflict };

struct SdramAddress {
  unsigned bank = 0;
  uint32_t row = 0;
  uint32_t column = 0;
};

struct LineFillTiming {
  uint32_t critical_cycles = 0;  // until the 64-bit chunk holding the requested word is in
  uint32_t total_cycles = 0;     // until the whole line is in
};

struct ExtMemoryStats {
  uint64_t sdram_accesses = 0;  // core accesses, line fills and line write-backs
  uint64_t row_hits = 0;
  uint64_t row_closed = 0;     // the bank had no open row: ACTIVATE only
  uint64_t row_conflicts = 0;  // another row was open: PRECHARGE + ACTIVATE
  uint64_t refreshes = 0;
  uint64_t async_accesses = 0;
  uint64_t mmr_accesses = 0;
};

// Address map (BF537, orgsim/bf537.h): SDRAM from 0 (EBSZ bytes), async banks 0-3 at
// 0x20000000 + n MB, system MMRs 0xFFC00000-0xFFDFFFFF.
class ExtMemoryModel {
 public:
  static constexpr uint32_t kAsyncBase = BF537_ASYNC_BASE;
  static constexpr uint32_t kAsyncBankBytes = BF537_ASYNC_BANK_SIZE;
  static constexpr uint32_t kSysMmrBase = BF537_SYSMMR_BASE;
  static constexpr uint32_t kSysMmrEnd = BF537_SYSMMR_END;
  static constexpr uint32_t kLineBytes = 32;

  ExtMemoryModel() { configure(ExtMemoryConfig{}); }
  explicit ExtMemoryModel(const ExtMemoryConfig& c) { configure(c); }
  // Sets the parameters, closes every row and idles the bus. Throws std::invalid_argument
  // unless sdram.size_bytes is a power of two of at least 1 MB and the bus widths are 1, 2 or 4.
  void configure(const ExtMemoryConfig& c);
  const ExtMemoryConfig& config() const { return cfg_; }

  // Core-clock latency of one uncached core access issued at now_cclk, from the request to the
  // data at the core (read) or to the data written in memory (write: a store may be posted; the
  // caller decides whether the core waits). SDRAM, async memory or a system MMR by address;
  // any other address (L1, core MMRs) costs 0.
  uint32_t access_cycles(uint32_t addr, unsigned bytes, bool write, uint64_t now_cclk);
  // A 32-byte line fill from SDRAM or async memory; total_cycles of line_fill().
  uint32_t line_fill_cycles(uint32_t line_addr, uint64_t now_cclk) {
    return line_fill(line_addr, now_cclk).total_cycles;
  }
  // The same with the critical-word timing: addr is the word the core asked for; the burst
  // starts there and wraps inside the line.
  LineFillTiming line_fill(uint32_t addr, uint64_t now_cclk);
  // Writing a dirty 32-byte line back.
  uint32_t line_writeback_cycles(uint32_t line_addr, uint64_t now_cclk);
  uint32_t system_mmr_cycles() const { return cfg_.system_mmr_sclk * cfg_.cclk_per_sclk; }

  bool is_sdram(uint32_t addr) const { return addr < cfg_.sdram.size_bytes; }
  bool is_async(uint32_t addr) const {
    return addr >= kAsyncBase && addr < kAsyncBase + 4 * kAsyncBankBytes;
  }
  bool is_system_mmr(uint32_t addr) const { return addr >= kSysMmrBase && addr < kSysMmrEnd; }
  SdramAddress decode(uint32_t addr) const;
  // What an SDRAM access to addr would find now (ignoring a refresh that may be due).
  RowState row_state(uint32_t addr) const;
  // When the EBIU is free again, in core cycles.
  uint64_t busy_until_cclk() const { return bus_free_ * cfg_.cclk_per_sclk; }

  const ExtMemoryStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }

 private:
  struct Bank {
    bool open = false;
    uint32_t row = 0;
    uint64_t activated = 0;   // SCLK of the last ACTIVATE
    uint64_t write_done = 0;  // SCLK after the last write data beat
  };
  // Common front end: SCLK at which the controller can start an access arriving at now_cclk.
  uint64_t start_sclk(uint64_t now_cclk) const;
  // Opens the row of addr no earlier than t; returns the SCLK at which READ/WRITE can issue.
  uint64_t open_row(uint32_t addr, uint64_t t);
  uint64_t apply_refresh(uint64_t t);
  uint32_t to_cclk_latency(uint64_t done_sclk, uint64_t now_cclk) const;
  uint32_t async_cycles(uint32_t addr, unsigned bytes, bool write, uint64_t now_cclk);

  ExtMemoryConfig cfg_{};
  unsigned bank_shift_ = 24;
  unsigned row_bits_ = 13;
  std::array<Bank, 4> banks_{};
  uint64_t bus_free_ = 0;  // SCLK
  uint64_t refresh_epoch_ = 0;
  bool last_async_read_ = false;
  int last_async_bank_ = -1;
  ExtMemoryStats stats_{};
};

}  // namespace orgsim::isa
