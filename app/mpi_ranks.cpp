#include "app/mpi_ranks.hpp"

// the C API only: Open MPI's deprecated C++ bindings would need libmpi_cxx
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace crater::ranks {

namespace {

bool g_active = false;  // MPI_Init_thread was called (and MPI_Finalize not yet)
int g_rank = 0, g_size = 1;

// Launchers say so in the environment: Open MPI's mpirun, PMIx (srun --mpi=pmix, prterun),
// PMI-1/2 (MPICH's hydra, srun --mpi=pmi2).
bool started_by_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (const char* s = std::getenv(v); s && *s) return true;
  return false;
}

// Until `request` completes, testing it with sleeps that grow from 50 us to 20 ms: a reply
// to a request comes within a millisecond, a bed on another rank can take minutes, and
// neither may keep this rank's core busy (Open MPI's blocking calls poll).
void wait_quietly(MPI_Request* request) {
  auto pause = std::chrono::microseconds(50);
  for (;;) {
    int done = 0;
    MPI_Test(request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(pause);
    pause = std::min<std::chrono::microseconds>(pause * 2, std::chrono::milliseconds(20));
  }
}

constexpr int kTagRequest = 1, kTagTask = 2, kTagDone = 3;

}  // namespace

struct TaskQueue::Channel {
  MPI_Comm comm = MPI_COMM_NULL;
};

void start(int* argc, char*** argv) {
  if (!started_by_launcher()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided);
  g_active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  if (provided < MPI_THREAD_SERIALIZED)
    throw std::runtime_error("this MPI library gives thread support level " + std::to_string(provided) +
                             "; crater's sweeps need MPI_THREAD_SERIALIZED (a worker thread asks rank 0 for the next run)");
}

void finish() {
  if (!g_active) return;
  g_active = false;
  MPI_Finalize();
}

void abort_all(int status) {
  if (g_active && g_size > 1) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

int rank() { return g_rank; }
int size() { return g_size; }

int broadcast(int value) {
  if (g_size == 1) return value;
  MPI_Request r;
  MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
  wait_quietly(&r);
  return value;
}

std::vector<std::string> gather(const std::string& mine) {
  if (g_size == 1) return {mine};
  int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(g_size));
  MPI_Request r;
  MPI_Igather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
  wait_quietly(&r);
  std::vector<int> offsets(static_cast<std::size_t>(g_size), 0);
  for (int k = 1; k < g_size; ++k) offsets[k] = offsets[k - 1] + lengths[k - 1];
  std::string all(g_rank == 0 ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0, '\0');
  MPI_Igatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD, &r);
  wait_quietly(&r);
  std::vector<std::string> out;
  if (g_rank == 0)
    for (int k = 0; k < g_size; ++k) out.push_back(all.substr(static_cast<std::size_t>(offsets[k]), static_cast<std::size_t>(lengths[k])));
  return out;
}

TaskQueue::TaskQueue(long n, OutcomeHandler on_outcome) : n_(n), on_outcome_(std::move(on_outcome)), channel_(new Channel) {
  if (g_size == 1) return;
  MPI_Comm_dup(MPI_COMM_WORLD, &channel_->comm);
  if (g_rank == 0) dispatcher_ = std::thread([this] { dispatch(); });
}

TaskQueue::~TaskQueue() {
  // unwinding before finish(): the dispatcher cannot be left running
  if (dispatcher_.joinable()) abort_all(1);
}

long TaskQueue::take() {
  const long t = next_++;
  return t < n_ ? t : -1;
}

long TaskQueue::next(long previous, const std::string& outcome) {
  if (g_size == 1 || g_rank == 0) return take();
  const std::lock_guard<std::mutex> lock(request_mutex_);
  const std::string message = std::to_string(previous) + "\n" + outcome;
  MPI_Request r;
  MPI_Isend(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kTagRequest, channel_->comm, &r);
  wait_quietly(&r);
  long task = -1;
  MPI_Irecv(&task, 1, MPI_LONG, 0, kTagTask, channel_->comm, &r);
  wait_quietly(&r);
  return task;
}

void TaskQueue::dispatch() {
  int ranks_done = 0;
  auto pause = std::chrono::milliseconds(20);
  while (ranks_done < g_size - 1) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, channel_->comm, &flag, &status);
    if (!flag) { std::this_thread::sleep_for(pause); continue; }
    const int from = status.MPI_SOURCE;
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string message(static_cast<std::size_t>(count), '\0');
    MPI_Recv(message.data(), count, MPI_CHAR, from, status.MPI_TAG, channel_->comm, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kTagDone) { ++ranks_done; continue; }
    const std::size_t eol = message.find('\n');
    const long previous = std::strtol(message.substr(0, eol).c_str(), nullptr, 10);
    if (previous >= 0) on_outcome_(previous, from, eol == std::string::npos ? std::string() : message.substr(eol + 1));
    long task = take();
    MPI_Send(&task, 1, MPI_LONG, from, kTagTask, channel_->comm);
  }
}

void TaskQueue::finish() {
  if (g_size == 1) return;
  if (g_rank == 0) dispatcher_.join();
  else {
    const std::lock_guard<std::mutex> lock(request_mutex_);
    MPI_Request r;
    MPI_Isend(nullptr, 0, MPI_CHAR, 0, kTagDone, channel_->comm, &r);
    wait_quietly(&r);
  }
  MPI_Comm_free(&channel_->comm);
}

}  // namespace crater::ranks
