#!/usr/bin/python3
"""rostest: gpr_driver_bridge.launch starts the adapter and the localizer (map loaded) in one
manager, and every sweep a driver publishes as a Float32MultiArray reaches the localizer
as a GprScan of the array's shape (the localizer counts each one received, none refused
for its channel count), and the localizer applies the mounting the adapter publishes."""
import math
import threading
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from std_msgs.msg import Float32MultiArray, MultiArrayDimension

CHANNELS, SAMPLES, SWEEPS = 11, 369, 40


class BridgeTest(unittest.TestCase):
    def test_driver_sweeps_reach_the_localizer(self):
        rospy.init_node("gpr_driver_bridge_checker")
        latest, lock = {}, threading.Lock()

        def on_diagnostics(msg):
            with lock:
                for s in msg.status:
                    latest[s.name.split(": ", 1)[-1]] = {kv.key: kv.value for kv in s.values}

        rospy.Subscriber("/diagnostics", DiagnosticArray, on_diagnostics, queue_size=50)
        pub = rospy.Publisher("gpr/traces", Float32MultiArray, queue_size=SWEEPS)
        deadline = rospy.Time.now() + rospy.Duration(60.0)  # the localizer loads its map first
        while pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        self.assertGreater(pub.get_num_connections(), 0, "the adapter never subscribed to gpr/traces")
        msg = Float32MultiArray()
        msg.layout.dim = [MultiArrayDimension("channels", CHANNELS, CHANNELS * SAMPLES),
                          MultiArrayDimension("samples", SAMPLES, SAMPLES)]
        for k in range(SWEEPS):
            msg.data = [math.sin(0.05 * d + 0.3 * c + 0.01 * k) for c in range(CHANNELS) for d in range(SAMPLES)]
            pub.publish(msg)
            rospy.sleep(0.02)

        def received(task, key):
            with lock:
                return latest.get(task, {}).get(key)

        deadline = rospy.Time.now() + rospy.Duration(10.0)
        while rospy.Time.now() < deadline and (received("GPR input", "received") != str(SWEEPS) or
                                               received("GPR driver input", "published") != str(SWEEPS)):
            rospy.sleep(0.1)
        self.assertEqual(received("GPR driver input", "published"), str(SWEEPS), latest.get("GPR driver input"))
        self.assertEqual(received("GPR input", "received"), str(SWEEPS), latest.get("GPR input"))
        self.assertEqual(received("GPR input", "rejected model_channels"), "0", latest.get("GPR input"))
        self.assertEqual(received("GPR input", "rejected size_mismatch"), "0", latest.get("GPR input"))
        self.assertEqual(received("GPR input", "array mounting"), "'gpr_array' at x 0.5 y 0 m, yaw 0 rad in 'base_link'",
                         latest.get("GPR input"))


if __name__ == "__main__":
    rostest.rosrun("edenet_localization", "gpr_driver_bridge_checker", BridgeTest)
