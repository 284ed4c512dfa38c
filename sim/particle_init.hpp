#pragma once
// Particles handed to an engine: from a pour, a LAMMPS data file or a checkpoint.
// 3 components per vector (z = 0 in 2D; spin along z in 2D). SI units.
#include <cstdint>
#include <vector>

#include "sim/snapshot.hpp"

namespace crater {

struct ParticleInit {
  std::vector<std::int64_t> id;
  std::vector<ParticleKind> kind;
  std::vector<double> radius, mass;
  std::vector<double> position, velocity, omega;  // 3 per particle
  // Periodic images, 3 per particle (LAMMPS's ix iy iz: the unwrapped position is
  // x + ix L_x, ...); empty when every image is 0.
  std::vector<int> image;
  std::size_t size() const { return id.size(); }
  void add(std::int64_t pid, ParticleKind k, double r, double m, const double* x, const double* v = nullptr,
           const double* w = nullptr) {
    id.push_back(pid);
    kind.push_back(k);
    radius.push_back(r);
    mass.push_back(m);
    for (int d = 0; d < 3; ++d) {
      position.push_back(x[d]);
      velocity.push_back(v ? v[d] : 0.0);
      omega.push_back(w ? w[d] : 0.0);
    }
  }
};

}  // namespace crater
