#include "synthetic_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"

namespace crater::test {
namespace fs = std::filesystem;

namespace {

std::string scene_at(const std::string& scene_file, double v0_over_va, std::uint64_t seed) {
  std::ifstream in(std::string(CRATER_SOURCE_DIR) + "/scenes/" + scene_file);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string key = "v0_over_va = 0.03";
  const auto at = text.find(key);
  if (at == std::string::npos) throw std::runtime_error("demo scene lacks " + key);
  char value[64];
  std::snprintf(value, sizeof value, "v0_over_va = %.17g", v0_over_va);
  text.replace(at, key.size(), value);
  if (seed == 0) return text;
  const auto seed_at = text.find("\nseed = ");
  if (seed_at == std::string::npos) throw std::runtime_error("demo scene lacks a seed");
  return text.replace(seed_at + 1, text.find('\n', seed_at + 1) - seed_at - 1, "seed = " + std::to_string(seed));
}

FILE* open(const fs::path& p) {
  FILE* f = std::fopen(p.string().c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + p.string());
  return f;
}

}  // namespace

SyntheticTruth write_synthetic_run(const std::string& dir, double v0_over_va, const std::string& scene_file,
                                   std::uint64_t seed) {
  fs::create_directories(dir);
  const std::string text = scene_at(scene_file, v0_over_va, seed);
  { std::ofstream(fs::path(dir) / "scene.toml") << text; }
  const Scene scene = parse_scene(text, (fs::path(dir) / "scene.toml").string());
  const DerivedParameters p = derive_parameters(scene);
  SyntheticTruth truth;
  truth.v0_over_va = v0_over_va;
  truth.v0 = p.v0;
  truth.v_a = p.v_a;
  truth.sample_dt = 1e-4;
  truth.bed_height = 9.0;
  truth.front_speed = 0.8 * p.v_a;
  const double g = scene.gravity, m = p.intruder_mass, radius = p.intruder_diameter / 2;
  const double gap = scene.intruder.gap_over_dp * p.d_p;
  const double surface = truth.bed_height;
  const double y0 = surface + gap + radius;
  truth.impact_time = (std::sqrt(p.v0 * p.v0 + 2 * g * gap) - p.v0) / g;
  truth.arrival_time = truth.impact_time + truth.bed_height / truth.front_speed;

  // Fine integration (midpoint), rows every sample_dt.
  FILE* intruder = open(fs::path(dir) / "intruder.csv");
  FILE* wall = open(fs::path(dir) / "wall.csv");
  FILE* energy = open(fs::path(dir) / "energy.csv");
  std::fprintf(intruder, "step,time,x,y,z,vx,vy,vz,fx,fy,fz\n");
  std::fprintf(wall, "step,time,fx,fy,fz\n");
  std::fprintf(energy,
               "step,time,kinetic_translation,kinetic_rotation,gravitational,elastic_normal,"
               "elastic_tangential,dissipated_normal_damping,dissipated_tangential_damping,"
               "dissipated_sliding,verlet_kinetic_correction,integration_loss,total\n");
  std::mt19937_64 rng(static_cast<std::uint64_t>(v0_over_va * 1e6));
  std::normal_distribution<double> wall_noise(0, 1e-5);
  const double weight = 1700.0, bed_potential = 4000.0, elastic = 2.5;
  const double substeps = 100, dt = truth.sample_dt / substeps;
  double y = y0, v = -p.v0, t = 0;
  const double e0 = 0.5 * m * v * v + m * g * y;
  // The peak transient: a bump S sin^2(pi (t - t_i)/(2 tau)) over [t_i, t_i + 2 tau] that
  // takes 30% of V0 (S tau = 0.3 V0), on top of the drag.
  const double tau = kTransientTau, bump = 0.3 * p.v0 / tau;
  auto contact_acc = [&](double yy, double vv, double tt) {  // a + g while in contact and moving down
    const double z = surface - (yy - radius);
    const double s = tt - truth.impact_time;
    const double transient = s > 0 && s < 2 * tau ? bump * std::pow(std::sin(M_PI * s / (2 * tau)), 2) : 0.0;
    return z > 0 && vv < 0 ? kDragC * z + kDragH * vv * vv + transient : 0.0;
  };
  // The wall load carries the intruder force delayed by the flight time H / c (scaled by
  // kWallEcho), so that the wall-intruder correlation has a known lag.
  const double flight = truth.bed_height / truth.front_speed;
  std::vector<double> force_history;
  auto force_before = [&](double tt) {        // intruder force at time tt (rows every sample_dt)
    if (tt <= truth.impact_time) return 0.0;  // no contact yet
    const double k = tt / truth.sample_dt;
    const std::size_t i = static_cast<std::size_t>(k);
    if (i + 1 >= force_history.size()) return force_history.empty() ? 0.0 : force_history.back();
    return force_history[i] + (k - i) * (force_history[i + 1] - force_history[i]);
  };
  int rest_rows = 0;
  // to rest, and on at rest until four flight times after the impact (the wall-intruder
  // correlation looks for the echo up to half the record after the impact)
  for (long row = 0; (rest_rows < 20 || t < truth.impact_time + 4 * flight) && t < 1.0; ++row) {
    const double f = m * contact_acc(y, v, t);
    force_history.push_back(f);
    if (f > truth.f_max) {
      truth.f_max = f;
      truth.f_max_time = t;
    }
    const double rise = t > truth.arrival_time ? 200 * (1 - std::exp(-(t - truth.arrival_time) / 1e-3)) : 0.0;
    const double load = weight + wall_noise(rng) + rise + kWallEcho * force_before(t - flight);
    if (scene.dimension == 2) {
      std::fprintf(intruder, "%ld,%.17g,0,%.17g,0,0,%.17g,0,0,%.17g,0\n", row * 10, t, y, v, f);
      std::fprintf(wall, "%ld,%.17g,0,%.17g,0\n", row * 10, t, -load);
    } else {
      std::fprintf(intruder, "%ld,%.17g,1,1,%.17g,0,0,%.17g,0,0,%.17g\n", row * 10, t, y, v, f);
      std::fprintf(wall, "%ld,%.17g,0,0,%.17g\n", row * 10, t, -load);
    }
    const double kinetic = 0.5 * m * v * v, grav = m * g * y + bed_potential;
    const double dissipated = e0 - 0.5 * m * v * v - m * g * y;
    std::fprintf(energy, "%ld,%.17g,%.17g,0,%.17g,%.17g,0,%.17g,0,0,0,0,%.17g\n", row * 10, t, kinetic, grav, elastic,
                 dissipated, kinetic + grav + elastic + dissipated);
    if (v >= 0) {
      ++rest_rows;
      v = 0;
      t += truth.sample_dt;
      continue;
    }
    for (int s = 0; s < substeps && v < 0; ++s) {
      const double ts = t + s * dt;
      const double am = contact_acc(y, v, ts) - g;
      const double ym = y + 0.5 * dt * v, vm = v + 0.5 * dt * am;
      y += dt * vm;
      v += dt * (contact_acc(ym, vm, ts + 0.5 * dt) - g);
    }
    t += truth.sample_dt;
  }
  std::fclose(intruder);
  std::fclose(wall);
  std::fclose(energy);
  FILE* summary = open(fs::path(dir) / "summary.csv");
  std::fprintf(summary,
               "v0_over_va,v0,b_study,b_measured,f_max,f_max_over_knd,time_to_peak,penetration_depth,"
               "stop_time,max_overlap_over_d,run_time\n");
  std::fprintf(summary, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,1\n", v0_over_va, p.v0, p.b_study,
               p.b_measured, truth.f_max, truth.f_max / (p.stiffness_scale * p.d_p),
               truth.f_max_time - truth.impact_time, y0 - y, t, 0.02 + 0.5 * v0_over_va);
  std::fclose(summary);
  return truth;
}

std::vector<SyntheticTruth> write_synthetic_sweep(const std::string& dir, const std::vector<double>& speeds,
                                                  std::uint64_t seed) {
  std::vector<SyntheticTruth> out;
  fs::create_directories(dir);
  FILE* sweep = open(fs::path(dir) / "sweep.csv");
  std::fprintf(sweep,
               "v0_over_va,v0,b_study,b_measured,f_max,f_max_over_knd,time_to_peak,penetration_depth,"
               "stop_time,max_overlap_over_d,run_time\n");
  std::mt19937_64 rng(99);
  std::normal_distribution<double> scatter(0, 0.05);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "run_%02zu", i);
    out.push_back(write_synthetic_run((fs::path(dir) / name).string(), speeds[i], "demo_2d_1000.toml", seed));
    const double f_over = kSweepPrefactor * std::pow(speeds[i], kSweepExponent) * std::exp(scatter(rng));
    std::fprintf(sweep, "%.17g,%.17g,0,0,%.17g,%.17g,0,0,0,%.17g,1\n", speeds[i], out.back().v0, out.back().f_max,
                 f_over, 0.02 + 0.5 * speeds[i]);
  }
  std::fclose(sweep);
  return out;
}

SyntheticFrames::SyntheticFrames(double t_end, std::size_t frames, double anisotropy_peak, double width)
    : t_end_(t_end), frames_(frames), peak_(anisotropy_peak), width_(width) {}

double SyntheticFrames::frame_time(std::size_t frame) const { return t_end_ * frame / (frames_ - 1); }

double SyntheticFrames::anisotropy_at(double t) const {
  if (anisotropy_) return anisotropy_(t);
  return 0.2 + 0.5 * std::exp(-((t - peak_) / width_) * ((t - peak_) / width_));
}

double SyntheticFrames::bottom_displacement_at(double t) const {
  return -bottom_amplitude_ * std::sin(2 * M_PI * t / bottom_period_);
}

Snapshot SyntheticFrames::read(std::size_t frame) const {
  Snapshot s;
  s.dimension = 2;
  s.time = frame_time(frame);
  s.box_lo = {0, 0, 0};
  s.box_hi = {6, 40, 0};
  s.periodic = {true, false, false};
  const double a = anisotropy_at(s.time);
  const std::size_t pairs = 3600;
  const double u = bottom_displacement_at(s.time);
  for (std::size_t k = 0; k < pairs; ++k) {
    // directions evenly spread (every one of the 3600 once; 37 k mod 3600 so that any
    // block of neighbouring pairs spans all directions too), forces f0 (1 + a cos 2(theta - 90 deg))
    const double theta = 2 * M_PI * ((37 * k) % pairs + 0.5) / pairs;
    const double x = 0.5 + 5.0 * (k % 60) / 60.0, y = 0.5 + 8.0 * (k / 60) / 60.0;
    for (int end = 0; end < 2; ++end) {
      s.id.push_back(static_cast<std::int64_t>(s.id.size()));
      s.kind.push_back(ParticleKind::grain);
      s.radius.push_back(0.05);
      s.mass.push_back(0.1);
      const double y_ref = y + end * 0.1 * std::sin(theta);
      const double uy = y_ref < bottom_below_ ? u : 0.0;  // the bottom layers move together
      s.position.insert(s.position.end(), {x + end * 0.1 * std::cos(theta), y_ref + uy, 0.0});
      s.displacement.insert(s.displacement.end(), {0.0, uy, 0.0});
      // dissipation in one cell only: around x in [1, 1.1), y in [2, 2.1) in the last frame
      const bool hot = frame + 1 == frames_ && end == 0 && k == 0;
      s.dissipated.push_back(hot ? 5.0 : 0.0);
    }
    const double f = 1.0 + a * std::cos(2 * (theta - M_PI / 2));
    s.contact_i.push_back(static_cast<std::int32_t>(2 * k + 1));
    s.contact_j.push_back(static_cast<std::int32_t>(2 * k));
    s.force_normal.insert(s.force_normal.end(), {f * std::cos(theta), f * std::sin(theta), 0.0});
    s.force_tangential.insert(s.force_tangential.end(), {0.0, 0.0, 0.0});
    s.overlap.push_back(1e-4);
    s.sliding.push_back(0);
  }
  if (intruder_radius_ > 0) {
    s.id.push_back(static_cast<std::int64_t>(s.id.size()));
    s.kind.push_back(ParticleKind::intruder);
    s.radius.push_back(intruder_radius_);
    s.mass.push_back(13.3);
    s.position.insert(s.position.end(), {intruder_x_, intruder_y_, 0.0});
    s.displacement.insert(s.displacement.end(), {0.0, 0.0, 0.0});
    s.dissipated.push_back(0.0);
  }
  return s;
}

}  // namespace crater::test
