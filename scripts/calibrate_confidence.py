#!/usr/bin/python3
"""Fits the localizer's confidence calibration from replays with ground truth.

The filter's raw confidence (posterior mass within 2 m of its estimate) is only as
honest as the model's descriptor distances: with the default weights it is over-
confident. This script reads localize_bag CSVs (their raw_confidence column), bins the raw
confidence, takes the fraction of
outputs within --radius of the truth per bin, makes it monotone (pool adjacent
violators: isotonic regression) and prints the knots as the value of
filter_confidence_calibration for config/localizer.yaml. Fit it on worlds the
evaluation does not use. --score scores the fitted knots on other replays (held-out
worlds, or one condition at a time): the expected calibration error of each file's raw and
calibrated confidence, as the localizer would publish it, and of the files together.

Usage: calibrate_confidence.py RUN.csv [RUN.csv ...] [--radius 2.0] [--bins 12]
                               [--score HELD_OUT.csv ...]
"""
import argparse

import numpy as np

from edenet_localization import online_metrics


def isotonic(values, weights):
    """Pool adjacent violators: the non-decreasing fit of `values` (weighted)."""
    blocks = []  # [value, weight, count]
    for v, w in zip(values, weights):
        blocks.append([v, w, 1])
        while len(blocks) > 1 and blocks[-2][0] > blocks[-1][0]:
            v2, w2, n2 = blocks.pop()
            v1, w1, n1 = blocks.pop()
            blocks.append([(v1 * w1 + v2 * w2) / (w1 + w2), w1 + w2, n1 + n2])
    out = []
    for v, _, n in blocks:
        out += [v] * n
    return out


def fit(raw, hit, bins):
    """Knots (raw confidence at bin centre -> fraction within radius), quantile bins."""
    pairs = sorted(zip(raw, hit))
    n = len(pairs)
    centres, fractions, counts = [], [], []
    for b in range(bins):
        chunk = pairs[b * n // bins:(b + 1) * n // bins]
        if not chunk:
            continue
        centres.append(sum(c for c, _ in chunk) / len(chunk))
        fractions.append(sum(h for _, h in chunk) / len(chunk))
        counts.append(len(chunk))
    return centres, isotonic(fractions, counts), counts


def apply(knots, raw):
    """The localizer's mapping of raw to calibrated confidence (place_filter.cpp,
    calibrate(); a test holds the two equal): linear between the knots and an implicit
    (0, 0), held at the last knot's value beyond it."""
    xs, ys = [0.0] + [x for x, _ in knots], [0.0] + [y for _, y in knots]
    return np.interp(np.asarray(raw, dtype=float), xs, ys)


def scored(path, radius):
    """A replay's raw confidence and whether each scored output is within radius."""
    cols = online_metrics.read_csv(path)
    ok = np.isfinite(cols["error_m"]) & np.isfinite(cols["raw_confidence"])
    return cols["raw_confidence"][ok], cols["error_m"][ok] <= radius


def score(knots, paths, radius):
    """Rows (file, outputs, ECE of the raw confidence, ECE calibrated), the last pooled."""
    rows, raws, hits = [], [], []
    for path in paths:
        raw, hit = scored(path, radius)
        raws.append(raw)
        hits.append(hit)
        rows.append((path, len(raw), ece(raw, hit), ece(apply(knots, raw), hit)))
    raw, hit = np.concatenate(raws), np.concatenate(hits)
    rows.append(("pooled", len(raw), ece(raw, hit), ece(apply(knots, raw), hit)))
    return rows


def ece(conf, hit):
    return online_metrics.calibration(conf, hit)["expected_calibration_error"]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("csv", nargs="+")
    p.add_argument("--radius", type=float, default=online_metrics.CORRECT_M)
    p.add_argument("--bins", type=int, default=12)
    p.add_argument("--score", nargs="+", default=[], metavar="CSV", help="replays to score the fitted knots on")
    a = p.parse_args(argv)
    raw, hit = [], []
    for path in a.csv:
        r, h = scored(path, a.radius)
        raw += r.tolist()
        hit += h.astype(float).tolist()
    if len(raw) < 10 * a.bins:
        raise SystemExit("calibrate_confidence: %d scored outputs are too few for %d bins" % (len(raw), a.bins))
    centres, fitted, counts = fit(raw, hit, a.bins)
    for c, f, n in zip(centres, fitted, counts):
        print("# raw %.3f -> %.3f  (%d outputs)" % (c, f, n))
    knots = [(round(c, 3), round(f, 3)) for c, f in zip(centres, fitted)]  # as printed, as the yaml gets them
    print('filter_confidence_calibration: "%s"' % " ".join("%.3f:%.3f" % k for k in knots))
    if a.score:
        print("# expected calibration error (within %g m), raw -> calibrated:" % a.radius)
        for path, n, before, after in score(knots, a.score, a.radius):
            print("#   %s: %d outputs, %.3f -> %.3f" % (path, n, before, after))


if __name__ == "__main__":
    main()
