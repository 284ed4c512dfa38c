#pragma once
// Run-level text drawn on every frame: a title and the study's dimensionless numbers.
#include <string>

#include "sim/derived_parameters.hpp"

namespace crater {

struct FrameLabels {
  std::string title;          // run or scene name; empty = none
  bool has_impact = false;    // V0/V_a and B known (not for bare LAMMPS dumps)
  double v0_over_va = 0;      // V0 / V_a
  double b = 0;               // B by the study's formula, P(beta) (V0/V_a)^(2/(beta+1))
};

FrameLabels labels_from(const std::string& title, const DerivedParameters* derived);

}  // namespace crater
