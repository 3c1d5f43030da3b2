// The two-wire bus between the TWI controller and the devices on it. A
// device attaches by its 7-bit address and sees the bus as the protocol
// does: a (repeated) START with the R/W bit, bytes written by the master
// (the device answers each with ACK or NAK), bytes the master reads, STOP.
// Bit-level timing belongs to the master (models/twi/twi.cc); devices react
// at the end of each byte.
#pragma once

#include <cstdint>
#include <map>

namespace orgsim::models {

class TwiDevice {
 public:
  virtual ~TwiDevice() = default;
  // A START or repeated START addressed to this device; read is the R/W
  // bit. Returns the address ACK.
  virtual bool twi_start(bool read) = 0;
  // A byte from the master; returns the ACK.
  virtual bool twi_write(uint8_t byte) = 0;
  // The next byte the master reads.
  virtual uint8_t twi_read() = 0;
  virtual void twi_stop() = 0;
};

class TwiBus {
 public:
  // Returns false when the address is taken (the first device keeps it).
  bool attach(uint8_t address7, TwiDevice* device) {
    return devices_.emplace(uint8_t(address7 & 0x7F), device).second;
  }
  void detach(uint8_t address7) { devices_.erase(uint8_t(address7 & 0x7F)); }
  // The device answering to address7, or nullptr (no one acknowledges).
  TwiDevice* find(uint8_t address7) const {
    auto it = devices_.find(uint8_t(address7 & 0x7F));
    return it == devices_.end() ? nullptr : it->second;
  }

 private:
  std::map<uint8_t, TwiDevice*> devices_;
};

}  // namespace orgsim::models
