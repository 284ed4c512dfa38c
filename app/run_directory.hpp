#pragma once
// The run directory of `crater run` / `crater sweep`: created (or reused) before any work,
// checked writable, and given the resolved scene.
#include <string>

#include "sim/scene.hpp"

namespace crater {

// Creates DIR (and parents); throws InputError naming the option if it cannot be written.
void prepare_run_directory(const std::string& dir, const char* option = "-o");
void write_text_file(const std::string& path, const std::string& text);

}  // namespace crater
