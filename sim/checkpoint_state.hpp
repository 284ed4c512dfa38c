#pragma once
// Everything a run needs to restart exactly: written to and read from an HDF5 checkpoint
// by io/checkpoint.cpp. Vectors hold `dimension` components per particle (xy or xyz)
// and spins 1 (2D, z) or 3 (3D) components per particle, in the engine's current order.
#include <cstdint>
#include <functional>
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
  // Periodic image counts, `dimension` per particle (may be empty). When present,
  // reference_position is the reference as the engine holds it, measured on the unwrapped
  // coordinate; when empty (checkpoints of format 1) the images are folded into it, which a
  // restarted run's displacements round differently.
  std::vector<std::int32_t> image;
  // The grains' positions (not the intruder's) when the grain lists were last built, in
  // the engine's order (may be empty): a restart builds the same lists from them, which
  // a bitwise continuation needs (the lists' split into near and far entries fixes the
  // order in which each grain's forces are summed; sim/engine_impl.hpp split_lists).
  std::vector<double> list_position;
  // In memory only, not in the file: each grain's key in the engine's order (its sort cell,
  // or its place in a restored order; grain_halo.hpp), by which a run over MPI ranks puts
  // the grains of its gathered checkpoint in one rank's order (decomposed_engine.cpp).
  std::vector<std::uint64_t> sort_cell;

  // Contact history: one entry per touching pair, keyed by particle ids; shear has
  // `dimension` components, from id_i's side. id_j = -1 for the bottom wall.
  std::vector<std::int64_t> history_id_i, history_id_j;
  std::vector<double> history_shear;

  // Running energy ledger channels (J), so an exact restart continues them: normal and
  // tangential damping, sliding, integration loss; with friction also the sliding
  // channel's running parts (its accumulator, the shear springs' absorbed work, the
  // offset), which a restart takes instead of the folded sum.
  std::vector<double> ledger;

  // For frames that continue bitwise (may be empty): the energy dissipated at each
  // particle's contacts so far (J, the frames' `dissipated`), and the grain-grain dashpot
  // work of the last step not yet added into it, per pair (ids as the history's, J).
  std::vector<double> dissipated;
  std::vector<std::int64_t> damping_id_i, damping_id_j;
  std::vector<double> damping_pending;

  // The records a run's summary reads (when has_records): the intruder's peak upward contact
  // force (N) and its time (s), its lowest centre height (m), and the largest overlap seen
  // (fraction of the smaller diameter, its step, the pair's ids; id_j = -1 the wall).
  bool has_records = false;
  double peak_force = 0, peak_time = 0, lowest = 0;
  double overlap_fraction = 0;
  std::int64_t overlap_step = 0, overlap_id_i = -1, overlap_id_j = -1;

  // A run's own progress, in the run checkpoint DIR/checkpoint.h5 only (run.present):
  // what `crater run --resume` needs besides the engine to continue the run's outputs as
  // if it had never stopped.
  struct RunProgress {
    bool present = false;
    std::string crater_version;       // the binary that wrote it (crater_binary_identity())
    std::string scene_path;           // the scene file the run was started from
    std::int64_t start_step = 0;      // the engine's step at the launch: outputs count from it
    double start_time = 0;            // s, the engine's time then (0 with an intruder: its clock starts at the launch)
    double slow_since = -1;           // s after launch the intruder has been slow since (-1: not slow)
    double energy_initial = 0;        // J, the ledger's total at the launch
    double surface_height = 0;        // m, the intruder's bottom at first touch (the penetration depth's zero)
    bool ledger_kept = true;          // false: a run begun over several MPI ranks, which keeps no energy ledger wherever it goes on
    std::vector<std::int64_t> sink_marks;  // per sink of the scene (scene_sinks order): SnapshotSink::checkpoint()
  } run;

  std::string scene_text;          // the scene TOML that made it
  std::string bed_hash;            // content hash of the bed parameters (hex)
  std::string derived_text;        // the derived parameters as printed
};

// Calls f(array, values per row) for each of s's arrays with a row per particle (grains,
// then the intruder), per grain (list_position, sort_cell: for_each_grain_array) and per
// contact history (for_each_history_array), so that a filter or a reordering of the rows
// misses none.
template <class F>
void for_each_particle_array(CheckpointState& s, F&& f) {
  const std::size_t dim = static_cast<std::size_t>(s.dimension), spin = s.dimension == 2 ? 1 : 3;
  f(s.id, 1); f(s.kind, 1); f(s.radius, 1); f(s.mass, 1); f(s.dissipated, 1);
  f(s.position, dim); f(s.velocity, dim); f(s.force, dim); f(s.reference_position, dim); f(s.image, dim);
  f(s.omega, spin); f(s.torque, spin);
}
template <class F>
void for_each_grain_array(CheckpointState& s, F&& f) {
  f(s.list_position, static_cast<std::size_t>(s.dimension));
  f(s.sort_cell, 1);
}
template <class F>
void for_each_history_array(CheckpointState& s, F&& f) {
  f(s.history_id_i, 1); f(s.history_id_j, 1); f(s.history_shear, static_cast<std::size_t>(s.dimension));
}

// Throws InputError naming the file and what is wrong (truncated, not a checkpoint,
// wrong hash when expected_hash is not empty).
void write_checkpoint(const std::string& path, const CheckpointState& state);
CheckpointState read_checkpoint(const std::string& path, const std::string& expected_hash = "");
// A part of a checkpoint, read one chunk at a time so that the whole is never in memory: the
// grains whose first two coordinates (m) `holds` (a brick's share, sim/brick_share.hpp), the
// intruder, the histories of those grains' contacts and the intruder's with the wall, and the
// grains' places in the whole (sort_cell), so that the part is what BrickShare::keep leaves of
// read_checkpoint's state; the pending dashpot work (the energy ledger's) is left out.
CheckpointState read_checkpoint_part(const std::string& path, const std::string& expected_hash,
                                     const std::function<bool(double, double)>& holds);
// The largest grain radius (m) of a checkpoint, read one chunk at a time.
double checkpoint_max_grain_radius(const std::string& path);

}  // namespace crater
