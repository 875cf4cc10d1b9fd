"""edenet_localization.online_metrics on rows with known answers: the confidence threshold
counts as confident (the filter's TRACKING rule, >=), a kidnap's doubt and recovery
distances, the CSV written and read back, and scripts/score_replay.py on such a file.
(The known answers of the evaluation's use: test_evaluate_metrics.py; localize_bag's header
against the schema: test_localize_bag.py.)"""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from edenet_localization import online_metrics

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def row(t, status, x, truth_x, conf, truth_y=0.0):
    return {"stamp": t, "status": status, "easting": x, "northing": 0.0, "confidence": conf, "stddev_m": 0.5,
            "map_entry": 7, "descriptor_distance": 0.2, "truth_easting": truth_x, "truth_northing": truth_y,
            "error_m": None if truth_x is None else abs(x - truth_x), "latency_ms": 1.0, "raw_confidence": None}


def test_the_threshold_itself_is_confident():
    # errors 6 m at confidence 0.5 (= the threshold), 6 m at 0.49, 1 m at 0.5 and 3 m at 0.9
    rows = [row(0, "tracking", 6.0, 0.0, 0.5), row(1, "relocalizing", 6.0, 0.0, 0.49),
            row(2, "tracking", 1.0, 0.0, 0.5), row(3, "tracking", 3.0, 0.0, 0.9)]
    s = online_metrics.summarize(online_metrics.columns(rows), confident=0.5)
    assert s["confident_false_fixes"] == 1 and s["confident_false_fix_rate"] == 0.25
    # false TRACKING ignores the confidence: the 6 m TRACKING output only (3 m is within 5 m)
    assert s["false_tracking"] == 1 and s["false_tracking_rate"] == 0.25
    assert s["correct_when_confident"] == pytest.approx(1 / 3)  # of 6, 1, 3 m only 1 m is within 2 m
    assert s["fraction_localized"] == 0.75 and s["final_status"] == online_metrics.TRACKING
    assert s["final_error_m"] == 3.0
    assert s["error_p50_m"] == pytest.approx(3.0) and s["error_all_p50_m"] == pytest.approx(4.5)
    assert not s["kidnap"]
    none = online_metrics.summarize(online_metrics.columns(rows), confident=0.95)
    assert none["confident_false_fixes"] == 0 and none["correct_when_confident"] is None
    assert none["false_tracking"] == 1


def test_kidnap_doubt_and_recovery_are_metres_driven_after_the_jump():
    # 1 m per output along x; at t = 10 the truth jumps 60 m ahead while the estimate stays
    # on the old place (confident, 60 m off); the filter doubts at t = 13 (3 m driven after
    # the jump) and is right again from t = 16 (6 m).
    rows = [row(t, "tracking", float(t), float(t), 0.9) for t in range(10)]
    rows.append(row(9.5, "tracking", 9.5, None, 0.9))  # at the splice itself: no truth
    for t in range(10, 25):
        truth = 60.0 + t
        x = float(t) if t < 16 else truth
        rows.append(row(t, "tracking" if t != 13 else "relocalizing", x, truth, 0.9))
    rows.sort(key=lambda r: r["stamp"])
    s = online_metrics.summarize(online_metrics.columns(rows))
    assert s["kidnap"] and s["kidnap_stamp"] == 10.0
    assert s["kidnap_doubt_after_m"] == 3.0 and s["kidnap_relocalized_after_m"] == 6.0
    assert "kidnap: doubted after 3.0 m, re-localized after 6.0 m" in online_metrics.report(s)


def test_csv_round_trip_keeps_the_columns_and_blanks(tmp_path):
    rows = [row(1.25, "tracking", 3.0, 2.5, 0.75), row(2.5, "lost", 0.0, None, 0.0)]
    path = str(tmp_path / "out.csv")
    online_metrics.write_csv(path, rows)
    with open(path) as f:
        header, first = f.readline().strip(), f.readline().strip()
    assert header == ",".join(online_metrics.COLUMNS)
    assert first == "1.250000,tracking,3.000,0.000,0.7500,0.500,7,0.2000,2.500,0.000,0.500,1.0000,,,,,,"
    cols = online_metrics.read_csv(path)
    assert list(cols["status"]) == ["TRACKING", "LOST"]
    assert cols["error_m"][0] == 0.5 and math.isnan(cols["error_m"][1]) and math.isnan(cols["raw_confidence"][0])


def test_score_replay_prints_and_writes_the_summary(tmp_path):
    rows = [row(t, "tracking", t + 0.5, float(t), 0.8) for t in range(20)]
    path, out = str(tmp_path / "replay.csv"), str(tmp_path / "summary.json")
    online_metrics.write_csv(path, rows)
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "score_replay.py"), path, "--json", out],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "TRACKING 100.0%" in r.stdout and "p50 0.50 m" in r.stdout
    s = json.load(open(out))
    assert s["outputs"] == 20 and s["correct_when_confident"] == 1.0 and s["confidence_threshold"] == 0.5
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "score_replay.py"), str(tmp_path / "no.csv")],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "no.csv" in r.stderr
    assert np.isnan(online_metrics.percentile([], 50))


def test_score_replay_pools_several_runs(tmp_path):
    """Two runs: 10 outputs all TRACKING 0.5 m off, and 30 outputs with the last 10 TRACKING
    8 m off (the first 20 RELOCALIZING). Pooled over 40 outputs: TRACKING 20/40, false
    TRACKING 10/40 (worst run 10/30); the p95 reported is the worst run's (8 m)."""
    good = [row(t, "tracking", t + 0.5, float(t), 0.8) for t in range(10)]
    bad = [row(t, "relocalizing", t + 0.5, float(t), 0.3) for t in range(20)]
    bad += [row(t, "tracking", t + 8.0, float(t), 0.3) for t in range(20, 30)]
    paths = [str(tmp_path / "good.csv"), str(tmp_path / "bad.csv")]
    online_metrics.write_csv(paths[0], good)
    online_metrics.write_csv(paths[1], bad)
    out = str(tmp_path / "pooled.json")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "score_replay.py"), *paths, "--json", out],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "== pooled" in r.stdout and "40 outputs of 2 runs: TRACKING 50.0%" in r.stdout
    s = json.load(open(out))
    assert set(s["runs"]) == set(paths)
    p = s["pooled"]
    assert p["false_tracking_rate"] == pytest.approx(0.25) and p["worst_false_tracking_rate"] == pytest.approx(1 / 3)
    assert p["confident_false_fix_rate"] == 0.0 and p["error_p95_m"] == pytest.approx(8.0)
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "score_replay.py"), *paths, "--png",
                        str(tmp_path / "x.png")], capture_output=True, text=True)
    assert r.returncode == 2 and "one CSV" in r.stderr


def test_a_run_that_never_tracked_leaves_the_worst_percentiles_to_the_others():
    # A real survey line can end before the filter tracks: no error percentile (NaN). The
    # pooled "worst run" figures are those of the runs that have one.
    never = [row(t, "relocalizing", t + 0.5, float(t), 0.3) for t in range(10)]
    tracked = [row(t, "tracking", t + 0.25 * (t % 2), float(t), 0.8) for t in range(10)]
    runs = [online_metrics.summarize(online_metrics.columns(r)) for r in (never, tracked)]
    assert math.isnan(runs[0]["error_p95_m"])
    p = online_metrics.pool(runs)
    assert p["error_p50_m"] == pytest.approx(runs[1]["error_p50_m"]) and p["error_p95_m"] == pytest.approx(0.25)
    assert p["worst_fraction_localized"] == 0.0 and p["fraction_localized"] == 0.5


def test_pooled_kidnaps_give_the_median_the_worst_and_the_runs_never_relocalized():
    # Three kidnapped runs re-localized after 6, 10 and never (doubted after 3, 5, 4 m), one
    # run without a kidnap: 3 kidnaps, median of the two that did 8 m, worst 10 m, 1 never.
    def summary(relocalized, doubt):
        return {"kidnap": True, "kidnap_relocalized_after_m": relocalized, "kidnap_doubt_after_m": doubt}
    runs = [summary(6.0, 3.0), summary(10.0, 5.0), summary(float("nan"), 4.0), {"kidnap": False}]
    p = online_metrics.pool_kidnaps(runs)
    assert p == {"kidnap_runs": 3, "kidnap_never_relocalized": 1, "kidnap_relocalized_p50_m": 8.0,
                 "worst_kidnap_relocalized_after_m": 10.0, "worst_kidnap_doubt_after_m": 5.0}
    assert online_metrics.pool_kidnaps([{"kidnap": False}]) == {}
    never = online_metrics.pool_kidnaps([summary(float("nan"), float("nan"))])
    assert never["kidnap_relocalized_p50_m"] is None and never["kidnap_never_relocalized"] == 1


def test_a_ground_truth_track_counts_the_travel_without_outputs():
    # The truth every 0.5 s at 1 m/s jumps 60 m ahead at t = 10; no output comes until t = 13
    # (a window filling again), and that one is right: 3 m driven after the jump, which only
    # the track shows (the outputs' own truth columns start again at t = 13).
    ts = np.arange(0.0, 20.0, 0.5)
    track = (ts, np.where(ts < 10, ts, ts + 60.0), np.zeros_like(ts))
    rows = [row(t, "tracking", float(t), float(t), 0.9) for t in range(10)]
    rows += [row(t, "tracking", 60.0 + t, 60.0 + t, 0.9) for t in range(13, 20)]
    cols = online_metrics.columns(rows)
    live = online_metrics.kidnap(cols, truth=track)
    assert live["kidnap_stamp"] == 10.0
    assert live["kidnap_doubt_after_m"] == 3.0 and live["kidnap_relocalized_after_m"] == 3.0
    assert online_metrics.kidnap(cols)["kidnap_doubt_after_m"] == 0.0


def test_nees_against_the_published_covariance():
    """TRACKING outputs 0/1/2/3 m off with stddev 1 m: NEES 0, 1, 4, 9 (mean 3.5, one of
    four above 5.99); an output 0.1 m off with stddev 0.05 m is scored against the published
    floor of 0.01 m^2 (NEES 1, not 4); other statuses do not count. The band of a mean of
    N = 5 chi^2(2) values is chi^2(10)'s 2.5 / 97.5 % quantiles (3.247, 20.483) over 5."""
    rows = [{"stamp": i, "status": st, "error_m": e, "stddev_m": sd, "confidence": 0.9}
            for i, (st, e, sd) in enumerate([("tracking", 0, 1), ("tracking", 1, 1), ("tracking", 2, 1),
                                              ("tracking", 3, 1), ("tracking", 0.1, 0.05), ("lost", 50, 1)])]
    n = online_metrics.nees(online_metrics.columns(rows))
    assert n["nees_outputs"] == 5
    assert n["nees_mean"] == pytest.approx((0 + 1 + 4 + 9 + 1) / 5)
    assert n["nees_p50"] == pytest.approx(1.0) and n["nees_above_p95"] == pytest.approx(0.2)
    assert n["nees_band"] == pytest.approx([3.247 / 5, 20.483 / 5], rel=1e-2)
    assert n["nees_consistent"] is True
    assert n["nees_effective_outputs"] == 5  # the lag-1 autocorrelation is negative: independent
    far = online_metrics.nees(online_metrics.columns([dict(rows[0], error_m=10.0)] * 50))
    assert far["nees_mean"] == pytest.approx(100.0) and far["nees_consistent"] is False
    assert online_metrics.nees(online_metrics.columns(rows[-1:]))["nees_mean"] is None


def test_effective_samples_count_what_consecutive_outputs_share():
    """Independent values count once each; each value repeated ten times still counts once
    (the same band for the same evidence); an AR(1) series with coefficient a is worth
    n (1 - a) / (1 + a) values."""
    rng = np.random.default_rng(3)
    v = rng.chisquare(2, 4000)
    assert online_metrics.effective_samples(v) == pytest.approx(4000, rel=0.1)
    assert online_metrics.effective_samples(np.repeat(v, 10)) == pytest.approx(4000, rel=0.1)
    x, e = np.zeros(20000), rng.normal(size=20000)
    for i in range(1, len(x)):
        x[i] = 0.9 * x[i - 1] + e[i]
    assert online_metrics.effective_samples(x) == pytest.approx(20000 * 0.1 / 1.9, rel=0.15)
    assert online_metrics.effective_samples(np.ones(7)) == 7 and online_metrics.effective_samples([2.0]) == 1
    # A drive whose errors persist (a new error every 25 outputs, 400 of them): the band of
    # the mean is about that of the 400 errors, not of the 10000 outputs.
    blocks = np.random.default_rng(0).chisquare(2, 400)
    rows = [{"stamp": i, "status": "tracking", "error_m": float(np.sqrt(blocks[i // 25])), "stddev_m": 1.0,
             "confidence": 0.9} for i in range(10000)]
    n = online_metrics.nees(online_metrics.columns(rows))
    assert 400 * 0.6 < n["nees_effective_outputs"] < 400 * 1.4, n["nees_effective_outputs"]
    k = n["nees_effective_outputs"]
    assert n["nees_band"] == pytest.approx([online_metrics.chi2_quantile(2 * k, -1.96) / k,
                                           online_metrics.chi2_quantile(2 * k, 1.96) / k])
    assert n["nees_band"][1] - n["nees_band"][0] > 0.4  # 10000 outputs taken as independent: 0.11


def test_a_replay_without_the_confidence_model_columns_reads_with_them_empty(tmp_path):
    old = [c for c in online_metrics.COLUMNS if c not in online_metrics.OPTIONAL]
    path = tmp_path / "old.csv"
    path.write_text(",".join(old) + "\n1.0,tracking,3,2,0.8,0.5,7,0.2,3,2,0,1.0,0.7\n")
    cols = online_metrics.read_csv(str(path))
    assert cols["raw_confidence"][0] == 0.7 and all(math.isnan(cols[c][0]) for c in online_metrics.OPTIONAL)
    path.write_text(",".join(old[:-1]) + "\n1.0,tracking,3,2,0.8,0.5,7,0.2,3,2,0,1.0\n")
    with pytest.raises(ValueError, match="raw_confidence"):
        online_metrics.read_csv(str(path))
