"""Watches the localizer on a live ROS graph (a bag replay) and scores it against the
replayed ground truth: scripts/localization_monitor.py (make demo, evaluate.py --online
nodelet) and the rostest checkers use it.

It subscribes to the localizer's `localization` output and the ground truth
(geometry_msgs/PoseStamped), turns the outputs into rows of the online CSV (the truth
interpolated at each output's stamp) and scores those rows with online_metrics, as
score_replay.py scores localize_bag's. What only a live graph shows is added here: the
output rate (wall clock), the REP-105 transform map -> odom checked against odometry
and truth, and, with a scan topic, the end-to-end latency of each output (its arrival
here minus the arrival of the sweep with its stamp: ROS transport both ways plus the
localizer's work).
"""
import bisect
import math
import struct
import time

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from tf2_msgs.msg import TFMessage

from edenet_localization import online_metrics
from edenet_localization.msg import Localization

STATUS = {Localization.STATUS_INITIALIZING: "initializing", Localization.STATUS_LOST: "lost",
          Localization.STATUS_RELOCALIZING: "relocalizing", Localization.STATUS_TRACKING: "tracking"}


def yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class Monitor:
    def __init__(self, truth_topic="/ground_truth/pose", output_topic="localization", odom_topic="/odom",
                 map_frame="utm", odom_frame="odom", scan_topic=None):
        # (stamp ns, status, easting, northing, confidence, stddev, map entry, distance, wall time)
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
        self.outputs.append((m.header.stamp.to_nsec(), m.status, m.easting, m.northing, m.confidence,
                             m.position_stddev_m, m.map_entry, m.descriptor_distance, time.time()))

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

    def on_truth(self, m):
        self.truth.append((m.header.stamp.to_sec(), m.pose.position.x, m.pose.position.y))

    def wait(self, idle=3.0, timeout=600.0):
        """Until outputs have stopped for `idle` seconds after some arrived, or `timeout`."""
        start = time.time()
        while not rospy.is_shutdown() and time.time() - start < timeout:
            if self.outputs and time.time() - self.outputs[-1][-1] > idle:
                break
            time.sleep(0.1)

    def truth_track(self):
        poses = sorted(self.truth)
        return [p[0] for p in poses], poses

    @staticmethod
    def truth_at(track, t):
        """The truth (a truth_track()) interpolated at stamp t; None outside it, across a gap
        or a splice."""
        stamps, poses = track
        k = bisect.bisect_left(stamps, t)
        if k == 0 or k == len(poses):
            return None
        (t0, x0, y0), (t1, x1, y1) = poses[k - 1], poses[k]
        if t1 - t0 > 1.0 or math.hypot(x1 - x0, y1 - y0) > online_metrics.JUMP_M:
            return None
        w = (t - t0) / (t1 - t0)
        return x0 + w * (x1 - x0), y0 + w * (y1 - y0)

    def rows(self):
        """The outputs so far as online CSV rows (online_metrics.COLUMNS), by stamp."""
        track, rows = self.truth_track(), []
        for ns, status, e, n, conf, sd, entry, dist, wall in sorted(self.outputs):
            truth = self.truth_at(track, ns * 1e-9)
            arrived = self.arrival(ns)
            rows.append({"stamp": ns * 1e-9, "status": STATUS.get(status, "?"), "easting": e, "northing": n,
                         "confidence": conf, "stddev_m": sd, "map_entry": entry, "descriptor_distance": dist,
                         "truth_easting": truth and truth[0], "truth_northing": truth and truth[1],
                         "error_m": truth and math.hypot(e - truth[0], n - truth[1]),
                         "latency_ms": arrived and 1000.0 * (wall - arrived), "raw_confidence": None,
                         **dict.fromkeys(online_metrics.OPTIONAL)})
        return rows

    def write_csv(self, path):
        online_metrics.write_csv(path, self.rows())

    def tf_errors(self):
        """REP-105 check: map -> odom composed with the odometry pose at the transform's
        stamp must put the vehicle where the truth is (up to the localization error)."""
        odom, track = sorted(self.odom), self.truth_track()
        ostamps = [o[0] for o in odom]
        errors = []
        for t, x, y, a in self.map_odom:
            k = bisect.bisect_left(ostamps, t)
            if k == 0 or k == len(odom):
                continue
            o = odom[k] if abs(ostamps[k] - t) < abs(ostamps[k - 1] - t) else odom[k - 1]
            truth = self.truth_at(track, t)
            if truth is None or abs(o[0] - t) > 0.05:
                continue
            bx = x + math.cos(a) * o[1] - math.sin(a) * o[2]
            by = y + math.sin(a) * o[1] + math.cos(a) * o[2]
            errors.append(math.hypot(bx - truth[0], by - truth[1]))
        return errors

    def summary(self, confident=online_metrics.CONFIDENT):
        """online_metrics' summary of the outputs, plus the live graph's numbers."""
        stamps, poses = self.truth_track()
        track = (stamps, [p[1] for p in poses], [p[2] for p in poses])
        s = online_metrics.summarize(online_metrics.columns(self.rows()), confident, truth=track)
        walls = sorted(o[-1] for o in self.outputs)
        s["truth_poses"] = len(self.truth)
        s["output_rate_hz"] = (len(walls) - 1) / (walls[-1] - walls[0]) if len(walls) > 1 and walls[-1] > walls[0] \
            else 0.0
        s["tf_transforms"] = len(self.map_odom)
        s["tf_error_p50_m"] = online_metrics.percentile(self.tf_errors(), 50)
        return s


def report(s):
    """online_metrics.report and the live graph's lines."""
    return "\n".join([online_metrics.report(s),
                      "output rate %.1f Hz; tf map -> odom: %d transforms, with odometry median %.2f m from the truth"
                      % (s["output_rate_hz"], s["tf_transforms"], s["tf_error_p50_m"])])
