#pragma once
// `crater render` command line -> the list of render jobs, validated before any work:
// a wrong view name, an odd frame size, a missing input or an unwritable output path is
// an InputError naming the option and what is allowed (exit 2).
#include <string>
#include <vector>

#include "render/render_job.hpp"

namespace crater {

struct RenderCommand {
  std::vector<RenderJob> jobs;
  std::string local_dump;   // --local-dump: LAMMPS `dump local` of contacts for a dump input
  int parallel = 2;         // --jobs: renders at once when there are several (2 cores)
};

RenderCommand parse_render_arguments(const std::vector<std::string>& args);

// Expands an input: a run directory (has run.h5) -> itself; a sweep directory (no run.h5,
// subdirectories with one) -> each run directory, sorted; a file -> itself.
std::vector<std::string> expand_render_input(const std::string& path);

extern const char* const kRenderHelp;

}  // namespace crater
