#!/usr/bin/python3
"""Watches the localizer during a bag replay and scores it against the bag's ground truth.

Subscribes to the localizer's `localization` output and the replayed ground truth
(geometry_msgs/PoseStamped, default /ground_truth/pose); ends when outputs have stopped
for --idle seconds after some arrived, or after --timeout. Prints (and with --json
writes) the fraction of outputs that are TRACKING, the error percentiles against the
truth interpolated at each output's stamp, confident false fixes, the output rate, and
for a spliced (kidnap) bag how the filter noticed the jump and found the vehicle again.
The demo runs it; the rostest checker (test/rostest/localization_checker.py) asserts on
the same summary. With --csv it also writes one row per output in localize_bag's CSV
format (scripts/evaluate.py --online nodelet scores it like localize_bag's), where
latency_ms is end to end: the output's arrival here minus the arrival of the sweep with
the stamp on --scan that produced it (ROS transport both ways plus the localizer's work).

Usage: localization_monitor.py [--truth /ground_truth/pose] [--idle 3] [--timeout 600]
                               [--confident 0.5] [--json OUT.json] [--csv OUT.csv] [--scan /gpr/scan]
"""
import argparse
import bisect
import csv
import json
import math
import os
import struct
import sys
import time

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from tf2_msgs.msg import TFMessage

from edenet_localization.msg import Localization

STATUS = {Localization.STATUS_INITIALIZING: "initializing", Localization.STATUS_LOST: "lost",
          Localization.STATUS_RELOCALIZING: "relocalizing", Localization.STATUS_TRACKING: "tracking"}
JUMP_M = 20.0  # a ground-truth step this large between consecutive poses is a splice (kidnap)


def yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def percentile(values, p):
    if not values:
        return float("nan")
    v = sorted(values)
    return v[min(len(v) - 1, int(round(p / 100.0 * (len(v) - 1))))]


class Monitor:
    def __init__(self, truth_topic="/ground_truth/pose", output_topic="localization", odom_topic="/odom",
                 map_frame="utm", odom_frame="odom", scan_topic=None):
        # (stamp, status, easting, northing, confidence, wall time, stddev, map entry, distance)
        self.outputs = []
        self.truth = []     # (stamp, x, y)
        self.odom = []      # (stamp, x, y, yaw)
        self.map_odom = []  # tf map_frame -> odom_frame: (stamp, x, y, yaw)
        self.frames = (map_frame, odom_frame)
        self.sub = rospy.Subscriber(output_topic, Localization, self.on_output, queue_size=500)
        self.truth_sub = rospy.Subscriber(truth_topic, PoseStamped, self.on_truth, queue_size=2000)
        self.odom_sub = rospy.Subscriber(odom_topic, Odometry, self.on_odom, queue_size=2000)
        self.tf_sub = rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=500)
        self.scan_stamps, self.scan_walls = [], []  # sweeps as they arrived: stamp (ns), wall time
        if scan_topic:  # raw bytes: only the header stamp is read, the radar data is not decoded
            self.scan_sub = rospy.Subscriber(scan_topic, rospy.AnyMsg, self.on_scan, queue_size=2000)

    def on_output(self, m):
        self.outputs.append((m.header.stamp.to_sec(), m.status, m.easting, m.northing, m.confidence, time.time(),
                             m.position_stddev_m, m.map_entry, m.descriptor_distance, m.header.stamp.to_nsec()))

    def on_scan(self, m):
        # A serialized message with a std_msgs/Header starts with seq, stamp.secs, stamp.nsecs.
        _, secs, nsecs = struct.unpack_from("<3I", m._buff)
        self.scan_stamps.append(secs * 1000000000 + nsecs)
        self.scan_walls.append(time.time())

    def arrival(self, stamp_ns):
        """Wall time of the sweep that produced an output of this stamp: the first sweep at or
        after it (in distance mode a column's stamp lies between two sweeps)."""
        k = bisect.bisect_left(self.scan_stamps, stamp_ns)
        return self.scan_walls[k] if k < len(self.scan_stamps) else None

    def on_odom(self, m):
        p, q = m.pose.pose.position, m.pose.pose.orientation
        self.odom.append((m.header.stamp.to_sec(), p.x, p.y, yaw(q)))

    def on_tf(self, m):
        for t in m.transforms:
            if (t.header.frame_id, t.child_frame_id) == self.frames:
                v, q = t.transform.translation, t.transform.rotation
                self.map_odom.append((t.header.stamp.to_sec(), v.x, v.y, yaw(q)))

    def tf_errors(self, stamps, poses):
        """REP-105 check: map -> odom composed with the odometry pose at the transform's
        stamp must put the vehicle where the truth is (up to the localization error)."""
        odom = sorted(self.odom)
        ostamps = [o[0] for o in odom]
        errors = []
        for t, x, y, a in self.map_odom:
            k = bisect.bisect_left(ostamps, t)
            if k == 0 or k == len(odom):
                continue
            o = odom[k] if abs(ostamps[k] - t) < abs(ostamps[k - 1] - t) else odom[k - 1]
            truth = self.truth_at(stamps, poses, t)
            if truth is None or abs(o[0] - t) > 0.05:
                continue
            bx = x + math.cos(a) * o[1] - math.sin(a) * o[2]
            by = y + math.sin(a) * o[1] + math.cos(a) * o[2]
            errors.append(math.hypot(bx - truth[0], by - truth[1]))
        return errors

    def on_truth(self, m):
        self.truth.append((m.header.stamp.to_sec(), m.pose.position.x, m.pose.position.y))

    def wait(self, idle=3.0, timeout=600.0):
        start = time.time()
        while not rospy.is_shutdown() and time.time() - start < timeout:
            if self.outputs and time.time() - self.outputs[-1][5] > idle:
                break
            time.sleep(0.1)

    def truth_at(self, stamps, poses, t):
        k = bisect.bisect_left(stamps, t)
        if k == 0 or k == len(stamps):
            return None
        (t0, x0, y0), (t1, x1, y1) = poses[k - 1], poses[k]
        if t1 - t0 > 1.0 or math.hypot(x1 - x0, y1 - y0) > JUMP_M:
            return None  # across a gap or the splice itself
        w = (t - t0) / (t1 - t0)
        return x0 + w * (x1 - x0), y0 + w * (y1 - y0)

    def summary(self, confident=0.5):
        poses = sorted(self.truth)
        stamps = [p[0] for p in poses]
        rows = []
        for stamp, status, e, n, conf, wall, *_ in sorted(self.outputs):
            t = self.truth_at(stamps, poses, stamp)
            rows.append((stamp, STATUS.get(status, "?"), conf, math.hypot(e - t[0], n - t[1]) if t else None, wall))
        scored = [r for r in rows if r[3] is not None]
        tracking = [r for r in scored if r[1] == "tracking"]
        walls = [r[4] for r in rows]
        s = {
            "outputs": len(rows),
            "truth_poses": len(poses),
            "tracking_fraction": len([r for r in rows if r[1] == "tracking"]) / len(rows) if rows else 0.0,
            "error_tracking_p50_m": percentile([r[3] for r in tracking], 50),
            "error_tracking_p95_m": percentile([r[3] for r in tracking], 95),
            "error_all_p50_m": percentile([r[3] for r in scored], 50),
            "error_all_p95_m": percentile([r[3] for r in scored], 95),
            "final_error_m": scored[-1][3] if scored else float("nan"),
            "final_status": rows[-1][1] if rows else "none",
            "confident_false_fixes": len([r for r in scored if r[2] >= confident and r[3] > 5.0]),
            "confidence_threshold": confident,
            "within_2m_when_confident": (len([r for r in scored if r[2] >= confident and r[3] <= 2.0]) /
                                         max(1, len([r for r in scored if r[2] >= confident]))),
            "output_rate_hz": (len(rows) - 1) / (walls[-1] - walls[0]) if len(rows) > 1 and walls[-1] > walls[0] else 0.0,
        }
        tf_errors = self.tf_errors(stamps, poses)
        s["tf_transforms"] = len(self.map_odom)
        s["tf_error_p50_m"] = percentile(tf_errors, 50)
        s.update(self.kidnap(poses, rows, confident))
        return s

    def write_csv(self, path):
        """localize_bag's columns (scripts/evaluation/metrics.py ONLINE_COLUMNS), written to a
        temporary file and renamed: a reader never sees half a file."""
        poses = sorted(self.truth)
        stamps = [p[0] for p in poses]
        tmp = path + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["stamp", "status", "easting", "northing", "confidence", "stddev_m", "map_entry",
                        "descriptor_distance", "truth_easting", "truth_northing", "error_m", "latency_ms"])
            for stamp, status, e, n, conf, wall, sd, entry, dist, ns in sorted(self.outputs):
                t = self.truth_at(stamps, poses, stamp)
                arrived = self.arrival(ns)
                w.writerow(["%.6f" % stamp, STATUS.get(status, "?"), "%.3f" % e, "%.3f" % n, "%.4f" % conf,
                            "%.3f" % sd, entry, "%.5f" % dist, "%.3f" % t[0] if t else "", "%.3f" % t[1] if t else "",
                            "%.3f" % math.hypot(e - t[0], n - t[1]) if t else "",
                            "%.3f" % (1000.0 * (wall - arrived)) if arrived else ""])
        os.replace(tmp, path)

    def kidnap(self, poses, rows, confident):
        """Where the truth jumps: how far the vehicle drove until the filter stopped
        confidently claiming a wrong place (doubt, or already right again), and until it
        was TRACKING within 2 m of the new place."""
        splice = next((i for i in range(1, len(poses))
                       if math.hypot(poses[i][1] - poses[i - 1][1], poses[i][2] - poses[i - 1][2]) > JUMP_M), None)
        if splice is None:
            return {"kidnap": False}
        t_jump = poses[splice][0]
        after = [r for r in rows if r[0] > t_jump]
        doubt = next((r for r in after if r[1] != "tracking" or r[2] < confident or
                      (r[3] is not None and r[3] <= 2.0)), None)
        fixed = next((r for r in after if r[1] == "tracking" and r[3] is not None and r[3] <= 2.0), None)

        def driven(t):  # along the truth after the jump
            d, prev = 0.0, poses[splice]
            for p in poses[splice + 1:]:
                if p[0] > t:
                    break
                d += math.hypot(p[1] - prev[1], p[2] - prev[2])
                prev = p
            return d
        return {"kidnap": True, "kidnap_stamp": t_jump,
                "kidnap_doubt_after_m": driven(doubt[0]) if doubt else float("nan"),
                "kidnap_relocalized_after_m": driven(fixed[0]) if fixed else float("nan")}


def report(s):
    lines = ["outputs: %d (%.1f Hz), TRACKING %.1f%%" % (s["outputs"], s["output_rate_hz"], 100 * s["tracking_fraction"]),
             "error while tracking: median %.2f m, 95th percentile %.2f m (all outputs: %.2f / %.2f m)" % (
                 s["error_tracking_p50_m"], s["error_tracking_p95_m"], s["error_all_p50_m"], s["error_all_p95_m"]),
             "final: %s, %.2f m off; confident (>= %.2f) false fixes (> 5 m): %d; confident within 2 m: %.1f%%" % (
                 s["final_status"], s["final_error_m"], s["confidence_threshold"], s["confident_false_fixes"],
                 100 * s["within_2m_when_confident"])]
    lines.append("tf %s -> %s: %d transforms; with odometry, median %.2f m from the truth" % (
        "map", "odom", s["tf_transforms"], s["tf_error_p50_m"]))
    if s.get("kidnap"):
        lines.append("kidnap: doubted after %.1f m, re-localized after %.1f m" % (
            s["kidnap_doubt_after_m"], s["kidnap_relocalized_after_m"]))
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--truth", default="/ground_truth/pose")
    p.add_argument("--output", default="localization")
    p.add_argument("--idle", type=float, default=3.0)
    p.add_argument("--timeout", type=float, default=600.0)
    p.add_argument("--confident", type=float, default=0.5)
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
