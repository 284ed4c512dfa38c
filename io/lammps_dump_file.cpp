// LAMMPS text dump indexing and parsing. A frame is a run of ITEM sections: [TIME],
// TIMESTEP, NUMBER OF ATOMS|ENTRIES, BOX BOUNDS, ATOMS|ENTRIES followed by the rows.
#include "io/lammps_dump_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/scene.hpp"

namespace crater {

namespace {

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// Parses the whitespace-separated numbers of `line` into out[0..count); false if the line
// holds another number of values or a value that is not a number.
bool parse_numbers(const char* begin, const char* end, double* out, std::size_t count) {
  std::size_t k = 0;
  const char* p = begin;
  while (true) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (p == end) break;
    if (k == count) return false;
    const auto [next, ec] = std::from_chars(p, end, out[k]);
    if (ec != std::errc() || (next < end && *next != ' ' && *next != '\t' && *next != '\r')) return false;
    ++k;
    p = next;
  }
  return k == count;
}

}  // namespace

LammpsDumpFile::LammpsDumpFile(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw InputError(path_ + ": cannot open the LAMMPS dump");
  std::size_t line_number = 0;
  std::string line;
  auto next_line = [&](const char* what) -> const std::string& {
    if (!std::getline(in, line)) throw InputError(path_ + ": line " + std::to_string(line_number + 1) + ": file ends where " + what + " should be");
    ++line_number;
    return line;
  };
  auto fail = [&](const std::string& what) -> InputError { return InputError(path_ + ": line " + std::to_string(line_number) + ": " + what); };

  LammpsDumpFrameHeader frame;
  frame.time = std::numeric_limits<double>::quiet_NaN();
  bool have_timestep = false, have_rows = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    if (!starts_with(line, "ITEM: ")) throw fail("expected an 'ITEM:' line, found \"" + line.substr(0, 40) + "\"");
    if (starts_with(line, "ITEM: TIME") && !starts_with(line, "ITEM: TIMESTEP")) {
      const std::string& value = next_line("the time");
      if (!parse_numbers(value.data(), value.data() + value.size(), &frame.time, 1)) throw fail("the time is not a number");
    } else if (starts_with(line, "ITEM: TIMESTEP")) {
      double step = 0;
      const std::string& value = next_line("the timestep");
      if (!parse_numbers(value.data(), value.data() + value.size(), &step, 1) || !whole_number_at_least(step, 0))
        throw fail("the timestep \"" + value.substr(0, 40) + "\" is not a whole number from 0 to 2^53");
      frame.timestep = static_cast<std::int64_t>(step);
      have_timestep = true;
    } else if (starts_with(line, "ITEM: NUMBER OF")) {
      double rows = 0;
      const std::string& value = next_line("the row count");
      if (!parse_numbers(value.data(), value.data() + value.size(), &rows, 1) || !whole_number_at_least(rows, 0))
        throw fail("the row count \"" + value.substr(0, 40) + "\" is not a whole number from 0 to 2^53");
      frame.rows = static_cast<std::size_t>(rows);
      have_rows = true;
    } else if (starts_with(line, "ITEM: BOX BOUNDS")) {
      const auto flags = split_words(line.substr(16));
      for (int a = 0; a < 3; ++a) {
        frame.periodic[a] = a < static_cast<int>(flags.size()) && flags[a] == "pp";
        const std::string& bounds = next_line("the box bounds");
        const auto words = split_words(bounds);
        double lo = 0, hi = 0;  // triclinic boxes add a tilt factor: read the first two
        if (words.size() < 2 || !parse_numbers(words[0].data(), words[0].data() + words[0].size(), &lo, 1) ||
            !parse_numbers(words[1].data(), words[1].data() + words[1].size(), &hi, 1))
          throw fail("box bounds are not numbers");
        frame.box_lo[a] = lo;
        frame.box_hi[a] = hi;
      }
    } else if (starts_with(line, "ITEM: ATOMS") || starts_with(line, "ITEM: ENTRIES")) {
      if (!have_timestep) throw fail("a table before any 'ITEM: TIMESTEP'");
      if (!have_rows) throw fail("a table without 'ITEM: NUMBER OF ATOMS' or 'ITEM: NUMBER OF ENTRIES'");
      frame.columns = split_words(line.substr(line.find(' ', 6) + 1));
      frame.data_offset = static_cast<std::uint64_t>(in.tellg());
      frame.data_line = line_number + 1;
      for (std::size_t r = 0; r < frame.rows; ++r)
        if (!std::getline(in, line))
          throw InputError(path_ + ": the frame at timestep " + std::to_string(frame.timestep) + " has " + std::to_string(r) + " of " +
                           std::to_string(frame.rows) + " rows (the file is cut short)");
      line_number += frame.rows;
      frames_.push_back(frame);
      frame = LammpsDumpFrameHeader{};
      frame.time = std::numeric_limits<double>::quiet_NaN();
      have_timestep = have_rows = false;
    } else {
      throw fail("unknown section \"" + line + "\"");
    }
  }
  if (have_timestep) throw InputError(path_ + ": the last frame (timestep " + std::to_string(frame.timestep) + ") has no table (the file is cut short)");
  if (frames_.empty()) throw InputError(path_ + ": no frames (not a LAMMPS text dump?)");
}

bool LammpsDumpFile::has_column(std::size_t frame, const std::string& name) const {
  const auto& c = frames_.at(frame).columns;
  return std::find(c.begin(), c.end(), name) != c.end();
}

std::size_t LammpsDumpFile::column(std::size_t frame, const std::string& name, const std::string& purpose) const {
  const auto& h = frames_.at(frame);
  const auto it = std::find(h.columns.begin(), h.columns.end(), name);
  if (it == h.columns.end())
    throw InputError(path_ + ": line " + std::to_string(h.data_line - 1) + ": no column '" + name + "' (" + purpose + ") at timestep " +
                     std::to_string(h.timestep));
  return static_cast<std::size_t>(it - h.columns.begin());
}

std::vector<double> LammpsDumpFile::read_table(std::size_t frame) const {
  const auto& h = frames_.at(frame);
  std::ifstream in(path_, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  const std::size_t width = h.columns.size();
  std::vector<double> values(h.rows * width);
  std::string line;
  for (std::size_t r = 0; r < h.rows; ++r) {
    if (!std::getline(in, line)) throw InputError(path_ + ": line " + std::to_string(h.data_line + r) + ": file ends inside a table");
    if (!parse_numbers(line.data(), line.data() + line.size(), &values[r * width], width))
      throw InputError(path_ + ": line " + std::to_string(h.data_line + r) + ": expected " + std::to_string(width) +
                       " numbers (" + std::to_string(width) + " columns)");
  }
  return values;
}

}  // namespace crater
