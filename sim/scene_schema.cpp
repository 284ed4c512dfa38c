#include "sim/scene_schema.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "sim/scene.hpp"

namespace crater {
namespace {
using K = KeyType;
constexpr SceneKey kKeys[] = {
  {"scene", "name", K::string, "", "file name", "any text", "Name printed in the log and on video titles."},
  {"scene", "dimension", K::integer, "", "(required)", "2 or 3", "Spatial dimension. 2D: x horizontal, y vertical, spin along z."},
  {"scene", "description", K::string, "", "\"\"", "any text", "Free text kept with the run."},

  {"grains", "count", K::integer, "", "(required)", "1 to 10^8", "Number of grains."},
  {"grains", "diameters", K::number_list, "m", "(required)", "each > 0", "Grain diameters; the smallest is D_p, the study's unit of length."},
  {"grains", "fractions", K::number_list, "", "equal", "each in (0, 1], sum 1", "Number fraction of each diameter."},
  {"grains", "density", K::number, "kg/m^3 (sphere) or kg/m^2 (disc)", "-", "> 0", "Grain density. Give one of density, mass_smallest and mass_per_area_smallest."},
  {"grains", "mass_smallest", K::number, "kg", "-", "> 0", "Mass of the smallest grain, m; fixes the density."},
  {"grains", "mass_per_area_smallest", K::number, "kg/m^2", "-", "> 0", "The study's m_g: mass per unit area of the smallest grain, m / (pi R_p^2); fixes the density (the study's 0.133 is density 1 kg/m^3 with D_p = 0.2 m, sphere mass model)."},
  {"grains", "mass_model", K::string, "", "\"sphere\"", "\"sphere\" or \"disc\" (2D only)", "2D mass and inertia: sphere-in-plane (m = 4/3 pi r^3 rho, I = 2/5 m r^2, LAMMPS default) or disc (m = pi r^2 rho, I = 1/2 m r^2, LAMMPS set density/disc)."},
  {"grains", "seed", K::integer, "", "1", ">= 0", "Seed of the random placement when pouring."},

  {"box", "width", K::number, "m", "(required)", "> max diameter", "Extent along x."},
  {"box", "depth", K::number, "m", "(required in 3D)", "> max diameter", "Extent along y (3D only)."},
  {"box", "height", K::number, "m", "(required)", "> max diameter", "Extent along the vertical (y in 2D, z in 3D); the bottom wall is at 0."},
  {"box", "periodic_x", K::boolean, "", "true", "true or false", "Periodic along x; false puts flat walls at x = 0 and x = width with the contact law."},
  {"box", "periodic_y", K::boolean, "", "true", "true or false", "Periodic along y (3D only); false puts walls at y = 0 and y = depth."},

  {"contact", "law", K::string, "", "\"hooke\"", "\"hooke\" or \"hertz\"", "Contact law: LAMMPS gran/hooke/history or gran/hertz/history."},
  {"contact", "k_n", K::number, "N/m (hooke), Pa (hertz)", "(required)", "> 0", "Normal stiffness."},
  {"contact", "k_t", K::number, "as k_n", "2/7 k_n", ">= 0", "Tangential stiffness."},
  {"contact", "k_t_over_k_n", K::number, "", "2/7", ">= 0", "Tangential stiffness as a fraction of k_n (instead of k_t)."},
  {"contact", "gamma_n", K::number, "1/s (hooke), 1/(s m) (hertz)", "from restitution", ">= 0", "Normal damping; give this or restitution."},
  {"contact", "restitution", K::number, "", "-", "(0, 1]", "Normal restitution e of the smallest pair; sets gamma_n = 2 sqrt(k_n/m_eff)(-ln e)/sqrt(pi^2 + ln^2 e) (Hooke), or by a two-grain collision at the reference speed (Hertz)."},
  {"contact", "gamma_t", K::number, "as gamma_n", "gamma_n", ">= 0", "Tangential damping."},
  {"contact", "gamma_t_over_gamma_n", K::number, "", "1", ">= 0", "Tangential damping as a fraction of gamma_n (instead of gamma_t)."},
  {"contact", "mu", K::number, "", "0.5", ">= 0", "Coulomb friction coefficient. mu = 0 with k_t = 0 runs without contact history."},
  {"contact", "clip_normal_force", K::boolean, "", "false", "true or false", "Clip the damped normal force at zero, so contacts never attract (LAMMPS gran/hooke/history does not). A given restitution is then met by gamma_n from the clipped two-grain collision (crater info shows it)."},
  {"contact", "dashpot", K::string, "", "\"half_step\"", "\"half_step\" or \"full_step\"", "Velocity the normal and tangential dashpots see: \"half_step\" is LAMMPS's v(t + dt/2) (first order in dt when damped: t_col 1.2e-3 short at dt = t_col/50, e = 0.9); \"full_step\" the predicted v(t + dt) = v(t + dt/2) + dt F(t)/(2m), second order (1.6e-4), not LAMMPS (docs/engine.md)."},

  {"gravity", "g", K::number, "m/s^2", "9.8", ">= 0", "Gravity, along -y (2D) or -z (3D)."},

  {"time", "dt", K::number, "s", "dt_over_tcol t_col", "> 0, below the stable limit", "Time step."},
  {"time", "dt_over_tcol", K::number, "", "0.02 (t_col/50)", "(0, 0.5]", "Time step as a fraction of the collision time t_col."},
  {"time", "steps", K::integer, "", "-", ">= 0", "Number of steps to run (or give duration)."},
  {"time", "duration", K::number, "s", "-", ">= 0", "Simulated time to run (or give steps)."},
  {"time", "reference_speed", K::number, "m/s", "V0, else free fall over the box height", "> 0", "Impact speed at which the Hertz collision time is evaluated."},
  {"time", "allow_unstable", K::boolean, "", "false", "true or false", "Accept a dt above the stable limit (stress tests only)."},

  {"intruder", "diameter", K::number, "m", "diameter_over_dp D_p", "> 0", "Intruder diameter."},
  {"intruder", "diameter_over_dp", K::number, "", "10", "> 0", "Intruder diameter in units of D_p."},
  {"intruder", "density", K::number, "as grains.density", "grain density", "> 0", "Intruder density, same convention as the grains."},
  {"intruder", "v0", K::number, "m/s", "-", "> 0", "Launch speed, downward. Give v0 or v0_over_va."},
  {"intruder", "v0_over_va", K::number, "", "-", "> 0", "Launch speed in units of V_a = sqrt(k_n/m_g)."},
  {"intruder", "gap_over_dp", K::number, "", "0.05", ">= 0", "Gap between the intruder and the highest grain under it at launch, in D_p."},
  {"intruder", "rest_speed", K::number, "m/s", "0.02 V0", "> 0", "The intruder is at rest when slower than this ... (the bed rings after the impact: with e = 0.9 the intruder keeps jiggling at about 1% of V0 long after it has stopped penetrating)"},
  {"intruder", "rest_time", K::number, "s", "50 t_col", "> 0", "... for this long."},
  {"intruder", "max_time", K::number, "s", "2", "> 0", "Stop the impact at this time after the launch even if the intruder moves."},
  {"intruder", "position", K::number_list, "m", "automatic", "[x, y] (2D) or [x, y, z] (3D), inside the box", "Centre at launch, instead of over the middle of the box gap_over_dp above the bed (then not given). It may touch or overlap grains, as a LAMMPS input may place it."},
  {"intruder", "velocity", K::number_list, "m/s", "V0 straight down", "[vx, vy] (2D) or [vx, vy, vz] (3D), not all 0", "Launch velocity, instead of v0 or v0_over_va (then not given): V0 = |velocity|."},

  {"bed", "source", K::string, "", "\"pour\"", "\"pour\", \"pack\", \"lammps_data\" or \"checkpoint\"", "Where the initial grains come from: poured in layers, packed at packing_fraction and settled (docs/beds.md), a LAMMPS data file, or a checkpoint."},
  {"bed", "file", K::string, "", "-", "a path, relative to the scene file", "LAMMPS data file (atom_style sphere) or crater checkpoint."},
  {"bed", "layers", K::integer, "", "10", "1 to 10000", "Pouring: number of layers the grains are poured in."},
  {"bed", "settle_time", K::number, "s", "automatic", ">= 0", "Pouring: the longest settling after the last layer; it ends earlier, when the mean force per grain is below 1e-9 of its weight. Automatic: 2000 times the bed's slowest period 4 H/c."},
  {"bed", "packing_fraction", K::number, "", "(required with pack)", "(0.1, 0.9) in 2D, (0.1, 0.7) in 3D", "Pack: the bed's packing fraction below 0.9 of its height. The grains are packed at random to it without gravity, then settled under gravity with the contact law; jammed packings are denser than about 0.84 (2D bidisperse) and 0.64 (3D)."},
  {"bed", "intruder_type", K::integer, "", "none", "1 to the file's atom types", "LAMMPS data file: the atoms of this type are the intruder (one atom), taken as it is (position, velocity, spin, diameter, mass); [intruder] may then hold only rest_speed, rest_time and max_time. Unset: every atom is a grain."},
  {"bed", "pour_mu", K::number, "", "[contact] mu", ">= 0", "Pouring: Coulomb friction coefficient while the grains are poured and settled. 0 pours them frictionless (no shear springs): a denser packing that settles fast; the scene's friction is switched on in the resting bed, before the undisturbed check with the real law."},

  {"output", "interval", K::integer, "steps", "100", ">= 1", "Interval of intruder.csv and energy.csv rows."},
  {"output", "intruder_csv", K::boolean, "", "true", "true or false", "Write intruder.csv (needs an intruder)."},
  {"output", "energy_csv", K::boolean, "", "true", "true or false", "Write energy.csv. With it false, no frames (run.h5, vtu/) and no video of the dissipated energy, the energy ledger is not kept at all, which makes each step cheaper."},
  {"output", "hdf5_interval", K::integer, "steps", "0", ">= 0", "Frame interval of run.h5; 0 writes none."},
  {"output", "vtu_interval", K::integer, "steps", "0", ">= 0", "Frame interval of vtu/; 0 writes none."},
  {"output", "checkpoint_interval", K::integer, "steps", "0", ">= 0", "Steps between the run's checkpoints (DIR/checkpoint.h5), from which crater run --resume DIR continues a run killed (even by SIGKILL) as if it had never stopped; 0 takes one only when Ctrl-C or SIGTERM stops the run."},

  {"guards", "max_overlap", K::number, "", "0.5", "(0, 1]", "Stop when an overlap exceeds this fraction of the smaller diameter."},

  {"video", "view", K::string, "", "(required)", "force-chains, displacement, velocity, quantity, photoelastic", "View rendered into this video."},
  {"video", "file", K::string, "", "VIEW.mp4", "a file name ending in .mp4, no directory; one per [[video]]", "Output file under DIR/videos/."},
  {"video", "interval", K::integer, "steps", "100", ">= 1", "Steps between frames."},
  {"video", "fps", K::integer, "frames/s", "30", "1 to 240", "Frame rate of the video."},
  {"video", "width", K::integer, "pixels", "1920", "even, 16 to 7680", "Frame width."},
  {"video", "height", K::integer, "pixels", "1080", "even, 16 to 4320", "Frame height."},
  {"video", "magnify", K::number, "", "40", "> 0", "Displacement view: arrow magnification."},
  {"video", "quantity", K::string, "", "\"speed\"", "speed, dissipated, pressure", "Quantity view: per-grain quantity to colour by."},
  {"video", "threshold", K::number, "", "0", ">= 0", "Force-chain view: hide contacts with f/<f> below this."},
  {"video", "camera", K::string, "", "\"bed\"", "\"bed\" or \"follow\"", "Fixed on the bed, or following the intruder."},
  {"video", "preset", K::string, "", "\"veryfast\"", kX264Presets, "x264 preset: ultrafast encodes a 1080p frame about 24 ms faster for a file about twice as large (BENCHMARKS.md table 4)."},
};
}  // namespace

std::span<const SceneKey> scene_keys() { return kKeys; }

const SceneKey* find_scene_key(std::string_view section, std::string_view key) {
  for (const auto& k : kKeys)
    if (k.section == section && k.key == key) return &k;
  return nullptr;
}

std::string_view key_type_name(KeyType t) {
  switch (t) {
    case KeyType::number: return "a number";
    case KeyType::integer: return "an integer";
    case KeyType::boolean: return "true or false";
    case KeyType::string: return "a string";
    case KeyType::number_list: return "an array of numbers";
    case KeyType::table_list: return "an array of tables";
  }
  return "?";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace crater
