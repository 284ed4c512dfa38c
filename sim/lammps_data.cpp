#include "sim/lammps_data.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/derived_parameters.hpp"

namespace crater {

namespace {
std::string strip_comment(const std::string& s) {
  auto p = s.find('#');
  return p == std::string::npos ? s : s.substr(0, p);
}
bool blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }
}  // namespace

LammpsData read_lammps_data(const std::string& path, int dimension, MassModel model, int intruder_type) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the LAMMPS data file");
  LammpsData out;
  std::string line;
  long lineno = 0;
  long natoms = -1;
  auto fail = [&](const std::string& what) { throw InputError(path + ":" + std::to_string(lineno) + ": " + what); };
  std::getline(in, line);  // title
  ++lineno;
  std::map<std::int64_t, std::size_t> index;
  std::vector<int> types;
  bool seen_atoms = false;
  std::string section;
  while (std::getline(in, line)) {
    ++lineno;
    std::string s = strip_comment(line);
    if (blank(s)) continue;
    std::istringstream ls(s);
    if (section.empty() || (s.find_first_of("0123456789-+.") != s.find_first_not_of(" \t"))) {
      // header line or section keyword
      std::string w1, w2, w3, w4;
      std::istringstream hs(s);
      double a, b;
      if (s.find("atoms") != std::string::npos && s.find("Atoms") == std::string::npos) {
        std::istringstream(s) >> natoms;
        continue;
      }
      if (s.find("xlo") != std::string::npos) { std::istringstream(s) >> a >> b; out.lo[0] = a; out.hi[0] = b; continue; }
      if (s.find("ylo") != std::string::npos) { std::istringstream(s) >> a >> b; out.lo[1] = a; out.hi[1] = b; continue; }
      if (s.find("zlo") != std::string::npos) { std::istringstream(s) >> a >> b; out.lo[2] = a; out.hi[2] = b; continue; }
      if (s.find("atom types") != std::string::npos || s.find("types") != std::string::npos) { section.clear(); continue; }
      hs >> w1;
      if (w1 == "Atoms") { section = "Atoms"; seen_atoms = true; if (line.find('#') != std::string::npos && line.find("sphere") == std::string::npos) fail("Atoms section is not atom_style sphere (expected '# sphere')"); continue; }
      if (w1 == "Velocities") { section = "Velocities"; continue; }
      if (w1 == "Masses" || w1 == "Pair" || w1 == "PairIJ") { section = "skip"; continue; }
      if (!section.empty() && section != "skip") fail("unexpected line in " + section + ": '" + s + "'");
      if (section == "skip") continue;
      fail("unknown header line '" + s + "'");
    }
    if (section == "skip") continue;
    if (section == "Atoms") {
      std::int64_t id; int type; double diam, dens, x[3];
      if (!(ls >> id >> type >> diam >> dens >> x[0] >> x[1] >> x[2]))
        fail("Atoms row needs 'id type diameter density x y z' (atom_style sphere)");
      if (!(diam > 0)) fail("diameter must be > 0");
      if (!(dens > 0)) fail("density must be > 0");
      double r = 0.5 * diam;
      double m;
      if (dimension == 2 && model == MassModel::disc) m = dens * (M_PI * r * r);
      else { m = dens; m *= 4.0 * M_PI / 3.0 * r * r * r; }  // LAMMPS: rmass *= 4.0*MY_PI/3.0 * r*r*r
      if (dimension == 2) x[2] = 0;
      index[id] = out.particles.size();
      out.particles.add(id, type == intruder_type ? ParticleKind::intruder : ParticleKind::grain, r, m, x);
      out.density.push_back(dens);
      types.push_back(type);
    } else if (section == "Velocities") {
      std::int64_t id; double v[3], w[3];
      if (!(ls >> id >> v[0] >> v[1] >> v[2] >> w[0] >> w[1] >> w[2]))
        fail("Velocities row needs 'id vx vy vz wx wy wz'");
      auto it = index.find(id);
      if (it == index.end()) fail("velocity for unknown atom id " + std::to_string(id));
      std::size_t k = it->second;
      for (int d = 0; d < 3; ++d) {
        out.particles.velocity[3 * k + d] = v[d];
        out.particles.omega[3 * k + d] = w[d];
      }
      if (dimension == 2) {
        out.particles.velocity[3 * k + 2] = 0;
        out.particles.omega[3 * k + 0] = out.particles.omega[3 * k + 1] = 0;
      }
    }
  }
  if (!seen_atoms) throw InputError(path + ": no Atoms section");
  if (natoms >= 0 && static_cast<std::size_t>(natoms) != out.particles.size())
    throw InputError(path + ": header says " + std::to_string(natoms) + " atoms, the Atoms section has " +
                     std::to_string(out.particles.size()));
  return out;
}

void write_lammps_data(const std::string& path, const ParticleInit& p, int dimension, MassModel model,
                       const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw InputError(path + ": cannot write the LAMMPS data file");
  std::fprintf(f, "crater bed (atom_style sphere; type 1 grains, type 2 intruder)\n\n%zu atoms\n2 atom types\n\n", p.size());
  std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms # sphere\n\n", lo[0], hi[0], lo[1],
               hi[1], lo[2], hi[2]);
  for (std::size_t k = 0; k < p.size(); ++k) {
    double r = p.radius[k];
    double vol = (dimension == 2 && model == MassModel::disc) ? M_PI * r * r : 4.0 * M_PI / 3.0 * r * r * r;
    std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id[k]),
                 p.kind[k] == ParticleKind::intruder ? 2 : 1, 2.0 * r, p.mass[k] / vol, p.position[3 * k],
                 p.position[3 * k + 1], p.position[3 * k + 2]);
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t k = 0; k < p.size(); ++k)
    std::fprintf(f, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id[k]), p.velocity[3 * k],
                 p.velocity[3 * k + 1], p.velocity[3 * k + 2], p.omega[3 * k], p.omega[3 * k + 1], p.omega[3 * k + 2]);
  std::fclose(f);
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace crater
