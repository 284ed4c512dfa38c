#pragma once
// The DEM engine behind a dimension- and law-free interface. make_engine() picks one of the
// instantiations Engine<Dim, Law, Friction> (engine_impl.hpp), so the inner loops carry no
// branch for what a scene does not use.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "sim/checkpoint_state.hpp"
#include "sim/grain_halo.hpp"
#include "sim/energy_ledger.hpp"
#include "sim/engine_config.hpp"
#include "sim/particle_init.hpp"
#include "sim/scene.hpp"
#include "sim/snapshot.hpp"

namespace crater {

// The intruder's state, 3 components (z = 0 in 2D).
struct BodyState {
  bool present = false;
  std::array<double, 3> position{}, velocity{}, force{};  // m, m/s, N (contact force only: grains and wall)
  std::array<double, 3> total_force{};  // N, contact force + gravity m g (what LAMMPS's fcm() of its group sums)
  double radius = 0, mass = 0;
  double peak_force = 0;       // largest upward (against gravity) contact force so far, N
  double peak_time = 0;        // s
  double lowest = 0;           // lowest centre height reached so far, m
};

// Largest overlap seen, relative to the smaller diameter of the pair.
struct OverlapRecord {
  double fraction = 0;
  std::int64_t step = 0;
  std::int64_t id_i = -1, id_j = -1;  // id_j = -1: the wall
};

class Engine {
 public:
  virtual ~Engine() = default;
  // Forces of the initial state without advancing history (LAMMPS's set-up). Call once
  // before advance() and after restore().
  virtual void setup() = 0;
  // n velocity-Verlet steps. Throws RunError when a guard trips.
  virtual void advance(std::int64_t n) = 0;
  virtual std::int64_t step() const = 0;
  virtual double time() const = 0;
  virtual int dimension() const = 0;
  virtual std::size_t particle_count() const = 0;  // grains + intruder

  // The particles and the fields asked for (dissipated only while the energy ledger is
  // kept). Under a halo (set_halo): every grain the rank holds, owned and ghosts
  // (GrainHalo::owned() tells which), then the intruder, and the contacts of its owned grains.
  virtual void snapshot(const SnapshotFields& fields, Snapshot& out) const = 0;
  virtual EnergyLedger energy() const = 0;
  virtual BodyState intruder() const = 0;
  virtual std::array<double, 3> wall_force() const = 0;  // force of the grains on the bottom wall, N
  virtual OverlapRecord largest_overlap() const = 0;
  virtual std::int64_t rebuild_count() const = 0;

  // Displacements are measured from the state at this call (the pre-impact reference).
  virtual void set_reference() = 0;
  // time() counts from this step on (0 now): an impact's clock starts at the launch.
  virtual void reset_clock() = 0;
  // Adds the intruder (kind intruder) at position with velocity and spin omega (rad/s; 2D:
  // its z component); id < 0 gives it max grain id + 1 (an id a grain holds is refused).
  virtual void add_intruder(double radius, double mass, const std::array<double, 3>& position,
                            const std::array<double, 3>& velocity, std::int64_t id = -1,
                            const std::array<double, 3>& omega = {}) = 0;
  // Sets every grain's velocity and spin to zero (bed preparation).
  virtual void freeze_grains() = 0;
  // Scales every grain velocity and spin by factor (bed preparation damping).
  virtual void scale_grain_velocities(double factor) = 0;
  // Bed preparation only: Cundall's local non-viscous damping, each grain's force (and
  // torque) component scaled by 1 - alpha sign(f v) before it is applied. alpha = 0 is
  // none (the default, and LAMMPS's integrator); it vanishes with the net force, so the
  // packing it relaxes to is static under the real law.
  virtual void set_local_damping(double alpha) = 0;
  // Bed preparation only: FIRE relaxation (Bitzek et al., PRL 97, 170201, 2006) at the fixed
  // dt: after each step the grain velocities are turned towards the net forces (gravity
  // included) by a mixing factor that grows while the power F.v stays positive; when it
  // turns negative every grain and spin is stopped. It ends in the same static packings as
  // damped dynamics, in far fewer steps when the bed creeps.
  virtual void set_fire_relaxation(bool on) = 0;
  // Bed preparation only: only the grains of these ids move, every other stays where it is
  // (now and after each step its velocity, spin, force and torque are zeroed:
  // snapshots and checkpoints then show it with no force). Empty: every grain moves (the default).
  virtual void set_mobile_grains(const std::vector<std::int64_t>& ids) = 0;
  // Largest grain speed (m/s), the sums of |F| and |torque|/r over grains (N), the largest |F| (N).
  virtual std::array<double, 4> grain_motion_stats() const = 0;

  // The exact state: restore() leaves the engine ready to advance (no setup() needed) and
  // the continued run is bitwise identical to one never stopped.
  virtual CheckpointState checkpoint() const = 0;
  virtual void restore(const CheckpointState& state) = 0;

  // A run over several MPI ranks (brick_decomposition.hpp): from the next list build on, the
  // engine keeps the grains the halo gives it, integrates them all but reads the ghosts'
  // state from their owners every step, and sums the intruder's and the wall's forces over
  // the owned grains of every rank. Call before setup(), with the same particles on every
  // rank; checkpoint() then holds this rank's owned grains, snapshot() its owned grains and
  // ghosts. Not with the energy ledger, FIRE or held grains (their sums over all grains are
  // not distributed).
  virtual void set_halo(GrainHaloBase* halo) = 0;
};

std::unique_ptr<Engine> make_engine(int dimension, ContactLaw law, bool friction, const EngineConfig& config,
                                    const ParticleInit& particles);

}  // namespace crater
