#pragma once
// The initial bed of a run, from the scene's [bed] source: a LAMMPS data file, a crater
// checkpoint (its bed hash must match the scene's), or a pour prepared once and cached by
// its hash under $CRATER_BED_CACHE (default ~/.cache/crater/beds).
#include <memory>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/engine.hpp"
#include "sim/run_log.hpp"
#include "sim/scene.hpp"

namespace crater {

std::string bed_cache_dir();
// The checkpoint a scene's bed is read from: its file, or its place in the bed cache (pour, pack).
std::string bed_checkpoint_path(const Scene& scene, const DerivedParameters& p);
// Whether the bed is a pour or pack the cache does not hold yet (obtain_bed prepares it).
bool bed_needs_preparing(const Scene& scene, const DerivedParameters& p);
// Returns an engine holding the bed, ready to advance (forces computed), keeping the energy
// ledger if the scene's outputs need it (scene_needs_ledger) and `ledger` allows it (a run
// over several MPI ranks keeps none).
std::unique_ptr<Engine> obtain_bed(const Scene& scene, const DerivedParameters& p, RunLog& log, bool ledger = true);

}  // namespace crater
