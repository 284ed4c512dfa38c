#include "bench/lammps_reference.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>  // environ

#include "sim/lammps_input_script.hpp"

namespace crater::testing {

bool lammps_available() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

std::string lammps_input(const LammpsRun& r) {
  LammpsPhysics ph;
  ph.dimension = r.dimension;
  ph.law = r.law;
  ph.mass_model = r.mass_model;
  ph.config = r.config;
  std::ostringstream o;
  o << lammps_setup_commands(ph, r.multi);
  if (r.ranks == 2) o << "processors 2 1 1\n";
  o << "read_data " << r.data_file << "\n";
  o << lammps_physics_commands(ph, true);
  o << "compute wf all reduce sum f_wall[2] f_wall[3] f_wall[4]\n";
  o << "thermo_style custom step atoms c_wf[1] c_wf[2] c_wf[3]\nthermo_modify format float %.17g\nthermo " << r.steps << "\n";
  if (r.final_dump) o << final_dump_commands(r.steps);
  o << r.extra;
  o << "run " << r.steps << "\n";
  return o.str();
}

std::string final_dump_commands(long steps) {
  return "dump out all custom " + std::to_string(steps) + " final.dump id x y z vx vy vz omegax omegay omegaz fx fy fz mass diameter\n" +
         "dump_modify out format float %.17g sort id\n";
}

LammpsResult run_lammps(const LammpsRun& r) {
  return run_lammps_input(lammps_input(r), r.work_dir, r.steps, r.ranks, r.final_dump);
}

LammpsResult run_lammps_input(const std::string& input, const std::string& work_dir, long steps, int ranks, bool final_dump) {
  namespace fs = std::filesystem;
  fs::create_directories(work_dir);
  {
    std::ofstream(fs::path(work_dir) / "in.crater") << input;
  }
  // a caller that is itself an MPI rank (the parity test under mpirun) hands its launcher's
  // variables down, with which LAMMPS's own MPI start-up fails: LAMMPS starts without them
  const bool under_mpi = std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
  std::string clean;
  if (under_mpi) {
    clean = "env";
    for (char** e = environ; *e != nullptr; ++e) {
      const std::string v(*e), name = v.substr(0, v.find('='));
      if (name.rfind("OMPI_", 0) == 0 || name.rfind("PMIX_", 0) == 0 || name.rfind("PMI_", 0) == 0 || name.rfind("OPAL_", 0) == 0)
        clean += " -u " + name;
    }
    clean += " ";
  }
  std::string cmd = "cd '" + work_dir + "' && " + clean +
                    (ranks > 1 ? "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " : std::string()) +
                    "lmp -in in.crater -log log.lammps -screen none > lmp.out 2>&1";
  int st = std::system(cmd.c_str());
  LammpsResult res;
  {
    std::ifstream lf(fs::path(work_dir) / "log.lammps");
    std::stringstream ss;
    ss << lf.rdbuf();
    res.log = ss.str();
  }
  if (st != 0) throw std::runtime_error("lmp failed:\n" + res.log);
  // thermo: last row holds the wall contact force sum (force on the grains by the wall)
  {
    std::istringstream ls(res.log);
    std::string line;
    bool in_thermo = false;
    while (std::getline(ls, line)) {
      if (line.find("Step") != std::string::npos && line.find("c_wf[1]") != std::string::npos) { in_thermo = true; continue; }
      if (in_thermo) {
        if (line.rfind("Loop time", 0) == 0) {
          in_thermo = false;
          std::sscanf(line.c_str(), "Loop time of %lf", &res.loop_seconds);
          continue;
        }
        long step, atoms;
        double a, b, c;
        if (std::sscanf(line.c_str(), "%ld %ld %lf %lf %lf", &step, &atoms, &a, &b, &c) == 5 && step == steps) {
          res.wall_force = {-a, -b, -c};
        }
      }
    }
  }
  std::ifstream df(fs::path(work_dir) / "final.dump");
  std::string line;
  long want_step = -1;
  while (std::getline(df, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) { std::getline(df, line); want_step = std::stol(line); continue; }
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      if (want_step != steps) continue;
      while (std::getline(df, line)) {
        if (line.rfind("ITEM:", 0) == 0) break;
        std::istringstream ls(line);
        long long id;
        LammpsAtom a{};
        ls >> id >> a.x[0] >> a.x[1] >> a.x[2] >> a.v[0] >> a.v[1] >> a.v[2] >> a.w[0] >> a.w[1] >> a.w[2] >> a.f[0] >> a.f[1] >> a.f[2] >> a.mass >> a.diameter;
        res.atoms[id] = a;
      }
    }
  }
  if (res.atoms.empty() && final_dump) throw std::runtime_error("no final dump from lmp:\n" + res.log);
  return res;
}

}  // namespace crater::testing
