#pragma once
// Every rank's values, concatenated in rank order, on every rank (MPI_Allgatherv of the
// values' bytes: the ranks of one run share one machine type), or on rank 0 alone. The count
// buffers are kept between calls, so a gather in every step allocates nothing once the sizes
// have settled.
#include <mpi.h>

#include <cstddef>
#include <vector>

namespace crater {

class AllGather {
 public:
  explicit AllGather(MPI_Comm comm) : comm_(comm) {
    int ranks = 1;
    MPI_Comm_size(comm_, &ranks);
    count_.resize(static_cast<std::size_t>(ranks));
    at_.resize(static_cast<std::size_t>(ranks) + 1);
  }

  template <class T>
  void operator()(const std::vector<T>& mine, std::vector<T>& all) {
    const int bytes = static_cast<int>(mine.size() * sizeof(T));
    MPI_Allgather(&bytes, 1, MPI_INT, count_.data(), 1, MPI_INT, comm_);
    at_[0] = 0;
    for (std::size_t r = 0; r < count_.size(); ++r) at_[r + 1] = at_[r] + count_[r];
    all.resize(static_cast<std::size_t>(at_.back()) / sizeof(T));
    MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, all.data(), count_.data(), at_.data(), MPI_BYTE, comm_);
  }

  // Every rank's values, concatenated in rank order, on rank 0 alone (`all` empty elsewhere).
  template <class T>
  void at_root(const std::vector<T>& mine, std::vector<T>& all) {
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    const int bytes = static_cast<int>(mine.size() * sizeof(T));
    MPI_Gather(&bytes, 1, MPI_INT, count_.data(), 1, MPI_INT, 0, comm_);
    at_[0] = 0;
    if (rank == 0)
      for (std::size_t r = 0; r < count_.size(); ++r) at_[r + 1] = at_[r] + count_[r];
    all.resize(rank == 0 ? static_cast<std::size_t>(at_.back()) / sizeof(T) : 0);
    MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), count_.data(), at_.data(), MPI_BYTE, 0, comm_);
  }

 private:
  MPI_Comm comm_;
  std::vector<int> count_, at_;
};

}  // namespace crater
