#include "orgsim/models/spi/spi_flash.h"

#include <cstring>
#include <fstream>

#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
enum : uint8_t {
  kWrsr = 0x01,
  kPp = 0x02,
  kRead = 0x03,
  kWrdi = 0x04,
  kRdsr = 0x05,
  kWren = 0x06,
  kFastRead = 0x0B,
  kRdid = 0x9F,
  kRes = 0xAB,
  kDp = 0xB9,
  kBe = 0xC7,
  kSe = 0xD8,
};
// RDID: manufacturer 20h (ST/Numonyx), memory type 20h, capacity 16h.
constexpr uint8_t kId[3] = {0x20, 0x20, 0x16};
constexpr uint8_t kResSignature = 0x15;
constexpr uint8_t kStatusWritable = 0x9C;  // SRWD, BP2-BP0
}  // namespace

SpiFlash::SpiFlash(sc_core::sc_module_name name)
    : sc_module(name),
      image_(this, "image", std::string(), "file loaded at offset 0 of the 4 MB serial flash"),
      // M25P32 datasheet (Numonyx rev. 15, 2010), typical values.
      page_program_time_(this, "page_program_time", sc_core::sc_time(640, sc_core::SC_US),
                         "PP cycle time tPP (M25P32 typical 0.64 ms)"),
      sector_erase_time_(this, "sector_erase_time", sc_core::sc_time(600, sc_core::SC_MS),
                         "SE cycle time tSE (M25P32 typical 0.6 s)"),
      bulk_erase_time_(this, "bulk_erase_time", sc_core::sc_time(23, sc_core::SC_SEC),
                       "BE cycle time tBE (M25P32 typical 23 s)"),
      write_status_time_(this, "write_status_time", sc_core::sc_time(1500, sc_core::SC_US),
                         "WRSR cycle time tW (assumption: 1.5 ms)"),
      mem_(kSize, 0xFF) {
  if (!image_.get().empty()) {
    std::ifstream in(image_.get(), std::ios::binary);
    if (!in) throw std::invalid_argument(image_.key() + ": cannot read " + image_.get());
    in.read(reinterpret_cast<char*>(mem_.data()), kSize);
    if (in.gcount() == std::streamsize(kSize) && in.peek() != EOF) {
      throw std::invalid_argument(image_.key() + ": " + image_.get() + " is larger than 4 MB");
    }
  }
}

bool SpiFlash::write(uint32_t offset, const void* bytes, uint32_t len) {
  if (offset > mem_.size() || len > mem_.size() - offset) return false;
  std::memcpy(mem_.data() + offset, bytes, len);
  return true;
}

uint8_t SpiFlash::status(const sc_core::sc_time& t) const {
  // WIP for the cycle's time; WEL stays set until the cycle completes.
  uint8_t s = status_;
  if (wel_clears_at_busy_end_ && t >= busy_until_) s &= uint8_t(~kWel);
  if (t < busy_until_) s |= kWip;
  return s;
}

void SpiFlash::begin_internal(const sc_core::sc_time& at, const sc_core::sc_time& duration) {
  busy_until_ = at + duration;
  wel_clears_at_busy_end_ = true;
}

void SpiFlash::spi_select(bool active, const sc_core::sc_time& at) {
  if (wel_clears_at_busy_end_ && at >= busy_until_) {
    status_ &= uint8_t(~kWel);
    wel_clears_at_busy_end_ = false;
  }
  if (active) {
    selected_ = true;
    cmd_ = 0;
    count_ = 0;
    addr_ = 0;
    ignored_ = false;
    return;
  }
  if (!selected_) return;
  selected_ = false;
  if (ignored_ || count_ == 0) return;
  // The select rises: commands that act at the end of their sequence.
  switch (cmd_) {
    case kWren: status_ |= kWel; break;
    case kWrdi: status_ &= uint8_t(~kWel); break;
    case kDp: deep_power_down_ = true; break;
    case kWrsr:
      if (count_ >= 2) begin_internal(at, write_status_time_.get());
      break;
    case kPp:
      if (count_ >= 5) {
        const uint32_t page = addr_ & ~(kPage - 1);
        for (uint32_t k = 0; k < kPage; ++k) {
          if (page_mask_[k]) mem_[page + k] &= page_buf_[k];
        }
        begin_internal(at, page_program_time_.get());
      }
      break;
    case kSe:
      if (count_ == 4) {
        const uint32_t sector = addr_ & ~(kSector - 1);
        std::memset(mem_.data() + sector, 0xFF, kSector);
        begin_internal(at, sector_erase_time_.get());
      }
      break;
    case kBe:
      std::memset(mem_.data(), 0xFF, mem_.size());
      begin_internal(at, bulk_erase_time_.get());
      break;
    default: break;
  }
}

uint8_t SpiFlash::spi_exchange(uint8_t mosi, const sc_core::sc_time& at) {
  if (!selected_) return 0xFF;
  if (wel_clears_at_busy_end_ && at >= busy_until_) {
    status_ &= uint8_t(~kWel);
    wel_clears_at_busy_end_ = false;
  }
  if (count_ == 0 && cmd_ == 0 && !ignored_) {
    cmd_ = mosi;
    count_ = 1;
    const bool busy = at < busy_until_;
    if (deep_power_down_ && cmd_ != kRes) {
      ignored_ = true;  // only RES wakes the part from deep power-down
    } else if (busy && cmd_ != kRdsr) {
      ignored_ = true;  // a program/erase/write cycle runs: only RDSR is decoded
    } else if ((cmd_ == kPp || cmd_ == kSe || cmd_ == kBe || cmd_ == kWrsr) && !(status_ & kWel)) {
      ignored_ = true;  // write-type commands need WREN first
    }
    if (cmd_ == kPp && !ignored_) {
      page_buf_.assign(kPage, 0xFF);
      page_mask_.assign(kPage, false);
    }
    return 0xFF;
  }
  if (ignored_) return 0xFF;
  const unsigned n = count_++;  // n = 1 is the first byte after the command
  auto address_byte = [&] {
    if (n >= 1 && n <= 3) {
      addr_ = (addr_ << 8 | mosi) & (kSize - 1);
      return true;
    }
    return false;
  };
  switch (cmd_) {
    case kRdsr: return status(at);
    case kRdid: return n <= 3 ? kId[n - 1] : 0x00;
    case kRes:
      deep_power_down_ = false;
      return n >= 4 ? kResSignature : 0xFF;  // three dummy bytes, then the signature
    case kRead:
      if (address_byte()) return 0xFF;
      return mem_[(addr_++) & (kSize - 1)];
    case kFastRead:
      if (address_byte() || n == 4) return 0xFF;  // n == 4: the dummy byte
      return mem_[(addr_++) & (kSize - 1)];
    case kPp:
      if (address_byte()) return 0xFF;
      {
        // Data wraps within the 256-byte page; the last 256 bytes sent count.
        const uint32_t k = (addr_ + (n - 4)) & (kPage - 1);
        page_buf_[k] = mosi;
        page_mask_[k] = true;
      }
      return 0xFF;
    case kSe: address_byte(); return 0xFF;
    case kWrsr:
      if (n == 1) status_ = uint8_t((status_ & ~kStatusWritable) | (mosi & kStatusWritable));
      return 0xFF;
    default: return 0xFF;
  }
}

}  // namespace orgsim::models
