#pragma once
// Resuming a run directory (`crater run --resume DIR`, `crater sweep --resume DIR`): its
// checkpoint DIR/checkpoint.h5, read and checked before anything is written. Every refusal
// is one InputError line saying why: not a run directory, a run that finished, no
// checkpoint (stopped before its first), a corrupt checkpoint or one that is not a run's,
// a checkpoint of another crater binary, or of another scene.
#include <string>

#include "sim/checkpoint_state.hpp"
#include "sim/scene.hpp"

namespace crater {

// Throws InputError unless DIR holds a crater run (its scene.toml and log.txt).
void require_run_directory(const std::string& dir);
// The checkpoint of the run in DIR, written with the scene whose text is scene_text.
CheckpointState read_run_checkpoint(const std::string& dir, const std::string& scene_text);

// The text of a file, or InputError naming it.
std::string read_scene_text(const std::string& path);

// "line N" of the first line where the texts differ.
std::string first_difference(const std::string& a, const std::string& b);

}  // namespace crater
