#include "orgsim/models/gdb/gdb_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "orgsim/models/common/log.h"
#include "orgsim/models/module/bf537_module.h"

namespace orgsim::models {

namespace {

// Register numbers of gdb/bfin-tdep.h (the 'g' packet's order).
enum : unsigned {
  kR0 = 0,
  kP0 = 8,
  kSp = 14,
  kFp = 15,
  kI0 = 16,
  kM0 = 20,
  kB0 = 24,
  kL0 = 28,
  kA0x = 32,
  kA0w,
  kA1x,
  kA1w,
  kAstat,
  kRets,
  kLc0,
  kLt0,
  kLb0,
  kLc1,
  kLt1,
  kLb1,
  kCycles,
  kCycles2,
  kUsp,
  kSeqstat,
  kSyscfg,
  kReti,
  kRetx,
  kRetn,
  kRete,
  kPc,
  kRegisterCount
};

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string hex_bytes(const uint8_t* p, size_t n) {
  static const char* const kHex = "0123456789abcdef";
  std::string s;
  for (size_t k = 0; k < n; ++k) {
    s += kHex[p[k] >> 4];
    s += kHex[p[k] & 15];
  }
  return s;
}

std::string hex_le32(uint32_t v) {
  uint8_t b[4] = {uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)};
  return hex_bytes(b, 4);
}

bool parse_hex(const std::string& s, size_t* pos, uint64_t* out) {
  uint64_t v = 0;
  size_t start = *pos;
  while (*pos < s.size() && hex_digit(s[*pos]) >= 0) v = v * 16 + uint64_t(hex_digit(s[(*pos)++]));
  *out = v;
  return *pos > start;
}

bool decode_hex(const std::string& s, size_t pos, size_t bytes, std::vector<uint8_t>* out) {
  if (s.size() < pos + 2 * bytes) return false;
  out->resize(bytes);
  for (size_t k = 0; k < bytes; ++k) {
    const int hi = hex_digit(s[pos + 2 * k]), lo = hex_digit(s[pos + 2 * k + 1]);
    if (hi < 0 || lo < 0) return false;
    (*out)[k] = uint8_t(hi * 16 + lo);
  }
  return true;
}

uint32_t le32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

}  // namespace

GdbServer::GdbServer(Bf537Module& module, uint16_t port) : module_(module) {
  listen_fd_ = socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0)
    throw std::runtime_error(std::string("gdb server: socket: ") + strerror(errno));
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      listen(listen_fd_, 1) != 0) {
    const std::string why = strerror(errno);
    close(listen_fd_);
    throw std::runtime_error("gdb server: cannot listen on 127.0.0.1:" + std::to_string(port) +
                             ": " + why);
  }
  socklen_t len = sizeof a;
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  module_.core.set_debugger(this);
}

GdbServer::~GdbServer() {
  module_.core.set_debugger(nullptr);
  close_client();
  if (listen_fd_ >= 0) close(listen_fd_);
}

void GdbServer::close_client() {
  if (client_fd_ >= 0) close(client_fd_);
  client_fd_ = -1;
}

void GdbServer::wait_for_client() {
  client_fd_ = accept(listen_fd_, nullptr, nullptr);
  if (client_fd_ < 0)
    throw std::runtime_error(std::string("gdb server: accept: ") + strerror(errno));
  const int one = 1;
  setsockopt(client_fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  running_ = false;
  module_.core.hold();
}

bool GdbServer::read_packet(std::string* packet) {
  for (;;) {
    // A complete "$...#xx" in the buffer?
    const size_t start = pending_.find('$');
    if (start != std::string::npos) {
      const size_t hash = pending_.find('#', start);
      if (hash != std::string::npos && pending_.size() >= hash + 3) {
        *packet = pending_.substr(start + 1, hash - start - 1);
        uint8_t sum = 0;
        for (char c : *packet) sum = uint8_t(sum + uint8_t(c));
        const int hi = hex_digit(pending_[hash + 1]), lo = hex_digit(pending_[hash + 2]);
        pending_.erase(0, hash + 3);
        if (hi < 0 || lo < 0 || uint8_t(hi * 16 + lo) != sum) {
          // A garbled packet: ask for it again, as the protocol says.
          if (::send(client_fd_, "-", 1, MSG_NOSIGNAL) < 0) return false;
          continue;
        }
        if (::send(client_fd_, "+", 1, MSG_NOSIGNAL) < 0) return false;
        ++packets_;
        return true;
      }
    } else if (pending_.find('\x03') != std::string::npos) {
      pending_.clear();
      packet->assign(1, '\x03');
      return true;
    } else {
      pending_.clear();  // acks and noise between packets
    }
    if (pending_.size() > (1u << 20)) {
      log_warning(&module_.core, "gdb: packet too long, client dropped");
      return false;
    }
    char buf[4096];
    const ssize_t n = recv(client_fd_, buf, sizeof buf, 0);
    if (n <= 0) return false;
    pending_.append(buf, size_t(n));
  }
}

void GdbServer::send(const std::string& payload) {
  uint8_t sum = 0;
  for (char c : payload) sum = uint8_t(sum + uint8_t(c));
  char tail[4];
  std::snprintf(tail, sizeof tail, "#%02x", sum);
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "$" + payload.
  std::string frame;
  frame.reserve(payload.size() + 4);
  frame.push_back('$');
  frame.append(payload);
  frame.append(tail);
  if (client_fd_ >= 0) {
    if (::send(client_fd_, frame.data(), frame.size(), MSG_NOSIGNAL) < 0) close_client();
  }
}

uint32_t GdbServer::register_value(unsigned n) {
  isa::Cpu& cpu = module_.core.cpu();
  const isa::CpuState& s = cpu.state();
  if (n < 16) return s.dpreg[n];
  if (n < 20) return s.i[n - kI0];
  if (n < 24) return s.m[n - kM0];
  if (n < 28) return s.b[n - kB0];
  if (n < 32) return s.l[n - kL0];
  switch (n) {
    case kA0x: return s.ax[0];
    case kA0w: return s.aw[0];
    case kA1x: return s.ax[1];
    case kA1w: return s.aw[1];
    case kAstat: return s.astat.pack() | cpu.astat_reserved;
    case kRets: return s.rets;
    case kLc0: return s.lc[0];
    case kLt0: return s.lt[0];
    case kLb0: return s.lb[0];
    case kLc1: return s.lc[1];
    case kLt1: return s.lt[1];
    case kLb1: return s.lb[1];
    case kCycles: return uint32_t(s.cycles);
    case kCycles2: return uint32_t(s.cycles >> 32);
    case kUsp: return s.usp;
    case kSeqstat: return s.seqstat;
    case kSyscfg: return s.syscfg;
    case kReti: return s.reti;
    case kRetx: return s.retx;
    case kRetn: return s.retn;
    case kRete: return s.rete;
    case kPc: return s.pc;
    default: return 0;
  }
}

bool GdbServer::write_register(unsigned n, uint32_t v) {
  isa::Cpu& cpu = module_.core.cpu();
  isa::CpuState& s = cpu.state();
  if (n < 16) {
    s.dpreg[n] = v;
  } else if (n < 20) {
    s.i[n - kI0] = v;
  } else if (n < 24) {
    s.m[n - kM0] = v;
  } else if (n < 28) {
    s.b[n - kB0] = v;
  } else if (n < 32) {
    s.l[n - kL0] = v;
  } else {
    switch (n) {
      case kA0x: s.ax[0] = uint32_t(int32_t(int8_t(v))); break;
      case kA0w: s.aw[0] = v; break;
      case kA1x: s.ax[1] = uint32_t(int32_t(int8_t(v))); break;
      case kA1w: s.aw[1] = v; break;
      case kAstat: cpu.set_reg(/*ASTAT*/ 4 << 3 | 6, v); break;
      case kRets: s.rets = v; break;
      case kLc0: s.lc[0] = v; break;
      case kLt0: s.lt[0] = v; break;
      case kLb0: s.lb[0] = v; break;
      case kLc1: s.lc[1] = v; break;
      case kLt1: s.lt[1] = v; break;
      case kLb1: s.lb[1] = v; break;
      case kCycles: s.cycles = (s.cycles & ~0xFFFFFFFFull) | v; break;
      case kCycles2: s.cycles = (s.cycles & 0xFFFFFFFFull) | uint64_t(v) << 32; break;
      case kUsp: s.usp = v; break;
      case kSeqstat: break;  // read-only, as for the core
      case kSyscfg: s.syscfg = v; break;
      case kReti: s.reti = v; break;
      case kRetx: s.retx = v; break;
      case kRetn: s.retn = v; break;
      case kRete: s.rete = v; break;
      case kPc: s.pc = v; break;
      default: return false;
    }
  }
  return true;
}

std::string GdbServer::read_registers() {
  std::string out;
  for (unsigned n = 0; n < kRegisterCount; ++n) out += hex_le32(register_value(n));
  return out;
}

bool GdbServer::read_memory(uint32_t addr, uint32_t len, std::string* hex) {
  std::vector<uint8_t> buf(len);
  isa::Cpu& cpu = module_.core.cpu();
  for (uint32_t k = 0; k < len; ++k) {
    const uint32_t a = addr + k;
    if (!module_.debug_read(a, &buf[k], 1)) {
      // Core MMRs answer word reads; anything else unreadable ends the reply.
      uint32_t word = 0;
      if (a >= BF537_COREMMR_BASE && cpu.core_mmr_access(a & ~3u, &word, 4, false)) {
        buf[k] = uint8_t(word >> (8 * (a & 3)));
        continue;
      }
      if (k == 0) return false;
      buf.resize(k);
      break;
    }
  }
  *hex = hex_bytes(buf.data(), buf.size());
  return true;
}

bool GdbServer::write_memory(uint32_t addr, const uint8_t* data, uint32_t len) {
  return module_.debug_write(addr, data, len);
}

std::string GdbServer::stop_reply() const {
  char b[64];
  if (watch_hit_valid_) {
    std::snprintf(b, sizeof b, "T%02xwatch:%x;", last_signal_, watch_hit_);
  } else {
    std::snprintf(b, sizeof b, "S%02x", last_signal_);
  }
  return b;
}

bool GdbServer::check_after_bundle() {
  if (step_) {
    step_ = false;
    last_signal_ = 5;
    return true;
  }
  const uint32_t pc = module_.core.cpu().pc();
  if (breakpoints_.count(pc)) {
    last_signal_ = 5;
    return true;
  }
  for (auto& [addr, w] : watches_) {
    std::string now;
    if (!read_memory(addr, w.len, &now)) continue;
    if (now != w.value) {
      w.value = now;
      watch_hit_ = addr;
      watch_hit_valid_ = true;
      last_signal_ = 5;
      return true;
    }
  }
  return false;
}

bool GdbServer::interrupt_requested() {
  if (client_fd_ < 0) return false;
  pollfd p{client_fd_, POLLIN, 0};
  if (poll(&p, 1, 0) <= 0) return false;
  char buf[256];
  const ssize_t n = recv(client_fd_, buf, sizeof buf, 0);
  if (n <= 0) {
    close_client();
    breakpoints_.clear();
    watches_.clear();
    return false;
  }
  pending_.append(buf, size_t(n));
  if (pending_.find('\x03') != std::string::npos) {
    pending_.clear();
    last_signal_ = 2;  // SIGINT
    return true;
  }
  return false;
}

void GdbServer::program_ended(isa::StopReason why, int code) {
  if (client_fd_ < 0) return;
  char b[16];
  if (why == isa::StopReason::Exited) {
    std::snprintf(b, sizeof b, "W%02x", code & 0xFF);
  } else {
    std::snprintf(b, sizeof b, "X%02x", why == isa::StopReason::Killed ? code & 0x7F : 11);
  }
  send(b);
  // Let gdb read the reply and hang up.
  std::string packet;
  pollfd p{client_fd_, POLLIN, 0};
  for (int k = 0; k < 20 && poll(&p, 1, 50) > 0; ++k) {
    if (!read_packet(&packet)) break;
    if (packet == "k" || packet[0] == 'D') break;
    send("");
  }
  close_client();
}

void GdbServer::stopped(isa::StopReason) {
  if (client_fd_ < 0) return;
  if (running_) send(stop_reply());
  running_ = false;
  std::string packet;
  for (;;) {
    if (!read_packet(&packet)) {
      // gdb went away: the program runs on without it.
      close_client();
      breakpoints_.clear();
      watches_.clear();
      step_ = false;
      log_warning(&module_.core, "gdb disconnected; the program continues");
      return;
    }
    if (!handle(packet)) {
      running_ = true;
      watch_hit_valid_ = false;
      return;
    }
  }
}

bool GdbServer::handle(const std::string& pk) {
  if (pk.empty()) {
    send("");
    return true;
  }
  const char cmd = pk[0];
  size_t pos = 1;
  uint64_t a = 0, b = 0;
  switch (cmd) {
    case '\x03': send(stop_reply()); return true;
    case '?': send(stop_reply()); return true;
    case 'g': send(read_registers()); return true;
    case 'G': {
      std::vector<uint8_t> bytes;
      if (!decode_hex(pk, 1, (pk.size() - 1) / 2, &bytes)) {
        send("E01");
        return true;
      }
      for (unsigned n = 0; n < kRegisterCount && 4 * n + 4 <= bytes.size(); ++n) {
        write_register(n, le32(&bytes[4 * n]));
      }
      send("OK");
      return true;
    }
    case 'p':
      if (!parse_hex(pk, &pos, &a) || a >= kRegisterCount) {
        send(a == kRegisterCount ? "00000000" : "E01");
        return true;
      }
      send(hex_le32(register_value(unsigned(a))));
      return true;
    case 'P': {
      std::vector<uint8_t> bytes;
      if (!parse_hex(pk, &pos, &a) || pos >= pk.size() || pk[pos] != '=' ||
          !decode_hex(pk, pos + 1, 4, &bytes) || !write_register(unsigned(a), le32(bytes.data()))) {
        send("E01");
        return true;
      }
      send("OK");
      return true;
    }
    case 'm': {
      std::string hex;
      if (!parse_hex(pk, &pos, &a) || pos >= pk.size() || pk[pos++] != ',' ||
          !parse_hex(pk, &pos, &b) || b > 0x10000 || !read_memory(uint32_t(a), uint32_t(b), &hex)) {
        send("E01");
        return true;
      }
      send(hex);
      return true;
    }
    case 'M': {
      std::vector<uint8_t> bytes;
      if (!parse_hex(pk, &pos, &a) || pos >= pk.size() || pk[pos++] != ',' ||
          !parse_hex(pk, &pos, &b) || pos >= pk.size() || pk[pos++] != ':' ||
          !decode_hex(pk, pos, size_t(b), &bytes) ||
          !write_memory(uint32_t(a), bytes.data(), uint32_t(b))) {
        send("E01");
        return true;
      }
      send("OK");
      return true;
    }
    case 'X': {
      if (!parse_hex(pk, &pos, &a) || pos >= pk.size() || pk[pos++] != ',' ||
          !parse_hex(pk, &pos, &b) || pos >= pk.size() || pk[pos++] != ':') {
        send("E01");
        return true;
      }
      std::vector<uint8_t> bytes;
      for (; pos < pk.size(); ++pos) {
        uint8_t c = uint8_t(pk[pos]);
        if (c == 0x7D && pos + 1 < pk.size()) c = uint8_t(pk[++pos]) ^ 0x20;
        bytes.push_back(c);
      }
      if (bytes.size() != b || (b && !write_memory(uint32_t(a), bytes.data(), uint32_t(b)))) {
        send("E01");
        return true;
      }
      send("OK");
      return true;
    }
    case 'c':
    case 's':
      if (parse_hex(pk, &pos, &a)) module_.core.cpu().state().pc = uint32_t(a);
      step_ = cmd == 's';
      return false;
    case 'Z':
    case 'z': {
      const char type = pk.size() > 1 ? pk[1] : '?';
      pos = 2;
      if (pk.size() < 3 || pk[pos++] != ',' || !parse_hex(pk, &pos, &a) || pos >= pk.size() ||
          pk[pos++] != ',' || !parse_hex(pk, &pos, &b)) {
        send("E01");
        return true;
      }
      if (type == '0' || type == '1') {
        if (cmd == 'Z') {
          breakpoints_.insert(uint32_t(a));
        } else {
          breakpoints_.erase(uint32_t(a));
        }
        send("OK");
      } else if (type == '2') {
        if (cmd == 'Z') {
          std::string value;
          if (b == 0 || b > 64 || !read_memory(uint32_t(a), uint32_t(b), &value)) {
            send("E01");
            return true;
          }
          watches_[uint32_t(a)] = {uint32_t(b), value};
        } else {
          watches_.erase(uint32_t(a));
        }
        send("OK");
      } else {
        send("");  // read and access watchpoints: not supported
      }
      return true;
    }
    case 'k':
      module_.core.finish(isa::StopReason::Killed, 9);
      close_client();
      return false;
    case 'D':
      send("OK");
      close_client();
      breakpoints_.clear();
      watches_.clear();
      step_ = false;
      return false;
    case 'H': send("OK"); return true;
    case 'T': send("OK"); return true;
    case 'q':
      if (pk.rfind("qSupported", 0) == 0) {
        send("PacketSize=4000");
      } else if (pk == "qAttached") {
        send("1");
      } else if (pk == "qC") {
        send("QC1");
      } else if (pk == "qfThreadInfo") {
        send("m1");
      } else if (pk == "qsThreadInfo") {
        send("l");
      } else {
        send("");
      }
      return true;
    case 'v':
      if (pk == "vMustReplyEmpty" || pk.rfind("vCont", 0) == 0) {
        send("");
      } else if (pk.rfind("vKill", 0) == 0) {
        send("OK");
        module_.core.finish(isa::StopReason::Killed, 9);
        close_client();
        return false;
      } else {
        send("");
      }
      return true;
    default: send(""); return true;
  }
}

}  // namespace orgsim::models
