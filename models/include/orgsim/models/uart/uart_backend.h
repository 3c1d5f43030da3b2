// Where a UART's serial line goes on the host: stdout, a file, a
// pseudo-terminal, a TCP port on 127.0.0.1 (as the SRV-1's WiFi bridge
// presents UART0: `nc 127.0.0.1 PORT` talks to the firmware) or nowhere.
// The UART model calls write() when a character has left its shift register
// and read() only from its polling method at simulated-time boundaries, so
// host input enters the simulation at deterministic simulated times; no host
// thread ever touches model state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace orgsim::models {

class UartBackend {
 public:
  virtual ~UartBackend() = default;
  // One character the firmware transmitted. Never blocks the simulation: a
  // host side that does not keep up loses characters, as a line would.
  virtual void write(uint8_t byte) = 0;
  // Characters the host has sent since the last call (non-blocking).
  virtual size_t read(uint8_t* buffer, size_t max) {
    (void)buffer;
    (void)max;
    return 0;
  }
  // Has host input that the UART must poll.
  virtual bool interactive() const { return false; }
  // "stdout", "file out.txt", "pty /dev/pts/3", "tcp 127.0.0.1:10001"...
  virtual std::string describe() const = 0;
};

// Parses a backend specification: stdout, none, file:PATH, pty, tcp:PORT.
// Throws std::invalid_argument naming the accepted forms, or
// std::runtime_error when the host resource cannot be opened.
std::unique_ptr<UartBackend> make_uart_backend(const std::string& spec);

}  // namespace orgsim::models
