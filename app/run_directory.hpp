#pragma once
// The run directory of `crater run` / `crater sweep`: created (or reused) before any work,
// checked writable, and given the resolved scene.
#include <string>
#include <vector>

#include "sim/run_log.hpp"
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

// Whether DIR holds a run that finished: no FAILED, and its log has the summary line a run
// writes last (summary_line(), "summary: ...").
bool run_finished(const std::string& dir);
// The scene text with `key = value` in [section] (a comment says it was set by `who`),
// replacing any of the keys in `drop` there.
std::string scene_text_with_key(const std::string& text, const std::string& section, const std::string& key,
                                const std::string& value, const std::vector<std::string>& drop, const std::string& who);
// The scene as a run directory keeps it (DIR/scene.toml): the text as read, with [bed] file
// made absolute, so that the directory reproduces its run on its own (and crater analyze
// reads it) wherever it is opened from.
std::string resolved_scene_text(const Scene& scene);

// A sweep's run directory for impact speed v: v0va_0.0300 (v = V0/V_a) or v0_12 (m/s);
// and whether a name is one (clear_previous_outputs removes a sweep's earlier runs).
std::string sweep_run_name(double v, bool ratio);
bool is_sweep_run_name(const std::string& name);

// The log's line for what prepare_run_directory cleared (nothing when it cleared nothing).
void log_cleared(RunLog& log, std::size_t cleared, const std::string& dir);
// A run or a bed preparation that stopped early: "WHAT stopped: WHY[NOTE]" in the log, and
// WHY in DIR/FAILED, so that the directory cannot pass for a finished one.
void record_stop(RunLog& log, const std::string& dir, const char* what, const std::string& why, const char* note = "");

}  // namespace crater
