#include "sim/fork_guard.hpp"

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace crater::fork_guard {

namespace {
struct Guard {
  std::mutex mutex;
  std::condition_variable changed;
  int busy = 0;                     // Busy scopes open, over all threads
  std::atomic<bool> forking{false};  // a Forking holds the other threads
};
Guard& guard() {
  static Guard g;
  return g;
}
bool g_child = false;
thread_local int t_mine = 0;  // this thread's open Busy scopes
}  // namespace

Busy::Busy() {
  if (g_child) return;
  Guard& g = guard();
  std::unique_lock<std::mutex> lock(g.mutex);
  // (nested: this thread is already counted, and a Forking waits for it at a safe point)
  if (t_mine == 0) g.changed.wait(lock, [&] { return !g.forking; });
  ++g.busy;
  ++t_mine;
  held_ = true;
}

Busy::~Busy() {
  if (!held_) return;
  Guard& g = guard();
  std::lock_guard<std::mutex> lock(g.mutex);
  --g.busy;
  --t_mine;
  g.changed.notify_all();
}

void safe_point() {
  Guard& g = guard();
  if (g_child || t_mine == 0 || !g.forking.load(std::memory_order_acquire)) return;
  std::unique_lock<std::mutex> lock(g.mutex);
  g.busy -= t_mine;
  g.changed.notify_all();
  g.changed.wait(lock, [&] { return !g.forking; });
  g.busy += t_mine;
}

Forking::Forking() {
  if (g_child) return;
  Guard& g = guard();
  std::unique_lock<std::mutex> lock(g.mutex);
  // another thread forking: this one waits as at a safe point (it may be busy itself)
  g.busy -= t_mine;
  g.changed.notify_all();
  g.changed.wait(lock, [&] { return !g.forking; });
  g.busy += t_mine;
  g.forking = true;
  g.changed.wait(lock, [&] { return g.busy == t_mine; });
  held_ = true;
}

void Forking::end() {
  if (!held_) return;
  held_ = false;
  Guard& g = guard();
  std::lock_guard<std::mutex> lock(g.mutex);
  g.forking = false;
  g.changed.notify_all();
}

void in_child() { g_child = true; }

}  // namespace crater::fork_guard
