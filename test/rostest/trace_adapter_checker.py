#!/usr/bin/python3
"""rostest: the trace adapter turns each driver type into the exact GprScan, drops malformed
input (counted by reason on /diagnostics) and goes on with the next good message, reports
an unsupported type as an ERROR, and refuses to start without sample_interval_ns.

The Header + float32[] type is a message class written here by hand (type name
gpr_driver_msgs/GPRTrace, the Noggin driver's definition and its md5), so no driver package
is needed, and its bytes can be made malformed on purpose."""
import hashlib
import os
import struct
import subprocess
import threading
import unittest

import roslib.packages
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from std_msgs.msg import Float32MultiArray, Header, Int16MultiArray, MultiArrayDimension, String

from edenet_localization.msg import GprScan

GPR_TRACE_DEFINITION = "Header header\nfloat32[] trace\n"


class GPRTrace(rospy.Message):
    """A driver's `Header header` + `float32[] trace`, serialised by hand. `raw`, when set,
    is sent instead of the fields (a malformed message)."""
    _type = "gpr_driver_msgs/GPRTrace"
    _md5sum = hashlib.md5(f"{Header._md5sum} header\nfloat32[] trace".encode()).hexdigest()
    _has_header = True
    _full_text = GPR_TRACE_DEFINITION + "\n" + "=" * 80 + "\nMSG: std_msgs/Header\n" + Header._full_text
    __slots__ = ["header", "trace", "raw"]
    _slot_types = ["std_msgs/Header", "float32[]", "string"]

    def __init__(self, header=None, trace=(), raw=None):
        self.header, self.trace, self.raw = header or Header(), list(trace), raw

    def serialize(self, buff):
        if self.raw is not None:
            buff.write(self.raw)
            return
        frame = self.header.frame_id.encode()
        buff.write(struct.pack("<3I", self.header.seq, self.header.stamp.secs, self.header.stamp.nsecs))
        buff.write(struct.pack("<I", len(frame)) + frame)
        buff.write(struct.pack(f"<I{len(self.trace)}f", len(self.trace), *self.trace))


def dims(*sizes_strides):
    return [MultiArrayDimension(label=l, size=s, stride=t) for l, s, t in sizes_strides]


class Collector:
    """Every GprScan of one adapter, and a way to wait for the n-th."""

    def __init__(self, topic):
        self.msgs, self.cond = [], threading.Condition()
        self.sub = rospy.Subscriber(topic, GprScan, self.on_msg, queue_size=50)

    def on_msg(self, m):
        with self.cond:
            self.msgs.append(m)
            self.cond.notify_all()

    def wait(self, n, timeout=10.0):
        with self.cond:
            self.cond.wait_for(lambda: len(self.msgs) >= n, timeout)
            return list(self.msgs)


class TraceAdapterTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("trace_adapter_checker")
        cls.diag, cls.diag_lock = {}, threading.Lock()
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diagnostics, queue_size=50)

    @classmethod
    def on_diagnostics(cls, msg):
        with cls.diag_lock:
            for s in msg.status:
                if s.name.endswith(": GPR driver input"):
                    node = s.name.split(": ", 1)[0].rsplit("/", 1)[-1]
                    cls.diag[node] = (s.level, s.message, {kv.key: kv.value for kv in s.values})

    def diagnostics(self, node, until, timeout=10.0):
        """The adapter's latest status once `until(level, message, values)` holds."""
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            with self.diag_lock:
                status = self.diag.get(node)
            if status and until(*status):
                return status
            rospy.sleep(0.1)
        self.fail(f"{node}: diagnostics never matched; last {status}")

    def publisher(self, topic, cls, out):
        """A publisher of `cls` on `topic` once the adapter listens there and `out` listens to it."""
        pub = rospy.Publisher(topic, cls, queue_size=10)
        deadline = rospy.Time.now() + rospy.Duration(15.0)
        while (pub.get_num_connections() == 0 or out.sub.get_num_connections() == 0) and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        self.assertGreater(pub.get_num_connections(), 0, f"no adapter subscribed to {topic}")
        self.assertGreater(out.sub.get_num_connections(), 0, f"no adapter publishes {out.sub.resolved_name}")
        return pub

    def assertScan(self, m, channels, samples, interval, spacing, frame, data):
        self.assertEqual((m.channels, m.samples), (channels, samples))
        self.assertEqual(m.sample_interval_ns, interval)
        self.assertEqual(m.channel_spacing_m, spacing)
        self.assertEqual(m.header.frame_id, frame)
        self.assertEqual(list(m.data), data)

    def test_float32_two_dims_with_offset_and_stride(self):
        out = Collector("/grid/scan")
        pub = self.publisher("/grid/traces", Float32MultiArray, out)
        msg = Float32MultiArray()
        # offset 1, 2 channels x 3 samples in rows of 4 (one padding value each)
        msg.layout.dim = dims(("channels", 2, 8), ("samples", 3, 4))
        msg.layout.data_offset = 1
        msg.data = [99.0, 0.5, -1.0, 2.25, 99.0, 3.0, -4.5, 6.0, 99.0]
        before = rospy.Time.now()
        pub.publish(msg)
        scans = out.wait(1)
        self.assertEqual(len(scans), 1)
        m = scans[0]
        self.assertScan(m, 2, 3, 0.1, 0.075, "grid_array", [0.5, -1.0, 2.25, 3.0, -4.5, 6.0])
        self.assertGreaterEqual(m.header.stamp, before)  # no header: stamped at receipt
        self.assertLessEqual(m.header.stamp, rospy.Time.now())

    def test_float32_flat_malformed_then_good(self):
        out = Collector("/flat/scan")
        pub = self.publisher("/flat/traces", Float32MultiArray, out)
        good = [float(i) for i in range(6)]
        for bad in ([1.0, 2.0, 3.0, 4.0, 5.0],                # 5 values do not divide into 3 channels
                    [1.0, 2.0, 3.0],                          # 1 sample per channel
                    [],                                       # empty
                    good[:5] + [float("nan")]):               # NaN
            pub.publish(Float32MultiArray(data=bad))
        pub.publish(Float32MultiArray(data=good))
        scans = out.wait(1)
        rospy.sleep(0.5)  # nothing else may come
        self.assertEqual(len(out.msgs), 1)
        self.assertScan(scans[0], 3, 2, 0.25, 0.5, "gpr_array", good)
        _, _, values = self.diagnostics("flat_adapter", lambda l, m, v: v.get("published") == "1")
        self.assertEqual(values["received"], "5")
        self.assertEqual(values["rejected"], "4")
        for reason in ("size_mismatch", "too_few_samples", "empty", "non_finite"):
            self.assertEqual(values[f"rejected {reason}"], "1", reason)
        self.assertIn("non_finite", values["last rejection"])

    def test_int16_counts_are_scaled(self):
        out = Collector("/counts/scan")
        pub = self.publisher("/counts/traces", Int16MultiArray, out)
        pub.publish(Int16MultiArray(data=[-32768, -4, 0, 3, 32767]))
        scans = out.wait(1)
        self.assertEqual(len(scans), 1)
        self.assertScan(scans[0], 1, 5, 0.5, 0.0, "counts_array", [-8192.0, -1.0, 0.0, 0.75, 8191.75])

    def test_header_trace_keeps_its_stamp_and_frame(self):
        out = Collector("/noggin/scan")
        pub = self.publisher("/noggin/traces", GPRTrace, out)
        stamp = rospy.Time(1700000000, 123456789)
        pub.publish(GPRTrace(Header(stamp=stamp, frame_id="noggin_link"), [0.5, -0.25, 1.5, 2.0]))
        pub.publish(GPRTrace(raw=struct.pack("<4I", 1, 2, 3, 1000) + b"abc"))  # frame_id past the end
        pub.publish(GPRTrace(Header(stamp=stamp), [1.0, 2.0, 3.0]))  # not the configured 4 samples
        pub.publish(GPRTrace(Header(stamp=stamp + rospy.Duration(1)), [1.0, 2.0, 3.0, 4.0]))  # no frame: default
        scans = out.wait(2)
        self.assertEqual(len(scans), 2)
        self.assertScan(scans[0], 1, 4, 0.1, 0.0, "noggin_link", [0.5, -0.25, 1.5, 2.0])
        self.assertEqual((scans[0].header.stamp.secs, scans[0].header.stamp.nsecs), (1700000000, 123456789))
        self.assertScan(scans[1], 1, 4, 0.1, 0.0, "gpr_array", [1.0, 2.0, 3.0, 4.0])
        self.assertEqual(scans[1].header.stamp, stamp + rospy.Duration(1))
        _, _, values = self.diagnostics("noggin_adapter", lambda l, m, v: v.get("published") == "2")
        self.assertEqual(values["rejected malformed"], "1")
        self.assertEqual(values["rejected size_mismatch"], "1")
        self.assertEqual(values["input types"], "gpr_driver_msgs/GPRTrace")

    def test_unsupported_type_is_an_error_and_nothing_is_published(self):
        out = Collector("/wrong/scan")
        pub = self.publisher("/wrong/traces", String, out)
        for _ in range(3):
            pub.publish(String(data="not a trace"))
        level, message, values = self.diagnostics("wrong_adapter", lambda l, m, v: v.get("received") == "3")
        self.assertEqual(level, DiagnosticStatus.ERROR)
        self.assertIn("std_msgs/String", message)
        self.assertEqual(values["unsupported type messages"], "3")
        self.assertEqual(out.msgs, [])

    def test_missing_sample_interval_is_fatal_by_name(self):
        env = dict(os.environ)
        # The node as roslaunch finds it (the devel space first): rosrun also searches the
        # source folder and refuses when a second build tree there holds another copy.
        node = roslib.packages.find_node("edenet_localization", "trace_adapter_node")[0]
        r = subprocess.run([node, "__name:=no_interval_adapter"],
                           env=env, capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("sample_interval_ns is required", r.stdout + r.stderr)


if __name__ == "__main__":
    rostest.rosrun("edenet_localization", "trace_adapter_checker", TraceAdapterTest)
