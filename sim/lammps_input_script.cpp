#include "sim/lammps_input_script.hpp"

#include <sstream>

#include "sim/lammps_data.hpp"
#include "sim/run_setup.hpp"

namespace crater {

namespace {
const auto& x = exact_text;  // every number as the shortest text that reads back exactly
// "k_n k_t gamma_n gamma_t mu 1": the arguments pair gran/* and fix wall/gran share
// (dampflag 1: tangential damping on).
std::string law_arguments(const LammpsPhysics& ph) {
  const auto& c = ph.config;
  std::ostringstream o;
  o << (ph.law == ContactLaw::hooke ? "hooke/history " : "hertz/history ") << x(c.k_n) << " " << x(c.k_t) << " " << x(c.gamma_n)
    << " " << x(c.gamma_t) << " " << x(c.mu) << " 1";
  return o.str();
}
}  // namespace

std::string lammps_setup_commands(const LammpsPhysics& ph, bool multi) {
  const auto& c = ph.config;
  const bool d2 = ph.dimension == 2;
  std::ostringstream o;
  o << "units si\ndimension " << ph.dimension << "\natom_style sphere\n";
  // 2D: z is periodic (LAMMPS requires it); the vertical is fixed, with the wall at its bottom
  o << "boundary " << (c.periodic[0] ? "p" : "f") << " " << (d2 ? "fm" : (c.periodic[1] ? "p" : "f")) << " " << (d2 ? "p" : "fm")
    << "\n";
  // neighbor before comm_modify: LAMMPS checks that mode multi has multi neighbour lists
  o << "neighbor " << x(c.skin) << (multi ? " multi" : " bin") << "\nneigh_modify delay 0 every 1 check yes\n";
  o << (multi ? "comm_modify mode multi vel yes\n" : "comm_modify vel yes\n");
  return o.str();
}

std::string lammps_physics_commands(const LammpsPhysics& ph, bool wall_contacts) {
  const auto& c = ph.config;
  const bool d2 = ph.dimension == 2;
  const int v = ph.dimension - 1;
  const std::string law = law_arguments(ph);
  std::ostringstream o;
  o << "pair_style gran/" << law << (c.clip_normal_force ? " limit_damping" : "") << "\npair_coeff * *\n";
  o << "timestep " << x(c.dt) << "\n";
  o << "fix integrate all nve/sphere" << (ph.mass_model == MassModel::disc ? " disc" : "") << "\n";
  if (c.gravity > 0) o << "fix gravity all gravity " << x(c.gravity) << " vector 0 " << (d2 ? "-1 0" : "0 -1") << "\n";
  o << "fix wall all wall/gran " << law << " " << (d2 ? "yplane" : "zplane") << " " << x(c.box_lo[v]) << " NULL"
    << (wall_contacts ? " contacts" : "") << "\n";
  for (int d = 0; d < v; ++d)
    if (!c.periodic[d])
      o << "fix side_" << "xy"[d] << " all wall/gran " << law << " " << "xy"[d] << "plane " << x(c.box_lo[d]) << " " << x(c.box_hi[d]) << "\n";
  if (d2) o << "fix plane all enforce2d\n";
  return o.str();
}

LammpsPhysics lammps_physics(const Scene& s, const DerivedParameters& p) {
  LammpsPhysics ph;
  ph.dimension = s.dimension;
  ph.law = s.contact.law;
  ph.mass_model = s.grains.mass_model;
  ph.config = engine_config(s, p);
  return ph;
}

std::string lammps_differences(const Scene& s) {
  std::string out;
  if (s.contact.clip_normal_force)
    out += "[contact] clip_normal_force: pair limit_damping clips the grain contacts, but LAMMPS 29Sep2021's fix wall/gran "
           "cannot: its wall contacts are not clipped. ";
  if (s.contact.full_step_dashpot)
    out += "[contact] dashpot = \"full_step\" has no LAMMPS equivalent: LAMMPS's dashpots see the half-step velocity. ";
  if (!out.empty()) out.pop_back();
  return out;
}

std::string lammps_bed_input(const Scene& s, const DerivedParameters& p, const std::string& data_file, long steps) {
  const LammpsPhysics ph = lammps_physics(s, p);
  std::ostringstream o;
  o << "# LAMMPS input continuing the crater bed in " << data_file << " (scene: " << s.name << ").\n"
    << "# Run: lmp -in bed.in [-var steps N]   (LAMMPS 29Sep2021 with GRANULAR; SI units)\n"
    << "# The parameters are the scene's as crater derives them (crater info shows them); the data file's\n"
    << "# density column is mass / (4/3 pi r^3) in 2D too, as read_data expects: do not `set density` again.\n";
  const std::string diff = lammps_differences(s);
  if (!diff.empty()) o << "# Not as in crater: " << diff << "\n";
  o << "variable steps index " << steps << "\n";
  o << lammps_setup_commands(ph);
  o << "read_data " << data_file << "\n";
  o << lammps_physics_commands(ph);
  const long every = steps >= 10 ? steps / 10 : 1;
  o << "thermo_style custom step atoms ke\nthermo_modify format float %.10g\nthermo " << every << "\n";
  o << "run ${steps}\n";
  return o.str();
}

}  // namespace crater
