#pragma once
// A CSV time series: header once, full-precision rows, flushed as it goes so a stopped run
// leaves every completed row.
#include <cstdio>
#include <initializer_list>
#include <string>

#include "sim/scene.hpp"

namespace crater {

class CsvSeries {
 public:
  CsvSeries() = default;
  CsvSeries(const std::string& path, const std::string& header) : path_(path) {
    f_ = std::fopen(path.c_str(), "w");
    if (!f_) throw InputError(path + ": cannot write (is the directory writable?)");
    std::fprintf(f_, "%s\n", header.c_str());
  }
  // The series of a resumed run (crater run --resume): PATH must start with `header`; its
  // rows after step last_step, and a last row cut short, are dropped, and rows are added
  // from there, so that the file reads as if the run had never stopped. Throws InputError
  // naming the file when it is missing or is not that series.
  static CsvSeries continued(const std::string& path, const std::string& header, long long last_step);
  ~CsvSeries() { if (f_) std::fclose(f_); }
  CsvSeries(CsvSeries&& o) noexcept : f_(o.f_), path_(std::move(o.path_)) { o.f_ = nullptr; }
  CsvSeries& operator=(CsvSeries&& o) noexcept { std::swap(f_, o.f_); std::swap(path_, o.path_); return *this; }
  bool open() const { return f_ != nullptr; }
  void row(long long step, std::initializer_list<double> values) {
    if (!f_) return;
    std::fprintf(f_, "%lld", step);
    for (double v : values) std::fprintf(f_, ",%.17g", v);
    std::fputc('\n', f_);
    std::fflush(f_);
  }
 private:
  FILE* f_ = nullptr;
  std::string path_;
};

}  // namespace crater
