#include "orgsim/models/uart/uart_backend.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace orgsim::models {
namespace {

class NoneBackend : public UartBackend {
 public:
  void write(uint8_t) override {}
  std::string describe() const override { return "none"; }
};

class StdoutBackend : public UartBackend {
 public:
  void write(uint8_t byte) override {
    std::fputc(byte, stdout);
    if (byte == '\n') std::fflush(stdout);
  }
  std::string describe() const override { return "stdout"; }
};

class FileBackend : public UartBackend {
 public:
  explicit FileBackend(const std::string& path) : path_(path) {
    f_ = std::fopen(path.c_str(), "wb");
    if (!f_) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  }
  ~FileBackend() override { std::fclose(f_); }
  void write(uint8_t byte) override {
    std::fputc(byte, f_);
    if (byte == '\n') std::fflush(f_);
  }
  std::string describe() const override { return "file " + path_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

size_t read_fd(int fd, uint8_t* buffer, size_t max) {
  const ssize_t n = ::read(fd, buffer, max);
  return n > 0 ? size_t(n) : 0;
}

class PtyBackend : public UartBackend {
 public:
  PtyBackend() {
    int slave = -1;
    char name[256] = {};
    if (openpty(&master_, &slave, name, nullptr, nullptr) != 0) {
      throw std::runtime_error(std::string("openpty failed: ") + std::strerror(errno));
    }
    // Raw line: bytes pass unchanged in both directions.
    termios tio{};
    if (tcgetattr(slave, &tio) == 0) {
      cfmakeraw(&tio);
      tcsetattr(slave, TCSANOW, &tio);
    }
    // Keep the slave open so that the master does not see a hang-up while no
    // program has it open yet.
    slave_ = slave;
    name_ = name;
    set_nonblocking(master_);
  }
  ~PtyBackend() override {
    close(master_);
    close(slave_);
  }
  void write(uint8_t byte) override { (void)!::write(master_, &byte, 1); }
  size_t read(uint8_t* buffer, size_t max) override { return read_fd(master_, buffer, max); }
  bool interactive() const override { return true; }
  std::string describe() const override { return "pty " + name_; }

 private:
  int master_ = -1, slave_ = -1;
  std::string name_;
};

class TcpBackend : public UartBackend {
 public:
  explicit TcpBackend(unsigned port) : port_(port) {
    listen_ = socket(AF_INET, SOCK_STREAM, 0);
    if (listen_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    const int one = 1;
    setsockopt(listen_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(uint16_t(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(listen_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        listen(listen_, 1) != 0) {
      const std::string why = std::strerror(errno);
      close(listen_);
      throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + why);
    }
    set_nonblocking(listen_);
  }
  ~TcpBackend() override {
    if (client_ >= 0) close(client_);
    close(listen_);
  }
  void write(uint8_t byte) override {
    if (client_ < 0) accept_client();
    if (client_ < 0) return;  // nobody connected: the character is lost
    if (send(client_, &byte, 1, MSG_NOSIGNAL | MSG_DONTWAIT) < 0 && errno != EAGAIN) drop();
  }
  size_t read(uint8_t* buffer, size_t max) override {
    if (client_ < 0) accept_client();
    if (client_ < 0) return 0;
    const ssize_t n = recv(client_, buffer, max, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
      drop();
      return 0;
    }
    return n > 0 ? size_t(n) : 0;
  }
  bool interactive() const override { return true; }
  std::string describe() const override { return "tcp 127.0.0.1:" + std::to_string(port_); }

 private:
  void accept_client() {
    const int c = accept(listen_, nullptr, nullptr);
    if (c >= 0) {
      client_ = c;
      set_nonblocking(client_);
    }
  }
  void drop() {
    close(client_);
    client_ = -1;
  }
  unsigned port_;
  int listen_ = -1, client_ = -1;
};

}  // namespace

std::unique_ptr<UartBackend> make_uart_backend(const std::string& spec) {
  if (spec == "none") return std::make_unique<NoneBackend>();
  if (spec == "stdout") return std::make_unique<StdoutBackend>();
  if (spec == "pty") return std::make_unique<PtyBackend>();
  if (spec.rfind("file:", 0) == 0 && spec.size() > 5) {
    return std::make_unique<FileBackend>(spec.substr(5));
  }
  if (spec.rfind("tcp:", 0) == 0) {
    const std::string p = spec.substr(4);
    char* end = nullptr;
    const unsigned long port = std::strtoul(p.c_str(), &end, 10);
    if (!p.empty() && end && *end == 0 && port > 0 && port < 65536) {
      return std::make_unique<TcpBackend>(unsigned(port));
    }
  }
  throw std::invalid_argument("'" + spec +
                              "' is not a UART backend (stdout, none, file:PATH, pty, tcp:PORT)");
}

}  // namespace orgsim::models
