#pragma once
// The run directory of `crater run` / `crater sweep`: created (or reused) before any work,
// checked writable, and given the resolved scene.
#include <string>

#include "sim/scene.hpp"

namespace crater {

// Creates DIR (and parents); throws InputError naming the option if it cannot be written.
// If DIR holds an earlier crater run (its scene.toml and log.txt), the files that run wrote
// are removed first (clear_previous_outputs); returns how many.
std::size_t prepare_run_directory(const std::string& dir, const char* option = "-o");

// The files an earlier `crater run` / `sweep` wrote into DIR, by name: the CSV series,
// summary.csv, FAILED, run.h5, reference.h5, sweep.csv, the VTU series, the mp4s of
// videos/ and videos/supplemental/, what `crater analyze` wrote into plots/, and a sweep's
// run sub-directories; emptied sub-directories go too. Nothing else: not a bed file a
// scene may read, not a file crater does not write. Only where DIR/scene.toml and
// DIR/log.txt show an earlier crater command. Returns the number of files removed.
std::size_t clear_previous_outputs(const std::string& dir);
void write_text_file(const std::string& path, const std::string& text);

}  // namespace crater
