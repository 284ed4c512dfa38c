#pragma once
// Names in run.h5 shared by its writer and reader (docs/output.md describes the layout).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/snapshot.hpp"

namespace crater::run_archive {

inline constexpr const char* kFormat = "crater run archive";
inline constexpr std::int64_t kFormatVersion = 1;
inline constexpr const char* kFramesGroup = "frames";
// Set last on a frame group: a frame without it was being written when the run stopped.
inline constexpr const char* kCompleteAttribute = "complete";

inline std::string frame_group_name(std::size_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", frame);
  return name;
}

// A Snapshot vector stored as a frame dataset of particle or contact rows.
template <class T>
struct FrameField {
  const char* name;
  std::vector<T> Snapshot::*member;
  std::size_t columns;
  bool per_contact;
};

// Calls visit(FrameField<T>) for every frame dataset except `kind` (an enum, stored as
// uint8 by the writer itself). The reader takes the particle count from `id` and the
// contact count from `contact_i`.
template <class Visit>
void for_each_frame_field(Visit&& visit) {
  visit(FrameField<std::int64_t>{"id", &Snapshot::id, 1, false});
  for (const auto& f : {FrameField<double>{"radius", &Snapshot::radius, 1, false},
                        FrameField<double>{"mass", &Snapshot::mass, 1, false},
                        FrameField<double>{"position", &Snapshot::position, 3, false},
                        FrameField<double>{"velocity", &Snapshot::velocity, 3, false},
                        FrameField<double>{"omega", &Snapshot::omega, 3, false},
                        FrameField<double>{"displacement", &Snapshot::displacement, 3, false},
                        FrameField<double>{"dissipated", &Snapshot::dissipated, 1, false},
                        FrameField<double>{"force_normal", &Snapshot::force_normal, 3, true},
                        FrameField<double>{"force_tangential", &Snapshot::force_tangential, 3, true},
                        FrameField<double>{"overlap", &Snapshot::overlap, 1, true}})
    visit(f);
  visit(FrameField<std::int32_t>{"contact_i", &Snapshot::contact_i, 1, true});
  visit(FrameField<std::int32_t>{"contact_j", &Snapshot::contact_j, 1, true});
  visit(FrameField<std::uint8_t>{"sliding", &Snapshot::sliding, 1, true});
}

}  // namespace crater::run_archive
