#pragma once
// Shared set-up for the physics validation tests: a few grains in a box far from every
// boundary (or just above the bottom wall), an engine built directly from them, and the
// per-id state read back through snapshot(). SI units.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sim/engine.hpp"

namespace crater::physics {

struct Grain {
  double radius = 0.1, mass = 0;
  std::array<double, 3> x{}, v{}, w{};
};

// Mass of a sphere of radius r and density rho (kg).
double sphere_mass(double r, double rho = 2500.0);

// A box of horizontal width `width` (periodic sides) and height `height`, the bottom wall at
// 0, gravity 0, ledger on, no contact parameters (the caller sets them).
EngineConfig open_box(int dim, double width, double height);

std::unique_ptr<Engine> build(int dim, ContactLaw law, bool friction, const EngineConfig& cfg,
                              const std::vector<Grain>& grains);

// Positions, velocities and spins of every particle, indexed by id (ids are 0..n-1 in
// build()). Spin is 3 components (2D: z only).
struct State {
  std::vector<std::array<double, 3>> x, v, w;
};
State read_state(const Engine& e);

// The suite's Hooke contact: k_n = 2e5 N/m, gamma_n for restitution e at m_eff (0 if e = 1),
// k_t = 2/7 k_n, gamma_t = gamma_n/2, friction mu, dt = t_col(m_eff)/steps_per_tcol.
void set_hooke_contact(EngineConfig& c, double meff, double e, double mu, double steps_per_tcol = 50);

// A grain of radius 0.1 m (density 2500) resting on the bottom wall at its static overlap
// m g / k_n under gravity 9.8, launched along x at v0 with spin spin_z about z (2D only);
// contact: set_hooke_contact with e = 0.5 on the wall, mu = 0.5.
struct SlidingGrain {
  EngineConfig cfg;
  Grain grain;
};
SlidingGrain sliding_grain(int dim, double inertia_factor, double v0, double spin_z = 0);

// A head-on or oblique two-body impact followed step by step. overlap(state) is the
// signed overlap (> 0 in contact); the run advances until the bodies have separated for a
// few steps. Contact start and end are the linear interpolations of the overlap's sign
// changes between steps (s).
struct ImpactRecord {
  double t_start = 0, t_end = 0;  // s
  double peak_overlap = 0;        // m, parabola through the three largest samples
  State before, after;            // state at the first step and after separation
  State touch, release;           // at the first step in contact and the first step out of it
  bool separated = false;
  double duration() const { return t_end - t_start; }
};
ImpactRecord follow_impact(Engine& e, const std::function<double(const State&)>& overlap, std::int64_t max_steps);

// A two-body impact along the x axis (second body: radius2 > 0) or onto the bottom wall
// (radius2 = 0, along the vertical), the first touch placed `onset_phase` of a step after
// step 10, nothing else near. The optional tangential velocity and spins make it oblique.
struct ImpactSpec {
  int dim = 3;
  ContactLaw law = ContactLaw::hooke;
  bool friction = false;
  EngineConfig cfg;                 // contact parameters and dt; the box is set here
  double radius1 = 0.1, mass1 = 0, radius2 = 0.1, mass2 = 0;
  double speed = 1.0;               // approach speed, m/s
  std::array<double, 3> tangential{};     // added to body 1's velocity (perpendicular part)
  std::array<double, 3> w1{}, w2{};       // spins
  double onset_phase = 0.5;
};
struct ImpactResult {
  ImpactRecord record;
  double restitution = 0;           // separation / approach speed along the normal
  std::array<double, 3> normal{};   // unit, from body 2 (or the wall) to body 1, mean of touch and release
                                    // (the line of centres turns a little in an oblique pair impact)
};
ImpactResult run_impact(const ImpactSpec& spec);

// A loose column of bidisperse grains (radii 0.1 and 0.14 m in a checkerboard, so that
// grains of both sizes touch in every direction; density 32: the small grain
// weighs 0.134 kg, the study's m_g) on a jittered
// lattice of spacing 0.3 m above the bottom wall, small random velocities; 2D: `columns`
// grains per row, 3D: columns x columns per layer. The matching box: periodic sides, width
// columns * 0.3 m, gravity 9.8, Hooke-type parameters k_n = 2e5, e = 0.9 for the small pair,
// k_t = 2/7 k_n, gamma_t = gamma_n/2, mu = 0.5, dt = t_col/50 (the caller picks the law).
std::vector<Grain> column(int dim, int columns, int layers, unsigned seed = 7);
EngineConfig column_config(int dim, int columns, int layers);

// Least-squares slope of log(y) against log(x).
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace crater::physics
