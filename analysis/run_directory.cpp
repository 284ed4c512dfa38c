#include "analysis/run_directory.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"

namespace crater::analysis {
namespace fs = std::filesystem;

namespace {
std::optional<CsvTable> read_if_present(const fs::path& p) {
  if (!fs::exists(p)) return std::nullopt;
  return read_csv(p.string());
}
}  // namespace

RunDirectory load_run_directory(const std::string& dir) {
  RunDirectory run;
  run.path = dir;
  const fs::path scene_path = fs::path(dir) / "scene.toml";
  if (!fs::exists(scene_path))
    throw InputError(scene_path.string() + ": missing (needed for V_a, k_n, D_p, g and the intruder)");
  const Scene scene = load_scene(scene_path.string());
  const DerivedParameters d = derive_parameters(scene);
  RunParameters& p = run.parameters;
  p.dimension = scene.dimension;
  p.v_a = d.v_a;
  p.grain_speed = d.grain_speed;
  p.v0 = d.v0;
  p.v0_over_va = d.v0_over_va;
  p.d_p = d.d_p;
  p.force_scale = d.stiffness_scale * d.d_p;
  p.gravity = scene.gravity;
  p.intruder_diameter = d.intruder_diameter;
  p.intruder_mass = d.intruder_mass;
  // an explicit position ([intruder] position, or the data file's intruder) sets no gap
  p.launch_gap = scene.intruder.position ? NAN : scene.intruder.gap_over_dp * d.d_p;

  const CsvTable intruder = read_csv((fs::path(dir) / "intruder.csv").string());
  const std::string up = p.dimension == 3 ? "z" : "y";
  run.intruder.time = intruder.column("time");
  run.intruder.height = intruder.column(up);
  run.intruder.velocity = intruder.column("v" + up);
  run.intruder.force = intruder.column("f" + up);
  if (run.intruder.time.size() < 2) throw InputError(intruder.source + ": fewer than 2 rows");

  run.wall = read_if_present(fs::path(dir) / "wall.csv");
  run.energy = read_if_present(fs::path(dir) / "energy.csv");
  run.summary = read_if_present(fs::path(dir) / "summary.csv");
  run.failed = stop_reason(dir);
  if (run.summary && run.summary->rows() == 1 && run.summary->has("v0_over_va"))
    p.v0_over_va = run.summary->column("v0_over_va")[0];  // as the run measured it
  return run;
}

bool is_sweep_directory(const std::string& dir) { return fs::exists(fs::path(dir) / "sweep.csv"); }
bool is_run_directory(const std::string& dir) { return fs::exists(fs::path(dir) / "intruder.csv"); }

std::string stop_reason(const std::string& dir) {
  std::ifstream failed(fs::path(dir) / "FAILED");
  if (!failed) return {};
  std::string why;
  std::getline(failed, why);
  return why.empty() ? "(no reason given)" : why;
}

std::vector<std::string> sweep_runs(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && is_run_directory(e.path().string())) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace crater::analysis
