#pragma once
// The energy ledger of a run (energy.csv) and its closure.
// total(t) is recomputed as the sum of the eight channels (kinetic translation and
// rotation, gravitational, elastic normal and tangential, dissipated by normal damping,
// tangential damping and sliding) so that a wrong `total` column cannot hide a leak;
// closure(t) = (total(t) - total(0)) / |total(0)|.
#include <string>
#include <vector>

#include "analysis/csv_table.hpp"

namespace crater::analysis {

inline const std::vector<std::string>& energy_channels() {
  static const std::vector<std::string> k = {"kinetic_translation",
                                             "kinetic_rotation",
                                             "gravitational",
                                             "elastic_normal",
                                             "elastic_tangential",
                                             "dissipated_normal_damping",
                                             "dissipated_tangential_damping",
                                             "dissipated_sliding",
                                             "verlet_kinetic_correction",
                                             "integration_loss"};
  return k;
}

struct EnergyBudget {
  std::vector<double> time;                   // s
  std::vector<std::vector<double>> channels;  // J, in energy_channels() order
  std::vector<double> total;                  // J, sum of the channels
  std::vector<double> closure;                // (total - total(0)) / |total(0)|
  double max_abs_closure = 0;
  double max_total_column_mismatch = 0;  // J, max |energy.csv total - sum| (0 if no column)
};

// Throws InputError if a channel column is missing or the initial total is zero.
EnergyBudget energy_budget(const CsvTable& energy_csv);

}  // namespace crater::analysis
