#pragma once
// Field-by-field, bitwise comparison of two frames, for the writer/reader round trips.
#include <gtest/gtest.h>

#include "sim/snapshot.hpp"

namespace crater::testing {

inline void expect_same_frame(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.box_lo, b.box_lo);
  EXPECT_EQ(a.box_hi, b.box_hi);
  EXPECT_EQ(a.periodic, b.periodic);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.displacement, b.displacement);
  EXPECT_EQ(a.dissipated, b.dissipated);
  EXPECT_EQ(a.contact_i, b.contact_i);
  EXPECT_EQ(a.contact_j, b.contact_j);
  EXPECT_EQ(a.force_normal, b.force_normal);
  EXPECT_EQ(a.force_tangential, b.force_tangential);
  EXPECT_EQ(a.overlap, b.overlap);
  EXPECT_EQ(a.sliding, b.sliding);
}

}  // namespace crater::testing
