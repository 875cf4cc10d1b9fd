#!/usr/bin/python3
"""How good was that replay: the online metrics of a localize_bag (or localization_monitor
--csv) CSV against its ground-truth columns (edenet_localization.online_metrics).

Usage: score_replay.py OUT.csv [--confident 0.5] [--json SUMMARY.json] [--png FIGURE.png]
"""
import argparse
import json
import sys

from edenet_localization import online_metrics


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("csv", help="one row per localizer output (localize_bag --out)")
    p.add_argument("--confident", type=float, default=online_metrics.CONFIDENT,
                   help="an output is confident at or above this confidence [0.5]")
    p.add_argument("--json", help="also write the summary here")
    p.add_argument("--png", help="also draw the estimates against the truth and the error over time here")
    a = p.parse_args(argv)
    try:
        cols = online_metrics.read_csv(a.csv)
        s = online_metrics.summarize(cols, a.confident)
    except (OSError, ValueError) as e:
        sys.stderr.write(f"score_replay: {e}\n")
        return 1
    print(online_metrics.report(s))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(s, f, indent=1)
    if a.png:
        if not len(cols["stamp"]):
            sys.stderr.write(f"score_replay: {a.csv} has no outputs to draw\n")
            return 1
        from edenet_localization.evaluation import plots  # matplotlib only when asked
        plots.replay(a.png, cols, a.csv)
        print(f"figure: {a.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
