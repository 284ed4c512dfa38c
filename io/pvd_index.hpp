#pragma once
// run.pvd: ParaView's index of a VTU time series (one DataSet per frame, its time and
// its file relative to the index).
#include <string>
#include <vector>

namespace crater {

struct PvdEntry {
  double time = 0;      // s
  std::string file;     // relative to the .pvd
};

// Writes PATH.part then renames it over PATH, so the index is whole at any moment.
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);
// Throws InputError "PATH: line N: what" for a malformed index.
std::vector<PvdEntry> read_pvd(const std::string& path);

}  // namespace crater
