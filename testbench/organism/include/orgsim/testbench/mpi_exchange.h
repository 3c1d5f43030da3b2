// The Exchange of a distributed run over Open MPI (docs/scale.md).
#pragma once

#include "orgsim/testbench/organism.h"

namespace orgsim::testbench {

class MpiExchange : public Exchange {
 public:
  // MPI_Init; errors return instead of aborting, so a lost rank becomes an
  // exception naming the operation.
  MpiExchange(int* argc, char*** argv);
  ~MpiExchange() override;  // MPI_Finalize
  // This process was started by mpirun (its environment says so).
  static bool launched_by_mpirun();

  int rank() const { return rank_; }
  int size() const { return size_; }
  std::vector<Frame> exchange(const std::vector<Frame>& out, uint32_t* flags) override;
  void barrier() override;
  // True when every rank passes true.
  bool all_ok(bool ok);
  int broadcast_status(int status);  // rank 0's, to all
  double max_over_ranks(double v);

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace orgsim::testbench
