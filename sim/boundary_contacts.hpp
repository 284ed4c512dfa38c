#pragma once
// The grains' contacts with a boundary, the bottom wall or the intruder: one entry per grain
// within reach, listed at each rebuild of the grain lists, as structure of arrays, each
// touching contact's shear history carried through the rebuilds by grain id. The engine
// owns one for the walls and one for the intruder; its force loops fill `out` and the
// gather adds it to the grains.
#include <cstdint>
#include <vector>

namespace crater {

template <int Dim>
struct BoundaryContacts {
  static constexpr int R = Dim == 2 ? 1 : 3;
  // A contact's result: force on the grain (N), torque factor (N, times -radius on the grain).
  struct Result {
    double f[Dim];
    double tor[R];
  };
  std::vector<std::uint32_t> grain;               // the grain of each entry (engine order)
  std::vector<std::uint8_t> touching, sliding;    // in contact; at the Coulomb limit
  std::vector<double> shear;                      // shear spring per entry (m; the history's size each)
  std::vector<Result> out;
  std::vector<double> fd;                         // ledger: the dashpot forces, 3 Dim per entry (N)
  std::size_t size() const { return grain.size(); }
};

// Walls: which wall each entry touches: 0 the bottom, 1 + 2 d and 2 + 2 d the low and high
// side walls of a horizontal axis d that is not periodic.
template <int Dim>
struct WallContacts : BoundaryContacts<Dim> {
  std::vector<int> wall;
};

// The intruder: each entry's grain id (its history's key) and the periodic image of the
// intruder it meets (per axis, in box lengths).
template <int Dim>
struct IntruderContacts : BoundaryContacts<Dim> {
  std::vector<std::int64_t> grain_id;
  std::vector<std::int8_t> shift;
};

}  // namespace crater
