#include "sim/run_log.hpp"

#include <unistd.h>

#include <cstdarg>

namespace crater {

RunLog::RunLog(const std::string& path, bool quiet, bool append) : quiet_(quiet), tty_(isatty(fileno(stderr)) != 0) {
  if (!path.empty()) file_ = std::fopen(path.c_str(), append ? "a" : "w");
}

RunLog::~RunLog() {
  end_progress();
  if (file_) std::fclose(file_);
}

void RunLog::line(const std::string& text) {
  end_progress();
  if (!quiet_) { std::fputs(text.c_str(), stdout); std::fputc('\n', stdout); std::fflush(stdout); }
  if (file_) { std::fputs(text.c_str(), file_); std::fputc('\n', file_); std::fflush(file_); }
}

void RunLog::printf(const char* fmt, ...) {
  char buf[4096];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  line(buf);
}

void RunLog::progress(std::int64_t step, std::int64_t total, double sim_time, double time_limit) {
  auto now = std::chrono::steady_clock::now();
  if (start_step_ < 0) { start_step_ = step; start_ = now; last_ = now; return; }
  const double since_last = std::chrono::duration<double>(now - last_).count();
  const double interval = tty_ ? 0.5 : 10.0;
  if (since_last < interval) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(step - start_step_) / elapsed : 0;
  double eta = -1;
  if (total > 0 && rate > 0) eta = static_cast<double>(total - step) / rate;
  else if (time_limit > 0 && sim_time > 0 && rate > 0) eta = elapsed * (time_limit - sim_time) / std::max(1e-300, sim_time);
  char buf[256];
  if (total > 0)
    std::snprintf(buf, sizeof buf, "step %lld/%lld  t = %.6g s  %.0f steps/s  ETA %.0f s", static_cast<long long>(step),
                  static_cast<long long>(total), sim_time, rate, eta);
  else
    std::snprintf(buf, sizeof buf, "step %lld  t = %.6g s (limit %.4g s)  %.0f steps/s  ETA <= %.0f s", static_cast<long long>(step),
                  sim_time, time_limit, rate, eta);
  if (quiet_) return;
  if (tty_) { std::fprintf(stderr, "\r%-90s", buf); progress_shown_ = true; }
  else std::fprintf(stderr, "%s\n", buf);
  std::fflush(stderr);
}

void RunLog::end_progress() {
  if (progress_shown_) { std::fputc('\n', stderr); progress_shown_ = false; }
}

}  // namespace crater
