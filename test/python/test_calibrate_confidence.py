"""scripts/calibrate_confidence.py: the isotonic fit, the knots it prints and the scoring of
those knots on held-out replays, each against answers worked out by hand. (That its
mapping of raw to calibrated confidence is the localizer's: test_localize_bag.py.)"""
import csv
import os
import subprocess
import sys

import numpy as np
import pytest

from tools import load_script

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "calibrate_confidence.py")


cal = load_script(SCRIPT)


def replay(path, raw, error):
    """A localize_bag CSV with the given raw confidences and errors (the other columns filler)."""
    cols = ["stamp", "status", "easting", "northing", "confidence", "stddev_m", "map_entry",
            "descriptor_distance", "truth_easting", "truth_northing", "error_m", "latency_ms", "raw_confidence"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for k, (r, e) in enumerate(zip(raw, error)):
            w.writerow([k * 0.01, "tracking", 0, 0, r, 1.0, k, 0.3, 0, 0, e, 0.5, r])
    return str(path)


def test_isotonic_pools_adjacent_violators():
    assert cal.isotonic([0.2, 0.1, 0.5], [1, 1, 1]) == pytest.approx([0.15, 0.15, 0.5])
    assert cal.isotonic([0.6, 0.2], [3, 1]) == pytest.approx([0.5, 0.5])  # weighted: (1.8 + 0.2) / 4
    assert cal.isotonic([0.1, 0.2, 0.3], [1, 1, 1]) == [0.1, 0.2, 0.3]


def test_knots_are_the_fraction_within_the_radius_per_quantile_bin():
    # Two bins of four outputs: raw 0.1..0.4 with one of four right, raw 0.6..0.9 with three.
    raw = [0.1, 0.2, 0.3, 0.4, 0.6, 0.7, 0.8, 0.9]
    hit = [0, 0, 1, 0, 1, 1, 0, 1]
    centres, fitted, counts = cal.fit(raw, hit, 2)
    assert centres == pytest.approx([0.25, 0.75])
    assert fitted == pytest.approx([0.25, 0.75])
    assert counts == [4, 4]


def test_apply_is_linear_from_zero_and_held_beyond_the_last_knot():
    knots = [(0.2, 0.1), (0.6, 0.9)]
    assert cal.apply(knots, [0.0, 0.1, 0.2, 0.4, 0.6, 0.95]) == pytest.approx([0.0, 0.05, 0.1, 0.5, 0.9, 0.9])


def test_held_out_scoring_of_the_printed_knots(tmp_path):
    # Fit: raw 0.2 is right 1 time in 4, raw 0.8 3 times in 4 (100 outputs each), so the
    # knots are 0.2:0.25 0.8:0.75. The held-out replay is right as often at the same raw
    # values: calibrated, its ECE is 0; the raw confidence is 0.05 off in both bins.
    raw = [0.2] * 100 + [0.8] * 100
    err = [1.0 if k % 4 == 0 else 9.0 for k in range(100)] + [9.0 if k % 4 == 0 else 1.0 for k in range(100)]
    fit_csv = replay(tmp_path / "fit.csv", raw, err)
    held = replay(tmp_path / "held.csv", raw, err)
    r = subprocess.run([sys.executable, SCRIPT, fit_csv, "--bins", "2", "--score", held],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert 'filter_confidence_calibration: "0.200:0.250 0.800:0.750"' in r.stdout
    assert "held.csv: 200 outputs, 0.050 -> 0.000" in r.stdout
    assert "pooled: 200 outputs, 0.050 -> 0.000" in r.stdout
    rows = cal.score([(0.2, 0.25), (0.8, 0.75)], [held], 2.0)
    assert [n for _, n, _, _ in rows] == [200, 200]
    assert rows[-1][3] == pytest.approx(0.0)


def test_too_few_outputs_are_refused_by_name(tmp_path):
    few = replay(tmp_path / "few.csv", np.linspace(0.1, 0.9, 20), [1.0] * 20)
    r = subprocess.run([sys.executable, SCRIPT, few], capture_output=True, text=True)
    assert r.returncode != 0
    assert "20 scored outputs are too few for 12 bins" in r.stderr
