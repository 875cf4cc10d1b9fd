"""Metrics with known answers (test/python/test_evaluate_metrics.py).

Retrieval: a query's retrieval at rank k is correct when the k-th retrieved map window's
true position lies within R metres of the query's true position; recall@N is the fraction
of queries with a correct retrieval among the first N.
Online: computed on the rows localize_bag writes (one per localizer output).
"""
import csv

import numpy as np

ONLINE_COLUMNS = ("stamp", "status", "easting", "northing", "confidence", "stddev_m", "map_entry",
                  "descriptor_distance", "truth_easting", "truth_northing", "error_m", "latency_ms")
LOCALIZED = "TRACKING"


def retrieval_errors(query_xy, map_xy, topk):
    """[Q, K] metres between each query's true position and its k-th retrieved map window."""
    return np.hypot(*(map_xy[topk] - query_xy[:, None, :]).transpose(2, 0, 1))


def route_reference(query_xy, map_xy):
    """Each query's footpoint on the map route: the nearest map window position. A query
    from another lane (3.5 m over) is never within 3 m of any map window, so for the
    multi-lane condition correctness is measured from this point (docs/evaluation.md)."""
    out = np.empty_like(query_xy)
    for s in range(0, len(query_xy), 1024):
        q = query_xy[s:s + 1024]
        d = ((map_xy[None, :, :] - q[:, None, :]) ** 2).sum(-1)
        out[s:s + 1024] = map_xy[np.argmin(d, axis=1)]
    return out


def recall_curve(errors, radius_m, n_max=None):
    """recall@N for N = 1..n_max (index N-1) at radius_m."""
    n_max = n_max or errors.shape[1]
    hit = np.cumsum(errors[:, :n_max] <= radius_m, axis=1) > 0
    return hit.mean(axis=0) if len(errors) else np.zeros(n_max)


def recall_at(errors, radii, ks=(1, 5, 10)):
    """{"r@k_Rm": value} for every k and radius."""
    out = {}
    for r in radii:
        curve = recall_curve(errors, r, max(ks))
        for k in ks:  # a map with fewer than k windows: all of them are retrieved
            out[f"r@{k}_{r:g}m"] = float(curve[min(k, len(curve)) - 1]) if len(curve) else 0.0
    return out


def chance_recall(query_xy, map_xy, radius_m, k):
    """Expected recall@k of a retrieval that draws k distinct map windows at random."""
    d = np.hypot(*(map_xy[None, :, :] - query_xy[:, None, :]).transpose(2, 0, 1))
    good = (d <= radius_m).sum(axis=1)
    m = len(map_xy)
    # P(no good one among k draws without replacement) = prod_i (m - g - i) / (m - i)
    miss = np.ones(len(good))
    for i in range(k):
        miss *= np.clip((m - good - i) / (m - i), 0.0, None)
    return float(1.0 - miss.mean()) if len(miss) else 0.0


def read_online_csv(path):
    """localize_bag's CSV as a dict of columns (numbers as float arrays, status as str)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if rows and set(ONLINE_COLUMNS) - set(rows[0]):
        raise ValueError(f"{path}: missing columns {sorted(set(ONLINE_COLUMNS) - set(rows[0]))}")
    cols = {}
    for c in ONLINE_COLUMNS:
        values = [r[c] for r in rows]
        if c == "status":
            cols[c] = np.array([v.strip().upper() for v in values])
        else:
            cols[c] = np.array([_num(v) for v in values], dtype=np.float64)
    return cols


def _num(v):
    try:
        return float(v)
    except ValueError:
        return float("nan")


def percentile(x, q):
    return float(np.percentile(x, q)) if len(x) else float("nan")


def online_metrics(cols, confidence_threshold=0.5, false_fix_m=5.0, correct_m=3.0, bins=10):
    """The online filter's numbers from localize_bag's columns (see docs/evaluation.md):
    fraction of outputs localized (status TRACKING), error percentiles over the localized
    outputs, time to first fix (first TRACKING stamp - first output stamp), confident false
    fixes (any output with a position, confidence > threshold and error > false_fix_m),
    confidence calibration (bins of confidence; per bin the fraction within correct_m;
    expected calibration error), and per-output latency."""
    n = len(cols["stamp"])
    status = cols["status"]
    err = cols["error_m"]
    conf = cols["confidence"]
    tracking = status == LOCALIZED
    loc_err = err[tracking & np.isfinite(err)]
    has_pos = np.isfinite(err) & np.isfinite(conf)
    false_fix = has_pos & (conf > confidence_threshold) & (err > false_fix_m)
    first = np.flatnonzero(tracking)
    lat = cols["latency_ms"][np.isfinite(cols["latency_ms"])]
    edges = np.linspace(0.0, 1.0, bins + 1)
    calib, ece = [], 0.0
    c_ok, e_ok = conf[has_pos], err[has_pos]
    for b in range(bins):
        sel = (c_ok >= edges[b]) & ((c_ok < edges[b + 1]) if b < bins - 1 else (c_ok <= edges[b + 1]))
        if not sel.any():
            continue
        acc, mc = float((e_ok[sel] <= correct_m).mean()), float(c_ok[sel].mean())
        calib.append({"bin": [float(edges[b]), float(edges[b + 1])], "count": int(sel.sum()),
                      "mean_confidence": mc, "fraction_within_m": acc})
        ece += sel.sum() / len(c_ok) * abs(acc - mc)
    return {
        "outputs": int(n),
        "fraction_localized": float(tracking.mean()) if n else 0.0,
        "status_counts": {s: int((status == s).sum()) for s in sorted(set(status.tolist()))},
        "error_p50_m": percentile(loc_err, 50), "error_p95_m": percentile(loc_err, 95),
        "error_p99_m": percentile(loc_err, 99),
        "time_to_first_fix_s": float(cols["stamp"][first[0]] - cols["stamp"][0]) if len(first) else None,
        "confidence_threshold": confidence_threshold, "false_fix_m": false_fix_m,
        "confident_false_fixes": int(false_fix.sum()),
        "confident_false_fix_rate": float(false_fix.sum() / n) if n else 0.0,
        "calibration_correct_m": correct_m, "calibration": calib,
        "expected_calibration_error": float(ece) if len(c_ok) else None,
        "latency_p50_ms": percentile(lat, 50), "latency_p99_ms": percentile(lat, 99),
    }
