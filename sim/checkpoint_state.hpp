#pragma once
// Everything a run needs to restart exactly: written to and read from an HDF5 checkpoint
// by io/checkpoint.cpp. Vectors hold `dimension` components per particle (xy or xyz)
// and spins 1 (2D, z) or 3 (3D) components per particle, in the engine's current order.
#include <cstdint>
#include <string>
#include <vector>

namespace crater {

struct CheckpointState {
  int dimension = 2;
  std::int64_t step = 0;
  double time = 0;                 // s
  std::vector<std::int64_t> id;
  std::vector<std::uint8_t> kind;  // ParticleKind
  std::vector<double> radius, mass;
  std::vector<double> position, velocity, omega;  // dimension or spin components each
  std::vector<double> force, torque;              // of the last step, so a restart is bitwise
  std::vector<double> reference_position;         // pre-impact state (may be empty)
  // The grains' positions (not the intruder's) when the grain lists were last built, in
  // the engine's order (may be empty): a restart builds the same lists from them, which
  // a bitwise continuation needs (the lists' split into near and far entries fixes the
  // order in which each grain's forces are summed; sim/engine_impl.hpp split_lists).
  std::vector<double> list_position;

  // Contact history: one entry per touching pair, keyed by particle ids; shear has
  // `dimension` components, from id_i's side. id_j = -1 for the bottom wall.
  std::vector<std::int64_t> history_id_i, history_id_j;
  std::vector<double> history_shear;

  // Running energy ledger channels (J), so an exact restart continues them: normal and
  // tangential damping, sliding, integration loss; with friction also the sliding
  // channel's running parts (its accumulator, the shear springs' absorbed work, the
  // offset), which a restart takes instead of the folded sum.
  std::vector<double> ledger;

  std::string scene_text;          // the scene TOML that made it
  std::string bed_hash;            // content hash of the bed parameters (hex)
  std::string derived_text;        // the derived parameters as printed
};

// Throws InputError naming the file and what is wrong (truncated, not a checkpoint,
// wrong hash when expected_hash is not empty).
void write_checkpoint(const std::string& path, const CheckpointState& state);
CheckpointState read_checkpoint(const std::string& path, const std::string& expected_hash = "");

}  // namespace crater
