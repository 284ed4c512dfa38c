#!/usr/bin/env python3
"""The study's claims measured on crater's sweeps (bench/study/reproduce.sh claims).

Reads each sweep directory written by `crater sweep` and analysed by `crater analyze`
(sweep.csv, plots/*.csv, RUN/intruder.csv, RUN/wall.csv, RUN/log.txt) and prints one
block per claim, with the numbers docs/REPRODUCTION.md quotes. Plain Python 3, no numpy.

Units: SI. Vertical is y in 2D and z in 3D; forces on the intruder are positive up.
"""
import csv
import math
import os
import re
import sys


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def runs_of(sweep):
    out = []
    for name in sorted(os.listdir(sweep)):
        d = os.path.join(sweep, name)
        if os.path.isfile(os.path.join(d, "intruder.csv")) and os.path.isfile(os.path.join(d, "summary.csv")):
            out.append(d)
    return out


def failed_runs(sweep):
    """Run directories a guard stopped (FAILED), with the reason's first line."""
    out = []
    for name in sorted(os.listdir(sweep)):
        f = os.path.join(sweep, name, "FAILED")
        if os.path.isfile(f):
            out.append((name, open(f).read().strip().splitlines()[0]))
    return out


def early_anisotropy(run, window):
    """The largest a_n within `window` s of the launch and its time, and a_n before impact."""
    rs = rows(os.path.join(run, "plots", "anisotropy.csv"))
    early = [r for r in rs if float(r["time_s"]) <= window]
    best = max(early, key=lambda r: float(r["a_n"]))
    return float(rs[0]["a_n"]), float(best["a_n"]), float(best["time_s"]), float(best["theta_f_deg"]), len(early)


def run_facts(run):
    """V0/V_a, intruder mass (kg), gravity (m/s^2), dimension, t_col (s) from the run's log."""
    text = open(os.path.join(run, "log.txt")).read()
    mass = float(re.search(r"^intruder .*mass ([0-9.eE+-]+) kg", text, re.M).group(1))
    g = float(re.search(r"^gravity\s+([0-9.eE+-]+)", text, re.M).group(1))
    tcol = float(re.search(r"^t_col\s+([0-9.eE+-]+)", text, re.M).group(1))
    dim = 3 if re.search(r"^dimension = 3", open(os.path.join(run, "scene.toml")).read(), re.M) else 2
    s = rows(os.path.join(run, "summary.csv"))[0]
    return float(s["v0_over_va"]), mass, g, dim, tcol, s


def series(run, dim):
    r = rows(os.path.join(run, "intruder.csv"))
    v = "z" if dim == 3 else "y"
    t = [float(x["time"]) for x in r]
    h = [float(x[v]) for x in r]
    vel = [float(x["v" + v]) for x in r]
    f = [float(x["f" + v]) for x in r]
    return t, h, vel, f


def linear_fit(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    b = sxy / sxx
    a = my - b * mx
    rss = sum((y - a - b * x) ** 2 for x, y in zip(xs, ys))
    se = math.sqrt(rss / (n - 2) / sxx) if n > 2 else float("nan")
    return a, b, se


def pearson(a, b):
    n = len(a)
    ma, mb = sum(a) / n, sum(b) / n
    sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    saa = sum((x - ma) ** 2 for x in a)
    sbb = sum((y - mb) ** 2 for y in b)
    return sab / math.sqrt(saa * sbb) if saa > 0 and sbb > 0 else float("nan")


def concavity(t, h, vel, f, mass, g):
    """Chord ratio of speed against depth from the impact to the deepest point: the area
    under v(z) over the area under the straight chord from (0, V0) to (z_end, v_end).
    Below 1: the curve sags under its chord (concave up, the study's finding)."""
    impact = next(i for i, x in enumerate(f) if x != 0.0)
    deepest = min(range(len(h)), key=lambda i: h[i])
    z = [h[impact] - h[i] for i in range(impact, deepest + 1)]
    v = [-vel[i] for i in range(impact, deepest + 1)]
    if len(z) < 3 or z[-1] <= 0:
        return float("nan")
    area = sum(0.5 * (v[i] + v[i + 1]) * (z[i + 1] - z[i]) for i in range(len(z) - 1))
    chord = 0.5 * (v[0] + v[-1]) * z[-1]
    return area / chord


def stop_and_go(t, f, vel, mass, g, tcol):
    """After the force peak, while the intruder still moves down: the share of time and the
    number of episodes (longer than 2 t_col) in which the contact force is below a tenth
    of the intruder's weight, i.e. it falls nearly freely inside the bed."""
    peak = max(range(len(f)), key=lambda i: f[i])
    end = len(f) - 1
    while end > peak and -vel[end] <= 0.02 * -vel[0]:
        end -= 1
    free_time = total = 0.0
    episodes, run_start = 0, None
    for i in range(peak, end):
        dt = t[i + 1] - t[i]
        total += dt
        free = f[i] < 0.1 * mass * g
        if free:
            free_time += dt
            if run_start is None:
                run_start = t[i]
        elif run_start is not None:
            if t[i] - run_start > 2 * tcol:
                episodes += 1
            run_start = None
    return (free_time / total if total > 0 else float("nan")), episodes, total


def fluctuation_decay(t, f, window=0.02, smooth=0.01, span=0.16):
    """How fast the intruder force's fluctuations die out after the peak. The force minus
    its running mean over `smooth` s is the fluctuation; its rms over consecutive windows
    of `window` s from the peak, over F_max, gives an amplitude per window; a straight
    line through log(amplitude) against time gives the e-folding time (s). Returns the
    first and the last window's amplitude, the e-folding time and the number of windows
    (the record after the peak may be shorter than `span`)."""
    peak = max(range(len(f)), key=lambda i: f[i])
    fmax = f[peak]
    # running mean by a two-pointer window over the (uniform) samples
    resid, lo, hi, acc = [], peak, peak, 0.0
    for i in range(peak, len(f)):
        while hi < len(f) and t[hi] <= t[i] + 0.5 * smooth:
            acc += f[hi]; hi += 1
        while t[lo] < t[i] - 0.5 * smooth:
            acc -= f[lo]; lo += 1
        resid.append((t[i], f[i] - acc / (hi - lo)))
    amps, centres = [], []
    k = 0
    while (k + 1) * window <= min(span, resid[-1][0] - t[peak]):
        a, b = t[peak] + k * window, t[peak] + (k + 1) * window
        w = [r for (tt, r) in resid if a <= tt < b]
        amps.append(math.sqrt(sum(r * r for r in w) / len(w)) / fmax)
        centres.append(0.5 * (a + b) - t[peak])
        k += 1
    good = [(c, math.log(a)) for c, a in zip(centres, amps) if a > 0]
    tau = float("nan")
    if len(good) >= 3:
        _, slope, _ = linear_fit([c for c, _ in good], [y for _, y in good])
        tau = -1.0 / slope if slope < 0 else float("inf")
    return (amps[0] if amps else float("nan")), (amps[-1] if amps else float("nan")), tau, len(amps)


def r_squared(xs, ys):
    a, b, _ = linear_fit(xs, ys)
    my = sum(ys) / len(ys)
    tot = sum((y - my) ** 2 for y in ys)
    res = sum((y - a - b * x) ** 2 for x, y in zip(xs, ys))
    return b, (1 - res / tot if tot > 0 else float("nan"))


def linear_in_v(points):
    """The study's "net acceleration varies linearly with the velocity with a depth-dependent
    slope": at each depth of the drag-law test, straight lines of a + g against V and
    against V^2 through the runs' points, their R^2 and the slope against V (1/s)."""
    by_depth = {}
    for r in points:
        by_depth.setdefault(float(r["depth_m"]), []).append((math.sqrt(float(r["speed_squared_m2_per_s2"])),
                                                            float(r["a_plus_g_m_per_s2"])))
    print("a + g against V at fixed depths (R^2 of a line in V, and in V^2; slope in V):")
    for depth in sorted(by_depth):
        pts = by_depth[depth]
        if len(pts) < 3:
            continue
        v = [p[0] for p in pts]
        a = [p[1] for p in pts]
        slope, r2v = r_squared(v, a)
        _, r2v2 = r_squared([x * x for x in v], a)
        print("  depth %.3f m: %d runs, R^2 %.3f (V) %.3f (V^2), slope %.4g 1/s" % (depth, len(pts), r2v, r2v2, slope))


def wall_mirror(run, t, f, dim):
    """How closely the wall's extra load (above its pre-impact value) follows the intruder
    force: the largest Pearson correlation over shifts of the wall series from 0 to half
    the record (each compared over at least half of it; nan when the record after the
    impact is too short for that; on every k-th sample, k = 1 up to 3000 samples after the
    impact, so the shift is resolved to k sample intervals), the shift that gives it, the measured travel time of
    the first disturbance (RUN/plots/wall_arrival.csv), and the ratio of the two peaks."""
    w = rows(os.path.join(run, "wall.csv"))
    v = "fz" if dim == 3 else "fy"
    load = [-float(x[v]) for x in w]
    tw = [float(x["time"]) for x in w]
    extra = [x - load[0] for x in load]
    dt = tw[1] - tw[0]
    arrival = os.path.join(run, "plots", "wall_arrival.csv")
    travel = float(rows(arrival)[0]["travel_time_s"]) if os.path.isfile(arrival) else float("nan")
    impact = next(i for i, x in enumerate(f) if x != 0.0)
    # every k-th sample, at most 3000 after the impact: the search is quadratic in them
    k = max(1, (len(f) - impact) // 3000)
    peaks = max(extra) / max(f)
    f, extra = f[impact::k], extra[impact::k]
    n = len(f)
    best = (float("nan"), float("nan"))
    for shift in range(0, n // 2 + 1):
        m = min(n, len(extra) - shift)
        if m < max(20, n // 2):
            break
        r = pearson(f[:m], extra[shift:shift + m])
        if not r <= best[0]:
            best = (r, shift * k * dt)
    # a best shift shorter than the travel time is no echo of the intruder force
    # and without a measured arrival the wall has not felt the impact within the record
    if travel != travel or (best[1] == best[1] and best[1] < travel):
        best = (float("nan"), best[1])
    return best[0], best[1], travel, peaks


def at_peak(t, h, vel, f):
    """Speed at the force peak over V0, and the depth (m) reached by then."""
    peak = max(range(len(f)), key=lambda i: f[i])
    impact = next(i for i, x in enumerate(f) if x != 0.0)
    return vel[peak] / vel[0], h[impact] - h[peak]


def block(title):
    print()
    print("== " + title)


def main(sweeps, together):
    for sw in ([] if together else sweeps):
        block("sweep " + sw)
        fit_file = os.path.join(sw, "plots", "peak_force_fit.csv")
        fit = rows(fit_file)[0] if os.path.isfile(fit_file) else None
        if fit is None:
            print("peak force: not fitted (fewer than 3 speeds)")
        else:
            print("peak force: F_max/(k_n D) = %.4g (V0/V_a)^%.3f +- %.3f (95%% CI %.3f .. %.3f, %s runs, V0/V_a %.4g .. %.4g)" % (
                float(fit["prefactor"]), float(fit["exponent"]), float(fit["exponent_se"]), float(fit["exponent_ci_low"]),
                float(fit["exponent_ci_high"]), fit["points"], float(fit["fit_v0_over_va_min"]), float(fit["fit_v0_over_va_max"])))
        print("columns: F/(knD) = F_max/(k_n D); t_peak_s = time to peak after impact; v_pk/V0 = speed at the peak;")
        print("  z_pk_m = depth at the peak; depth_m = penetration; chord = area under v(z) over its chord (< 1: concave up);")
        print("  free = share of the time after the peak with contact force < 0.1 m g; episodes = such spells > 2 t_col;")
        print("  wall_r = best correlation of the wall's extra load with the intruder force, the wall shifted by")
        print("  wall_lag s; travel_s = travel time of the first disturbance; wall/F = ratio of their peaks")
        print("%-8s %-9s %-9s %-8s %-8s %-10s %-8s %-8s %-9s %-9s %-9s %-8s %-8s %-8s" % (
            "V0/V_a", "F/(knD)", "t_peak_s", "v_pk/V0", "z_pk_m", "depth_m", "chord", "free", "episodes", "wall_r", "wall_lag",
            "travel_s", "wall/F", "overlap"))
        for run in runs_of(sw):
            ratio, mass, g, dim, tcol, s = run_facts(run)
            t, h, vel, f = series(run, dim)
            ch = concavity(t, h, vel, f, mass, g)
            fr, ep, _ = stop_and_go(t, f, vel, mass, g, tcol)
            wr, wl, wo, wp = wall_mirror(run, t, f, dim) if os.path.isfile(os.path.join(run, "wall.csv")) else (float("nan"),) * 4
            vp, zp = at_peak(t, h, vel, f)
            print("%-8.4g %-9.4g %-9.4g %-8.3f %-8.3f %-10.4g %-8.3f %-8.3f %-9d %-9.3f %-9.4g %-8.3g %-8.3f %-8.3f" % (
                ratio, float(s["f_max_over_knd"]), float(s["time_to_peak"]), vp, zp, float(s["penetration_depth"]), ch, fr, ep, wr,
                wl, wo, wp, float(s["max_overlap_over_d"])))
        print("force fluctuations after the peak (force minus its 10 ms running mean, rms per 20 ms window over F_max):")
        for run in runs_of(sw):
            ratio, mass, g, dim, tcol, s = run_facts(run)
            t, h, vel, f = series(run, dim)
            a0, a1, tau, nw = fluctuation_decay(t, f)
            print("  V0/V_a %-7.4g first window %.4f, window %d %.4f, e-folding time %.4g s" % (ratio, a0, nw, a1, tau))
        for name, why in failed_runs(sw):
            print("stopped by a guard, left out: %s: %s" % (name, why))
        ps = os.path.join(sw, "plots", "propagation_speed.csv")
        if os.path.isfile(ps):
            c = [float(r["propagation_speed_m_per_s"]) for r in rows(ps)]
            c = [x for x in c if x == x]
            if c:
                mean = sum(c) / len(c)
                sd = math.sqrt(sum((x - mean) ** 2 for x in c) / (len(c) - 1)) if len(c) > 1 else 0.0
                print("propagation speed (wall time of flight): mean %.4g m/s, sd %.3g m/s over %d runs, range %.4g .. %.4g" % (
                    mean, sd, len(c), min(c), max(c)))
        for run in runs_of(sw):
            if not os.path.isfile(os.path.join(run, "plots", "anisotropy.csv")):
                continue
            ratio, _, _, _, _, s = run_facts(run)
            a0, a1, t1, th, frames = early_anisotropy(run, 0.06)
            ag = max(rows(os.path.join(run, "plots", "anisotropy.csv")), key=lambda r: float(r["a_n"]))
            t_force = float(s["time_to_peak"])
            print("anisotropy V0/V_a %.4g: a_n %.3f before impact; in the first 60 ms (%d frames) largest %.3f at %.4g s "
                  "(theta_f %.0f deg), force peak at %.4g s, so the force peak leads it by %.4g s; over the whole run largest "
                  "%.3f at %.4g s" % (ratio, a0, frames, a1, t1, th, t_force, t1 - t_force, float(ag["a_n"]), float(ag["time_s"])))
        dl = os.path.join(sw, "plots", "drag_law_test.csv")
        if os.path.isfile(dl):
            print("drag law: " + rows(dl)[0]["verdict"])
        dp = os.path.join(sw, "plots", "drag_law_points.csv")
        if os.path.isfile(dp):
            linear_in_v(rows(dp))
    # exponents of sweeps fitted together (size, stiffness, law: one line or not)
    if together:
        block("sweeps fitted together")
        xs, ys = [], []
        for sw in sweeps:
            for r in rows(os.path.join(sw, "sweep.csv")):
                if float(r["f_max_over_knd"]) > 0:
                    xs.append(math.log(float(r["v0_over_va"])))
                    ys.append(math.log(float(r["f_max_over_knd"])))
        a, b, se = linear_fit(xs, ys)
        print("F_max/(k_n D) = %.4g (V0/V_a)^%.3f +- %.3f (%d runs of %s)" % (math.exp(a), b, se, len(xs), ", ".join(sweeps)))


def mean_sd(xs):
    xs = [x for x in xs if x == x]
    if not xs:
        return float("nan"), float("nan"), 0
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else float("nan")
    return m, sd, len(xs)


def realisations(top):
    """Per speed, the mean +- sd over the bed realisations (top/seed_K/ sweeps, analysed with
    `crater analyze top --realisations`) of each claim's per-run number."""
    block("realisations " + top)
    plots = os.path.join(top, "plots")
    fits = os.path.join(plots, "early_peak_force_fits.csv")
    if os.path.isfile(fits):
        print("early-stage peak force F_early/(k_n D) = P (V0/V_a)^b:")
        for r in rows(fits):
            print("  %-18s %3s points: b = %.3f [%.3f, %.3f] (%s), P = %.4g, V0/V_a %.4g .. %.4g" % (
                r["fit"], r["points"], float(r["exponent"]), float(r["exponent_ci_low"]), float(r["exponent_ci_high"]),
                r["interval"], float(r["prefactor"]), float(r["fit_v0_over_va_min"]), float(r["fit_v0_over_va_max"])))
    scaling = os.path.join(plots, "early_peak_force_scaling.csv")
    if os.path.isfile(scaling):
        # the exponent over sub-ranges of speed: per bed, then the mean with Student's t
        # interval over the beds (95%; t quantiles for 1 to 5 degrees of freedom)
        t975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571}
        pts = [(r["bed_seed"], float(r["v0_over_va"]), float(r["f_early_over_knd"])) for r in rows(scaling)]
        for lo, hi in ((0.008, 0.08), (0.03, 0.25)):
            bs = []
            for bed in sorted(set(p[0] for p in pts)):
                sel = [(math.log(x), math.log(y)) for b, x, y in pts if b == bed and lo * (1 - 1e-6) <= x <= hi * (1 + 1e-6) and y > 0]
                if len(sel) >= 3:
                    bs.append((bed, linear_fit([a for a, _ in sel], [c for _, c in sel])[1], len(sel)))
            if len(bs) >= 2:
                m, sd, n = mean_sd([b for _, b, _ in bs])
                h = t975.get(n - 1, 1.96) * sd / math.sqrt(n)
                print("  V0/V_a %.4g .. %.4g: per bed %s; mean %.3f [%.3f, %.3f] (t over %d beds)" % (
                    lo, hi, ", ".join("seed %s %.3f (%d)" % (b, e, k) for b, e, k in bs), m, m - h, m + h, n))
    means = os.path.join(plots, "early_peak_force_means.csv")
    if os.path.isfile(means):
        print("F_early/(k_n D) per speed, mean over beds [95% t interval]:")
        for r in rows(means):
            print("  V0/V_a %-7.4g %s beds: %.4g [%.4g, %.4g]" % (float(r["v0_over_va"]), r["realisations"],
                  float(r["mean_f_early_over_knd"]), float(r["ci_low"]), float(r["ci_high"])))
    slopes = os.path.join(plots, "early_peak_force_local_slopes.csv")
    if os.path.isfile(slopes):
        print("local slopes between neighbouring speeds (of the means; mean over beds [95% t interval]):")
        for r in rows(slopes):
            print("  at V0/V_a %-8.4g %.3f; %.3f [%.3f, %.3f]" % (float(r["v0_over_va_mid"]), float(r["slope_of_means"]),
                  float(r["slope_mean"]), float(r["slope_ci_low"]), float(r["slope_ci_high"])))
    seeds = sorted(d for d in os.listdir(top) if d.startswith("seed_") and os.path.isdir(os.path.join(top, d)))
    per_speed = {}
    for sd in seeds:
        for run in runs_of(os.path.join(top, sd)):
            ratio, mass, g, dim, tcol, s = run_facts(run)
            t, h, vel, f = series(run, dim)
            vp, zp = at_peak(t, h, vel, f)
            fr, ep, _ = stop_and_go(t, f, vel, mass, g, tcol)
            wr = wall_mirror(run, t, f, dim)[0] if os.path.isfile(os.path.join(run, "wall.csv")) else float("nan")
            per_speed.setdefault(round(ratio, 6), []).append({
                "F_max/(knD)": float(s["f_max_over_knd"]), "t_peak_ms": 1e3 * float(s["time_to_peak"]), "v_pk/V0": vp,
                "z_pk/depth": zp / float(s["penetration_depth"]) if float(s["penetration_depth"]) > 0 else float("nan"),
                "depth_m": float(s["penetration_depth"]), "stop_s": float(s["stop_time"]),
                "chord": concavity(t, h, vel, f, mass, g), "free": fr, "episodes": ep, "wall_r": wr,
                "overlap": float(s["max_overlap_over_d"])})
    if per_speed:
        keys = list(next(iter(per_speed.values()))[0].keys())
        print("per speed, mean +- sd over the beds (columns as in the sweep blocks; z_pk/depth = depth at the peak over the")
        print("  final depth, stop_s = time of rest after the launch):")
        print("%-8s %-5s " % ("V0/V_a", "beds") + " ".join("%-17s" % k for k in keys))
        for ratio in sorted(per_speed):
            rs = per_speed[ratio]
            cells = []
            for k in keys:
                m, sd, n = mean_sd([r[k] for r in rs])
                cells.append("%-17s" % ("%.4g +- %.2g" % (m, sd)))
            print("%-8.4g %-5d " % (ratio, len(rs)) + " ".join(cells))
    # crater analyze's per-run tables over the beds: per speed, mean +- sd of their columns
    for name, cols in (("stop_and_go_sweep.csv", ("spells", "total_duration_s", "first_start_depth_m", "last_end_depth_m")),
                       ("wall_intruder_correlation_sweep.csv", ("zero_lag_correlation", "best_lag_correlation", "best_lag_s",
                                                                "pulse_amplitude_correlation", "pulse_speed_m_per_s",
                                                                "pulse_speed_over_grain_wave_speed"))):
        path = os.path.join(plots, name)
        if not os.path.isfile(path):
            continue
        table = rows(path)
        print("%s, per speed, mean +- sd over the beds:" % path)
        print("%-8s %-5s " % ("V0/V_a", "beds") + " ".join("%-22s" % c for c in cols))
        for ratio in sorted(set(round(float(r["v0_over_va"]), 6) for r in table)):
            sel = [r for r in table if round(float(r["v0_over_va"]), 6) == ratio]
            cells = []
            for c in cols:
                m, sd, n = mean_sd([float(r[c]) for r in sel])
                cells.append("%-22s" % ("%.4g +- %.2g" % (m, sd)))
            print("%-8.4g %-5d " % (ratio, len(sel)) + " ".join(cells))
    for sd in seeds:
        for name in ("drag_law_test.csv", "propagation_speed.csv"):
            path = os.path.join(top, sd, "plots", name)
            if not os.path.isfile(path):
                continue
            if name == "drag_law_test.csv":
                r = rows(path)[0]
                print("%s drag law: %s; leave one run out: %s of %s recomputed verdicts agree" % (
                    sd, r["verdict"], r.get("leave_one_out_agreeing", "?"), r.get("leave_one_out_tested", "?")))
            else:
                c = [float(r["speed_over_va"]) for r in rows(path)]
                print("%s propagation speed (wall time of flight) over V_a: %s" % (sd, " ".join("%.3f" % x for x in c)))


if __name__ == "__main__":
    args = sys.argv[1:]
    if args and args[0] == "--realisations":
        if len(args) < 2:
            sys.exit("usage: claims.py --realisations DIR [DIR ...] (a directory of seed_K/ sweeps)")
        for top in args[1:]:
            realisations(top)
        sys.exit(0)
    together = bool(args) and args[0] == "--together"
    if together:
        args = args[1:]
    if not args:
        sys.exit("usage: claims.py [--together | --realisations] SWEEP_DIR [SWEEP_DIR ...]")
    main(args, together)
