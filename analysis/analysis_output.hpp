#pragma once
// What `crater analyze` produced for one directory: the CSV tables it wrote, the plots
// still to draw, and notes for the report (what was measured, what was skipped and why).
#include <string>
#include <vector>

#include "analysis/plot_spec.hpp"

namespace crater::analysis {

struct AnalysisOutput {
  std::string directory;             // DIR/plots, where everything goes
  std::vector<std::string> tables;   // CSV files written (paths)
  std::vector<LinePlot> line_plots;  // PNGs to draw under directory
  std::vector<HeatMap> heat_maps;
  std::vector<std::string> notes;  // one line each, printed and kept in report.txt

  // Writes directory/file_name as CSV and records it.
  void table(const std::string& file_name, const std::vector<std::string>& names,
             const std::vector<std::vector<double>>& columns);
  void text_table(const std::string& file_name, const std::vector<std::string>& names,
                  const std::vector<std::vector<std::string>>& rows);
  void note(const std::string& line) { notes.push_back(line); }
};

// printf-style formatting for notes.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace crater::analysis
