// sim/fork_guard.hpp: a Forking holds every other busy thread at a safe point until it
// ends, a thread entering a Busy waits while another forks, and two threads forking from
// inside their own Busy take turns instead of waiting for each other.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "sim/fork_guard.hpp"

using namespace crater;

namespace {
// A busy thread that counts its steps, each followed by a safe point.
struct Stepper {
  std::atomic<long> steps{0};
  std::atomic<bool> stop{false};
  std::thread thread{[this] {
    const fork_guard::Busy busy;
    while (!stop) {
      ++steps;
      fork_guard::safe_point();
    }
  }};
  ~Stepper() {
    stop = true;
    thread.join();
  }
  void wait_for_steps(long more) const {
    const long target = steps + more;
    while (steps < target) std::this_thread::yield();
  }
};
}  // namespace

TEST(ForkGuard, AForkingHoldsTheBusyThreadsAtASafePoint) {
  Stepper a, b;
  a.wait_for_steps(100);
  b.wait_for_steps(100);
  fork_guard::Forking forking;
  const long held_a = a.steps, held_b = b.steps;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // they would run on, were they not held
  EXPECT_EQ(a.steps, held_a);
  EXPECT_EQ(b.steps, held_b);
  forking.end();
  a.wait_for_steps(100);  // and they go on
  b.wait_for_steps(100);
}

TEST(ForkGuard, ABusyBegunDuringAForkWaitsForItsEnd) {
  std::atomic<bool> entered{false};
  fork_guard::Forking forking;
  std::thread late([&] {
    const fork_guard::Busy busy;
    entered = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(entered);
  forking.end();
  late.join();
  EXPECT_TRUE(entered);
}

TEST(ForkGuard, ThreadsForkingFromTheirOwnBusyTakeTurns) {
  std::atomic<int> forks{0};
  auto worker = [&] {
    const fork_guard::Busy busy;
    for (int k = 0; k < 200; ++k) {
      { const fork_guard::Busy nested; }  // (HDF5 work inside the run)
      fork_guard::Forking forking;
      ++forks;
      forking.end();
      fork_guard::safe_point();
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  EXPECT_EQ(forks, 400);
}
