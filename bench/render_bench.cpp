// Cost of a rendered frame: ms per frame for synthetic snapshots (bench/synthetic_frame.hpp:
// lattice beds of reference width with lattice-neighbour and wall contacts), median over
// the runs. Usage:
//   render_bench [--grains2d N] [--grains3d N] [--runs R] [--size WxH] [--view NAME]... [--png PREFIX]
// Prints one line per case; the first frame (shader compilation) is timed apart.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/spread.hpp"
#include "bench/synthetic_frame.hpp"
#include "render/frame_renderer.hpp"
#include "render/png_still.hpp"

namespace {

void run_case(const char* name, const crater::Snapshot& s, crater::RenderOptions options, int runs,
              const std::string& png) {
  using clock = std::chrono::steady_clock;
  crater::FrameRenderer renderer(options, crater::FrameLabels{name, true, 0.05, 0.88});
  auto t0 = clock::now();
  renderer.render(s);
  const double first = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  static bool reported = false;
  if (!reported) {
    reported = true;
    const std::string caps = renderer.context().capabilities();
    const auto line = caps.find("OpenGL renderer string:");
    std::printf("OpenGL %d.%d, %s\n", renderer.context().gl_major(), renderer.context().gl_minor(),
                line == std::string::npos ? "?" : caps.substr(line, caps.find('\n', line) - line).c_str());
  }
  std::vector<double> ms;
  for (int r = 0; r < runs; ++r) {
    t0 = clock::now();
    renderer.render(s);
    ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
  }
  std::string views;
  for (auto v : options.views) views += std::string(views.empty() ? "" : "+") + crater::view_kind_name(v);
  const crater::bench::Spread t = crater::bench::spread(ms);
  std::printf("%-28s %-40s %dx%d particles %zu contacts %zu: first %.1f ms, median %.1f ms (min %.1f, max %.1f, %d runs)\n",
              name, views.c_str(), options.width, options.height, s.particle_count(), s.contact_count(), first,
              t.median, t.min, t.max, runs);
  std::fflush(stdout);
  if (!png.empty()) crater::write_png(png + name + ".png", renderer.rgb(), renderer.width(), renderer.height());
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t grains2d = 10000, grains3d = 50000;
  int runs = 7;
  std::string png;
  crater::RenderOptions options;
  std::vector<crater::ViewKind> views;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "--grains2d") grains2d = std::stoul(next());
    else if (a == "--grains3d") grains3d = std::stoul(next());
    else if (a == "--runs") runs = std::stoi(next());
    else if (a == "--size") crater::parse_frame_size(next(), options.width, options.height);
    else if (a == "--view") views.push_back(crater::parse_view_kind(next(), "--view"));
    else if (a == "--png") png = next();
    else { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return 2; }
  }
  if (views.empty()) views = {crater::ViewKind::force_chains};
  options.views = views;
  options.validate();
  const auto seed = 1u;
  if (grains2d) run_case("2d", crater::make_synthetic_frame(2, static_cast<std::int64_t>(grains2d), seed), options, runs, png);
  if (grains3d) {
    const crater::Snapshot bed = crater::make_synthetic_frame(3, static_cast<std::int64_t>(grains3d), seed);
    run_case("3d-whole", bed, options, runs, png);
    crater::RenderOptions slab = options;
    slab.slab = 4;
    run_case("3d-slab4", bed, slab, runs, png);
  }
  return 0;
}
