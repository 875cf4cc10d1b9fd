#!/usr/bin/python3
"""rostest: amcl's services and displays during a real replay (a rainy query bag).

Once the localizer tracks, ~reset must empty the window (the next output only after the
window refilled, about window_length * window_spacing_m of driving) and the filter; later
~global_localization must re-initialise the filter from one global search while keeping
the window (the next output within a few sweeps). Each change shows at once as an empty
~particlecloud, and the cloud after the next update holds only the places of its
retrievals. Throughout, ~particlecloud carries filter_particles poses in map_frame at
most every 0.2 s of sensor time, ~map_entries (latched) every map entry, and the
localizer tracks again by the end.
"""
import math
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseArray
from std_srvs.srv import Empty

from edenet_localization.monitor import Monitor, report
from edenet_localization.msg import Localization
from edenet_localization.online_metrics import TRACKING

STAMP, STATUS, EASTING, NORTHING, CONFIDENCE = 0, 1, 2, 3, 4  # Monitor.outputs columns


class Clouds:
    """The particle clouds as they arrive: (stamp s, frame, [(x, y)])."""

    def __init__(self, topic):
        self.lock = threading.Lock()
        self.clouds = []
        self.sub = rospy.Subscriber(topic, PoseArray, self.on_cloud, queue_size=100)

    def on_cloud(self, m):
        with self.lock:
            self.clouds.append((m.header.stamp.to_sec(), m.header.frame_id,
                                [(p.position.x, p.position.y) for p in m.poses]))

    def after(self, count):
        with self.lock:
            return list(self.clouds[count:])


class AmclServices(unittest.TestCase):
    def setUp(self):
        self.localizer = rospy.get_param("~localizer", "localizer")
        self.monitor = Monitor(rospy.get_param("~truth_topic", "/ground_truth/pose"))
        self.clouds = Clouds(self.localizer + "/particlecloud")
        self.entries = []
        rospy.Subscriber(self.localizer + "/map_entries", PoseArray, self.entries.append)
        self.diagnostics = {}
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics)

    def on_diagnostics(self, msg):
        for s in msg.status:
            self.diagnostics[s.name.split(": ", 1)[-1]] = {kv.key: kv.value for kv in s.values}

    def outputs(self):
        return sorted(self.monitor.outputs)

    def wait_for(self, condition, timeout, what):
        start = time.time()
        while not condition():
            self.assertFalse(rospy.is_shutdown())
            self.assertLess(time.time() - start, timeout, "timed out waiting for " + what)
            time.sleep(0.01)

    def wait_tracking(self, since_ns, count):
        """Until `count` consecutive TRACKING outputs stamped after since_ns."""
        def tracking():
            recent = [o for o in self.outputs() if o[STAMP] > since_ns][-count:]
            return len(recent) == count and all(o[STATUS] == Localization.STATUS_TRACKING for o in recent)
        self.wait_for(tracking, 60.0, "%d outputs TRACKING" % count)

    def call(self, service):
        """Calls ~service; returns the empty cloud it published (stamped with the newest sweep
        at the call: the outputs after it are the ones the change affected) and the first
        cloud after it (the next update)."""
        before = len(self.clouds.after(0))
        rospy.ServiceProxy(self.localizer + "/" + service, Empty)()

        def empty_and_next():  # clouds published before the call may still be on their way
            clouds = self.clouds.after(before)
            k = next((i for i, c in enumerate(clouds) if not c[2]), None)
            return None if k is None or k + 1 >= len(clouds) else clouds[k:k + 2]
        self.wait_for(empty_and_next, 10.0, "an empty cloud and the next after " + service)
        return empty_and_next()

    def driven(self, t0, t1):
        track = self.monitor.truth_track()
        a, b = self.monitor.truth_at(track, t0), self.monitor.truth_at(track, t1)
        self.assertIsNotNone(a)
        self.assertIsNotNone(b)
        return math.hypot(b[0] - a[0], b[1] - a[1])

    def first_after(self, stamp_s, count=1):
        self.wait_for(lambda: len([o for o in self.outputs() if o[STAMP] * 1e-9 > stamp_s]) >= count, 10.0,
                      "outputs after the change")
        return [o for o in self.outputs() if o[STAMP] * 1e-9 > stamp_s][:count]

    def test_services_and_displays(self):
        rospy.wait_for_service(self.localizer + "/reset", 30.0)
        rospy.wait_for_service(self.localizer + "/global_localization", 30.0)
        particles = rospy.get_param(self.localizer + "/filter_particles")
        map_frame = rospy.get_param(self.localizer + "/map_frame")
        length_m = rospy.get_param(self.localizer + "/window_length") * rospy.get_param(
            self.localizer + "/window_spacing_m")
        k = rospy.get_param(self.localizer + "/search_k")

        # ~reset: the window refills before the next output, which starts from the retrievals.
        self.wait_tracking(0, 20)
        last_before = self.outputs()[-1]
        change, update = self.call("reset")
        after = self.first_after(change[0], 20)
        refill = self.driven(change[0], after[0][STAMP] * 1e-9)
        rospy.loginfo("reset at %.3f: last output before %s (conf %.2f); after: refilled over %.2f m, statuses %s, "
                      "%d places in the first cloud", change[0], last_before[STATUS], last_before[CONFIDENCE], refill,
                      [o[STATUS] for o in after], len(set(update[2])))
        self.assertGreater(refill, 0.8 * length_m, "an output before the window refilled")
        self.assertLessEqual(len(set(update[2])), k, "the first update after the reset is not a re-initialisation")

        # ~global_localization: no refill, a re-initialisation from the retrievals.
        self.wait_tracking(after[-1][STAMP], 20)
        last_before = self.outputs()[-1]
        change, update = self.call("global_localization")
        after = self.first_after(change[0], 20)
        gap = self.driven(change[0], after[0][STAMP] * 1e-9)
        rospy.loginfo("global localization at %.3f: last output before %s (conf %.2f); after: first over %.2f m, "
                      "statuses %s confidences %s, %d places in the first cloud", change[0], last_before[STATUS],
                      last_before[CONFIDENCE], gap, [o[STATUS] for o in after], ["%.2f" % o[CONFIDENCE] for o in after],
                      len(set(update[2])))
        self.assertLess(gap, 0.5, "the window was not kept")
        self.assertLessEqual(len(set(update[2])), k, "the first update after the call is not a re-initialisation")

        self.monitor.wait(idle=rospy.get_param("~idle_s", 4.0), timeout=150.0)
        rospy.sleep(2.0)  # one more diagnostics period
        s = self.monitor.summary()
        rospy.loginfo("amcl_services_checker:\n%s", report(s))
        self.assertEqual(s["final_status"], TRACKING, report(s))

        # The displays: every cloud in map_frame with every particle, at most every 0.2 s
        # (sensor time) apart from the changes' own.
        clouds = [c for c in self.clouds.after(0) if c[2]]
        self.assertGreater(len(clouds), 20)
        self.assertEqual({c[1] for c in self.clouds.after(0)}, {map_frame})
        self.assertEqual({len(c[2]) for c in clouds}, {particles})
        fast = [b[0] - a[0] for a, b in zip(clouds, clouds[1:]) if b[0] - a[0] < 0.2 - 1e-6]
        self.assertLessEqual(len(fast), 2, "particle clouds faster than 5 Hz besides the two changes': %s" % fast)
        localization = self.diagnostics.get("Localization", {})
        self.assertEqual(len(self.entries), 1, "map_entries: not exactly one latched message")
        self.assertEqual(self.entries[0].header.frame_id, map_frame)
        self.assertEqual(len(self.entries[0].poses), min(int(localization["map entries"]), 50000))
        self.assertEqual(localization.get("reset requests"), "1", localization)
        self.assertEqual(localization.get("global localization requests"), "1", localization)


if __name__ == "__main__":
    rospy.init_node("amcl_services_checker")
    rostest.rosrun("edenet_localization", "amcl_services_checker", AmclServices)
