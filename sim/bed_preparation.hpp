#pragma once
// A bed for an impact: the grains poured layer by layer under gravity (the study's protocol)
// or packed at random to a chosen packing fraction ([bed] source = "pack"), settled to a
// static packing under the real contact law, and verified.
#include <cstdint>
#include <memory>

#include "sim/checkpoint_state.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/engine.hpp"
#include "sim/run_log.hpp"
#include "sim/scene.hpp"

namespace crater {

struct BedReport {
  double height_over_dp = 0;        // mean free-surface height / D_p
  double packing_fraction = 0;      // below the free surface
  double mean_force_ratio = 0;      // mean |F_i| / (m_i g)
  double largest_force_ratio = 0;   // largest |F_i| / (m g), m the smallest grain's mass
  double mean_torque_ratio = 0;     // mean |tau_i| / (r_i m_i g)
  bool at_round_off_floor = false;  // the settling ended at the round-off floor, above 1e-9
  double coordination = 0;          // contact ends per grain (a wall contact counts once)
  double kinetic_energy = 0;        // J
  double max_check_move_over_dp = 0;  // largest move in the undisturbed check / D_p
  std::int64_t check_steps = 0;
  // the grain that moved most in the check: its id, height (m) and contacts (walls count once)
  std::int64_t check_worst_id = -1;
  double check_worst_height = 0;
  int check_worst_contacts = 0;
  std::int64_t steps = 0;           // steps of the whole bed run: pour, settle (every round), 2000 of the real law; not the check's
  double seconds = 0;               // computer time
  Snapshot bed;                     // the bed handed on, with its contacts
};

// The grains of a scene, before pouring: ids 1..N, diameters by the scene's fractions in a
// seeded random order.
ParticleInit grains_of_scene(const Scene& scene, const DerivedParameters& p);

// Height (m) the grains fill at a typical poured packing fraction, before pouring.
double estimated_bed_height(const Scene& scene, const ParticleInit& grains);
// The mean |F|/(m g) that position round-off leaves in a bed of height h_est (m):
// k eps H/(m g), k the stiffness scale.
double settle_force_floor(const Scene& scene, const DerivedParameters& p, double h_est);
// Pours, settles and checks; returns the engine holding the settled bed (no intruder).
std::unique_ptr<Engine> prepare_bed(const Scene& scene, const DerivedParameters& p, RunLog& log, BedReport& report);

// Contact ends per grain of a frame with contacts: 2 per grain pair, 1 per wall contact.
double coordination_number(const Snapshot& bed);

// Height (mean top of the surface grains, m) and packing fraction below it.
void measure_bed(const Scene& scene, const Snapshot& bed, double& height, double& packing);

std::string describe(const BedReport& r);

}  // namespace crater
