#!/usr/bin/python3
"""rostest: an initial pose next to the truth makes the localizer converge sooner.

Two localizers (namespaces plain/ and seeded/) see the same replay; seeded/ gets, when the
bag starts, two initial poses it must refuse (another frame, a NaN) and then the truth
(sigma 1 m), as rviz's "2D Pose Estimate" would send it. Counted in outputs until the
first TRACKING within 2 m of the truth, seeded/ must not be later than plain/, and must
gain at least ~min_gain_outputs; its first particle cloud lies within 3 sigma of the pose.
"""
import math
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseArray, PoseStamped, PoseWithCovarianceStamped

from edenet_localization.monitor import Monitor, report
from edenet_localization.msg import Localization

SIGMA_M = 1.0


def initial_pose(frame, x, y, stamp):
    m = PoseWithCovarianceStamped()
    m.header.frame_id, m.header.stamp = frame, stamp
    m.pose.pose.position.x, m.pose.pose.position.y = x, y
    m.pose.pose.orientation.w = 1.0
    m.pose.covariance[0] = m.pose.covariance[7] = SIGMA_M ** 2
    return m


def outputs_until_converged(monitor):
    """1-based count of outputs up to the first TRACKING within 2 m of the truth; None: never."""
    for k, row in enumerate(monitor.rows(), 1):
        if row["status"] == "tracking" and row["error_m"] is not None and row["error_m"] <= 2.0:
            return k
    return None


class InitialPose(unittest.TestCase):
    def test_initial_pose_converges_sooner(self):
        truth_topic = rospy.get_param("~truth_topic", "/ground_truth/pose")
        plain, seeded = Monitor(truth_topic, "plain/localization"), Monitor(truth_topic, "seeded/localization")
        clouds = []
        cloud_sub = rospy.Subscriber("seeded/localizer/particlecloud", PoseArray, clouds.append)
        diagnostics = {}

        def on_diagnostics(msg):
            for s in msg.status:
                diagnostics[s.name] = {kv.key: kv.value for kv in s.values}
        rospy.Subscriber("/diagnostics", DiagnosticArray, on_diagnostics)
        pub = rospy.Publisher("seeded/initialpose", PoseWithCovarianceStamped, queue_size=10)
        start = time.time()
        while pub.get_num_connections() == 0 or cloud_sub.get_num_connections() == 0:
            self.assertLess(time.time() - start, 30.0, "seeded/localizer: initialpose or particlecloud not connected")
            time.sleep(0.05)
        first = rospy.wait_for_message(truth_topic, PoseStamped, timeout=60.0)
        x, y, stamp = first.pose.position.x, first.pose.position.y, first.header.stamp
        frame = rospy.get_param("seeded/localizer/map_frame")
        pub.publish(initial_pose("odom", x, y, stamp))          # refused: another frame
        pub.publish(initial_pose(frame, float("nan"), y, stamp))  # refused: not finite
        pub.publish(initial_pose(frame, x, y, stamp))

        for m in (plain, seeded):
            m.wait(idle=rospy.get_param("~idle_s", 4.0), timeout=150.0)
        rospy.sleep(2.0)  # one more diagnostics period
        n_plain, n_seeded = outputs_until_converged(plain), outputs_until_converged(seeded)
        rospy.loginfo("initial_pose_checker: outputs until TRACKING within 2 m: %s without, %s with an initial pose"
                      "\nplain:\n%s\nseeded:\n%s", n_plain, n_seeded, report(plain.summary()),
                      report(seeded.summary()))
        seeded_diag = next(v for k, v in diagnostics.items() if "seeded" in k and k.endswith("Localization"))
        self.assertEqual(seeded_diag.get("initial poses applied"), "1", seeded_diag)
        self.assertEqual(seeded_diag.get("initial poses refused"), "2", seeded_diag)
        self.assertIn("must be finite", seeded_diag.get("last initial pose refusal", ""), seeded_diag)

        # The seed's own cloud (published when it was applied, before any update).
        seed_cloud = next(c for c in clouds if c.poses)
        self.assertEqual(len(seed_cloud.poses), rospy.get_param("seeded/localizer/filter_particles"))
        far = max(math.hypot(p.position.x - x, p.position.y - y) for p in seed_cloud.poses)
        self.assertLessEqual(far, 3.0 * SIGMA_M + 1e-6)

        self.assertIsNotNone(n_seeded, "never converged with an initial pose")
        self.assertIsNotNone(n_plain, "never converged without an initial pose")
        self.assertLessEqual(n_seeded + rospy.get_param("~min_gain_outputs", 0), n_plain)


if __name__ == "__main__":
    rospy.init_node("initial_pose_checker")
    rostest.rosrun("edenet_localization", "initial_pose_checker", InitialPose)
