"""Results files: JSON (everything), CSV (one row per method x query run), and the
Markdown table in the paper's layout (rows methods, columns conditions, cells R@1/5/10)."""
import csv
import json
import os

from .data import CONDITIONS
from ..atomic import atomic_open

KS = (1, 5, 10)

# Every EDENet row is trained with the same recipe and budget (docs/edenet.md, Training): the
# suite's training worlds, 12 epochs x 300 steps, seed 0; the weights file is in results.json.
LABELS = {"ncc": "NCC (raw, exhaustive)", "dec": "DEC (hand-crafted)",
          "edenet": "EDENet, default weights (grounded: v2; cmu: cmu_v2)",
          "edenet_one_window": "the same weights, each window only as recorded (no depth shift search)",
          "edenet_v1": "EDENet v1 weights (grounded_v1, cmu_v1: 3600 steps)",
          "edenet_conv": "EDENet v1 recipe, conv instead of Gabor (3600 steps)",
          "edenet_nodaa": "EDENet v1 recipe, no DAA (3600 steps)",
          "edenet_conv_v2": "EDENet v2 recipe, conv instead of Gabor (so far: 17 epochs)",
          "edenet_nodaa_v2": "EDENet v2 recipe, no DAA (so far: 19 epochs)",
          "edenet_cmu": "EDENet, cmu weights (simulated 500 MHz)", "edenet_real": "EDENet, trained on real lines",
          "edenet_real_v2": "EDENet, trained on real lines incl. GPR_SEAL, polarity flips",
          "edenet_loso": "EDENet, leave-one-site-out (trained on the two other sites)",
          "ncc_refwin": "NCC, the reference's windows", "ncc_abs": "NCC, polarity-blind (abs r)",
          "edenet_real_v2_dec": "the real-lines EDENet's 10 best re-ranked by DEC (evaluation only)",
          "edenet_loso_dec": "leave-one-site-out EDENet's 10 best re-ranked by DEC (evaluation only)",
          "edenet_real_v2_fused": "the real-lines EDENet fused with DEC, DEC weight 0.8 (config/localizer_real_fused.yaml)",
          "edenet_loso_fused": "leave-one-site-out EDENet fused with DEC, DEC weight 0.8",
          "edenet_real_agc": "the real-lines EDENet fine-tuned with the AGC on every site (20 ns, at most 10x)",
          "edenet_real_agc_fused": "the same fused with DEC, DEC weight 0.8 (evaluation only)",
          "edenet_real_site_inputs": "the real-lines EDENet fine-tuned with GPR_SEAL on its own input (crop 40 ns, "
                                     "background removal)",
          "edenet_real_site_inputs_fused": "the same fused with DEC, DEC weight 0.8 (evaluation only)",
          "edenet_one_window*dec0.4": "the default weights' descriptor (no depth shift search) fused with DEC, "
                                      "DEC weight 0.4 (evaluation only: the shipped config does not fuse)"}


def pool(rows, keys):
    """Query-weighted mean of `keys` over rows (query runs of several worlds)."""
    n = sum(r["queries"] for r in rows)
    out = {k: (sum(r[k] * r["queries"] for r in rows) / n if n else float("nan")) for k in keys}
    out["queries"] = n
    out["query_runs"] = len(rows)
    return out


POOLED = "all queries"


def pooled(per_run, pool_all=False):
    """{method: {condition: pooled recall}} from the per-query-run rows; with pool_all and
    more than one condition also POOLED, every query run of the method together."""
    keys = [k for k in per_run[0] if "r@" in k or k in ("reachable_3m", "lateral_offset_p50_m")] if per_run else []
    out = {}
    for m in dict.fromkeys(r["method"] for r in per_run):
        out[m] = {}
        for c in dict.fromkeys(r["condition"] for r in per_run):
            rows = [r for r in per_run if r["method"] == m and r["condition"] == c]
            if rows:
                out[m][c] = pool(rows, keys)
        if pool_all and len(out[m]) > 1:
            out[m][POOLED] = pool([r for r in per_run if r["method"] == m], keys)
    return out


def write_json(path, data):
    with atomic_open(path) as f:
        json.dump(data, f, indent=1, sort_keys=False)
        f.write("\n")


def write_csv(path, rows):
    if not rows:
        return
    cols = list(dict.fromkeys(k for r in rows for k in r))
    with atomic_open(path, newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)


ROUTE_CONDITIONS = ("multi-lane",)  # measured from the footpoint on the map route


def key(cond, name):
    return ("route_" + name) if cond in ROUTE_CONDITIONS else name


def cell(row, radius, cond=""):
    return "/".join(f"{row[key(cond, f'r@{k}_{radius:g}m')]:.2f}" for k in KS) if row else "–"


def table(pooled_rows, radius, labels=None):
    """Markdown: rows = methods, columns = the conditions present (paper order first)."""
    conds = [c for c in CONDITIONS if any(c in v for v in pooled_rows.values())]
    conds += [c for v in pooled_rows.values() for c in v if c not in conds]
    conds = list(dict.fromkeys(conds))
    head = "| method | " + " | ".join(conds) + " |"
    lines = [head, "|" + "---|" * (len(conds) + 1)]
    for m, per_cond in pooled_rows.items():
        name = (labels or {}).get(m, m)
        lines.append(f"| {name} | " + " | ".join(cell(per_cond.get(c), radius, c) for c in conds) + " |")
    chance = next(iter(pooled_rows.values()), {})
    if chance and all(key(c, f"chance_r@1_{radius:g}m") in chance[c] for c in chance):
        lines.append("| chance (random map windows) | " + " | ".join(
            "/".join(f"{chance[c][key(c, f'chance_r@{k}_{radius:g}m')]:.3f}" for k in KS) if c in chance else "–"
            for c in conds) + " |")
    return "\n".join(lines)


ONLINE_ROWS = (("fraction of outputs TRACKING (all runs / worst run)", ("fraction_localized", "worst_fraction_localized"),
                "{:.2f}"),
               ("error p50 / p95 / p99 (m, worst run)", ("error_p50_m", "error_p95_m", "error_p99_m"), "{:.2f}"),
               ("time to first fix (s, from the first output)", "time_to_first_fix_s", "{:.1f}"),
               ("confident false fixes (> {fix:g} m), rate (all / worst run)",
                ("confident_false_fix_rate", "worst_confident_false_fix_rate"), "{:.3f}"),
               ("TRACKING outputs > {fix:g} m off, rate (all / worst run)",
                ("false_tracking_rate", "worst_false_tracking_rate"), "{:.3f}"),
               ("expected calibration error (all / worst run)",
                ("expected_calibration_error", "worst_expected_calibration_error"), "{:.2f}"),
               ("x/y NEES while tracking: mean (all / worst run), fraction > 5.99",
                ("nees_mean", "worst_nees_mean", "nees_above_p95"), "{:.2f}"),
               ("runs: NEES mean in its 95 % band / first output TRACKING",
                ("nees_consistent_runs", "first_output_tracking_runs"), "{:d}"),
               ("latency p50 / p99 (ms)", ("latency_p50_ms", "latency_p99_ms"), "{:.2f}"))


def online_table(online, false_fix_m=5.0):
    """Markdown: rows = online metrics, columns = conditions (`false_fix_m`: the distance the
    false-fix rows were counted at, for their names)."""
    conds = [c for c in CONDITIONS if c in online] + [c for c in online if c not in CONDITIONS]
    lines = ["| online | " + " | ".join(conds) + " |", "|" + "---|" * (len(conds) + 1)]
    for name, keys, fmt in ONLINE_ROWS:
        keys = keys if isinstance(keys, tuple) else (keys,)
        cells = [" / ".join("–" if online[c].get(k) is None else fmt.format(online[c][k]) for k in keys)
                 for c in conds]
        lines.append(f"| {name.format(fix=false_fix_m)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
