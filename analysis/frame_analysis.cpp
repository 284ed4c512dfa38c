#include "analysis/frame_analysis.hpp"

#include <cmath>

#include "analysis/dissipation_map.hpp"
#include "analysis/time_series.hpp"

namespace crater::analysis {

AnisotropySeries anisotropy_series(const SnapshotSource& frames, const OrientationBins& bins) {
  AnisotropySeries s;
  for (std::size_t f = 0; f < frames.frame_count(); ++f) {
    const Snapshot frame = frames.read(f);
    const auto contacts = grain_contact_forces(frame);
    if (contacts.empty()) {
      ++s.frames_without_contacts;
      continue;
    }
    Anisotropy a;
    try {
      a = force_anisotropy(contacts, frame.dimension, bins);
    } catch (const std::invalid_argument&) {
      ++s.frames_without_contacts;  // contacts present but all forces zero
      continue;
    }
    s.time.push_back(frame.time);
    s.a_n.push_back(a.a_n);
    s.theta_f_deg.push_back(a.theta_f_deg);
    s.contacts.push_back(static_cast<double>(a.contacts));
  }
  return s;
}

namespace {

void anisotropy_outputs(const AnisotropySeries& s, const RunDirectory& run, double impact, AnalysisOutput& out) {
  std::vector<double> force(s.time.size());
  for (std::size_t i = 0; i < s.time.size(); ++i)
    force[i] = interpolate(run.intruder.time, run.intruder.force, s.time[i]);
  out.table("anisotropy.csv", {"time_s", "a_n", "theta_f_deg", "grain_contacts", "intruder_force_N"},
            {s.time, s.a_n, s.theta_f_deg, s.contacts, force});

  // Peaks after the impact: the study compares the rise of a_n with the intruder force.
  std::vector<double> t_after, a_after;
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (s.time[i] >= impact) {
      t_after.push_back(s.time[i]);
      a_after.push_back(s.a_n[i]);
    }
  if (!t_after.empty()) {
    const Peak a_peak = find_peak(t_after, a_after);
    const Peak f_peak = find_peak(run.intruder.time, run.intruder.force);
    const double lag = f_peak.time - a_peak.time;
    out.table("anisotropy_peaks.csv", {"a_n_peak", "a_n_peak_time_s", "force_peak_N", "force_peak_time_s", "lag_s"},
              {{a_peak.value}, {a_peak.time}, {f_peak.value}, {f_peak.time}, {lag}});
    out.note(
        format("anisotropy: a_n peaks at %.4g (t = %.6g s), intruder force at t = %.6g s: force lags by %.4g s "
               "(frame spacing limits this to +-%.3g s)",
               a_peak.value, a_peak.time, f_peak.time, lag,
               s.time.size() > 1 ? (s.time.back() - s.time.front()) / (s.time.size() - 1) : 0.0));
  } else {
    out.note("anisotropy: no frame after the impact; peak lag not measured");
  }

  LinePlot p =
      line_plot("anisotropy.png", "Normal-force anisotropy and intruder force", "time (s)", "intruder force F_y (N)");
  p.y_right_label = "anisotropy a_n (-)";
  if (run.parameters.dimension == 3) p.y_label = "intruder force F_z (N)";
  p.series.push_back(curve("intruder force", run.intruder.time, run.intruder.force, palette_colour(0)));
  p.series.push_back(curve("a_n", s.time, s.a_n, palette_colour(1), true));
  out.line_plots.push_back(p);

  LinePlot d = line_plot("anisotropy_direction.png", "Principal direction of the normal-force network", "time (s)",
                         "theta_f (degrees above horizontal)");
  d.series.push_back(curve("theta_f", s.time, s.theta_f_deg, palette_colour(2)));
  out.line_plots.push_back(d);
}

void dissipation_outputs(const SnapshotSource& frames, std::size_t map_cells, AnalysisOutput& out) {
  // The last frame carries the running totals, hence the whole run's dissipation.
  for (std::size_t f = frames.frame_count(); f-- > 0;) {
    const Snapshot frame = frames.read(f);
    if (frame.dissipated.size() != frame.particle_count() || frame.particle_count() == 0) continue;
    const DissipationMap m = dissipation_map(frame, map_cells);
    std::vector<double> xc, hc, e, density;
    const double cell = (m.x_hi - m.x_lo) / m.nx;
    for (std::size_t ih = 0; ih < m.nh; ++ih)
      for (std::size_t ix = 0; ix < m.nx; ++ix) {
        xc.push_back(m.x_lo + (ix + 0.5) * cell);
        hc.push_back(m.h_lo + (ih + 0.5) * cell);
        e.push_back(m.energy[ih * m.nx + ix]);
        density.push_back(m.energy[ih * m.nx + ix] / m.cell_measure);
      }
    const bool three_d = frame.dimension == 3;
    out.table("dissipation_map.csv",
              {"x_m", "height_m", "dissipated_J",
               three_d ? "dissipated_per_volume_J_per_m3" : "dissipated_per_area_J_per_m2"},
              {xc, hc, e, density});
    out.note(format("dissipation map: frame at t = %.6g s, %zu x %zu cells of %.4g m, %.6g J dissipated in the bed",
                    frame.time, m.nx, m.nh, cell, m.total));
    HeatMap h;
    h.file = "dissipation_map.png";
    h.title = "Energy dissipated per cell (J), whole run";
    h.x_label = "x (m)";
    h.y_label = three_d ? "z (m)" : "y (m)";
    h.value_label = "dissipated (J)";
    h.nx = m.nx;
    h.ny = m.nh;
    h.x_lo = m.x_lo;
    h.x_hi = m.x_hi;
    h.y_lo = m.h_lo;
    h.y_hi = m.h_hi;
    h.values = m.energy;
    out.heat_maps.push_back(h);
    return;
  }
  out.note("dissipation map skipped: no frame carries per-grain dissipation (scene output did not ask for it)");
}

}  // namespace

void analyze_frames(const SnapshotSource& frames, const RunDirectory& run, double impact, const OrientationBins& bins,
                    std::size_t map_cells, AnalysisOutput& out) {
  const AnisotropySeries s = anisotropy_series(frames, bins);
  if (s.time.empty()) {
    out.note(format("anisotropy skipped: none of the %zu frames carries grain-grain contacts", frames.frame_count()));
  } else {
    if (s.frames_without_contacts)
      out.note(format("anisotropy: %zu frames without contacts left out", s.frames_without_contacts));
    anisotropy_outputs(s, run, impact, out);
  }
  dissipation_outputs(frames, map_cells, out);
}

}  // namespace crater::analysis
