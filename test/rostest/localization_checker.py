#!/usr/bin/python3
"""rostest checker: replays happen beside it (rosbag play in the .test file); it scores
the localizer's output against the bag's ground truth with the same Monitor the demo
uses (its numbers: edenet_localization.online_metrics), and asserts the tolerances given as
private parameters."""
import unittest

import rospy
import rostest

from edenet_localization.monitor import Monitor, report
from edenet_localization.online_metrics import CONFIDENT, TRACKING


class LocalizationChecker(unittest.TestCase):
    def test_localizes_against_ground_truth(self):
        p = lambda name, default: rospy.get_param("~" + name, default)  # noqa: E731
        m = Monitor(p("truth_topic", "/ground_truth/pose"), p("output_topic", "localization"))
        m.wait(idle=p("idle_s", 4.0), timeout=p("timeout_s", 150.0))
        s = m.summary(confident=p("confident", CONFIDENT))
        rospy.loginfo("localization_checker:\n%s", report(s))
        self.assertGreater(s["outputs"], p("min_outputs", 100), report(s))
        self.assertLessEqual(s["error_p50_m"], p("max_median_error_m", 2.0), report(s))
        self.assertGreaterEqual(s["fraction_localized"], p("min_tracking_fraction", 0.5), report(s))
        self.assertLessEqual(s["final_error_m"], p("max_final_error_m", 3.0), report(s))
        self.assertGreaterEqual(s["output_rate_hz"], p("min_output_rate_hz", 0.0), report(s))
        self.assertEqual(s["final_status"], TRACKING, report(s))
        self.assertGreaterEqual(s["correct_when_confident"], p("min_within_2m_when_confident", 0.8), report(s))
        # Honesty guards, where the test sets them: no TRACKING before the evidence exists,
        # confident false fixes, calibration.
        if p("first_output_not_tracking", False):
            self.assertNotEqual(s["first_status"], TRACKING, report(s))
        if rospy.has_param("~max_confident_false_fix_rate"):
            self.assertLessEqual(s["confident_false_fix_rate"], p("max_confident_false_fix_rate", 0.0), report(s))
        if rospy.has_param("~max_calibration_error"):
            self.assertLessEqual(s["expected_calibration_error"], p("max_calibration_error", 0.0), report(s))
        # REP-105: map -> odom on tf, consistent with the pose output and the odometry.
        self.assertGreater(s["tf_transforms"], 100, report(s))
        self.assertLessEqual(s["tf_error_p50_m"], p("max_median_error_m", 2.0) + 0.5, report(s))
        if p("kidnap", False):
            self.assertTrue(s["kidnap"], "no jump in the ground truth: not a kidnap bag")
            self.assertLessEqual(s["kidnap_doubt_after_m"], p("max_doubt_after_m", 15.0), report(s))
            self.assertLessEqual(s["kidnap_relocalized_after_m"], p("max_relocalize_after_m", 30.0), report(s))


if __name__ == "__main__":
    rospy.init_node("localization_checker")
    rostest.rosrun("edenet_localization", "localization_checker", LocalizationChecker)
