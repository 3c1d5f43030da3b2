// GDB remote serial protocol server for one core (`orgsim run --gdb PORT`),
// for the bfin-elf-gdb that tools/bootstrap builds: registers in
// bfin-tdep.c's order, memory, software breakpoints (Z0, kept by the server:
// nothing is written into the program), write watchpoints (Z2, by value
// after each bundle), single step, continue, Ctrl-C. It listens on
// 127.0.0.1 only. While gdb holds the core the server blocks the core's
// thread, so simulated time stops for the whole simulation.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>

#include "orgsim/models/core/core.h"

namespace orgsim::models {

class Bf537Module;

class GdbServer : public Core::Debugger {
 public:
  // Binds 127.0.0.1:port (0: any free port; port() says which). Throws
  // std::runtime_error when the port cannot be bound.
  GdbServer(Bf537Module& module, uint16_t port);
  ~GdbServer() override;
  uint16_t port() const { return port_; }
  // Waits for gdb to connect and holds the core at its first bundle.
  void wait_for_client();

  void stopped(isa::StopReason why) override;
  bool stepping() const override { return step_ || !breakpoints_.empty() || !watches_.empty(); }
  bool check_after_bundle() override;
  bool interrupt_requested() override;
  void program_ended(isa::StopReason why, int code) override;

  uint64_t packets() const { return packets_; }

 private:
  // One command; returns false when the core should run again.
  bool handle(const std::string& packet);
  bool read_packet(std::string* packet);
  void send(const std::string& payload);
  std::string stop_reply() const;
  std::string read_registers();
  bool write_register(unsigned n, uint32_t v);
  uint32_t register_value(unsigned n);
  bool read_memory(uint32_t addr, uint32_t len, std::string* hex);
  bool write_memory(uint32_t addr, const uint8_t* data, uint32_t len);
  void close_client();

  Bf537Module& module_;
  int listen_fd_ = -1;
  int client_fd_ = -1;
  uint16_t port_ = 0;
  bool step_ = false;
  bool running_ = false;
  int last_signal_ = 5;  // SIGTRAP
  uint32_t watch_hit_ = 0;
  bool watch_hit_valid_ = false;
  std::set<uint32_t> breakpoints_;
  struct Watch {
    uint32_t len;
    std::string value;
  };
  std::map<uint32_t, Watch> watches_;
  uint64_t packets_ = 0;
  std::string pending_;  // bytes read but not yet parsed
};

}  // namespace orgsim::models
