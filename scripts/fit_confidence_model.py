#!/usr/bin/python3
"""Fits the localizer's confidence model (filter_confidence_model) from replays with truth.

The filter's calibrated confidence says how concentrated its hypotheses are; on ground the
map does not cover they still concentrate on the least-bad place. The confidence model
(include/edenet_localization/localize/confidence_model.hpp) adds what gives such a place
away: the estimate's match distance averaged over the last tens of metres, how far the
place has held, and how much better than the estimate's the best match elsewhere has been
(the match gap). This script reads localize_bag CSVs (columns base_confidence,
match_distance_mean, held_m, match_gap_mean), fits a logistic regression of "within
--radius of the truth" on those features, and prints the coefficients as the value of
filter_confidence_model. Fit on validation worlds with every condition the localizer must
judge (the unmapped lane included), never on evaluation worlds. --false-weight counts each
output more than 5 m off that many times: the likelihood alone weighs a 100 m miss like a
2.1 m one, while a confident false fix is what a consumer pays for. --score scores the fit
on other replays: expected calibration error and confident false fixes (confidence >= 0.5,
more than 5 m off) of each file, base -> modelled. --cross-validate estimates how the fit
does on a world it has not seen: the replays are named WORLD_CONDITION.csv (as
scripts/validation_worlds.sh writes them); each world is scored by the model fitted on
the others, and each condition's held-out outputs are pooled.

Usage: fit_confidence_model.py RUN.csv [RUN.csv ...] [--radius 2.0] [--false-weight 1]
       [--without-gap] [--score HELD_OUT.csv ...] [--cross-validate]
"""
import argparse
import collections
import os
import sys

import numpy as np

from edenet_localization import online_metrics

HELD_CAP_M = 100.0  # confidence_model.hpp, kHeldCapM (a test holds the two equal)
CLAMP = 1e-3        # the base confidence is clamped to [CLAMP, 1 - CLAMP] before its logit
L2 = 1e-4           # ridge on the standardised features: keeps the Newton steps finite


def features(base, match, held, gap=None):
    """The model's inputs, in its coefficients' order after the bias (no gap: four)."""
    p = np.clip(np.asarray(base, dtype=float), CLAMP, 1.0 - CLAMP)
    cols = [np.log(p / (1.0 - p)), np.asarray(match, dtype=float),
            np.minimum(np.maximum(np.asarray(held, dtype=float), 0.0), HELD_CAP_M) / HELD_CAP_M]
    if gap is not None:
        cols.append(np.asarray(gap, dtype=float))
    return np.column_stack(cols)


def apply(model, base, match, held, gap=None):
    """The localizer's confidence under `model` (bias and four weights, or three: no gap)."""
    if len(model) == 5 and gap is None:
        raise ValueError("a five-coefficient model needs the match gap")
    z = model[0] + features(base, match, held, gap if len(model) == 5 else None) @ np.asarray(model[1:], dtype=float)
    return 1.0 / (1.0 + np.exp(-z))


def fit(x, hit, weight=None, iterations=50):
    """Logistic regression (Newton's method) of hit on the columns of x, each row counted
    `weight` times (default once): [bias, weights]."""
    mu, sd = x.mean(axis=0), x.std(axis=0)
    sd[sd == 0] = 1.0
    f = np.column_stack([np.ones(len(x)), (x - mu) / sd])
    y = np.asarray(hit, dtype=float)
    c = np.ones(len(y)) if weight is None else np.asarray(weight, dtype=float) / np.mean(weight)
    w = np.zeros(f.shape[1])
    for _ in range(iterations):
        p = 1.0 / (1.0 + np.exp(-f @ w))
        grad = f.T @ (c * (p - y)) / len(y) + L2 * w
        hess = (f.T * (c * p * (1.0 - p))) @ f / len(y) + L2 * np.eye(len(w))
        step = np.linalg.solve(hess, grad)
        w -= step
        if np.abs(step).max() < 1e-9:
            break
    weights = w[1:] / sd
    return np.concatenate([[w[0] - (weights * mu).sum()], weights])


def scored(path, radius, gap=True):
    """A replay's features (gap None without it), whether each output is within radius, and its error."""
    cols = online_metrics.read_csv(path)
    need = ("base_confidence", "match_distance_mean", "held_m") + (("match_gap_mean",) if gap else ())
    if not all(np.isfinite(cols[c]).any() for c in need):
        raise SystemExit(f"fit_confidence_model: {path}: no {', '.join(need)} values "
                         "(a replay by a localize_bag older than the confidence model's features"
                         + ("; --without-gap fits the model without the match gap)" if gap else ")"))
    ok = np.isfinite(cols["error_m"]) & np.all([np.isfinite(cols[c]) for c in need], axis=0)
    return (cols["base_confidence"][ok], cols["match_distance_mean"][ok], cols["held_m"][ok],
            cols["match_gap_mean"][ok] if gap else None, cols["error_m"][ok] <= radius, cols["error_m"][ok])


def summary(conf, hit, err):
    """ECE and the fraction of outputs confident (>= 0.5) and more than 5 m off."""
    ece = online_metrics.calibration(conf, hit)["expected_calibration_error"]
    false = np.mean((conf >= online_metrics.CONFIDENT) & (err > online_metrics.FALSE_FIX_M))
    return ece, false


def pooled(parts):
    """scored() results of several replays as one (gaps None when the parts have none)."""
    return tuple(None if c[0] is None else np.concatenate(c) for c in zip(*parts))


def fit_weighted(base, match, held, gaps, hit, err, false_weight):
    """The model fitted on pooled outputs, those more than 5 m off counted false_weight times."""
    return fit(features(base, match, held, gaps), hit, np.where(err > online_metrics.FALSE_FIX_M, false_weight, 1.0))


def world_and_condition(path):
    """"301_rainy.csv" -> ("301", "rainy"): the names scripts/validation_worlds.sh gives replays."""
    world, sep, condition = os.path.splitext(os.path.basename(path))[0].partition("_")
    if not sep or not world or not condition:
        raise SystemExit(f"fit_confidence_model: {path}: --cross-validate needs replays named "
                         "WORLD_CONDITION.csv (e.g. 301_rainy.csv)")
    return world, condition


def cross_validate(paths, parts, radius, false_weight):
    """Leave one world out: per condition, the ECE and confident false fixes of every world's
    outputs under the model fitted on the other worlds; rows (condition, outputs, ece, false)."""
    names = [world_and_condition(p) for p in paths]
    worlds = sorted({w for w, _ in names})
    if len(worlds) < 2:
        raise SystemExit(f"fit_confidence_model: --cross-validate needs replays of two worlds or more, got {worlds}")
    held_out = collections.defaultdict(lambda: ([], [], []))
    for world in worlds:
        model = fit_weighted(*pooled([part for (w, _), part in zip(names, parts) if w != world]), false_weight)
        for (w, condition), (b, m, h, g, hit, err) in zip(names, parts):
            if w == world:
                conf, hits, errs = held_out[condition]
                conf.append(apply(model, b, m, h, g)), hits.append(hit), errs.append(err)
    rows = []
    for condition in sorted(held_out):
        conf, hit, err = (np.concatenate(c) for c in held_out[condition])
        rows.append((condition, len(conf)) + summary(conf, hit, err))
    return worlds, rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("csv", nargs="+")
    p.add_argument("--radius", type=float, default=online_metrics.CORRECT_M)
    p.add_argument("--false-weight", type=float, default=1.0,
                   help="count each output more than 5 m off this many times [1]")
    p.add_argument("--without-gap", action="store_true", help="fit the four-coefficient model (no match gap)")
    p.add_argument("--score", nargs="+", default=[], metavar="CSV", help="replays to score the fit on")
    p.add_argument("--cross-validate", action="store_true",
                   help="score each world (WORLD_CONDITION.csv) with the model fitted on the others")
    a = p.parse_args(argv)
    if not a.false_weight > 0:
        p.error(f"--false-weight {a.false_weight}: must be > 0")
    gap = not a.without_gap
    parts = [scored(path, a.radius, gap) for path in a.csv]
    outputs = pooled(parts)
    base, hit = outputs[0], outputs[4]
    if len(base) < 100 or hit.all() or not hit.any():
        sys.exit("fit_confidence_model: %d scored outputs, %d within %g m: need at least 100 with both "
                 "answers" % (len(base), int(hit.sum()), a.radius))
    model = fit_weighted(*outputs, a.false_weight)
    print("# %d outputs, %.1f %% within %g m" % (len(base), 100.0 * hit.mean(), a.radius))
    print('filter_confidence_model: "%s"' % " ".join("%.4f" % v for v in model))
    model = [round(v, 4) for v in model]  # as printed, as the yaml gets them
    if a.score:
        print("# ECE, confident (>= 0.5) and > 5 m off: base -> modelled")
        for path in a.score:
            b, m, h, g, hit, err = scored(path, a.radius, gap)
            (e0, f0), (e1, f1) = summary(b, hit, err), summary(apply(model, b, m, h, g), hit, err)
            print("#   %s: %d outputs, ECE %.3f -> %.3f, confident false %.2f -> %.2f %%"
                  % (path, len(b), e0, e1, 100 * f0, 100 * f1))
    if a.cross_validate:
        worlds, rows = cross_validate(a.csv, parts, a.radius, a.false_weight)
        print("# leave one world out (%d worlds: %s): per condition, ECE, confident false fixes" % (len(worlds), " ".join(worlds)))
        for condition, n, ece, false in rows:
            print("#   %s: %d outputs, ECE %.3f, confident false %.2f %%" % (condition, n, ece, 100 * false))


if __name__ == "__main__":
    main()
