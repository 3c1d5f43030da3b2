// A pcapng capture of Ethernet links (the pcapng format, IETF
// draft-ietf-opsawg-pcapng): one Interface Description Block per link
// (if_name = the link's name, LINKTYPE_ETHERNET, if_tsresol = 9: ns,
// if_fcslen = 4: frames carry their FCS), one Enhanced Packet Block per frame
// that arrived, stamped with the simulated time its last bit reached the
// receiving end, epb_flags outbound for a->b and inbound for b->a (as seen
// from the link's first port) and the CRC-error bit for corrupted frames.
// Frames lost on a link (dropped, lost while down) are not captured - the tap
// sits at the receiver - but counted.
//
// Frames are buffered and written in (time, link name, direction, origin,
// seq) order, so the file depends only on the simulation, never on the order
// in which links reported. The file is a valid pcapng after every flush.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <systemc>
#include <tuple>
#include <vector>

#include "orgsim/models/ethernet/ethernet_link.h"

namespace orgsim::models {

class PcapngWriter {
 public:
  // Creates (truncates) the file and writes the section header; throws
  // std::runtime_error naming the path and the reason when it cannot.
  explicit PcapngWriter(const std::string& path);
  ~PcapngWriter();  // flush(); errors are logged, not thrown
  PcapngWriter(const PcapngWriter&) = delete;
  PcapngWriter& operator=(const PcapngWriter&) = delete;

  // An interface for the link and a tap on it. Returns the interface id.
  uint32_t attach(EthernetLink& link);
  // The tap call (attach() installs it); public for other frame sources.
  void record(uint32_t interface, const LinkTap& tap);
  // A frame that arrived, captured elsewhere (a distributed run's part
  // files): the same as record() of an arrived frame.
  void record_arrived(uint32_t interface, const sc_core::sc_time& time, LinkDirection direction,
                      const std::string& origin, uint64_t seq, bool crc_error,
                      const std::vector<uint8_t>& bytes);
  // Counts a frame lost on a link (not captured) that was reported elsewhere.
  void count_not_captured(uint64_t n) { not_captured_ += n; }

  // Writes the buffered frames captured before `complete_before` (those at
  // or after it may still be joined by frames of the same time) and
  // flushes the file. Throws std::runtime_error on a write error.
  void flush(const sc_core::sc_time& complete_before);
  // Writes every buffered frame (end of run, SIGINT).
  void flush();

  const std::string& path() const { return path_; }
  uint64_t frames_written() const { return written_; }
  uint64_t frames_buffered() const { return pending_.size(); }
  uint64_t frames_not_captured() const { return not_captured_; }  // lost on the links

 private:
  struct Interface {
    std::string link;
  };
  struct Packet {
    sc_core::sc_time time;
    uint32_t interface;
    LinkDirection direction;
    std::string origin;
    uint64_t seq;
    bool crc_error;
    std::vector<uint8_t> bytes;
  };
  void write_packet(const Packet& p);
  void write_out();

  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<Interface> interfaces_;
  std::vector<Packet> pending_;
  std::vector<uint8_t> out_;  // blocks not yet written to the file
  uint64_t written_ = 0, not_captured_ = 0;
};

}  // namespace orgsim::models
