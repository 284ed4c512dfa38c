#pragma once
// Numeric CSV with a header row: reading the run directory's files and writing the tidy
// tables of `crater analyze` (headers carry units, e.g. time_s,force_N).
#include <string>
#include <vector>

namespace crater::analysis {

struct CsvTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[k][row]

  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  bool has(const std::string& name) const;
  // Throws InputError naming the file when the column is missing.
  const std::vector<double>& column(const std::string& name) const;
  std::string source;  // file it came from, for messages
};

// Throws InputError (file, line, what) on a missing file, a ragged row or a non-number.
CsvTable read_csv(const std::string& path);

// Writes names as the header and columns (equal length) as rows, full double precision.
void write_csv(const std::string& path, const std::vector<std::string>& names,
               const std::vector<std::vector<double>>& columns);

// A table with text cells (verdicts, notes): rows of already formatted fields.
void write_text_csv(const std::string& path, const std::vector<std::string>& names,
                    const std::vector<std::vector<std::string>>& rows);

}  // namespace crater::analysis
