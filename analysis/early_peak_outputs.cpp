// Per run: the study's early-stage peak force (analysis/early_peak_force.hpp) beside the
// run's largest force sample, into early_peak_force.csv/.png.
#include "analysis/early_peak_force.hpp"
#include "analysis/run_outputs.hpp"

namespace crater::analysis {

void early_peak_outputs(const RunDirectory& run, double impact, const std::optional<FrontFlight>& flight,
                        AnalysisOutput& out) {
  if (!flight) {
    out.note("early peak force skipped: no measured time of flight to the wall (no wall.csv, or no arrival detected)");
    return;
  }
  const IntruderTrack& tr = run.intruder;
  const RunParameters& p = run.parameters;
  const std::optional<double> back =
      reflected_front_return(tr.time, intruder_bottom_height(run), flight->arrival_time, flight->speed);
  const double window_end = back ? *back : tr.time.back();
  Peak early;
  try {
    early = largest_in_window(tr.time, tr.force, impact, window_end);
  } catch (const std::invalid_argument& e) {
    out.note(std::string("early peak force skipped: ") + e.what());
    return;
  }
  const Peak largest = find_peak(tr.time, tr.force);
  out.table(
      "early_peak_force.csv",
      {"v0_over_va", "bed_seed", "impact_time_s", "arrival_time_s", "front_speed_m_per_s", "doubled_flight_time_s",
       "return_time_s", "return_in_record", "window_s", "f_early_N", "f_early_time_since_impact_s", "f_early_over_knd",
       "f_largest_N", "f_largest_time_since_impact_s", "f_largest_over_knd", "early_over_largest"},
      {{p.v0_over_va},
       {p.bed_seed},
       {impact},
       {flight->arrival_time},
       {flight->speed},
       {2 * flight->travel_time},
       {window_end},
       {back ? 1.0 : 0.0},
       {window_end - impact},
       {early.value},
       {early.time - impact},
       {early.value / p.force_scale},
       {largest.value},
       {largest.time - impact},
       {largest.value / p.force_scale},
       {early.value / largest.value}});
  out.note(
      format("early peak force: F_early = %.6g N (F/(k_n D) = %.5g) at %.4g s after impact, before the reflected "
             "front is back at %.4g s after impact%s (front at %.5g m/s, the flight doubled: %.4g s); the largest "
             "sample %.6g N (%.5g k_n D) at %.4g s after impact",
             early.value, early.value / p.force_scale, early.time - impact, window_end - impact,
             back ? "" : " (the record's end: the front is not back within it)", flight->speed, 2 * flight->travel_time,
             largest.value, largest.value / p.force_scale, largest.time - impact));

  std::vector<double> since(tr.time.size());
  for (std::size_t i = 0; i < since.size(); ++i) since[i] = tr.time[i] - impact;
  LinePlot plot =
      line_plot("early_peak_force.png",
                format("Early-stage peak force, V0/V_a = %.4g: before the reflected front is back", p.v0_over_va),
                "time since impact (s)", "intruder force (N)");
  plot.series.push_back(curve("intruder force", since, tr.force, palette_colour(0)));
  const double top = largest.value;
  plot.series.push_back(curve(format("reflected front back (%.3g s)", window_end - impact),
                              {window_end - impact, window_end - impact}, {0.0, top}, palette_colour(1)));
  plot.series.push_back(
      markers(format("F_early = %.4g N", early.value), {early.time - impact}, {early.value}, palette_colour(2)));
  plot.series.push_back(markers(format("largest sample %.4g N", largest.value), {largest.time - impact},
                                {largest.value}, palette_colour(3)));
  out.line_plots.push_back(plot);
}

}  // namespace crater::analysis
