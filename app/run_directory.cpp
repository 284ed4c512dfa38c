#include "app/run_directory.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "sim/impact_run.hpp"

namespace crater {

namespace {
namespace fs = std::filesystem;

bool has_extension(const fs::path& p, const char* ext) { return p.extension() == ext; }

// Removes the regular files of sub for which matches(path) holds, then sub if now empty.
template <class Pred>
void clear_files(const fs::path& sub, Pred matches, std::size_t& removed) {
  std::error_code ec;
  if (!fs::is_directory(sub, ec)) return;
  std::vector<fs::path> doomed;
  for (const auto& e : fs::directory_iterator(sub, ec))
    if (e.is_regular_file(ec) && matches(e.path())) doomed.push_back(e.path());
  for (const auto& p : doomed)
    if (fs::remove(p, ec)) ++removed;
  fs::remove(sub, ec);  // fails, as it should, unless empty
}

bool holds_crater_run(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "scene.toml", ec) && fs::is_regular_file(dir / "log.txt", ec);
}
}  // namespace

std::size_t clear_previous_outputs(const std::string& dir_name) {
  const fs::path dir(dir_name);
  if (!holds_crater_run(dir)) return 0;
  std::size_t removed = 0;
  static const char* kFiles[] = {"intruder.csv", "wall.csv",      "energy.csv",    "summary.csv",     "FAILED",
                                 "run.h5",       "reference.h5",  "sweep.csv",     "checkpoint.h5",   "run.h5.resume",
                                 "sweep_plan.txt"};
  std::error_code ec;
  for (const char* f : kFiles)
    if (fs::is_regular_file(dir / f, ec) && fs::remove(dir / f, ec)) ++removed;
  // a checkpoint being written when the run was killed (checkpoint.h5.tmpPID)
  clear_files(dir, [](const fs::path& p) { return p.filename().string().rfind("checkpoint.h5.tmp", 0) == 0; }, removed);
  clear_files(dir / "vtu", [](const fs::path& p) {
    const std::string n = p.filename().string();
    return (n.rfind("frame_", 0) == 0 && (has_extension(p, ".vtu") || has_extension(p, ".part"))) || n == "run.pvd" ||
           n == "run.pvd.part" || n == "crater_state.py";
  }, removed);
  // (NAME.mp4.part, NAME.mp4.PID-K.part: a video whose writer was killed before it finished)
  const auto video = [](const fs::path& p) {
    return has_extension(p, ".mp4") || (has_extension(p, ".part") && p.filename().string().find(".mp4.") != std::string::npos);
  };
  clear_files(dir / "videos" / "supplemental", video, removed);
  // an in-situ video's segments and their state.txt (render/video_sink.hpp): NAME.mp4.segments/
  const auto segment = [&](const fs::path& p) { return video(p) || p.filename().string().rfind("state.txt", 0) == 0; };
  std::vector<fs::path> segment_dirs;
  for (const auto& e : fs::directory_iterator(dir / "videos", ec))
    if (e.is_directory(ec) && e.path().extension() == ".segments") segment_dirs.push_back(e.path());
  for (const auto& d : segment_dirs) clear_files(d, segment, removed);
  clear_files(dir / "videos", video, removed);
  clear_files(dir / "plots", [](const fs::path& p) {
    return has_extension(p, ".png") || has_extension(p, ".csv") || p.filename() == "report.txt";
  }, removed);
  // a sweep's runs (v0va_0.0300/, v0_12/): whole, with their scene and log, then the directory
  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_directory(ec) && is_sweep_run_name(e.path().filename().string()) && holds_crater_run(e.path()))
      runs.push_back(e.path());
  }
  for (const auto& r : runs) {
    removed += clear_previous_outputs(r.string());
    for (const char* f : {"scene.toml", "log.txt"})
      if (fs::remove(r / f, ec)) ++removed;
    fs::remove(r, ec);
  }
  return removed;
}

std::size_t prepare_run_directory(const std::string& dir, const char* option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(std::string(option) + " " + dir + ": cannot create the run directory (" + ec.message() + ")");
  const fs::path probe = fs::path(dir) / ".crater-write-test";
  {
    std::ofstream f(probe);
    if (!f) throw InputError(std::string(option) + " " + dir + ": the run directory is not writable");
  }
  fs::remove(probe, ec);
  return clear_previous_outputs(dir);
}

bool run_finished(const std::string& dir_name) {
  const fs::path dir(dir_name);
  std::error_code ec;
  if (!holds_crater_run(dir) || fs::exists(dir / "FAILED", ec)) return false;
  std::ifstream log(dir / "log.txt");
  for (std::string line; std::getline(log, line);)
    if (line.rfind(kSummaryLinePrefix, 0) == 0) return true;
  return false;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot write");
  f << text;
}

std::string sweep_run_name(double v, bool ratio) {
  char buf[64];
  std::snprintf(buf, sizeof buf, ratio ? "v0va_%.4f" : "v0_%.4g", v);
  return buf;
}

bool is_sweep_run_name(const std::string& name) { return name.rfind("v0va_", 0) == 0 || name.rfind("v0_", 0) == 0; }

void log_cleared(RunLog& log, std::size_t cleared, const std::string& dir) {
  if (cleared) log.printf("run directory: removed %zu files of an earlier run in %s", cleared, dir.c_str());
}

void record_stop(RunLog& log, const std::string& dir, const char* what, const std::string& why, const char* note) {
  log.printf("%s stopped: %s%s", what, why.c_str(), note);
  write_text_file(dir + "/FAILED", why + "\n");
}

std::string scene_text_with_key(const std::string& text, const std::string& section, const std::string& key,
                                const std::string& value, const std::vector<std::string>& drop, const std::string& who) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line, current;
  bool placed = false;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] == '[') {
      const auto close = line.find(']', first);
      current = close == std::string::npos ? "" : line.substr(first + 1, close - first - 1);
      out << line << '\n';
      if (current == section && !placed) {
        out << key << " = " << value << "   # set by " << who << "\n";
        placed = true;
      }
      continue;
    }
    if (current == section && first != std::string::npos) {
      const auto eq = line.find('=');
      std::string k = eq == std::string::npos ? "" : line.substr(first, eq - first);
      while (!k.empty() && (k.back() == ' ' || k.back() == '\t')) k.pop_back();
      if (std::find(drop.begin(), drop.end(), k) != drop.end()) continue;
    }
    out << line << '\n';
  }
  if (!placed) out << "\n[" << section << "]\n" << key << " = " << value << "   # set by " << who << "\n";
  return out.str();
}

std::string resolved_scene_text(const Scene& s) {
  if (s.bed.file.empty()) return s.source_text;  // a poured or packed bed: no file
  std::string quoted = "\"";
  for (char c : fs::absolute(s.bed.file).lexically_normal().string()) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  quoted += '"';
  return scene_text_with_key(s.source_text, "bed", "file", quoted, {"file"}, "crater: the path made absolute");
}

}  // namespace crater
