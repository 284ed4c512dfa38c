#pragma once
// A random packing of grains at a chosen packing fraction, before gravity: uniform random
// centres in a box closed by the bottom wall and a lid, then the overlaps removed by FIRE
// minimisation of a harmonic overlap energy while the radii grow to their own (the soft-sphere
// protocol of O'Hern et al., PRE 68, 011306, 2003, with growth as Lubachevsky and Stillinger's).
// Below the jamming fraction of the grains the minimum has no overlap at all: the result is a
// homogeneous random packing of exactly the asked packing fraction, which gravity and friction
// then settle with little further motion (bed_preparation.cpp).
//
// Geometry only: no masses, no friction, no time. Lengths in m.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace crater {

struct PackingRegion {
  int dimension = 2;
  double width = 0;             // x extent, m
  double depth = 0;             // y extent (3D), m
  double height = 0;            // the lid: grains lie between the bottom wall (0) and it, m
  bool periodic_x = true;       // false: flat walls at 0 and width
  bool periodic_y = true;       // 3D only
};

struct RandomPackingOptions {
  std::uint64_t seed = 1;
  double tolerance = 0;         // m: the largest overlap (pair, wall or lid) left at the end
  double start_scale = 0.75;    // radii start at this fraction of their own and grow to 1
  int growth_stages = 10;
  std::int64_t max_iterations = 2000000;  // FIRE iterations in all
  // Called every `report_every` iterations and at the end of each stage.
  std::function<void(const std::string&)> report;
  std::int64_t report_every = 20000;
};

struct RandomPacking {
  std::vector<double> position;  // 3 per grain (vertical last used component; z = 0 in 2D), m
  double largest_overlap = 0;    // m, at the end
  std::int64_t iterations = 0;   // FIRE iterations
  bool converged = false;        // largest_overlap <= tolerance
};

// Solid fraction of `radius` (m) in `region`: sum of areas (2D) or volumes (3D) over the box.
double packing_fraction_of(const PackingRegion& region, const std::vector<double>& radius);

// Throws std::invalid_argument when a grain cannot fit the region at all.
RandomPacking random_packing(const PackingRegion& region, const std::vector<double>& radius, const RandomPackingOptions& options);

}  // namespace crater
