// crater prepare SCENE -o DIR: make the scene's bed (poured or packed), verify it, and save it.
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "analysis/fabric_tensor.hpp"
#include "app/bed_source.hpp"
#include "app/command.hpp"
#include "app/mpi_ranks.hpp"
#include "app/run_directory.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/interrupt.hpp"
#include "sim/lammps_data.hpp"
#include "sim/lammps_input_script.hpp"
#include "sim/run_setup.hpp"

namespace crater {

namespace {

// "1,2,5" or "1-3" (or both, "1-3,7"): seeds for independent beds of one protocol.
std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> out;
  std::stringstream ss(text);
  std::string item;
  auto number = [&](const std::string& t) {
    char* end = nullptr;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || !end || *end || v < 0)
      throw InputError("--seeds " + text + ": '" + item + "' is not a seed (give integers >= 0, e.g. 1,2,3 or 1-5)");
    return static_cast<std::uint64_t>(v);
  };
  while (std::getline(ss, item, ',')) {
    const auto dash = item.find('-', 1);
    if (dash == std::string::npos) { out.push_back(number(item)); continue; }
    const std::uint64_t a = number(item.substr(0, dash)), b = number(item.substr(dash + 1));
    if (b < a || b - a >= 1000) throw InputError("--seeds " + text + ": '" + item + "' must be A-B with A <= B, at most 1000 seeds");
    for (std::uint64_t k = a; k <= b; ++k) out.push_back(k);
  }
  if (out.empty()) throw InputError("--seeds needs a list, e.g. 1,2,3 or 1-5");
  return out;
}

struct PreparedBed {
  BedReport report;
  analysis::Anisotropy fabric;
  std::uint64_t seed = 0;
  std::string hash;
};

const char* kReportHeader =
    "seed,grains,height_over_dp,packing_fraction,coordination,a_n,theta_f_deg,mean_force_ratio,largest_force_ratio,mean_torque_ratio,"
    "at_round_off_floor,largest_check_move_over_dp,steps,seconds,bed_hash";

std::string report_row(const PreparedBed& b, std::int64_t grains) {
  char buf[512];
  const BedReport& r = b.report;
  std::snprintf(buf, sizeof buf, "%llu,%lld,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%.6g,%lld,%.1f,%s", static_cast<unsigned long long>(b.seed),
                static_cast<long long>(grains), r.height_over_dp, r.packing_fraction, r.coordination, b.fabric.a_n, b.fabric.theta_f_deg,
                r.mean_force_ratio, r.largest_force_ratio, r.mean_torque_ratio, r.at_round_off_floor ? 1 : 0, r.max_check_move_over_dp,
                static_cast<long long>(r.steps), r.seconds, b.hash.c_str());
  return buf;
}

// One bed into `dir`: prepared, checked, written (bed.data, bed.h5, bed_report.csv) and cached.
PreparedBed prepare_into(const Scene& scene, const std::string& dir, bool quiet) {
  const DerivedParameters p = derive_parameters(scene);
  const std::size_t cleared = prepare_run_directory(dir);
  write_text_file(dir + "/scene.toml", scene.source_text);
  RunLog log(dir + "/log.txt", quiet);
  log.line(describe(scene, p));
  log_cleared(log, cleared, dir);
  PreparedBed out;
  out.seed = scene.grains.seed;
  std::unique_ptr<Engine> engine;
  try {
    engine = prepare_bed(scene, p, log, out.report);
  } catch (const RunError& e) {  // a guard, or Ctrl-C / SIGTERM: no bed file that could pass for one
    record_stop(log, dir, "prepare", e.what(), "; no bed written");
    throw;
  }
  log.line(describe(out.report));
  Snapshot snap;
  SnapshotFields f;
  f.velocities = true;
  f.spins = true;
  engine->snapshot(f, snap);
  try {
    out.fabric = analysis::force_anisotropy(analysis::grain_contact_forces(out.report.bed), scene.dimension);
    log.printf("bed fabric: normal-force anisotropy a_n = %.4f, principal direction theta_f = %.2f deg above the horizontal "
               "(%zu grain contacts; docs/analysis.md)",
               out.fabric.a_n, out.fabric.theta_f_deg, out.fabric.contacts);
  } catch (const std::invalid_argument& e) {
    log.printf("bed fabric: none (%s)", e.what());
  }
  ParticleInit bed;
  for (std::size_t k = 0; k < snap.particle_count(); ++k)
    bed.add(snap.id[k], snap.kind[k], snap.radius[k], snap.mass[k], &snap.position[3 * k], &snap.velocity[3 * k], &snap.omega[3 * k]);
  std::array<double, 3> lo = snap.box_lo, hi = snap.box_hi;
  if (scene.dimension == 2) { lo[2] = -0.5 * p.d_max; hi[2] = 0.5 * p.d_max; }
  lo[scene.dimension - 1] = -p.d_max;  // LAMMPS needs the atoms inside its box; the wall stays at 0
  write_lammps_data(dir + "/bed.data", bed, lo, hi);
  log.printf("wrote %s/bed.data (LAMMPS atom_style sphere, one atom type per diameter; density column mass / (4/3 pi r^3), "
             "LAMMPS's convention in 2D too; the bottom wall is at 0)", dir.c_str());
  const long lammps_steps = p.steps > 0 ? static_cast<long>(p.steps) : static_cast<long>(out.report.check_steps);
  write_text_file(dir + "/bed.in", lammps_bed_input(scene, p, "bed.data", lammps_steps));
  log.printf("wrote %s/bed.in (LAMMPS input continuing the bed: lmp -in bed.in [-var steps N], %ld steps by default)", dir.c_str(),
             lammps_steps);
  if (const std::string diff = lammps_differences(scene); !diff.empty()) log.line("bed.in: not as in crater: " + diff);
  const CheckpointState st = scene_checkpoint(*engine, scene, p);
  out.hash = st.bed_hash;
  write_checkpoint(dir + "/bed.h5", st);
  log.printf("wrote %s/bed.h5 (checkpoint with contact history, bed hash %s)", dir.c_str(), st.bed_hash.c_str());
  write_text_file(dir + "/bed_report.csv", std::string(kReportHeader) + "\n" + report_row(out, p.grain_count) + "\n");
  if (out.report.max_check_move_over_dp <= 1e-6) {
    std::filesystem::create_directories(bed_cache_dir());
    const std::string cached = bed_cache_dir() + "/" + st.bed_hash + ".h5";
    write_checkpoint(cached, st);
    log.printf("cached as %s (crater run of a scene with this bed reuses it)", cached.c_str());
  }
  return out;
}

}  // namespace

int cmd_prepare(const std::vector<std::string>& args) {
  install_interrupt_handlers();  // Ctrl-C / SIGTERM stop between steps, outputs closed
  std::string scene_path, dir;
  std::vector<std::uint64_t> seeds;
  int threads = 0;
  bool quiet = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& s = args[k];
    if (s == "-o") { if (k + 1 >= args.size()) throw InputError("-o needs a directory"); dir = args[++k]; }
    else if (s == "--threads") {
      if (k + 1 >= args.size()) throw InputError("--threads needs a value");
      char* end = nullptr;
      long t = std::strtol(args[++k].c_str(), &end, 10);
      if (!end || *end || t < 1 || t > 256) throw InputError("--threads " + args[k] + ": must be an integer from 1 to 256");
      threads = static_cast<int>(t);
    } else if (s == "--seeds") {
      if (k + 1 >= args.size()) throw InputError("--seeds needs a list, e.g. 1,2,3 or 1-5");
      seeds = parse_seeds(args[++k]);
    } else if (s == "--quiet") quiet = true;
    else if (!s.empty() && s[0] == '-') throw InputError("unknown option '" + s + "'; see crater prepare --help");
    else if (scene_path.empty()) scene_path = s;
    else throw InputError("unexpected argument '" + s + "'");
  }
  if (scene_path.empty() || dir.empty()) throw InputError("usage: crater prepare SCENE.toml -o DIR");
  const Scene scene = load_scene(scene_path);
  derive_parameters(scene);  // a bad scene stops here, before any directory is made
  if (threads > 0) omp_set_num_threads(threads);
  if (seeds.empty() && ranks::size() > 1)
    throw InputError("one bed is prepared on one rank (the domain decomposition does not run the preparation's FIRE and held grains): start crater prepare without "
                     "mpirun, its OpenMP threads use the node's cores, or give --seeds to spread several beds over the " +
                     std::to_string(ranks::size()) + " ranks");
  if (seeds.empty()) {
    const PreparedBed b = prepare_into(scene, dir, quiet);
    return b.report.max_check_move_over_dp <= 1e-6 ? kExitOk : kExitRunFailed;
  }
  // Under MPI (app/mpi_ranks.hpp) the seeds go round the ranks (beds of one protocol cost
  // alike); rank 0 writes beds.csv, the other ranks' rows gathered when all are done.
  std::filesystem::create_directories(dir);
  std::string table = std::string(kReportHeader) + "\n";
  std::vector<std::string> rows(seeds.size());
  std::string mine;  // "index row" lines of this rank's beds
  bool all_pass = true;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(ranks::size())) != ranks::rank()) continue;
    const std::uint64_t seed = seeds[i];
    const std::string text = scene_text_with_key(scene.source_text, "grains", "seed", std::to_string(seed), {"seed"}, "crater prepare --seeds");
    const Scene realisation = parse_scene(text, scene.path);
    const PreparedBed b = prepare_into(realisation, dir + "/seed-" + std::to_string(seed), quiet || !ranks::root());
    all_pass = all_pass && b.report.max_check_move_over_dp <= 1e-6;
    rows[i] = report_row(b, scene.grains.count);
    mine += std::to_string(i) + " " + rows[i] + "\n";
    if (ranks::size() == 1) {
      table += rows[i] + "\n";
      write_text_file(dir + "/beds.csv", table);  // rewritten after each bed: a stopped series keeps the finished rows
    }
  }
  if (ranks::size() == 1) return all_pass ? kExitOk : kExitRunFailed;
  const std::vector<std::string> gathered = ranks::gather(std::string(all_pass ? "1" : "0") + "\n" + mine);
  int status = kExitOk;
  if (ranks::root()) {
    for (const std::string& part : gathered) {
      std::istringstream in(part);
      std::string line;
      std::getline(in, line);
      if (line != "1") status = kExitRunFailed;
      while (std::getline(in, line)) {
        const std::size_t space = line.find(' ');
        rows[std::stoul(line.substr(0, space))] = line.substr(space + 1);
      }
    }
    for (const std::string& row : rows) table += row + "\n";
    write_text_file(dir + "/beds.csv", table);
  }
  return ranks::broadcast(status);
}

}  // namespace crater
