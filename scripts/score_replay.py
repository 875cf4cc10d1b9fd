#!/usr/bin/python3
"""How good was that replay: the online metrics of a localize_bag (or localization_monitor
--csv) CSV against its ground-truth columns (edenet_localization.online_metrics). Given
several CSVs (e.g. one condition's runs over several worlds), each run's summary and then
the runs pooled as make eval pools them.

Usage: score_replay.py OUT.csv [MORE.csv ...] [--confident 0.5] [--json SUMMARY.json] [--png FIGURE.png]
"""
import argparse
import json
import sys

from edenet_localization import online_metrics
from edenet_localization.atomic import atomic_open


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("csv", nargs="+", help="one row per localizer output (localize_bag --out)")
    p.add_argument("--confident", type=float, default=online_metrics.CONFIDENT,
                   help="an output is confident at or above this confidence [0.5]")
    p.add_argument("--json", help="also write the summary here (several CSVs: {runs: {csv: summary}, pooled})")
    p.add_argument("--png", help="also draw the estimates against the truth and the error over time here (one CSV)")
    a = p.parse_args(argv)
    if a.png and len(a.csv) > 1:
        sys.stderr.write("score_replay: --png draws one replay; give one CSV\n")
        return 2
    runs = {}
    for path in a.csv:
        try:
            cols = online_metrics.read_csv(path)
            runs[path] = online_metrics.summarize(cols, a.confident)
        except (OSError, ValueError) as e:
            sys.stderr.write(f"score_replay: {e}\n")
            return 1
        if len(a.csv) > 1:
            print(f"== {path}")
        print(online_metrics.report(runs[path]))
    out = runs[a.csv[0]]
    if len(a.csv) > 1:
        out = {"runs": runs, "pooled": online_metrics.pool(list(runs.values()))}
        print(f"== pooled\n{online_metrics.pool_report(out['pooled'])}")
    if a.json:
        with atomic_open(a.json) as f:
            json.dump(out, f, indent=1)
    if a.png:
        if not len(cols["stamp"]):
            sys.stderr.write(f"score_replay: {a.csv[0]} has no outputs to draw\n")
            return 1
        from edenet_localization.evaluation import plots  # matplotlib only when asked
        plots.replay(a.png, cols, a.csv[0])
        print(f"figure: {a.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
