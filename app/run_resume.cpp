#include "app/run_resume.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/binary_identity.hpp"
#include "app/run_directory.hpp"

namespace crater {

std::string read_scene_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string first_difference(const std::string& a, const std::string& b) {
  std::size_t line = 1;
  for (std::size_t k = 0; k < a.size() && k < b.size() && a[k] == b[k]; ++k) line += a[k] == '\n';
  return "line " + std::to_string(line);
}

void require_run_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(fs::path(dir) / "scene.toml", ec) || !fs::is_regular_file(fs::path(dir) / "log.txt", ec))
    throw InputError(dir + ": not a run directory (no scene.toml and log.txt of a crater run)");
}

CheckpointState read_run_checkpoint(const std::string& dir, const std::string& scene_text) {
  CheckpointState state = read_run_checkpoint(dir);
  if (state.scene_text != scene_text)
    throw InputError(dir + "/checkpoint.h5: written for another scene (its scene differs from this run's at " +
                     first_difference(state.scene_text, scene_text) + ")");
  return state;
}

namespace {
CheckpointState read_run_checkpoint_of(const std::string& dir, const std::function<bool(double, double)>* holds) {
  namespace fs = std::filesystem;
  std::error_code ec;
  require_run_directory(dir);
  if (run_finished(dir)) throw InputError(dir + ": the run finished (its log.txt ends with the summary); there is nothing to resume");
  const std::string path = (fs::path(dir) / "checkpoint.h5").string();
  if (!fs::exists(path, ec))
    throw InputError(path + ": missing: the run stopped before its first checkpoint ([output] checkpoint_interval), so it "
                     "cannot be resumed; run the scene again");
  CheckpointState state = holds ? read_checkpoint_part(path, "", *holds) : read_checkpoint(path);
  if (!state.run.present) throw InputError(path + ": the checkpoint of a bed, not of a run (it has no run progress)");
  if (state.run.crater_version != crater_binary_identity())
    throw InputError(path + ": written by " + state.run.crater_version + ", this is " + crater_binary_identity() +
                     "; a run continues bitwise only on the binary that began it (resume with that one, or run the scene again)");
  return state;
}
}  // namespace

CheckpointState read_run_checkpoint(const std::string& dir) { return read_run_checkpoint_of(dir, nullptr); }

CheckpointState read_run_checkpoint_part(const std::string& dir, const std::function<bool(double, double)>& holds) {
  return read_run_checkpoint_of(dir, &holds);
}

Scene scene_as_begun(const std::string& dir_text, const std::string& source_text, const std::string& scene_path,
                     const std::string& refusal) {
  Scene scene = parse_scene(dir_text, scene_path);
  scene.source_text = source_text;
  const std::string resolved = resolved_scene_text(scene);
  if (resolved != dir_text) throw InputError(refusal + " (it differs at " + first_difference(resolved, dir_text) + ")");
  return scene;
}

}  // namespace crater
