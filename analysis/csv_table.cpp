#include "analysis/csv_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/scene.hpp"

namespace crater::analysis {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream s(line);
  while (std::getline(s, cell, ',')) {
    cell.erase(0, cell.find_first_not_of(" \t"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string quoted(const std::string& cell) {
  if (cell.find_first_of(",\"\n") == std::string::npos) return cell;
  std::string q = "\"";
  for (char c : cell) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

bool CsvTable::has(const std::string& name) const { return std::find(names.begin(), names.end(), name) != names.end(); }

const std::vector<double>& CsvTable::column(const std::string& name) const {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw InputError(source + ": no column '" + name + "'");
  return columns[it - names.begin()];
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  CsvTable t;
  t.source = path;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file (no header)");
  t.names = split(line);
  t.columns.resize(t.names.size());
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    auto cells = split(line);
    if (cells.size() != t.names.size())
      throw InputError(path + ":" + std::to_string(line_number) + ": " + std::to_string(cells.size()) +
                       " fields, header has " + std::to_string(t.names.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cells[k].c_str(), &end);
      if (cells[k].empty() || *end != '\0')
        throw InputError(path + ":" + std::to_string(line_number) + ": column '" + t.names[k] + "': '" + cells[k] +
                         "' is not a number");
      t.columns[k].push_back(v);
    }
  }
  return t;
}

void write_csv(const std::string& path, const std::vector<std::string>& names,
               const std::vector<std::vector<double>>& columns) {
  if (names.size() != columns.size()) throw std::invalid_argument("write_csv: names and columns differ in count");
  for (const auto& c : columns)
    if (c.size() != columns[0].size()) throw std::invalid_argument("write_csv: ragged columns for " + path);
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write");
  for (std::size_t k = 0; k < names.size(); ++k) std::fprintf(f, "%s%s", k ? "," : "", names[k].c_str());
  std::fputc('\n', f);
  const std::size_t rows = columns.empty() ? 0 : columns[0].size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t k = 0; k < columns.size(); ++k) std::fprintf(f, "%s%.17g", k ? "," : "", columns[k][r]);
    std::fputc('\n', f);
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

void write_text_csv(const std::string& path, const std::vector<std::string>& names,
                    const std::vector<std::vector<std::string>>& rows) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  for (std::size_t k = 0; k < names.size(); ++k) out << (k ? "," : "") << quoted(names[k]);
  out << '\n';
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << quoted(row[k]);
    out << '\n';
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace crater::analysis
