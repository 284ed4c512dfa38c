#pragma once
// Everything a run prints goes to the terminal and to DIR/log.txt. Progress lines are
// redrawn in place on a terminal and printed as plain periodic lines otherwise.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace crater {

class RunLog {
 public:
  RunLog() = default;
  // append: a resumed run's log goes on after the stopped run's lines.
  explicit RunLog(const std::string& path, bool quiet = false, bool append = false);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  void line(const std::string& text);                 // a line to the terminal and the log
  void printf(const char* fmt, ...) __attribute__((format(printf, 2, 3)));

  // Progress of step `step` of `total` (total 0: open-ended, `time_limit` gives the ETA).
  void progress(std::int64_t step, std::int64_t total, double sim_time, double time_limit);
  void end_progress();

 private:
  FILE* file_ = nullptr;
  bool quiet_ = false;
  bool tty_ = false;
  bool progress_shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
  std::int64_t start_step_ = -1;
};

}  // namespace crater
