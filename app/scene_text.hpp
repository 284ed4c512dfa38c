#pragma once
// Edits of a scene file's text, for the scene.toml of a run that a command varied (a sweep's
// speed, a bed's seed): the file in the run directory must reproduce that run on its own.
#include <string>
#include <vector>

namespace crater {

// The scene text with `key = value` in [section], replacing any of the keys in `drop` there;
// the new line says it was set `by` (a command's name).
std::string with_key(const std::string& text, const std::string& section, const std::string& key, const std::string& value,
                     const std::vector<std::string>& drop, const std::string& by);

// A number in full precision, as TOML reads it back to the same double.
std::string number_text(double v);

}  // namespace crater
