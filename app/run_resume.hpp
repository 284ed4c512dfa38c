#pragma once
// Resuming a run directory (`crater run --resume DIR`, `crater sweep --resume DIR`): its
// checkpoint DIR/checkpoint.h5, read and checked before anything is written. Every refusal
// is one InputError line saying why: not a run directory, a run that finished, no
// checkpoint (stopped before its first), a corrupt checkpoint or one that is not a run's,
// a checkpoint of another crater binary, or of another scene.
#include <functional>
#include <string>

#include "sim/checkpoint_state.hpp"
#include "sim/scene.hpp"

namespace crater {

// Throws InputError unless DIR holds a crater run (its scene.toml and log.txt).
void require_run_directory(const std::string& dir);
// The checkpoint of the run in DIR, written with the scene whose text is scene_text.
CheckpointState read_run_checkpoint(const std::string& dir, const std::string& scene_text);
// The checkpoint of the run in DIR, its scene not checked (scene_as_begun does).
CheckpointState read_run_checkpoint(const std::string& dir);
// Its part (read_checkpoint_part): the grains whose first two coordinates `holds` (a rank's share
// of a run over several MPI ranks), read one chunk at a time.
CheckpointState read_run_checkpoint_part(const std::string& dir, const std::function<bool(double, double)>& holds);

// DIR/scene.toml read back as the scene a run (or sweep) began with. The file holds the
// scene's text with its [bed] file made absolute (resolved_scene_text), so it is parsed as
// the scene file at scene_path (the scene's name) and finds its bed from any directory;
// the text the scene file held (source_text: a checkpoint's, a sweep plan's) is then put
// back, as run.h5 and every checkpoint carry it. InputError `refusal (it differs at line
// N)` when DIR/scene.toml is not source_text so resolved: edited, or another scene's.
Scene scene_as_begun(const std::string& dir_text, const std::string& source_text, const std::string& scene_path,
                     const std::string& refusal);

// The text of a file, or InputError naming it.
std::string read_scene_text(const std::string& path);

// "line N" of the first line where the texts differ.
std::string first_difference(const std::string& a, const std::string& b);

}  // namespace crater
