// Frames between ranks over Open MPI (docs/scale.md): at every window
// boundary each rank sends every other rank the frames for its ports and
// its stop flags (MPI_Alltoall of [bytes, flags] pairs), then the frames
// themselves (MPI_Alltoallv) when any rank has some.
#include "orgsim/testbench/mpi_exchange.h"

#include <mpi.h>

#include <cstring>
#include <stdexcept>

namespace orgsim::testbench {

namespace {

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw std::runtime_error(std::string("MPI ") + what +
                           " failed: " + std::string(text, size_t(len)) + " (a rank has gone)");
}

template <typename T>
void put(std::vector<char>& b, const T& v) {
  const char* p = reinterpret_cast<const char*>(&v);
  b.insert(b.end(), p, p + sizeof v);
}
void put_bytes(std::vector<char>& b, const void* p, size_t n) {
  put(b, uint32_t(n));
  b.insert(b.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
}

class Reader {
 public:
  Reader(const char* p, size_t n) : p_(p), end_(p + n) {}
  bool done() const { return p_ >= end_; }
  template <typename T>
  T get() {
    T v;
    need(sizeof v);
    std::memcpy(&v, p_, sizeof v);
    p_ += sizeof v;
    return v;
  }
  std::string bytes() {
    const uint32_t n = get<uint32_t>();
    need(n);
    std::string s(p_, n);
    p_ += n;
    return s;
  }

 private:
  void need(size_t n) {
    if (size_t(end_ - p_) < n) throw std::runtime_error("MPI exchange: a truncated message");
  }
  const char* p_;
  const char* end_;
};

}  // namespace

bool MpiExchange::launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

MpiExchange::MpiExchange(int* argc, char*** argv) {
  int provided = 0;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_SINGLE, &provided), "initialisation");
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiExchange::~MpiExchange() { MPI_Finalize(); }

std::vector<Exchange::Frame> MpiExchange::exchange(const std::vector<Frame>& out, uint32_t* flags) {
  const size_t n = static_cast<size_t>(size_);
  std::vector<std::vector<char>> bufs(n);
  for (const Frame& f : out) {
    std::vector<char>& b = bufs.at(size_t(f.rank));
    put_bytes(b, f.port.data(), f.port.size());
    put_bytes(b, f.frame.bytes.data(), f.frame.bytes.size());
    put(b, uint64_t(f.frame.start.value()));
    put(b, uint64_t(f.frame.serialization.value()));
    put(b, uint8_t(f.frame.fcs_error));
    put_bytes(b, f.frame.origin.data(), f.frame.origin.size());
    put(b, f.frame.seq);
  }
  std::vector<int> info(2 * n), got(2 * n);
  for (int r = 0; r < size_; ++r) {
    info[size_t(2 * r)] = int(bufs[size_t(r)].size());
    info[size_t(2 * r + 1)] = int(*flags);
  }
  check(MPI_Alltoall(info.data(), 2, MPI_INT, got.data(), 2, MPI_INT, MPI_COMM_WORLD),
        "exchange of counts");
  uint32_t all = 0;
  bool any_frames = false;
  for (int r = 0; r < size_; ++r) {
    all |= uint32_t(got[size_t(2 * r + 1)]);
    if (got[size_t(2 * r)] > 0 || info[size_t(2 * r)] > 0) any_frames = true;
  }
  *flags = all;
  std::vector<Frame> in;
  if (!any_frames) return in;
  std::vector<int> send_counts(n), send_displs(n), recv_counts(n), recv_displs(n);
  std::vector<char> send, recv;
  int so = 0, ro = 0;
  for (int r = 0; r < size_; ++r) {
    send_counts[size_t(r)] = info[size_t(2 * r)];
    send_displs[size_t(r)] = so;
    so += send_counts[size_t(r)];
    send.insert(send.end(), bufs[size_t(r)].begin(), bufs[size_t(r)].end());
    recv_counts[size_t(r)] = got[size_t(2 * r)];
    recv_displs[size_t(r)] = ro;
    ro += recv_counts[size_t(r)];
  }
  recv.resize(size_t(ro));
  send.push_back(0);  // never a null buffer
  recv.push_back(0);
  check(MPI_Alltoallv(send.data(), send_counts.data(), send_displs.data(), MPI_BYTE, recv.data(),
                      recv_counts.data(), recv_displs.data(), MPI_BYTE, MPI_COMM_WORLD),
        "exchange of frames");
  for (int r = 0; r < size_; ++r) {
    Reader rd(recv.data() + recv_displs[size_t(r)], size_t(recv_counts[size_t(r)]));
    while (!rd.done()) {
      Frame f;
      f.rank = r;
      f.port = rd.bytes();
      const std::string bytes = rd.bytes();
      f.frame.bytes.assign(bytes.begin(), bytes.end());
      f.frame.start = sc_core::sc_time::from_value(rd.get<uint64_t>());
      f.frame.serialization = sc_core::sc_time::from_value(rd.get<uint64_t>());
      f.frame.fcs_error = rd.get<uint8_t>() != 0;
      f.frame.origin = rd.bytes();
      f.frame.seq = rd.get<uint64_t>();
      in.push_back(std::move(f));
    }
  }
  return in;
}

void MpiExchange::barrier() { check(MPI_Barrier(MPI_COMM_WORLD), "barrier"); }

bool MpiExchange::all_ok(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  check(MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "agreement");
  return all == 1;
}

int MpiExchange::broadcast_status(int status) {
  check(MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD), "broadcast");
  return status;
}

double MpiExchange::max_over_ranks(double v) {
  double all = v;
  check(MPI_Allreduce(&v, &all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "reduction");
  return all;
}

}  // namespace orgsim::testbench
