// CsvSeries::continued: a resumed run's series cut back to its checkpoint's step.
#include "sim/csv_series.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace crater {

CsvSeries CsvSeries::continued(const std::string& path, const std::string& header, long long last_step) {
  std::uintmax_t keep = 0;  // bytes: the header and every row up to last_step
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": missing; the run being resumed wrote it, so its rows up to step " +
                              std::to_string(last_step) + " are gone (run the scene again)");
    std::string line;
    if (!std::getline(in, line) || in.eof() || line != header)
      throw InputError(path + ": line 1 is not the header '" + header + "' of this series");
    keep = line.size() + 1;
    for (std::size_t number = 2; std::getline(in, line); ++number) {
      if (in.eof()) break;  // no newline: a row cut short by the stop
      char* end = nullptr;
      const long long step = std::strtoll(line.c_str(), &end, 10);
      if (end == line.c_str() || *end != ',')
        throw InputError(path + ": line " + std::to_string(number) + " is not a row of this series (it starts with no step)");
      if (step > last_step) break;
      keep += line.size() + 1;
    }
  }
  std::error_code ec;
  std::filesystem::resize_file(path, keep, ec);
  if (ec) throw InputError(path + ": cannot cut it back to step " + std::to_string(last_step) + " (" + ec.message() + ")");
  CsvSeries s;
  s.path_ = path;
  s.f_ = std::fopen(path.c_str(), "a");
  if (!s.f_) throw InputError(path + ": cannot write (is the directory writable?)");
  return s;
}

}  // namespace crater
