// `crater analyze DIR`: tables and plots of every observable a run or sweep directory holds.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analyze_directory.hpp"
#include "analysis/plot_png.hpp"
#include "app/command.hpp"
#include "io/snapshot_source.hpp"
#include "sim/scene.hpp"

namespace crater {
namespace {

double parse_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw InputError(option + ": '" + text + "' is not a number");
  return v;
}

std::size_t parse_count(const std::string& option, const std::string& text, double at_least) {
  const double v = parse_number(option, text);
  if (v < at_least || v != static_cast<double>(static_cast<long long>(v)))
    throw InputError(option + ": '" + text + "' must be an integer >= " + std::to_string(static_cast<int>(at_least)));
  return static_cast<std::size_t>(v);
}

std::vector<double> parse_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const double v = parse_number(option, item);
    if (!(v > 0)) throw InputError(option + ": depths must be > 0, got " + item);
    out.push_back(v);
  }
  if (out.empty()) throw InputError(option + ": empty list");
  return out;
}

analysis::FrameOpener frame_opener() {
  return [](const std::string& dir, std::string& why_not) -> std::unique_ptr<SnapshotSource> {
    const std::string archive = (std::filesystem::path(dir) / "run.h5").string();
    if (!std::filesystem::exists(archive)) {
      why_not = "no run.h5 in " + dir + " (scene output.hdf5_interval = 0)";
      return nullptr;
    }
    try {
      return open_snapshots(dir);
    } catch (const std::exception& e) {  // an unreadable archive costs the frame observables only
      why_not = e.what();
      return nullptr;
    }
  };
}

void report(const analysis::AnalysisOutput& out, const std::vector<std::string>& pngs, FILE* stream) {
  std::fprintf(stream, "%s: %zu tables, %zu plots\n", out.directory.c_str(), out.tables.size(), pngs.size());
  for (const auto& n : out.notes) std::fprintf(stream, "  %s\n", n.c_str());
  std::ofstream file(std::filesystem::path(out.directory) / "report.txt");
  for (const auto& n : out.notes) file << n << '\n';
  file << "tables:\n";
  for (const auto& t : out.tables) file << "  " << std::filesystem::path(t).filename().string() << '\n';
  file << "plots:\n";
  for (const auto& p : pngs) file << "  " << std::filesystem::path(p).filename().string() << '\n';
}

}  // namespace

int cmd_analyze(const std::vector<std::string>& args) {
  analysis::AnalysisOptions options;
  std::string dir;
  bool plots = true, realisations = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(a + ": needs a value");
      return args[++i];
    };
    if (a == "--bins")
      options.bins.count_2d = static_cast<int>(parse_count(a, value(), 4));
    else if (a == "--polar-bins")
      options.bins.polar_3d = static_cast<int>(parse_count(a, value(), 2));
    else if (a == "--azimuthal-bins")
      options.bins.azimuthal_3d = static_cast<int>(parse_count(a, value(), 2));
    else if (a == "--sigmas")
      options.arrival.noise_sigmas = parse_number(a, value());
    else if (a == "--depths")
      options.depths = parse_list(a, value());
    else if (a == "--depth-count")
      options.depth_count = static_cast<int>(parse_count(a, value(), 2));
    else if (a == "--smooth")
      options.smoothing_half_width = parse_count(a, value(), 0);
    else if (a == "--fit-min")
      options.fit_lo = parse_number(a, value());
    else if (a == "--fit-max")
      options.fit_hi = parse_number(a, value());
    else if (a == "--confidence")
      options.confidence = parse_number(a, value());
    else if (a == "--map-cells")
      options.map_cells = parse_count(a, value(), 1);
    else if (a == "--stop-go-speed")
      options.stop_go_speed_fraction = parse_number(a, value());
    else if (a == "--detrend-tcol")
      options.detrend_window_tcol = parse_number(a, value());
    else if (a == "--pulse-sigmas")
      options.pulse_sigmas = parse_number(a, value());
    else if (a == "--window-dp")
      options.window_dp = parse_number(a, value());
    else if (a == "--bottom-dp")
      options.bottom_layers_dp = parse_number(a, value());
    else if (a == "--reversal-dp")
      options.reversal_threshold_dp = parse_number(a, value());
    else if (a == "--lag-window-tcol")
      options.lag_window_tcol = parse_number(a, value());
    else if (a == "--transient-fraction")
      options.transient_fraction = parse_number(a, value());
    else if (a == "--no-plots")
      plots = false;
    else if (a == "--realisations")
      realisations = true;
    else if (!a.empty() && a[0] == '-')
      throw InputError("unknown option '" + a + "'; see crater analyze --help");
    else if (dir.empty())
      dir = a;
    else
      throw InputError("expected one directory, got '" + dir + "' and '" + a + "'");
  }
  if (dir.empty()) throw InputError("expected a run or sweep directory: crater analyze DIR");
  if (!(options.confidence > 0 && options.confidence < 1)) throw InputError("--confidence must be in (0, 1)");
  if (!(options.arrival.noise_sigmas > 0)) throw InputError("--sigmas must be > 0");
  if (!(options.fit_lo < options.fit_hi))
    throw InputError("--fit-min must be below --fit-max (a V0/V_a range for the peak-force fit)");
  if (!(options.stop_go_speed_fraction >= 0 && options.stop_go_speed_fraction < 1))
    throw InputError("--stop-go-speed must be in [0, 1) (a fraction of V0)");
  if (!(options.detrend_window_tcol > 0)) throw InputError("--detrend-tcol must be > 0 (a window in t_col)");
  if (!(options.pulse_sigmas > 0)) throw InputError("--pulse-sigmas must be > 0");
  if (!(options.window_dp > 0)) throw InputError("--window-dp must be > 0 (a distance in D_p)");
  if (!(options.bottom_layers_dp > 0)) throw InputError("--bottom-dp must be > 0 (a height in D_p)");
  if (!(options.reversal_threshold_dp >= 0)) throw InputError("--reversal-dp must be >= 0 (a displacement in D_p)");
  if (!(options.lag_window_tcol > 0)) throw InputError("--lag-window-tcol must be > 0 (a duration in t_col)");
  if (!(options.transient_fraction > 0 && options.transient_fraction < 1))
    throw InputError("--transient-fraction must be in (0, 1) (a fraction of the peak a + g)");
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": not a directory");

  std::vector<analysis::AnalysisOutput> outputs;
  if (realisations) {
    if (!analysis::is_sweep_set_directory(dir))
      throw InputError(dir +
                       ": --realisations needs a directory of sweep directories (sub-directories with sweep.csv, "
                       "and no sweep.csv or intruder.csv of its own)");
    outputs = analysis::analyze_sweep_set(dir, options, frame_opener());
  } else if (analysis::is_sweep_directory(dir))
    outputs = analysis::analyze_sweep(dir, options, frame_opener());
  else if (analysis::is_run_directory(dir))
    outputs.push_back(analysis::analyze_run(analysis::load_run_directory(dir), options, frame_opener()));
  else
    throw InputError(dir + ": neither a run directory (intruder.csv) nor a sweep directory (sweep.csv)" +
                     (analysis::is_sweep_set_directory(dir)
                          ? std::string("; it holds sweep directories: --realisations pools them as bed realisations")
                          : std::string()));
  // Tables first, then the PNGs: a plotting failure leaves every table in place.
  for (auto& out : outputs) {
    std::vector<std::string> pngs;
    if (plots)
      pngs = analysis::draw_plots(out);
    else
      out.note("plots not drawn (--no-plots)");
    report(out, pngs, stdout);
  }
  return kExitOk;
}

}  // namespace crater
