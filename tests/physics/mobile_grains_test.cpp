// Engine::set_mobile_grains, with which bed preparation relaxes the spheres on a hinge with
// their surroundings held (sim/bed_preparation.cpp): a held grain stays where it is, to
// the bit, whatever the forces on it, under plain dynamics and under FIRE, while the
// mobile ones move; the empty set frees every grain again.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

void check(int dim, bool fire) {
  const int cols = dim == 2 ? 12 : 4, layers = 6;
  EngineConfig cfg = column_config(dim, cols, layers);
  auto e = build(dim, ContactLaw::hooke, true, cfg, column(dim, cols, layers));
  e->set_fire_relaxation(fire);
  const State start = read_state(*e);
  const std::size_t n = start.x.size();
  // the odd ids move, the even ones are held (so every held grain has mobile neighbours
  // pushing on it, and the lowest rest on held ones)
  std::vector<std::int64_t> mobile;
  for (std::size_t i = 1; i < n; i += 2) mobile.push_back(static_cast<std::int64_t>(i));
  e->set_mobile_grains(mobile);
  e->advance(2000);
  const State held = read_state(*e);
  double moved = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double d2 = 0;
    for (int d = 0; d < dim; ++d) d2 += std::pow(held.x[i][d] - start.x[i][d], 2);
    if (i % 2 == 0) {
      EXPECT_EQ(std::memcmp(held.x[i].data(), start.x[i].data(), sizeof(double) * 3), 0) << "held grain " << i << " moved";
      for (int d = 0; d < 3; ++d) EXPECT_EQ(held.v[i][d], 0.0) << "held grain " << i;
    } else {
      moved = std::max(moved, std::sqrt(d2));
    }
  }
  EXPECT_GT(moved, 1e-3) << "the mobile grains fall (m)";
  e->set_mobile_grains({});
  e->advance(500);
  const State free = read_state(*e);
  double held_moved = 0;
  for (std::size_t i = 0; i < n; i += 2)
    for (int d = 0; d < dim; ++d) held_moved = std::max(held_moved, std::abs(free.x[i][d] - held.x[i][d]));
  EXPECT_GT(held_moved, 1e-6) << "the held grains move again once the set is empty (m)";
}

TEST(MobileGrains, HeldGrainsStayToTheBitUnderDynamics2D) { check(2, false); }
TEST(MobileGrains, HeldGrainsStayToTheBitUnderDynamics3D) { check(3, false); }
TEST(MobileGrains, HeldGrainsStayToTheBitUnderFire3D) { check(3, true); }

}  // namespace
