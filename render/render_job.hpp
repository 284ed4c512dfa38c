#pragma once
// One output of `crater render`: frames of a SnapshotSource drawn with RenderOptions into
// an MP4, or one frame into a PNG. Kept apart from the command line so that it can be
// driven by any source (HDF5 archive, LAMMPS dump, memory).
#include <cstdint>
#include <functional>
#include <string>

#include "io/snapshot_source.hpp"
#include "render/frame_labels.hpp"
#include "render/render_options.hpp"

namespace crater {

struct RenderJob {
  std::string input;        // what to read (for messages and open_snapshots)
  std::string output;       // .mp4, or .png when still >= 0
  std::string label;        // short name for progress lines, e.g. the run directory name
  RenderOptions options;
  std::int64_t still = -1;  // frame index for a PNG still, -1 = video of every frame
  std::int64_t every = 1;   // video: every this-many-th frame of the input, from the first (>= 1)
};

// Called after each frame with (frames done, frames in total).
using FrameProgress = std::function<void(std::size_t, std::size_t)>;

// Renders `job` from `source`; returns the number of frames written. Throws InputError
// for a still index beyond the source, std::runtime_error for render/ffmpeg failures.
std::size_t run_render_job(const SnapshotSource& source, const RenderJob& job, const FrameProgress& progress);

// Title from the source's scene text when it has one (run.h5), else the fallback title
// (LAMMPS dumps); V0/V_a and B from the derived parameters the archive stores, else from
// the scene text.
FrameLabels labels_for_source(const SnapshotSource& source, const std::string& fallback_title);

}  // namespace crater
