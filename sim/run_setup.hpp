#pragma once
// From a validated scene to an engine: the engine parameters, the initial bed (LAMMPS data
// file or checkpoint), and the intruder's placement and launch.
#include <memory>
#include <string>
#include <vector>

#include "sim/derived_parameters.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/engine.hpp"
#include "sim/scene.hpp"

namespace crater {

// A run's Verlet skin of the grain list, in D_p (the intruder's list: 1 D_p more).
constexpr double kRunSkinOverDp = 0.3;
// The engine's parameters for the scene, its lists at skin_over_dp D_p (bed preparation
// takes thinner ones, sim/bed_preparation.cpp).
EngineConfig engine_config(const Scene& scene, const DerivedParameters& p, double skin_over_dp = kRunSkinOverDp);

// Whether the scene needs contact history (mu > 0 or k_t > 0).
bool scene_has_friction(const Scene& scene);

std::unique_ptr<Engine> make_scene_engine(const Scene& scene, const DerivedParameters& p, const ParticleInit& bed);
// The same with the energy ledger on or off regardless of the scene (bed preparation keeps none).
std::unique_ptr<Engine> make_scene_engine(const Scene& scene, const DerivedParameters& p, const ParticleInit& bed, bool ledger);
// An engine for the scene (ledger on or off) continuing from a saved state.
std::unique_ptr<Engine> restored_scene_engine(const Scene& scene, const DerivedParameters& p, const CheckpointState& state,
                                              bool ledger);
// The same two with the engine's parameters given (the scene picks the instantiation).
std::unique_ptr<Engine> make_scene_engine(const Scene& scene, const EngineConfig& config, const ParticleInit& bed);
std::unique_ptr<Engine> restored_scene_engine(const Scene& scene, const EngineConfig& config, const CheckpointState& state);
// The engine's state as a checkpoint of this scene: its text, its bed's hash and its derived
// parameters with it (what read_checkpoint and a resume check it against).
CheckpointState scene_checkpoint(const Engine& engine, const Scene& scene, const DerivedParameters& p);
// The ledger costs time in every contact; it is kept when something reads it: energy.csv,
// frames (run.h5, vtu/) that carry the per-grain dissipated energy, or a video of it.
bool scene_needs_ledger(const Scene& scene);

struct LammpsBed {
  ParticleInit grains;             // the file's grains (its intruder atom, if any, is the scene's [intruder])
  std::vector<std::string> notes;  // how each column and section was read, for the run log
};

// The grains of [bed] source = "lammps_data", read by LAMMPS's conventions (sim/lammps_data.hpp):
// periodic coordinates brought into the box with their image flags, image flags along
// non-periodic directions reset to 0 and, in 2D, vz, wx, wy set to 0 (as LAMMPS and fix
// enforce2d do). Checks that they fit the scene: the periods of the box, the grain count,
// each diameter one of [grains] diameters and each mass the scene's for it (to 1e-9), every
// grain inside the box.
LammpsBed bed_from_lammps_data(const Scene& scene, const DerivedParameters& p);

struct IntruderPlacement {
  double radius = 0, mass = 0;
  std::array<double, 3> position{}, velocity{}, omega{};
  std::int64_t id = -1;        // -1: the engine gives it max grain id + 1
  double surface_height = 0;   // highest grain top under the intruder's footprint, m
  std::string given_by;        // where an explicit position came from ("" for the automatic placement)
};

// Automatic: centre over the middle of the box, a gap of gap_over_dp D_p above the highest
// grain top under its footprint, moving down at V0. [intruder] position / velocity, or the
// data file's intruder atom, replace position and velocity (and give its id and spin).
IntruderPlacement place_intruder(const Scene& scene, const DerivedParameters& p, const Snapshot& bed);

}  // namespace crater
