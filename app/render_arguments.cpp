#include "app/render_arguments.hpp"

#include <algorithm>
#include <filesystem>

#include <unistd.h>

#include "sim/scene.hpp"

namespace crater {

namespace fs = std::filesystem;

const char* const kRenderHelp =
    "usage: crater render INPUT... [--view NAME]... [options] -o OUT\n"
    "       crater render INPUT... --supplemental DIR [options]\n\n"
    "Draws the frames of a run off-screen (no X server) into an MP4 (H.264, yuv420p) or,\n"
    "with --still, one frame into a PNG. INPUT is a run directory (DIR/run.h5), a run.h5\n"
    "file, a LAMMPS `dump custom` file, or a sweep directory (its run directories are\n"
    "rendered in turn, two at a time). Several views are drawn side by side.\n\n"
    "  --view NAME        force-chains | displacement | velocity | quantity | photoelastic\n"
    "                     (repeatable; default force-chains)\n"
    "  --size WxH         frame size in pixels, even, up to 7680x4320 (default 1920x1080)\n"
    "  --fps N            video frame rate, 1..240 (default 30)\n"
    "  --preset P         x264 preset: ultrafast, superfast, veryfast (default), faster,\n"
    "                     fast, medium; faster presets write larger files\n"
    "  --magnify X        displacement arrows: length = X |u| (default 40, as the study)\n"
    "  --threshold X      force chains: hide contacts with f/<f> < X (default 0)\n"
    "  --quantity Q       quantity view: speed | dissipated | pressure (default speed)\n"
    "  --log              quantity view: logarithmic colour scale (4 decades)\n"
    "  --camera C         bed (fixed on the bed, default) | follow (follows the intruder)\n"
    "  --follow-height X  follow camera: visible height in grain diameters (default 40)\n"
    "  --slab X           3D: draw only the slab X grain diameters thick through the\n"
    "                     intruder axis, seen from the side (default 0 = whole bed)\n"
    "  --region H0,H1,V0,V1  draw/frame only this box of the view plane (metres)\n"
    "  --bottom F         region = bottom fraction F of the bed (0..1)\n"
    "  --fringe X         photoelastic: fringe stress in units of <sigma1-sigma2> (default 2)\n"
    "  --title TEXT       title on every frame (default: the scene name)\n"
    "  --still FRAME      write frame number FRAME (0-based) as a PNG instead of a video\n"
    "  --every K          video of every K-th frame of the input, from the first (default 1):\n"
    "                     K times the simulated time per frame, K times shorter\n"
    "  -o OUT             output file (.mp4, or .png with --still); with several inputs a\n"
    "                     directory that receives NAME.mp4 per run\n"
    "  --supplemental DIR the study's set into DIR/videos/supplemental: pulse-propagation\n"
    "                     (speed, log scale), force-chains, displacement-bottom-x40,\n"
    "                     velocity-field (apart from a run's in-situ videos/VIEW.mp4)\n"
    "  --local-dump FILE  LAMMPS `dump local` with the contacts of a dump INPUT\n"
    "  --jobs N           renders at once with several outputs (default 2)\n\n"
    "Exit status 2 on bad options (before any work), 1 if a render failed. docs/rendering.md\n";

namespace {

bool is_run_dir(const fs::path& p) { return fs::is_regular_file(p / "run.h5"); }

std::string label_of(const std::string& input) {
  fs::path p = fs::absolute(fs::path(input)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "runs/a/" -> "runs/a"
  if (fs::is_directory(p)) return p.filename().string();
  if (p.filename() == "run.h5") return p.parent_path().filename().string();
  return p.stem().string();
}

// The directory `path` will be written in must exist (or be creatable) and be writable.
void require_writable_dir(const fs::path& dir, const std::string& option, const std::string& what) {
  fs::path probe = dir.empty() ? fs::path(".") : dir;
  while (!probe.empty() && !fs::exists(probe)) probe = probe.parent_path();
  if (probe.empty()) probe = ".";
  if (!fs::is_directory(probe))
    throw InputError(option + ": cannot write " + what + ": " + probe.string() + " is not a directory");
  // Try it: permission bits say nothing for root, read-only mounts or /proc.
  std::string temp = (probe / ".crater-write-probe-XXXXXX").string();
  const int fd = mkstemp(temp.data());
  if (fd < 0)
    throw InputError(option + ": cannot write " + what + ": directory " + probe.string() +
                     " is not writable (give a path in a writable directory)");
  ::close(fd);
  ::unlink(temp.c_str());
}

void require_writable_file(const std::string& path, const std::string& option) {
  const fs::path p(path);
  if (fs::is_directory(p)) throw InputError(option + ": " + path + " is a directory, a file name is needed");
  if (fs::exists(p) && access(p.c_str(), W_OK) != 0) throw InputError(option + ": cannot write " + path + ": not writable");
  require_writable_dir(p.parent_path(), option, path);
}

double number(const std::string& option, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError(option + ": '" + text + "' is not a number");
}

int integer(const std::string& option, const std::string& text) {
  const double v = number(option, text);
  if (v != static_cast<int>(v)) throw InputError(option + ": '" + text + "' is not a whole number");
  return static_cast<int>(v);
}

}  // namespace

std::vector<std::string> expand_render_input(const std::string& path) {
  const fs::path p(path);
  if (!fs::exists(p)) throw InputError("INPUT: " + path + ": no such file or directory");
  if (!fs::is_directory(p)) return {path};
  if (is_run_dir(p)) return {path};
  std::vector<std::string> runs;
  for (const auto& entry : fs::directory_iterator(p))
    if (entry.is_directory() && is_run_dir(entry.path())) runs.push_back(entry.path().string());
  if (runs.empty())
    throw InputError("INPUT: " + path + " is neither a run directory (no run.h5) nor a sweep of run directories");
  std::sort(runs.begin(), runs.end());
  return runs;
}

RenderCommand parse_render_arguments(const std::vector<std::string>& args) {
  RenderCommand command;
  RenderOptions o;
  std::vector<ViewKind> views;
  std::vector<std::string> inputs;
  std::string out, supplemental;
  std::int64_t still = -1, every = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(a + ": needs a value (see crater render --help)");
      return args[++i];
    };
    if (a == "--view") views.push_back(parse_view_kind(value(), "--view"));
    else if (a == "--size") parse_frame_size(value(), o.width, o.height);
    else if (a == "--fps") o.fps = integer(a, value());
    else if (a == "--preset") o.preset = value();
    else if (a == "--magnify") o.magnify = number(a, value());
    else if (a == "--threshold") o.threshold = number(a, value());
    else if (a == "--quantity") o.quantity = value();
    else if (a == "--log") o.log_scale = true;
    else if (a == "--camera") {
      const std::string& c = value();
      if (c == "bed") o.camera = CameraMode::bed;
      else if (c == "follow") o.camera = CameraMode::follow;
      else throw InputError("--camera: unknown camera '" + c + "'; allowed: bed, follow");
    } else if (a == "--follow-height") o.follow_height = number(a, value());
    else if (a == "--slab") o.slab = number(a, value());
    else if (a == "--region") {
      const std::string& r = value();
      double v[4];
      std::size_t start = 0;
      for (int k = 0; k < 4; ++k) {
        const std::size_t comma = r.find(',', start);
        if ((k < 3) != (comma != std::string::npos))
          throw InputError("--region: '" + r + "' is not H0,H1,V0,V1 (four numbers in metres)");
        v[k] = number(a, r.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma + 1;
      }
      o.region_h0 = v[0]; o.region_h1 = v[1]; o.region_v0 = v[2]; o.region_v1 = v[3];
      if (!o.has_region()) throw InputError("--region: '" + r + "' needs H0 < H1 and V0 < V1");
    } else if (a == "--bottom") o.bottom_fraction = number(a, value());
    else if (a == "--fringe") o.fringe = number(a, value());
    else if (a == "--title") o.title = value();
    else if (a == "--every") {
      every = integer(a, value());
      if (every < 1) throw InputError("--every: must be >= 1 (every K-th frame of the input)");
    } else if (a == "--still") {
      still = integer(a, value());
      if (still < 0) throw InputError("--still: frame must be >= 0");
    } else if (a == "-o" || a == "--output") out = value();
    else if (a == "--supplemental") supplemental = value();
    else if (a == "--local-dump") command.local_dump = value();
    else if (a == "--jobs") {
      command.parallel = integer(a, value());
      if (command.parallel < 1 || command.parallel > 64) throw InputError("--jobs: must be 1..64");
    } else if (!a.empty() && a[0] == '-') throw InputError(a + ": unknown option (see crater render --help)");
    else inputs.push_back(a);
  }
  if (!views.empty()) o.views = views;
  o.validate();
  if (inputs.empty()) throw InputError("INPUT: give a run directory, run.h5, LAMMPS dump or sweep directory");
  if (out.empty() && supplemental.empty()) throw InputError("-o: an output is needed (or --supplemental DIR)");
  if (!out.empty() && !supplemental.empty()) throw InputError("-o: use either -o OUT or --supplemental DIR, not both");
  if (!command.local_dump.empty() && !fs::is_regular_file(command.local_dump))
    throw InputError("--local-dump: " + command.local_dump + ": no such file");

  std::vector<std::string> runs;
  for (const auto& in : inputs)
    for (auto& r : expand_render_input(in)) runs.push_back(std::move(r));

  auto job_for = [&](const std::string& input, const RenderOptions& options, const std::string& output,
                     const std::string& label) {
    RenderJob job;
    job.input = input;
    job.options = options;
    job.output = output;
    job.label = label;
    job.still = still;
    job.every = every;
    command.jobs.push_back(std::move(job));
  };

  if (still >= 0 && every != 1) throw InputError("--every: not with --still (a still is one frame)");
  const std::string extension = still >= 0 ? ".png" : ".mp4";
  if (!supplemental.empty()) {
    if (still >= 0) throw InputError("--still: not with --supplemental (it makes videos)");
    // A directory of its own: the in-situ videos of a run are videos/VIEW.mp4, and the set's
    // force-chains.mp4 would otherwise replace the run's own.
    const fs::path videos = fs::path(supplemental) / "videos" / "supplemental";
    require_writable_dir(videos, "--supplemental", videos.string());
    for (const auto& run : runs) {
      const std::string name = label_of(run);
      const std::string prefix = runs.size() > 1 ? name + "-" : "";
      RenderOptions pulse = o, chains = o, bottom = o, velocity = o;
      // The pulse: grains by speed on a log scale, where the front stands out over decades.
      pulse.views = {ViewKind::quantity};
      pulse.quantity = "speed";
      pulse.log_scale = true;
      chains.views = {ViewKind::force_chains};
      bottom.views = {ViewKind::displacement};
      bottom.magnify = 40;
      bottom.bottom_fraction = 0.3;
      velocity.views = {ViewKind::velocity};
      job_for(run, pulse, (videos / (prefix + "pulse-propagation.mp4")).string(), name + " pulse");
      job_for(run, chains, (videos / (prefix + "force-chains.mp4")).string(), name + " chains");
      job_for(run, bottom, (videos / (prefix + "displacement-bottom-x40.mp4")).string(), name + " displacement");
      job_for(run, velocity, (videos / (prefix + "velocity-field.mp4")).string(), name + " velocity");
    }
    return command;
  }
  if (runs.size() == 1 && !(fs::is_directory(out))) {
    if (fs::path(out).extension() != extension)
      throw InputError("-o: " + out + " must end in " + extension + (still >= 0 ? " (a still)" : " (H.264 video)"));
    require_writable_file(out, "-o");
    job_for(runs[0], o, out, label_of(runs[0]));
    return command;
  }
  // Several runs: -o is a directory receiving NAME.mp4 (or .png) per run.
  if (fs::exists(out) && !fs::is_directory(out))
    throw InputError("-o: with " + std::to_string(runs.size()) + " runs, " + out + " must be a directory");
  require_writable_dir(out, "-o", out);
  for (const auto& run : runs) {
    const std::string name = label_of(run);
    job_for(run, o, (fs::path(out) / (name + extension)).string(), name);
  }
  return command;
}

}  // namespace crater
