#include "analysis/energy_budget.hpp"

#include <algorithm>
#include <cmath>

#include "sim/scene.hpp"

namespace crater::analysis {

EnergyBudget energy_budget(const CsvTable& energy_csv) {
  EnergyBudget b;
  b.time = energy_csv.column("time");
  for (const auto& name : energy_channels()) b.channels.push_back(energy_csv.column(name));
  const std::size_t n = b.time.size();
  if (n == 0) throw InputError(energy_csv.source + ": no rows");
  b.total.assign(n, 0.0);
  for (const auto& c : b.channels)
    for (std::size_t i = 0; i < n; ++i) b.total[i] += c[i];
  const double initial = b.total[0];
  if (!(std::fabs(initial) > 0)) throw InputError(energy_csv.source + ": initial total energy is 0; closure undefined");
  b.closure.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    b.closure[i] = (b.total[i] - initial) / std::fabs(initial);
    b.max_abs_closure = std::max(b.max_abs_closure, std::fabs(b.closure[i]));
  }
  if (energy_csv.has("total")) {
    const auto& reported = energy_csv.column("total");
    for (std::size_t i = 0; i < n; ++i)
      b.max_total_column_mismatch = std::max(b.max_total_column_mismatch, std::fabs(reported[i] - b.total[i]));
  }
  return b;
}

}  // namespace crater::analysis
