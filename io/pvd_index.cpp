// run.pvd writer and a reader for the subset of the format crater writes (and ParaView
// writes: one <DataSet timestep=".." file=".."/> per line or not, attributes in any order).
#include "io/pvd_index.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/scene.hpp"

namespace crater {

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  const std::string part = path + ".part";
  {
    std::ofstream out(part, std::ios::trunc);
    if (!out) throw std::runtime_error(part + ": cannot write");
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    char time[32];
    for (const auto& e : entries) {
      std::snprintf(time, sizeof time, "%.17g", e.time);
      out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    if (!out.flush()) throw std::runtime_error(part + ": write failed");
  }
  std::filesystem::rename(part, path);
}

namespace {

// The value of attribute `name` inside the element text `element`, or npos-signalled "".
bool attribute(const std::string& element, const std::string& name, std::string& value) {
  const std::string key = " " + name + "=\"";
  const auto start = element.find(key);
  if (start == std::string::npos) return false;
  const auto begin = start + key.size();
  const auto end = element.find('"', begin);
  if (end == std::string::npos) return false;
  value = element.substr(begin, end - begin);
  return true;
}

}  // namespace

std::vector<PvdEntry> read_pvd(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the PVD index");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  auto line_of = [&](std::size_t pos) { return std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n')); };
  if (text.find("<VTKFile") == std::string::npos || text.find("type=\"Collection\"") == std::string::npos)
    throw InputError(path + ": not a PVD index (no <VTKFile type=\"Collection\">)");
  if (text.find("</VTKFile>") == std::string::npos) throw InputError(path + ": PVD index is cut short (no </VTKFile>)");
  std::vector<PvdEntry> entries;
  for (std::size_t pos = text.find("<DataSet"); pos != std::string::npos; pos = text.find("<DataSet", pos + 1)) {
    const auto close = text.find('>', pos);
    if (close == std::string::npos) throw InputError(path + ": line " + line_of(pos) + ": unterminated <DataSet");
    const std::string element = text.substr(pos, close - pos);
    PvdEntry e;
    std::string time;
    if (!attribute(element, "file", e.file)) throw InputError(path + ": line " + line_of(pos) + ": <DataSet> without file=\"...\"");
    if (!attribute(element, "timestep", time)) throw InputError(path + ": line " + line_of(pos) + ": <DataSet> without timestep=\"...\"");
    try {
      std::size_t used = 0;
      e.time = std::stod(time, &used);
      if (used != time.size()) throw std::invalid_argument(time);
    } catch (const std::exception&) {
      throw InputError(path + ": line " + line_of(pos) + ": timestep \"" + time + "\" is not a number");
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace crater
