#include "sim/lammps_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <system_error>

namespace crater {

namespace {

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::size_t k = 0;
  const std::size_t end = std::min(line.find('#'), line.size());
  while (k < end) {
    while (k < end && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
    std::size_t start = k;
    while (k < end && line[k] != ' ' && line[k] != '\t' && line[k] != '\r') ++k;
    if (k > start) out.push_back(line.substr(start, k - start));
  }
  return out;
}

bool parse(const std::string& s, double& v) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
}
bool parse(const std::string& s, std::int64_t& v) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

bool starts_number(const std::string& s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+' || s[0] == '.');
}

// The section keywords LAMMPS data files may hold; the ones atom_style sphere has no use
// for are skipped (their rows are not read).
const std::set<std::string> kSkippedSections = {"Masses", "Pair Coeffs", "PairIJ Coeffs"};
const std::set<std::string> kRefusedSections = {"Bonds", "Angles", "Dihedrals", "Impropers", "Ellipsoids", "Lines",
                                                "Triangles", "Bodies", "Bond Coeffs", "Angle Coeffs",
                                                "Dihedral Coeffs", "Improper Coeffs"};

}  // namespace

std::string exact_text(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::string far_from_periodic_box(char axis, double x, double length) {
  char b[160];
  std::snprintf(b, sizeof b, "%c = %.10g lies more than %.0f periods (%.10g m) from the periodic box", axis, x, kMaxRemapPeriods,
                length);
  return b;
}

double lammps_mass(double density, double radius) {
  double m = density;
  m *= 4.0 * M_PI / 3.0 * radius * radius * radius;  // LAMMPS: rmass *= 4.0*MY_PI/3.0 * r*r*r
  return m;
}

double lammps_density(double mass, double radius) {
  const double d0 = mass / (4.0 * M_PI / 3.0 * radius * radius * radius);  // LAMMPS's write_data
  // The product of d0 and the volume can miss `mass` by an ulp; a density a few ulps away
  // may hit it (not always: where the densities' ulp times the volume exceeds the masses'
  // ulp, some masses are no such product). Keep the closest.
  double best = d0, best_error = std::fabs(lammps_mass(d0, radius) - mass);
  double up = d0, down = d0;
  for (int k = 0; k < 4 && best_error > 0; ++k) {
    up = std::nextafter(up, INFINITY);
    down = std::nextafter(down, 0.0);
    for (double d : {up, down})
      if (const double e = std::fabs(lammps_mass(d, radius) - mass); e < best_error) { best = d; best_error = e; }
  }
  return best;
}

LammpsData read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the LAMMPS data file");
  LammpsData out;
  out.path = path;
  std::string line;
  long lineno = 0;
  auto fail = [&](const std::string& what) { throw InputError(path + ":" + std::to_string(lineno) + ": " + what); };
  std::getline(in, line);  // the title
  ++lineno;
  std::int64_t natoms = -1;
  bool box[3] = {false, false, false};
  std::map<std::int64_t, std::size_t> index;
  std::vector<char> has_velocity;
  std::string section;  // "" in the header
  bool seen_atoms = false, seen_velocities = false;
  int atom_columns = 0;  // 7, or 10 with image flags

  while (std::getline(in, line)) {
    ++lineno;
    const std::vector<std::string> t = tokens(line);
    if (t.empty()) continue;
    if (!starts_number(t[0])) {  // a section keyword
      std::string name = t[0];
      if (t.size() >= 2 && (name == "Pair" || name == "PairIJ" || name == "Bond" || name == "Angle" || name == "Dihedral" ||
                            name == "Improper"))
        name += " " + t[1];
      if (name == "Atoms") {
        if (seen_atoms) fail("a second Atoms section");
        const auto hash = line.find('#');
        if (hash != std::string::npos) {
          const std::vector<std::string> style = tokens(line.substr(hash + 1));
          if (!style.empty() && style[0] != "sphere")
            fail("Atoms section of atom_style " + style[0] + "; crater reads atom_style sphere (id type diameter density x y z)");
        }
        section = "Atoms";
        seen_atoms = true;
      } else if (name == "Velocities") {
        if (!seen_atoms) fail("Velocities before Atoms (LAMMPS needs the atoms first)");
        if (seen_velocities) fail("a second Velocities section");
        section = "Velocities";
        seen_velocities = true;
        has_velocity.assign(out.size(), 0);
      } else if (kSkippedSections.count(name)) {
        section = "skip";
        out.skipped_sections.push_back(name);
      } else if (kRefusedSections.count(name)) {
        fail("section '" + name + "': crater reads atom_style sphere files (Atoms, Velocities)");
      } else {
        fail("unknown section or header line '" + line + "'");
      }
      continue;
    }
    if (section.empty()) {  // header: "N atoms", "N atom types", "lo hi xlo xhi", ...
      const std::string key = t.size() >= 3 ? t[t.size() - 2] + " " + t[t.size() - 1] : t.back();
      if (t.size() == 2 && t[1] == "atoms") {
        if (!parse(t[0], natoms) || natoms < 1) fail("'N atoms' needs a positive integer");
      } else if (t.size() == 3 && key == "atom types") {
        std::int64_t n = 0;
        if (!parse(t[0], n) || n < 1 || n > 1000000) fail("'N atom types' needs an integer from 1");
        out.atom_types = static_cast<int>(n);
      } else if (t.size() == 4 && (key == "xlo xhi" || key == "ylo yhi" || key == "zlo zhi")) {
        const int d = key[0] - 'x';
        if (!parse(t[0], out.lo[d]) || !parse(t[1], out.hi[d]) || !(out.hi[d] > out.lo[d]))
          fail(key + " needs two numbers, the first the smaller");
        box[d] = true;
      } else if (t.size() == 6 && t[3] == "xy") {
        fail("a triclinic box (xy xz yz): crater's box is orthogonal");
      } else if (t.size() == 2 || t.size() == 3 || t.size() == 4) {
        // bonds, angles, ellipsoids ... : only zero counts fit atom_style sphere
        std::int64_t n = 0;
        if (!parse(t[0], n)) fail("unknown header line '" + line + "'");
        if (n != 0) fail("header '" + line + "': crater reads atom_style sphere files (atoms only)");
      } else {
        fail("unknown header line '" + line + "'");
      }
      continue;
    }
    if (section == "skip") continue;
    if (section == "Atoms") {
      if (atom_columns == 0) atom_columns = static_cast<int>(t.size());
      if (t.size() != 7 && t.size() != 10)
        fail("Atoms row has " + std::to_string(t.size()) +
             " columns; atom_style sphere has 7 (id type diameter density x y z) or 10 (with image flags ix iy iz)");
      if (static_cast<int>(t.size()) != atom_columns)
        fail("Atoms row has " + std::to_string(t.size()) + " columns, the first row " + std::to_string(atom_columns) +
             " (image flags on every row or on none)");
      std::int64_t id = 0, type = 0;
      double diameter = 0, density = 0, x[3];
      if (!parse(t[0], id) || id < 1) fail("atom id '" + t[0] + "' must be an integer >= 1");
      if (!parse(t[1], type) || type < 1 || (out.atom_types > 0 && type > out.atom_types))
        fail("atom type '" + t[1] + "' must be an integer from 1 to " + std::to_string(out.atom_types) + " (the header's atom types)");
      if (!parse(t[2], diameter) || !(diameter > 0))
        fail("diameter '" + t[2] + "' must be a number > 0 (a granular bed has no point particles)");
      if (!parse(t[3], density) || !(density > 0)) fail("density '" + t[3] + "' must be a number > 0");
      for (int d = 0; d < 3; ++d)
        if (!parse(t[4 + d], x[d])) fail(std::string("coordinate ") + "xyz"[d] + " '" + t[4 + d] + "' is not a number");
      int im[3] = {0, 0, 0};
      if (t.size() == 10)
        for (int d = 0; d < 3; ++d) {
          std::int64_t v = 0;
          if (!parse(t[7 + d], v) || std::llabs(v) > (1 << 20))
            fail(std::string("image flag i") + "xyz"[d] + " '" + t[7 + d] + "' must be an integer");
          im[d] = static_cast<int>(v);
        }
      if (!index.emplace(id, out.size()).second) fail("atom id " + std::to_string(id) + " appears twice");
      const double r = 0.5 * diameter;  // as LAMMPS: radius = 0.5 * diameter
      out.id.push_back(id);
      out.type.push_back(static_cast<int>(type));
      out.line.push_back(lineno);
      out.radius.push_back(r);
      out.density.push_back(density);
      out.mass.push_back(lammps_mass(density, r));
      for (int d = 0; d < 3; ++d) {
        out.position.push_back(x[d]);
        out.velocity.push_back(0.0);
        out.omega.push_back(0.0);
        out.image.push_back(im[d]);
      }
    } else if (section == "Velocities") {
      if (t.size() != 7) fail("Velocities row needs 7 columns: id vx vy vz wx wy wz (atom_style sphere)");
      std::int64_t id = 0;
      double v[6];
      if (!parse(t[0], id)) fail("atom id '" + t[0] + "' must be an integer");
      for (int k = 0; k < 6; ++k)
        if (!parse(t[1 + k], v[k])) fail("velocity value '" + t[1 + k] + "' is not a number");
      auto it = index.find(id);
      if (it == index.end()) fail("velocity for atom id " + std::to_string(id) + ", which the Atoms section does not hold");
      const std::size_t k = it->second;
      if (has_velocity[k]) fail("a second velocity row for atom id " + std::to_string(id));
      has_velocity[k] = 1;
      for (int d = 0; d < 3; ++d) {
        out.velocity[3 * k + d] = v[d];
        out.omega[3 * k + d] = v[3 + d];
      }
    }
  }
  lineno = 0;
  auto fail_file = [&](const std::string& what) { throw InputError(path + ": " + what); };
  if (!seen_atoms) fail_file("no Atoms section (is this a LAMMPS data file?)");
  if (natoms < 0) fail_file("the header has no 'N atoms' line");
  if (out.atom_types == 0) fail_file("the header has no 'N atom types' line");
  for (int d = 0; d < 3; ++d)
    if (!box[d]) fail_file(std::string("the header has no '") + "xyz"[d] + "lo " + "xyz"[d] + "hi' line");
  if (static_cast<std::size_t>(natoms) != out.size())
    fail_file("the header says " + std::to_string(natoms) + " atoms, the Atoms section holds " + std::to_string(out.size()));
  if (seen_velocities) {
    const auto missing = std::count(has_velocity.begin(), has_velocity.end(), 0);
    if (missing > 0)
      fail_file("the Velocities section misses " + std::to_string(missing) + " of the " + std::to_string(out.size()) +
                " atoms (LAMMPS needs one row per atom)");
  }
  out.image_flags = atom_columns == 10;
  out.velocities = seen_velocities;
  return out;
}

ParticleInit lammps_particles(const LammpsData& d, int dimension, int intruder_type) {
  ParticleInit p;
  for (std::size_t k = 0; k < d.size(); ++k) {
    double x[3], v[3], w[3];
    for (int c = 0; c < 3; ++c) {
      x[c] = d.position[3 * k + c];
      v[c] = d.velocity[3 * k + c];
      w[c] = d.omega[3 * k + c];
    }
    if (dimension == 2) x[2] = v[2] = w[0] = w[1] = 0;
    p.add(d.id[k], d.type[k] == intruder_type ? ParticleKind::intruder : ParticleKind::grain, d.radius[k], d.mass[k], x, v, w);
  }
  p.image = d.image;
  return p;
}

int write_lammps_data(const std::string& path, const ParticleInit& p, const std::array<double, 3>& lo,
                      const std::array<double, 3>& hi) {
  // one type per grain diameter, ascending; the intruder after them
  std::vector<double> diameters;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.kind[k] == ParticleKind::grain) diameters.push_back(2.0 * p.radius[k]);
  std::sort(diameters.begin(), diameters.end());
  diameters.erase(std::unique(diameters.begin(), diameters.end()), diameters.end());
  bool has_intruder = false;
  for (auto k : p.kind) has_intruder |= k == ParticleKind::intruder;
  const int types = static_cast<int>(diameters.size()) + (has_intruder ? 1 : 0);
  auto type_of = [&](std::size_t k) {
    if (p.kind[k] == ParticleKind::intruder) return types;
    return static_cast<int>(std::lower_bound(diameters.begin(), diameters.end(), 2.0 * p.radius[k]) - diameters.begin()) + 1;
  };

  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw InputError(path + ": cannot write the LAMMPS data file");
  auto put = [&](const std::string& text) { std::fputs(text.c_str(), f); };
  put("crater bed, LAMMPS atom_style sphere (read_data; SI units)\n\n");
  put("# density column: mass / (4/3 pi r^3), LAMMPS's convention in 2D too; the mass model (fix nve/sphere\n"
      "# [disc]) is set in the input script, not here. Types:");
  for (std::size_t k = 0; k < diameters.size(); ++k)
    put(std::string(" ").append(std::to_string(k + 1)).append(" = D ").append(exact_text(diameters[k])).append(" m,"));
  if (has_intruder) put(std::string(" ").append(std::to_string(types)).append(" = the intruder,"));
  put(" positions inside the box.\n\n");
  put(std::to_string(p.size()) + " atoms\n" + std::to_string(types) + " atom types\n\n");
  const char* axis[3] = {"xlo xhi", "ylo yhi", "zlo zhi"};
  for (int d = 0; d < 3; ++d) put(exact_text(lo[d]) + " " + exact_text(hi[d]) + " " + axis[d] + "\n");
  put("\nAtoms # sphere\n\n");
  const bool images = p.image.size() == 3 * p.size();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double r = p.radius[k];
    std::string row = std::to_string(p.id[k]) + " " + std::to_string(type_of(k)) + " " + exact_text(2.0 * r) + " " +
                      exact_text(lammps_density(p.mass[k], r));
    for (int d = 0; d < 3; ++d) row.append(" ").append(exact_text(p.position[3 * k + d]));
    for (int d = 0; d < 3; ++d) row.append(" ").append(std::to_string(images ? p.image[3 * k + d] : 0));
    put(row + "\n");
  }
  put("\nVelocities\n\n");
  for (std::size_t k = 0; k < p.size(); ++k) {
    std::string row = std::to_string(p.id[k]);
    // appended piece by piece: " " + std::string&& trips GCC 12's -Wrestrict false positive
    for (int d = 0; d < 3; ++d) row.append(" ").append(exact_text(p.velocity[3 * k + d]));
    for (int d = 0; d < 3; ++d) row.append(" ").append(exact_text(p.omega[3 * k + d]));
    put(row + "\n");
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write the LAMMPS data file (disk full?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(path + ": cannot write the LAMMPS data file");
  return types;
}

}  // namespace crater
