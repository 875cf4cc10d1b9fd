#!/usr/bin/python3
"""Watches the localizer during a bag replay and scores it against the bag's ground truth.

Subscribes to the localizer's `localization` output and the replayed ground truth
(geometry_msgs/PoseStamped, default /ground_truth/pose); ends when outputs have stopped
for --idle seconds after some arrived, or after --timeout. Prints (and with --json
writes) the online metrics (edenet_localization.online_metrics: the same numbers
score_replay.py gives for a localize_bag CSV) and the live graph's (output rate, tf).
With --csv it also writes one row per output in localize_bag's CSV format (evaluate.py
--online nodelet scores it), where latency_ms is end to end: the output's arrival here
minus the arrival of the sweep with its stamp on --scan.

Usage: localization_monitor.py [--truth /ground_truth/pose] [--idle 3] [--timeout 600]
                               [--confident 0.5] [--json OUT.json] [--csv OUT.csv] [--scan /gpr/scan]
"""
import argparse
import json
import sys

import rospy

from edenet_localization import online_metrics
from edenet_localization.monitor import Monitor, report


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--truth", default="/ground_truth/pose")
    p.add_argument("--output", default="localization")
    p.add_argument("--idle", type=float, default=3.0)
    p.add_argument("--timeout", type=float, default=600.0)
    p.add_argument("--confident", type=float, default=online_metrics.CONFIDENT,
                   help="an output is confident at or above this [0.5]")
    p.add_argument("--json")
    p.add_argument("--csv", help="one row per output, localize_bag's columns")
    p.add_argument("--scan", default="/gpr/scan", help="sweeps, for the end-to-end latency of --csv")
    a = p.parse_args(rospy.myargv(argv if argv is not None else sys.argv)[1:])
    rospy.init_node("localization_monitor", anonymous=True)
    m = Monitor(a.truth, a.output, scan_topic=a.scan if a.csv else None)
    m.wait(a.idle, a.timeout)
    s = m.summary(a.confident)
    print(report(s))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(s, f, indent=1)
    if a.csv:
        m.write_csv(a.csv)
    return 0 if s["outputs"] > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
