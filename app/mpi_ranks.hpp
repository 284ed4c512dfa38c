#pragma once
// The MPI ranks a crater process runs among. crater joins MPI only when a launcher started
// it (mpirun, mpiexec, srun: their environment says so), so a plain `crater ...` has no MPI
// start-up at all. `crater run` shares one impact among the ranks (the domain
// decomposition, sim/decomposed_engine.hpp); the commands made of independent runs spread
// them over the ranks: `crater sweep` its speeds, `crater prepare --seeds` its beds
// (docs/parallel.md).
//
// Every wait on other ranks sleeps between tests of a non-blocking call instead of spinning:
// a rank waiting for a bed or a run on another rank leaves its core to the computing ones.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace crater::ranks {

// In main, before anything else: joins MPI if a launcher started the process. Throws
// std::runtime_error if MPI cannot give the thread support the sweeps use.
void start(int* argc, char*** argv);
// At exit: leaves MPI (a no-op without it).
void finish();
// Stops every rank with `status` after `message` was printed (MPI_Abort; exit without MPI).
[[noreturn]] void abort_all(int status);

int rank();
int size();
inline bool root() { return rank() == 0; }

// Rank 0's value on every rank.
int broadcast(int value);
// The texts of every rank, in rank order, on rank 0 (empty elsewhere).
std::vector<std::string> gather(const std::string& mine);

// Tasks 0..n-1 handed to the worker threads of every rank, each task once, first come first
// served (a slow run does not hold up the runs queued behind it on its rank). Rank 0 keeps the
// count and answers the other ranks from a thread that polls every 20 ms; each request of a
// worker of another rank carries the outcome of its previous task (text its caller defines),
// given to `on_outcome` on rank 0 as it arrives, so rank 0 can log every run when it ends.
// One rank: a counter and nothing else.
class TaskQueue {
 public:
  using OutcomeHandler = std::function<void(long task, int rank, const std::string& outcome)>;
  // Collective: every rank constructs it with the same n.
  TaskQueue(long n, OutcomeHandler on_outcome);
  ~TaskQueue();
  TaskQueue(const TaskQueue&) = delete;
  TaskQueue& operator=(const TaskQueue&) = delete;

  // The next task for a worker of this rank, or -1 when none is left. `previous` (-1 for
  // none) and `outcome`: the worker's last task and its outcome. Rank 0's own workers
  // report theirs themselves (`outcome` ignored there). Thread-safe.
  long next(long previous, const std::string& outcome);
  // Collective, after this rank's workers are joined: returns on rank 0 once every rank's
  // workers are done and their outcomes handled.
  void finish();

 private:
  struct Channel;  // the queue's own communicator (mpi.h stays out of this header)
  void dispatch();
  long take();  // the next task of the count, or -1
  long n_;
  OutcomeHandler on_outcome_;
  std::atomic<long> next_{0};
  std::mutex request_mutex_;  // one request to rank 0 at a time from this rank
  std::unique_ptr<Channel> channel_;
  std::thread dispatcher_;
};

}  // namespace crater::ranks
