#pragma once
// fork() copies only the thread that calls it: a child that then takes a lock another
// thread held at that moment (the allocator's, HDF5's) waits forever. crater forks children
// that read a file before the process trusts it (io/hdf5_file.hpp: probe_in_child) while a
// sweep's other runs go on in their threads: under AddressSanitizer, whose allocator has no
// fork handler, such a child hung on the allocator's lock (the sweep resume test).
//
// So a thread that may hold such locks works inside a Busy (a sweep's run, crater's HDF5
// calls) and lets a fork through at its safe points (between steps, where it holds none);
// a Forking waits until every other thread is outside its Busy or at a safe point, and
// holds them there until the fork is done.
namespace crater::fork_guard {

// This thread may hold a lock a forked child needs. Nests; waits while another thread
// forks. A no-op in a forked child.
class Busy {
 public:
  Busy();
  ~Busy();
  Busy(const Busy&) = delete;
  Busy& operator=(const Busy&) = delete;

 private:
  bool held_ = false;
};

// Inside a Busy, a point where this thread holds no such lock: a fork waiting goes now.
void safe_point();

// Around fork(): from construction to end() (or destruction) no other thread is busy.
class Forking {
 public:
  Forking();
  ~Forking() { end(); }
  void end();
  Forking(const Forking&) = delete;
  Forking& operator=(const Forking&) = delete;

 private:
  bool held_ = false;
};

// Called first in a forked child: Busy and safe_point do nothing there (one thread, and the
// guard's own lock may have been held by another thread at the fork).
void in_child();

}  // namespace crater::fork_guard
