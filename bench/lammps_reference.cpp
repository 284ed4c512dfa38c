#include "bench/lammps_reference.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace crater::testing {

bool lammps_available() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

std::string lammps_input(const LammpsRun& r) {
  const auto& c = r.config;
  std::ostringstream o;
  o.precision(17);
  const bool d2 = r.dimension == 2;
  const char* style = r.law == ContactLaw::hooke ? "hooke/history" : "hertz/history";
  o << "units si\ndimension " << r.dimension << "\natom_style sphere\n";
  o << "boundary " << (c.periodic[0] ? "p" : "f") << " " << (d2 ? "f" : (c.periodic[1] ? "p" : "f")) << " "
    << (d2 ? "p" : "f") << "\n";
  // neighbor before comm_modify: LAMMPS checks that mode multi has multi neighbour lists
  o << "neighbor " << c.skin << (r.multi ? " multi" : " bin") << "\nneigh_modify delay 0 every 1 check yes\n";
  o << (r.multi ? "comm_modify mode multi vel yes\n" : "comm_modify vel yes\n");
  if (r.ranks == 2) o << "processors " << (d2 ? "2 1 1" : "2 1 1") << "\n";
  o << "read_data " << r.data_file << "\n";
  if (r.mass_model == MassModel::disc) o << "set group all density/disc " << r.disc_density << "\n";
  o << "pair_style gran/" << style << " " << c.k_n << " " << c.k_t << " " << c.gamma_n << " " << c.gamma_t << " "
    << c.mu << " 1\npair_coeff * *\n";
  o << "timestep " << c.dt << "\n";
  o << "fix integ all nve/sphere" << (r.mass_model == MassModel::disc ? " disc" : "") << "\n";
  if (c.gravity > 0) o << "fix grav all gravity " << c.gravity << " vector 0 " << (d2 ? "-1 0" : "0 -1") << "\n";
  o << "fix wall all wall/gran " << style << " " << c.k_n << " " << c.k_t << " " << c.gamma_n << " " << c.gamma_t << " "
    << c.mu << " 1 " << (d2 ? "yplane" : "zplane") << " " << c.box_lo[d2 ? 1 : 2] << " NULL contacts\n";
  if (d2) o << "fix e2d all enforce2d\n";
  o << "compute wf all reduce sum f_wall[2] f_wall[3] f_wall[4]\n";
  o << "thermo_style custom step atoms c_wf[1] c_wf[2] c_wf[3]\nthermo_modify format float %.17g\nthermo " << r.steps << "\n";
  if (r.final_dump) {
    o << "dump out all custom " << r.steps << " final.dump id x y z vx vy vz omegax omegay omegaz fx fy fz\n";
    o << "dump_modify out format float %.17g sort id\n";
  }
  o << r.extra;
  o << "run " << r.steps << "\n";
  return o.str();
}

LammpsResult run_lammps(const LammpsRun& r) {
  namespace fs = std::filesystem;
  fs::create_directories(r.work_dir);
  {
    std::ofstream(fs::path(r.work_dir) / "in.crater") << lammps_input(r);
  }
  std::string cmd = "cd '" + r.work_dir + "' && " +
                    (r.ranks > 1 ? "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(r.ranks) + " " : std::string()) +
                    "lmp -in in.crater -log log.lammps -screen none > lmp.out 2>&1";
  int st = std::system(cmd.c_str());
  LammpsResult res;
  {
    std::ifstream lf(fs::path(r.work_dir) / "log.lammps");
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
        if (std::sscanf(line.c_str(), "%ld %ld %lf %lf %lf", &step, &atoms, &a, &b, &c) == 5 && step == r.steps) {
          res.wall_force = {-a, -b, -c};
        }
      }
    }
  }
  std::ifstream df(fs::path(r.work_dir) / "final.dump");
  std::string line;
  long want_step = -1;
  while (std::getline(df, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) { std::getline(df, line); want_step = std::stol(line); continue; }
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      if (want_step != r.steps) continue;
      while (std::getline(df, line)) {
        if (line.rfind("ITEM:", 0) == 0) break;
        std::istringstream ls(line);
        long long id;
        LammpsAtom a{};
        ls >> id >> a.x[0] >> a.x[1] >> a.x[2] >> a.v[0] >> a.v[1] >> a.v[2] >> a.w[0] >> a.w[1] >> a.w[2] >> a.f[0] >> a.f[1] >> a.f[2];
        res.atoms[id] = a;
      }
    }
  }
  if (res.atoms.empty() && r.final_dump) throw std::runtime_error("no final dump from lmp:\n" + res.log);
  return res;
}

}  // namespace crater::testing
