"""scripts/fit_confidence_model.py: the logistic fit recovers a model that generated the
data, prints it as the yaml takes it, scores it on held-out replays, and refuses replays
without the features by name. (That its formula is the localizer's: test_localize_bag.py.)"""
import csv
import os
import subprocess
import sys

import numpy as np
import pytest

from edenet_localization import online_metrics
from tools import load_script

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "fit_confidence_model.py")
fit = load_script(SCRIPT)
MODEL = [0.5, 0.8, -6.0, 2.0, 8.0]


def replay(path, base, match, held, error, gap=None, confidence=None):
    """A localize_bag CSV with these features and errors (the other columns filler; no gap:
    its column empty, as a replay from before the gap was a feature reads)."""
    conf = base if confidence is None else confidence
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(online_metrics.COLUMNS)
        for k in range(len(base)):
            w.writerow([k * 0.01, "tracking", 0, 0, "%.6f" % conf[k], 1.0, k, 0.3, 0, 0, error[k], 0.5, 0.5,
                        "%.6f" % base[k], "%.6f" % match[k], "%.3f" % held[k],
                        "" if gap is None else "%.6f" % gap[k]])
    return str(path)


def drawn(n, seed, model=MODEL):
    """Features drawn at random and outcomes drawn from `model`: right ones 1 m off, wrong 9 m."""
    rng = np.random.default_rng(seed)
    base, match, held = rng.uniform(0.02, 0.98, n), rng.uniform(0.1, 0.8, n), rng.uniform(0, 80, n)
    gap = rng.uniform(-0.2, 0.1, n)
    hit = rng.uniform(size=n) < fit.apply(model, base, match, held, gap)
    return base, match, held, np.where(hit, 1.0, 9.0), gap


def test_the_fit_recovers_the_model_that_drew_the_outcomes():
    base, match, held, err, gap = drawn(40000, 1)
    w = fit.fit(fit.features(base, match, held, gap), err <= 2.0)
    assert w == pytest.approx(MODEL, abs=0.3)
    # Without the gap the four-coefficient model is fitted (to data drawn without it).
    base, match, held, err, _ = drawn(40000, 1, MODEL[:4])
    assert fit.fit(fit.features(base, match, held), err <= 2.0) == pytest.approx(MODEL[:4], abs=0.15)


def test_a_false_weight_counts_the_far_misses_that_many_times():
    # Weight 3 on the 9 m misses is the fit of those rows written three times (to the ridge's
    # standardisation, which sees each row once in one and three times in the other).
    base, match, held, err, gap = drawn(3000, 4)
    x, hit, far = fit.features(base, match, held, gap), err <= 2.0, err > 5.0
    weighted = fit.fit(x, hit, np.where(far, 3.0, 1.0))
    tripled = fit.fit(np.concatenate([x, x[far], x[far]]), np.concatenate([hit, hit[far], hit[far]]))
    assert weighted == pytest.approx(tripled, rel=0.02)
    assert weighted[0] < fit.fit(x, hit)[0]  # the misses weigh more: a lower bias


def test_apply_is_the_documented_formula():
    # sigmoid(0.5 + 0.8 logit(0.8) - 6 x 0.3 + 2 x min(25, cap) / cap + 8 x -0.05); held beyond the cap is the cap.
    cap = fit.HELD_CAP_M
    assert cap == 100.0  # confidence_model.hpp's kHeldCapM (test_localize_bag holds the localizer to it)
    z = 0.5 + 0.8 * np.log(4.0) - 1.8 + 2.0 * 25.0 / cap
    assert fit.apply(MODEL, [0.8], [0.3], [25.0], [-0.05])[0] == pytest.approx(1 / (1 + np.exp(-(z - 0.4))))
    assert fit.apply(MODEL[:4], [0.8], [0.3], [25.0])[0] == pytest.approx(1 / (1 + np.exp(-z)))
    assert fit.apply(MODEL, [0.8], [0.3], [500.0], [0])[0] == pytest.approx(fit.apply(MODEL, [0.8], [0.3], [cap], [0])[0])
    assert fit.apply(MODEL, [0.8], [0.3], [0.9 * cap], [0])[0] < fit.apply(MODEL, [0.8], [0.3], [cap], [0])[0]
    assert np.isfinite(fit.apply(MODEL, [0.0, 1.0], [0.3, 0.3], [0.0, 0.0], [0, 0])).all()  # clamped logit
    with pytest.raises(ValueError, match="match gap"):
        fit.apply(MODEL, [0.8], [0.3], [25.0])


def test_prints_the_model_and_scores_held_out_replays(tmp_path):
    fit_csv = replay(tmp_path / "fit.csv", *drawn(40000, 2))
    base, match, held, err, gap = drawn(5000, 3)
    held_out = replay(tmp_path / "held.csv", base, match, held, err, gap)
    r = subprocess.run([sys.executable, SCRIPT, fit_csv, "--score", held_out], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    line = next(s for s in r.stdout.splitlines() if s.startswith("filter_confidence_model:"))
    printed = [float(v) for v in line.split('"')[1].split()]
    assert printed == pytest.approx(MODEL, abs=0.3)
    # The held-out file's base confidence is far from its outcomes, the fitted model close.
    row = next(s for s in r.stdout.splitlines() if "held.csv" in s)
    before, after = (float(v) for v in row.split("ECE ")[1].split(",")[0].split(" -> "))
    assert before > 0.1 and after < 0.03, row


def test_replays_without_the_features_or_with_one_answer_are_refused_by_name(tmp_path):
    old = tmp_path / "old.csv"
    cols = [c for c in online_metrics.COLUMNS if c not in online_metrics.OPTIONAL]
    old.write_text(",".join(cols) + "\n" + "\n".join("%d,tracking,0,0,0.5,1,0,0.3,0,0,1,0.5,0.5" % k
                                                      for k in range(200)) + "\n")
    r = subprocess.run([sys.executable, SCRIPT, str(old)], capture_output=True, text=True)
    assert r.returncode != 0 and "old.csv: no base_confidence, match_distance_mean, held_m, match_gap_mean values" in r.stderr
    # A replay from before the match gap: named, and fitted without it when asked to.
    base, match, held, err, _ = drawn(2000, 5, MODEL[:4])
    no_gap = replay(tmp_path / "nogap.csv", base, match, held, err)
    r = subprocess.run([sys.executable, SCRIPT, no_gap], capture_output=True, text=True)
    assert r.returncode != 0 and "--without-gap" in r.stderr
    r = subprocess.run([sys.executable, SCRIPT, no_gap, "--without-gap"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert len(next(s for s in r.stdout.splitlines() if s.startswith("filter_confidence_model:")).split('"')[1].split()) == 4
    r = subprocess.run([sys.executable, SCRIPT, no_gap, "--false-weight", "0"], capture_output=True, text=True)
    assert r.returncode != 0 and "--false-weight 0.0: must be > 0" in r.stderr
    n = 300
    right = replay(tmp_path / "right.csv", np.full(n, 0.9), np.full(n, 0.2), np.full(n, 10.0), np.full(n, 0.5),
                   np.full(n, 0.02))
    r = subprocess.run([sys.executable, SCRIPT, right], capture_output=True, text=True)
    assert r.returncode != 0 and "300 scored outputs, 300 within 2 m" in r.stderr


def test_cross_validation_scores_each_world_with_the_model_fitted_on_the_others(tmp_path):
    # Three worlds drawn from one model: every world's held-out outputs are calibrated; a
    # world drawn from another model (every far miss confident) is not, as no other world
    # taught the fit that.
    paths = [replay(tmp_path / ("%d_%s.csv" % (w, c)), *drawn(15000, 10 * w + k))
             for w in (1, 2, 3) for k, c in enumerate(("sunny", "rainy"))]
    r = subprocess.run([sys.executable, SCRIPT, *paths, "--cross-validate"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "leave one world out (3 worlds: 1 2 3)" in r.stdout
    rows = {s.split(":")[0].strip("# "): s for s in r.stdout.splitlines() if "outputs, ECE" in s}
    assert set(rows) == {"sunny", "rainy"} and "45000 outputs" in rows["rainy"]
    assert all(float(s.split("ECE ")[1].split(",")[0]) < 0.02 for s in rows.values()), rows
    other = replay(tmp_path / "4_snowy.csv", *drawn(15000, 99, [4.0, 0.0, 0.0, 0.0, 0.0]))
    r = subprocess.run([sys.executable, SCRIPT, *paths, other, "--cross-validate"], capture_output=True, text=True)
    snowy = next(s for s in r.stdout.splitlines() if "snowy:" in s)
    assert float(snowy.split("ECE ")[1].split(",")[0]) > 0.1, snowy


def test_cross_validation_needs_world_names_and_two_worlds(tmp_path):
    one = replay(tmp_path / "1_sunny.csv", *drawn(2000, 6))
    r = subprocess.run([sys.executable, SCRIPT, one, "--cross-validate"], capture_output=True, text=True)
    assert r.returncode != 0 and "two worlds or more, got ['1']" in r.stderr
    unnamed = replay(tmp_path / "sunny.csv", *drawn(2000, 7))
    r = subprocess.run([sys.executable, SCRIPT, one, unnamed, "--cross-validate"], capture_output=True, text=True)
    assert r.returncode != 0 and "sunny.csv: --cross-validate needs replays named WORLD_CONDITION.csv" in r.stderr
