"""The online metrics of a localizer replay and the CSV they are computed from: one row per
localizer output, as localize_bag writes it offline and scripts/localization_monitor.py
writes it from the running nodelet. Every consumer scores through here (evaluate.py, the
monitor and the rostest checkers, scripts/score_replay.py, make demo), so a number means
the same wherever it is printed.

Definitions:
- confident: confidence >= the threshold (the comparison the filter's TRACKING rule makes);
- correct: within correct_m of the truth (2 m: what the calibrated confidence claims);
- confident false fix: a confident output with a position more than false_fix_m off;
- false TRACKING: a TRACKING output more than false_fix_m off, whatever its confidence
  (what a consumer that trusts the status alone would take);
- errors "while tracking" are over the outputs with status TRACKING and a truth;
- NEES (normalised estimation error squared) of a TRACKING output: its x/y error against
  the covariance it was published with, error^2 / max(stddev_m^2, 0.01) (the node publishes
  max(stddev_m^2, 0.01 m^2) on both axes). A consistent estimator's NEES follows chi^2(2):
  mean 2, above 5.99 one time in twenty; the mean of N such values lies in the 95 % band of
  chi^2(2N) / N. Outputs come at the sweep rate and overlap in evidence, so the band (with
  N = the outputs) is a strict test;
- a kidnap: the truth jumps by more than JUMP_M between consecutive poses; the filter
  doubts at the first output after it that is not TRACKING, not confident or correct again,
  and has relocalized at the first correct TRACKING output (metres driven after the jump,
  along the truth: the ground-truth track where the caller has it, as the live monitor does,
  else the truth columns of the outputs, which miss travel while no output came).
"""
import csv
import math
import os

import numpy as np
from .atomic import atomic_open

# The CSV's columns, in the order localize_bag writes them (test_localize_bag.py holds the two
# equal); the printf formats are localize_bag's, so both writers produce the same text.
COLUMNS = ("stamp", "status", "easting", "northing", "confidence", "stddev_m", "map_entry",
           "descriptor_distance", "truth_easting", "truth_northing", "error_m", "latency_ms",
           "raw_confidence", "base_confidence", "match_distance_mean", "held_m", "match_gap_mean",
           "off_map")
# Replays written before the confidence model's features were: read with those columns empty.
OPTIONAL = ("base_confidence", "match_distance_mean", "held_m", "match_gap_mean", "off_map")
FORMATS = {"stamp": "%.6f", "status": "%s", "easting": "%.3f", "northing": "%.3f", "confidence": "%.4f",
           "stddev_m": "%.3f", "map_entry": "%d", "descriptor_distance": "%.4f", "truth_easting": "%.3f",
           "truth_northing": "%.3f", "error_m": "%.3f", "latency_ms": "%.4f", "raw_confidence": "%.4f",
           "base_confidence": "%.4f", "match_distance_mean": "%.4f", "held_m": "%.2f",
           "match_gap_mean": "%.4f", "off_map": "%.4f"}
TRACKING = "TRACKING"  # statuses are compared upper-case (localize_bag writes them lower-case)
CONFIDENT = 0.5
FALSE_FIX_M = 5.0
CORRECT_M = 2.0
JUMP_M = 20.0
POSITION_VARIANCE_FLOOR_M2 = 0.01  # the published x/y variance: max(stddev_m^2, this) (localization_outputs.cpp)
CHI2_2_P95 = -2.0 * math.log(0.05)  # 5.99: the 95 % quantile of chi^2(2)


def write_csv(path, rows):
    """Rows (dicts with the COLUMNS; None or NaN = no value) written to a temporary file and
    renamed: a reader never sees half a file."""
    with atomic_open(path, newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([_format(c, r.get(c)) for c in COLUMNS])


def _format(column, value):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    return FORMATS[column] % value


def read_csv(path):
    """A localize_bag / monitor CSV as columns (see columns())."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or []) and c not in OPTIONAL]
        if missing:
            raise ValueError(f"{path}: missing columns {missing}")
        return columns(list(reader))


def columns(rows):
    """Rows (dicts of strings or numbers) as a dict of columns: status an upper-case str
    array, every other column float64 with NaN where a row has no value."""
    cols = {"status": np.array([str(r["status"]).strip().upper() for r in rows], dtype=str)}
    for c in COLUMNS:
        if c != "status":
            cols[c] = np.array([_number(r.get(c)) for r in rows], dtype=np.float64)
    return cols


def _number(v):
    try:
        return float(v)
    except (TypeError, ValueError):  # None, "" or text: no value
        return float("nan")


def chi2_quantile(k, z):
    """The quantile of chi^2(k) at standard-normal z (Wilson-Hilferty: within 1 % for k >= 10,
    0.1 % for k >= 100)."""
    a = 2.0 / (9.0 * k)
    return k * (1.0 - a + z * math.sqrt(a)) ** 3


SOKAL_WINDOW = 5.0  # effective_samples: the window spans this many autocorrelation times


def effective_samples(v):
    """How many independent values a series v is worth: len(v) / tau, tau = 1 + 2 sum_k rho_k
    its integrated autocorrelation time, the autocorrelations summed over the smallest window
    M >= 5 tau(M) (Sokal's automatic window, as MCMC diagnostics estimate it). Consecutive
    outputs share all but a few columns of their window, so 5000 outputs of one drive hold
    far fewer independent errors; at least 1."""
    v = np.asarray(v, dtype=np.float64)
    n = len(v)
    x = v - v.mean()
    var = float(x @ x)
    if n < 3 or var <= 0.0:
        return float(n)
    f = np.fft.rfft(x, 2 * n)
    rho = np.fft.irfft(f * np.conj(f))[1:n] / var
    taus = 1.0 + 2.0 * np.cumsum(rho)  # tau(M) for M = 1 .. n - 1
    window = np.flatnonzero(np.arange(1, n) >= SOKAL_WINDOW * taus)
    tau = taus[window[0]] if len(window) else taus[-1]
    return float(n) if tau <= 1.0 else max(1.0, n / tau)  # anti-correlated (tau < 1): counted as n


def nees(cols):
    """NEES of the TRACKING outputs with a truth: mean, median, the fraction above CHI2_2_P95,
    the 95 % band of the mean over the effective number of independent outputs
    (effective_samples) and whether the mean lies in it (None where nothing tracked)."""
    err, sd = cols["error_m"], cols["stddev_m"]
    sel = (cols["status"] == TRACKING) & np.isfinite(err) & np.isfinite(sd)
    n = int(sel.sum())
    if not n:
        return {"nees_outputs": 0, "nees_effective_outputs": None, "nees_mean": None, "nees_p50": None,
                "nees_above_p95": None, "nees_band": None, "nees_consistent": None}
    v = err[sel] ** 2 / np.maximum(sd[sel] ** 2, POSITION_VARIANCE_FLOOR_M2)
    k = effective_samples(v)
    band = [chi2_quantile(2 * k, -1.96) / k, chi2_quantile(2 * k, 1.96) / k]
    mean = float(v.mean())
    return {"nees_outputs": n, "nees_effective_outputs": k, "nees_mean": mean, "nees_p50": float(np.median(v)),
            "nees_above_p95": float((v > CHI2_2_P95).mean()), "nees_band": band,
            "nees_consistent": bool(band[0] <= mean <= band[1])}


def percentile(x, q):
    x = np.asarray(x, dtype=np.float64)
    return float(np.percentile(x, q)) if len(x) else float("nan")


def summarize(cols, confident=CONFIDENT, false_fix_m=FALSE_FIX_M, correct_m=CORRECT_M, bins=10, truth=None):
    """Every online metric of one replay's columns (a dict; None where undefined, NaN for a
    percentile of nothing); `truth`: see kidnap()."""
    n = len(cols["stamp"])
    status, err, conf = cols["status"], cols["error_m"], cols["confidence"]
    tracking = status == TRACKING
    scored = np.isfinite(err) & np.isfinite(conf)
    is_confident = scored & (conf >= confident)
    false_fix = is_confident & (err > false_fix_m)
    false_tracking = tracking & np.isfinite(err) & (err > false_fix_m)
    first = np.flatnonzero(tracking)
    lat = cols["latency_ms"][np.isfinite(cols["latency_ms"])]
    out = {
        "outputs": int(n),
        "status_counts": {s: int((status == s).sum()) for s in sorted(set(status.tolist()))},
        "fraction_localized": float(tracking.mean()) if n else 0.0,
        "error_p50_m": percentile(err[tracking & scored], 50), "error_p95_m": percentile(err[tracking & scored], 95),
        "error_p99_m": percentile(err[tracking & scored], 99),
        "error_all_p50_m": percentile(err[scored], 50), "error_all_p95_m": percentile(err[scored], 95),
        "first_status": str(status[0]) if n else "NONE",
        "final_status": str(status[-1]) if n else "NONE",
        "final_error_m": float(err[scored][-1]) if scored.any() else float("nan"),
        "time_to_first_fix_s": float(cols["stamp"][first[0]] - cols["stamp"][0]) if len(first) else None,
        "confidence_threshold": confident, "false_fix_m": false_fix_m,
        "confident_false_fixes": int(false_fix.sum()),
        "confident_false_fix_rate": float(false_fix.sum() / n) if n else 0.0,
        "false_tracking": int(false_tracking.sum()),
        "false_tracking_rate": float(false_tracking.sum() / n) if n else 0.0,
        "calibration_correct_m": correct_m,
        "correct_when_confident": float((err[is_confident] <= correct_m).mean()) if is_confident.any() else None,
        "latency_p50_ms": percentile(lat, 50), "latency_p99_ms": percentile(lat, 99),
    }
    out.update(calibration(conf[scored], err[scored] <= correct_m, bins))
    out.update(nees(cols))
    out.update(kidnap(cols, confident, correct_m, truth))
    return out


def pooled_ece(rs):
    """The expected calibration error of every output of the runs together (their bins merged)."""
    bins = {}
    for r in rs:
        for b in r.get("calibration") or []:
            k = tuple(b["bin"])
            n, conf, hit = bins.get(k, (0, 0.0, 0.0))
            bins[k] = (n + b["count"], conf + b["count"] * b["mean_confidence"], hit + b["count"] * b["fraction_within_m"])
    total = sum(n for n, _, _ in bins.values())
    return sum(abs(hit - conf) for n, conf, hit in bins.values()) / total if total else None


def pool(rs):
    """Several runs' summaries (summarize()) as one: output-weighted fraction localized and
    false-fix rates, the calibration error of all outputs together, x/y NEES over every
    tracked output; percentiles, time to first fix and latency do not pool, so the worst
    run's value is reported, and beside every pooled figure its worst run (worst_*), over
    the runs that have one (a run that never tracked has no error percentiles: NaN)."""
    def worst(key, pick=max):
        return pick((r[key] for r in rs if r.get(key) is not None and not math.isnan(r[key])), default=None)

    def tracked_mean(key):
        return sum(r[key] * r["nees_outputs"] for r in rs if r.get("nees_outputs")) / tracked if tracked else None
    n = max(sum(r["outputs"] for r in rs), 1)
    tracked = sum(r.get("nees_outputs", 0) for r in rs)
    return {"outputs": n, "query_runs": len(rs), **pool_kidnaps(rs),
            "fraction_localized": sum(r["fraction_localized"] * r["outputs"] for r in rs) / n,
            "confident_false_fixes": sum(r["confident_false_fixes"] for r in rs),
            "confident_false_fix_rate": sum(r["confident_false_fixes"] for r in rs) / n,
            "false_tracking_rate": sum(r.get("false_tracking", 0) for r in rs) / n,
            "expected_calibration_error": pooled_ece(rs),
            "nees_mean": tracked_mean("nees_mean"), "nees_above_p95": tracked_mean("nees_above_p95"),
            "nees_consistent_runs": sum(bool(r.get("nees_consistent")) for r in rs),
            "first_output_tracking_runs": sum(r.get("first_status") == TRACKING for r in rs),
            "worst_fraction_localized": worst("fraction_localized", min),
            "worst_confident_false_fix_rate": worst("confident_false_fix_rate"),
            "worst_false_tracking_rate": worst("false_tracking_rate"),
            "worst_expected_calibration_error": worst("expected_calibration_error"),
            "worst_nees_mean": worst("nees_mean"),
            **{k: worst(k) for k in ("error_p50_m", "error_p95_m", "error_p99_m", "time_to_first_fix_s",
                                     "latency_p50_ms", "latency_p99_ms")}}


def pool_kidnaps(rs):
    """The kidnapped runs among rs (spliced bags): how many, the median and the worst metres
    driven until the filter tracked the new place, and how many never did (no key: none)."""
    kid = [r for r in rs if r.get("kidnap")]
    if not kid:
        return {}
    after = np.array([r["kidnap_relocalized_after_m"] for r in kid], dtype=np.float64)
    doubt = np.array([r["kidnap_doubt_after_m"] for r in kid], dtype=np.float64)
    done = after[np.isfinite(after)]
    return {"kidnap_runs": len(kid), "kidnap_never_relocalized": int(len(kid) - len(done)),
            "kidnap_relocalized_p50_m": float(np.median(done)) if len(done) else None,
            "worst_kidnap_relocalized_after_m": float(done.max()) if len(done) else None,
            "worst_kidnap_doubt_after_m": float(np.nanmax(doubt)) if np.isfinite(doubt).any() else None}


def calibration(conf, correct, bins=10):
    """Per confidence bin (equal widths over [0, 1]) the fraction correct beside the mean
    confidence, and the expected calibration error (their count-weighted gap)."""
    edges = np.linspace(0.0, 1.0, bins + 1)
    table, ece = [], 0.0
    for b in range(bins):
        sel = (conf >= edges[b]) & ((conf < edges[b + 1]) if b < bins - 1 else (conf <= edges[b + 1]))
        if not sel.any():
            continue
        acc, mc = float(correct[sel].mean()), float(conf[sel].mean())
        table.append({"bin": [float(edges[b]), float(edges[b + 1])], "count": int(sel.sum()),
                      "mean_confidence": mc, "fraction_within_m": acc})
        ece += sel.sum() / len(conf) * abs(acc - mc)
    return {"calibration": table, "expected_calibration_error": float(ece) if len(conf) else None}


def kidnap(cols, confident=CONFIDENT, correct_m=CORRECT_M, truth=None):
    """Where the truth jumps (a spliced bag): metres driven after the jump until the filter
    doubted its old place, and until it tracked the new one (NaN: never). `truth`: the
    ground-truth track (stamps, eastings, northings) in time order; default the outputs'
    truth columns."""
    if truth is None:
        known = np.isfinite(cols["truth_easting"]) & np.isfinite(cols["truth_northing"])
        truth = (cols["stamp"][known], cols["truth_easting"][known], cols["truth_northing"][known])
    ts, xs, ys = (np.asarray(a, dtype=np.float64) for a in truth)
    hops = np.hypot(np.diff(xs), np.diff(ys))
    jumps = np.flatnonzero(hops > JUMP_M)
    if not len(jumps):
        return {"kidnap": False}
    landed = jumps[0] + 1  # the first truth after the jump
    travelled = np.concatenate([[0.0], np.cumsum(hops[landed:])])  # along the truth from `landed`
    err, conf, tracking = cols["error_m"], cols["confidence"], cols["status"] == TRACKING
    correct = np.isfinite(err) & (err <= correct_m)
    after = cols["stamp"] > ts[landed - 1]
    doubt = np.flatnonzero(after & (~tracking | (conf < confident) | correct))
    fixed = np.flatnonzero(after & tracking & correct)

    def driven(rows):
        if not len(rows):
            return float("nan")
        k = np.searchsorted(ts[landed:], cols["stamp"][rows[0]], side="right") - 1  # last truth at or before
        return float(travelled[max(k, 0)])
    return {"kidnap": True, "kidnap_stamp": float(ts[landed]),
            "kidnap_doubt_after_m": driven(doubt), "kidnap_relocalized_after_m": driven(fixed)}


def report(s):
    """The summary as a few lines of text."""
    def m(v, fmt="%.2f", scale=1.0):
        return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt % (scale * v)
    lines = ["outputs: %d, TRACKING %.1f%% %s; time to first fix %s s" % (
                 s["outputs"], 100 * s["fraction_localized"], s["status_counts"], m(s["time_to_first_fix_s"], "%.1f")),
             "error while tracking: p50 %s m, p95 %s m, p99 %s m (all outputs with a truth: p50 %s / p95 %s m)" % (
                 m(s["error_p50_m"]), m(s["error_p95_m"]), m(s["error_p99_m"]), m(s["error_all_p50_m"]),
                 m(s["error_all_p95_m"])),
             "final: %s, %s m off" % (s["final_status"], m(s["final_error_m"])),
             "confident (>= %.2f): false fixes (> %g m) %d (rate %.3f); within %g m %s%%; "
             "expected calibration error %s" % (
                 s["confidence_threshold"], s["false_fix_m"], s["confident_false_fixes"],
                 s["confident_false_fix_rate"], s["calibration_correct_m"],
                 m(s["correct_when_confident"], "%.1f", 100.0),
                 m(s["expected_calibration_error"])),
             "false TRACKING (> %g m off): %d (rate %.3f)" % (
                 s["false_fix_m"], s.get("false_tracking", 0), s.get("false_tracking_rate", 0.0)),
             "x/y NEES while tracking: mean %s (95 %% band %s), p50 %s, above %.2f %s%% (consistent: 2, band, 5 %%)" % (
                 m(s.get("nees_mean")), "-" if not s.get("nees_band") else "%.2f-%.2f" % tuple(s["nees_band"]),
                 m(s.get("nees_p50")), CHI2_2_P95, m(s.get("nees_above_p95"), "%.1f", 100.0)),
             "latency per output: p50 %s ms, p99 %s ms" % (m(s["latency_p50_ms"], "%.3f"),
                                                         m(s["latency_p99_ms"], "%.3f"))]
    if s.get("kidnap"):
        lines.append("kidnap: doubted after %s m, re-localized after %s m" % (
            m(s["kidnap_doubt_after_m"], "%.1f"), m(s["kidnap_relocalized_after_m"], "%.1f")))
    return "\n".join(lines)


def pool_report(p):
    """A pooled summary (pool()) as a few lines of text."""
    def m(v, fmt="%.3f"):
        return "-" if v is None else fmt % v
    return "\n".join([
        "%d outputs of %d runs: TRACKING %.1f%% (worst run %s)" % (
            p["outputs"], p["query_runs"], 100 * p["fraction_localized"], m(p["worst_fraction_localized"])),
        "error while tracking, worst run: p50 %s m, p95 %s m, p99 %s m" % (
            m(p["error_p50_m"], "%.2f"), m(p["error_p95_m"], "%.2f"), m(p["error_p99_m"], "%.2f")),
        "confident false fixes rate %.3f (worst run %s); false TRACKING rate %.3f (worst run %s)" % (
            p["confident_false_fix_rate"], m(p["worst_confident_false_fix_rate"]), p["false_tracking_rate"],
            m(p["worst_false_tracking_rate"])),
        "expected calibration error %s (worst run %s); x/y NEES while tracking: mean %s, above %.2f %s%%, "
        "runs in their band %d; runs starting TRACKING %d" % (
            m(p["expected_calibration_error"]), m(p["worst_expected_calibration_error"]), m(p["nees_mean"], "%.2f"),
            CHI2_2_P95, m(None if p["nees_above_p95"] is None else 100 * p["nees_above_p95"], "%.1f"),
            p["nees_consistent_runs"], p["first_output_tracking_runs"])]
        + (["kidnaps %d: re-localized after p50 %s m, worst %s m (never: %d); doubted after worst %s m" % (
            p["kidnap_runs"], m(p["kidnap_relocalized_p50_m"], "%.1f"), m(p["worst_kidnap_relocalized_after_m"], "%.1f"),
            p["kidnap_never_relocalized"], m(p["worst_kidnap_doubt_after_m"], "%.1f"))] if p.get("kidnap_runs") else []))
