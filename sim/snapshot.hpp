#pragma once
// A frame of a run as the sinks (HDF5/VTU writers, renderer, analysis probes) see it.
// Dimension-free: every vector is stored as 3 doubles (z = 0 in 2D) so that sinks need
// no template parameter. SI units throughout.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace crater {

// Which fields a sink needs; the engine gathers only their union.
struct SnapshotFields {
  bool velocities = false;
  bool spins = false;
  bool displacements = false;
  bool contacts = false;
  bool dissipation = false;
  SnapshotFields& operator|=(const SnapshotFields& o) {
    velocities |= o.velocities; spins |= o.spins;
    displacements |= o.displacements; contacts |= o.contacts; dissipation |= o.dissipation;
    return *this;
  }
};

// Particle kinds in a snapshot.
enum class ParticleKind : std::uint8_t { grain = 0, intruder = 1 };

// j index of a contact with the bottom wall.
inline constexpr std::int32_t kWallIndex = -1;

struct Snapshot {
  int dimension = 2;            // 2 or 3
  std::int64_t step = 0;
  double time = 0.0;            // s
  std::array<double, 3> box_lo{0, 0, 0}, box_hi{0, 0, 0};  // m
  std::array<bool, 3> periodic{false, false, false};

  // Per particle (n = id.size()); vectors are 3 per particle, xyz interleaved.
  std::vector<std::int64_t> id;
  std::vector<ParticleKind> kind;
  std::vector<double> radius;        // m
  std::vector<double> mass;          // kg
  std::vector<double> position;      // m
  std::vector<double> velocity;      // m/s      (if fields.velocities)
  std::vector<double> omega;         // rad/s    (if fields.spins)
  std::vector<double> displacement;  // m, from the pre-impact reference (if fields.displacements)
  std::vector<double> dissipated;    // J, energy dissipated at this grain's contacts so far
                                     // (half of each contact's share; if fields.dissipation)

  // Contacts (m = contact_i.size()). Indices are into the particle arrays of this
  // snapshot; contact_j == kWallIndex for the bottom wall. Forces act on particle i.
  std::vector<std::int32_t> contact_i, contact_j;
  std::vector<double> force_normal;      // N, 3 per contact
  std::vector<double> force_tangential;  // N, 3 per contact
  std::vector<double> overlap;           // m
  std::vector<std::uint8_t> sliding;     // 1 where |F_t| reached mu |F_n|

  std::size_t particle_count() const { return id.size(); }
  std::size_t contact_count() const { return contact_i.size(); }
  // A separation d (m) along axis, brought to its nearest periodic image where that axis
  // is periodic (unchanged otherwise).
  double nearest_image(int axis, double d) const {
    const double length = box_hi[axis] - box_lo[axis];
    return periodic[axis] && length > 0 ? d - length * std::round(d / length) : d;
  }
};

}  // namespace crater
