#include "analysis/analysis_output.hpp"

#include <cstdarg>
#include <cstdio>
#include <filesystem>

#include "analysis/csv_table.hpp"

namespace crater::analysis {

void AnalysisOutput::table(const std::string& file_name, const std::vector<std::string>& names,
                           const std::vector<std::vector<double>>& columns) {
  const std::string path = (std::filesystem::path(directory) / file_name).string();
  write_csv(path, names, columns);
  tables.push_back(path);
}

void AnalysisOutput::text_table(const std::string& file_name, const std::vector<std::string>& names,
                                const std::vector<std::vector<std::string>>& rows) {
  const std::string path = (std::filesystem::path(directory) / file_name).string();
  write_text_csv(path, names, rows);
  tables.push_back(path);
}

std::string format(const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

}  // namespace crater::analysis
