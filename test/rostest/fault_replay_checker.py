#!/usr/bin/python3
"""rostest: bad input never stops the localizer. Relays a replayed query bag's sweeps
(gpr/scan_bag -> gpr/scan) and, part way, injects every kind of fault: a truncated sweep,
a NaN, zero channels, ten sweeps of a 10-channel array, absurd sample intervals (1e300 and
1e-300 ns), odometry with NaN, Inf and -1e300 m positions (each of which used to silence the
localizer until restart), a stamp 10 s in the past (a
stale message: odometry has moved on, so it is rejected for want of a travelled
distance; a looped bag, where odometry loops too, resets the window instead: see
localizer_input_checker) and one second of silence (a gap). Then asserts that each fault is counted
by name on /diagnostics and that the localizer tracks within tolerance again by the end.
"""
import copy
import threading
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry

from edenet_localization.monitor import Monitor, report
from edenet_localization.msg import GprScan
from edenet_localization.online_metrics import TRACKING

START = 700  # sweeps relayed cleanly before the first fault (the window is full, tracking)


class FaultRelay:
    def __init__(self):
        self.pub = rospy.Publisher("gpr/scan", GprScan, queue_size=500)
        self.count = 0
        self.lock = threading.Lock()
        self.odom = rospy.Publisher("odom", Odometry, queue_size=10)
        self.sub = rospy.Subscriber("gpr/scan_bag", GprScan, self.relay, queue_size=500)

    def bad_odometry(self, stamp):
        """Three odometry messages beside the bag's: NaN, Inf and -1e300 m."""
        for x, y in ((float("nan"), 0.0), (0.0, float("inf")), (-1e300, 0.0)):
            o = Odometry()
            o.header.stamp, o.header.frame_id = stamp, "odom"
            o.pose.pose.position.x, o.pose.pose.position.y, o.pose.pose.orientation.w = x, y, 1.0
            self.odom.publish(o)

    def relay(self, m):
        with self.lock:
            k = self.count - START
            self.count += 1
        if k == 0:
            bad = copy.deepcopy(m)
            bad.data = bad.data[:-1]
            self.pub.publish(bad)                      # size_mismatch
        elif k == 10:
            bad = copy.deepcopy(m)
            bad.data = list(bad.data)
            bad.data[5] = float("nan")
            self.pub.publish(bad)                      # non_finite
        elif k == 20:
            bad = copy.deepcopy(m)
            bad.channels, bad.data = 0, []
            self.pub.publish(bad)                      # no_channels
        elif 30 <= k < 40:
            small = copy.deepcopy(m)
            small.channels -= 1
            small.data = list(m.data[:small.channels * m.samples])
            self.pub.publish(small)                    # model_channels (another array)
            return
        elif k in (100, 110):
            bad = copy.deepcopy(m)
            bad.sample_interval_ns = 1e300 if k == 100 else 1e-300
            self.pub.publish(bad)                      # bad_sample_interval
        elif k == 150:
            self.bad_odometry(m.header.stamp)          # odometry rejected: non_finite x2, absurd
        elif k == 200:
            back = copy.deepcopy(m)
            back.header.stamp -= rospy.Duration(10.0)
            self.pub.publish(back)                     # stale: missing_distance
        elif 400 <= k < 526:
            return                                     # one second of silence: time_gap
        self.pub.publish(m)


class FaultReplay(unittest.TestCase):
    def test_faults_are_counted_and_localization_resumes(self):
        latest = {}

        def on_diag(msg):
            for s in msg.status:
                latest[s.name.split(": ", 1)[-1]] = {kv.key: kv.value for kv in s.values}
        rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag)
        relay = FaultRelay()
        m = Monitor(rospy.get_param("~truth_topic", "/ground_truth/pose"))
        m.wait(idle=rospy.get_param("~idle_s", 4.0), timeout=150.0)
        rospy.sleep(2.0)  # one more diagnostics period after the last sweep
        s = m.summary()
        rospy.loginfo("fault_replay_checker: relayed %d sweeps\n%s", relay.count, report(s))
        self.assertGreater(relay.count, START + 1000, "the bag was too short to inject every fault")
        inp, win = latest.get("GPR input", {}), latest.get("Rolling window", {})
        for key in ("rejected size_mismatch", "rejected non_finite", "rejected no_channels",
                    "rejected missing_distance"):
            self.assertEqual(inp.get(key), "1", "%s: %s" % (key, inp))
        self.assertEqual(inp.get("rejected model_channels"), "10", inp)
        self.assertEqual(inp.get("rejected bad_sample_interval"), "2", inp)
        self.assertEqual(inp.get("odometry rejected non_finite"), "2", inp)
        self.assertEqual(inp.get("odometry rejected absurd_position"), "1", inp)
        self.assertEqual(win.get("resets time_gap"), "1", win)  # the silence
        self.assertEqual(s["final_status"], TRACKING, report(s))
        self.assertLessEqual(s["final_error_m"], rospy.get_param("~max_final_error_m", 3.0), report(s))


if __name__ == "__main__":
    rospy.init_node("fault_replay_checker")
    rostest.rosrun("edenet_localization", "fault_replay_checker", FaultReplay)
