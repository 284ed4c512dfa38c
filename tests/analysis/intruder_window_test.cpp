// The window around the intruder: grains by their centre's distance to its surface
// (periodic), and the contacts of those grains.
#include "analysis/intruder_window.hpp"

#include <gtest/gtest.h>

#include "analysis/fabric_tensor.hpp"

using namespace crater;
using namespace crater::analysis;

namespace {

// An intruder of radius 1 m at (0.5, 5) in a 10 m periodic box, grains at given centres.
Snapshot frame_with(const std::vector<std::array<double, 2>>& grains) {
  Snapshot s;
  s.dimension = 2;
  s.box_lo = {0, 0, 0};
  s.box_hi = {10, 20, 0};
  s.periodic = {true, false, false};
  auto add = [&](double x, double y, double r, ParticleKind k) {
    s.id.push_back(static_cast<std::int64_t>(s.id.size()));
    s.kind.push_back(k);
    s.radius.push_back(r);
    s.mass.push_back(1);
    s.position.insert(s.position.end(), {x, y, 0.0});
  };
  add(0.5, 5, 1.0, ParticleKind::intruder);
  for (const auto& g : grains) add(g[0], g[1], 0.1, ParticleKind::grain);
  return s;
}

}  // namespace

TEST(IntruderWindow, SelectsGrainsByDistanceToTheSurfaceAcrossThePeriodicEdge) {
  // distances to the surface: 0.5, 0.5 (through the periodic edge: x = 9.0 is 1.5 m from 0.5),
  // 1.0 (straight below), 2.0 and 3.0
  const Snapshot s = frame_with({{2.0, 5.0}, {9.0, 5.0}, {0.5, 3.0}, {0.5, 2.0}, {4.5, 5.0}});
  const auto near = grains_near_intruder(s, 1.0);
  EXPECT_EQ(near, (std::vector<char>{0, 1, 1, 1, 0, 0}));
  EXPECT_EQ(grains_near_intruder(s, 2.0), (std::vector<char>{0, 1, 1, 1, 1, 0}));
  Snapshot no_intruder = s;
  no_intruder.kind[0] = ParticleKind::grain;
  EXPECT_THROW(grains_near_intruder(no_intruder, 1.0), std::invalid_argument);
}

TEST(IntruderWindow, ContactsOfTheWindowsGrains) {
  Snapshot s = frame_with({{2.0, 5.0}, {2.2, 5.0}, {6.0, 5.0}, {6.2, 5.0}});
  // grain-grain contacts 1-2 (one end in the window), 3-4 (none), and the intruder's 0-1
  for (auto [i, j] : std::vector<std::pair<int, int>>{{2, 1}, {4, 3}, {1, 0}}) {
    s.contact_i.push_back(i);
    s.contact_j.push_back(j);
    s.force_normal.insert(s.force_normal.end(), {1.0, 0.0, 0.0});
  }
  const auto near = grains_near_intruder(s, 0.6);  // grain 1 only (0.5 from the surface)
  EXPECT_EQ(grain_contact_forces(s).size(), 2u);
  const auto window = grain_contact_forces(s, near);
  ASSERT_EQ(window.size(), 1u);
  EXPECT_NEAR(window[0].force, 1.0, 1e-12);
  EXPECT_THROW(grain_contact_forces(s, std::vector<char>(2, 1)), std::invalid_argument);
}
