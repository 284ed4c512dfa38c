#include "render/grain_quantities.hpp"

#include <algorithm>
#include <cmath>

namespace crater {

void grain_speed(const Snapshot& s, std::vector<float>& out) {
  const std::size_t n = s.particle_count();
  out.assign(n, 0.0f);
  if (s.velocity.size() < 3 * n) return;
  for (std::size_t i = 0; i < n; ++i) {
    const double* v = &s.velocity[3 * i];
    out[i] = static_cast<float>(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
}

void grain_dissipated(const Snapshot& s, std::vector<float>& out) {
  const std::size_t n = s.particle_count();
  out.assign(n, 0.0f);
  if (s.dissipated.size() < n) return;
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>(s.dissipated[i]);
}

void grain_pressure(const Snapshot& s, std::vector<float>& out) {
  const std::size_t n = s.particle_count();
  out.assign(n, 0.0f);
  for (std::size_t c = 0; c < s.contact_count(); ++c) {
    const double* f = &s.force_normal[3 * c];
    const auto fn = static_cast<float>(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
    out[static_cast<std::size_t>(s.contact_i[c])] += fn;
    if (s.contact_j[c] != kWallIndex) out[static_cast<std::size_t>(s.contact_j[c])] += fn;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double r = s.radius[i];
    const double surface = s.dimension == 3 ? 4 * M_PI * r * r : 2 * M_PI * r;
    out[i] = static_cast<float>(out[i] / surface);
  }
}

void grain_stress_difference(const Snapshot& s, const FrameGeometry& g, std::vector<double>& tensor,
                             std::vector<float>& out) {
  const std::size_t n = s.particle_count();
  // sxx, syy, sxy per grain: sum of r_a f_b before dividing by the volume.
  tensor.assign(3 * n, 0.0);
  const int h = g.horizontal, v = g.vertical;
  auto accumulate = [&](std::size_t i, const double* r, const double* f, double sign) {
    double* t = &tensor[3 * i];
    t[0] += sign * r[h] * f[h];
    t[1] += sign * r[v] * f[v];
    t[2] += sign * 0.5 * (r[h] * f[v] + r[v] * f[h]);
  };
  for (std::size_t c = 0; c < s.contact_count(); ++c) {
    double f[3];
    for (int k = 0; k < 3; ++k) f[k] = s.force_normal[3 * c + k] + s.force_tangential[3 * c + k];
    const auto i = static_cast<std::size_t>(s.contact_i[c]);
    double r[3] = {0, 0, 0};
    if (s.contact_j[c] == kWallIndex) {
      r[g.vertical] = -s.radius[i];
      accumulate(i, r, f, 1.0);
      continue;
    }
    const auto j = static_cast<std::size_t>(s.contact_j[c]);
    double d[3];
    g.minimum_image(s, &s.position[3 * i], &s.position[3 * j], d);
    const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(dist > 0)) continue;
    for (int k = 0; k < 3; ++k) r[k] = s.radius[i] * d[k] / dist;
    accumulate(i, r, f, 1.0);
    // On j: force -f at branch vector -R_j d/|d|; the product keeps its sign.
    for (int k = 0; k < 3; ++k) r[k] = -s.radius[j] * d[k] / dist;
    accumulate(j, r, f, -1.0);
  }
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = s.radius[i];
    const double volume = s.dimension == 3 ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r;
    const double* t = &tensor[3 * i];
    const double diff = std::sqrt((t[0] - t[1]) * (t[0] - t[1]) + 4 * t[2] * t[2]);
    out[i] = static_cast<float>(diff / volume);
  }
}

void photoelastic_intensity(const std::vector<float>& stress_difference, double fringe, std::vector<float>& out) {
  double sum = 0;
  std::size_t loaded = 0;
  for (float d : stress_difference)
    if (d > 0) { sum += d; ++loaded; }
  out.resize(stress_difference.size());
  const double sigma_f = loaded ? fringe * sum / static_cast<double>(loaded) : 1.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double phase = std::sin(M_PI * stress_difference[i] / sigma_f);
    out[i] = static_cast<float>(phase * phase);
  }
}

double quantile(const std::vector<float>& values, double q, std::vector<float>& scratch) {
  if (values.empty()) return 0.0;
  scratch.assign(values.begin(), values.end());
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(scratch.size() - 1));
  std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), scratch.end());
  return scratch[k];
}

}  // namespace crater
