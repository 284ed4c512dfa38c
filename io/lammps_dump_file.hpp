#pragma once
// A LAMMPS text dump (`dump custom` or `dump local`): an index of its frames built by one
// pass over the file, and the table of one frame parsed on demand. Knows nothing of what
// the columns mean; lammps_snapshot_source.cpp does.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crater {

struct LammpsDumpFrameHeader {
  std::int64_t timestep = 0;
  double time = 0;              // s (`dump_modify time yes`), NaN when the dump has none
  std::array<double, 3> box_lo{0, 0, 0}, box_hi{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};   // BOX BOUNDS flags "pp"
  std::vector<std::string> columns;                      // ITEM: ATOMS / ITEM: ENTRIES names
  std::size_t rows = 0;
  std::uint64_t data_offset = 0;                         // byte offset of the first row
  std::size_t data_line = 0;                             // its line number (1-based)
};

class LammpsDumpFile {
 public:
  // Indexes every frame; throws InputError "FILE: line N: what" for a malformed or cut-off dump.
  explicit LammpsDumpFile(std::string path);

  const std::string& path() const { return path_; }
  std::size_t frame_count() const { return frames_.size(); }
  const LammpsDumpFrameHeader& header(std::size_t frame) const { return frames_.at(frame); }
  // Index of `name` in the frame's columns; throws InputError naming the column and
  // `purpose` (what it is needed for) when absent.
  std::size_t column(std::size_t frame, const std::string& name, const std::string& purpose) const;
  bool has_column(std::size_t frame, const std::string& name) const;
  // The frame's rows x columns values, row-major.
  std::vector<double> read_table(std::size_t frame) const;

 private:
  std::string path_;
  std::vector<LammpsDumpFrameHeader> frames_;
};

// A count, timestep or id read as a double (parse_numbers) that is a whole number in
// [lo, 2^53], below which a double holds every integer (so the cast to int64 is exact).
inline bool whole_number_at_least(double v, double lo) {
  return v >= lo && v <= 9007199254740992.0 && v == static_cast<double>(static_cast<std::int64_t>(v));
}

}  // namespace crater
