#pragma once
// From a validated scene to an engine: the engine parameters, the initial bed (LAMMPS data
// file or checkpoint), and the intruder's placement and launch.
#include <memory>

#include "sim/derived_parameters.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/engine.hpp"
#include "sim/scene.hpp"

namespace crater {

// Verlet skin of the grain list (m): 0.3 D_p; the intruder's list: 1 D_p more.
EngineConfig engine_config(const Scene& scene, const DerivedParameters& p);

// Whether the scene needs contact history (mu > 0 or k_t > 0).
bool scene_has_friction(const Scene& scene);

std::unique_ptr<Engine> make_scene_engine(const Scene& scene, const DerivedParameters& p, const ParticleInit& bed);
// The same with the energy ledger on or off regardless of the scene (bed preparation keeps none).
std::unique_ptr<Engine> make_scene_engine(const Scene& scene, const DerivedParameters& p, const ParticleInit& bed, bool ledger);
// An engine for the scene (ledger on or off) continuing from a saved state.
std::unique_ptr<Engine> restored_scene_engine(const Scene& scene, const DerivedParameters& p, const CheckpointState& state,
                                              bool ledger);
// The ledger costs time in every contact; it is kept when something reads it: energy.csv,
// frames (run.h5, vtu/) that carry the per-grain dissipated energy, or a video of it.
bool scene_needs_ledger(const Scene& scene);

// Initial particles from [bed] source = "lammps_data". Checks that the file's grains fit
// the scene (count, box, diameters).
ParticleInit bed_from_lammps_data(const Scene& scene, const DerivedParameters& p);

struct IntruderPlacement {
  double radius = 0, mass = 0;
  std::array<double, 3> position{}, velocity{};
  double surface_height = 0;   // highest grain top under the intruder's footprint, m
};

// Centre over the middle of the box, a gap of gap_over_dp D_p above the highest grain top
// under its footprint, moving down at V0.
IntruderPlacement place_intruder(const Scene& scene, const DerivedParameters& p, const Snapshot& bed);

}  // namespace crater
