"""The GprScan contract as a Python user sees it: fields, layout, and a bag round trip."""
import os
import tempfile

import numpy as np
import rosbag
import rospy
from edenet_localization.msg import GprScan, Localization, LocalizationCandidate


def test_gprscan_fields_and_types():
    fields = dict(zip(GprScan.__slots__, GprScan._slot_types))
    assert fields == {
        "header": "std_msgs/Header",
        "channels": "uint32",
        "samples": "uint32",
        "sample_interval_ns": "float64",
        "channel_spacing_m": "float64",
        "data": "float32[]",
    }


def test_localization_message_carries_the_output_contract():
    fields = dict(zip(Localization.__slots__, Localization._slot_types))
    for name, kind in [("easting", "float64"), ("northing", "float64"), ("utm_zone", "uint8"),
                       ("northern_hemisphere", "bool"), ("heading", "float64"),
                       ("heading_valid", "bool"), ("confidence", "float32"),
                       ("map_entry", "uint32"), ("descriptor_distance", "float32"),
                       ("status", "uint8"),
                       ("candidates", "edenet_localization/LocalizationCandidate[]")]:
        assert fields[name] == kind, name
    assert [Localization.STATUS_INITIALIZING, Localization.STATUS_LOST,
            Localization.STATUS_RELOCALIZING, Localization.STATUS_TRACKING] == [0, 1, 2, 3]
    assert "score" in LocalizationCandidate.__slots__


def test_bag_round_trip_keeps_channel_major_layout():
    channels, samples = 11, 369
    # value = 1000 * channel + sample: channel-major means data[c * D + d]
    grid = (1000 * np.arange(channels)[:, None] + np.arange(samples)[None, :]).astype(np.float32)
    path = os.path.join(tempfile.mkdtemp(), "scans.bag")
    with rosbag.Bag(path, "w") as bag:
        for i in range(5):
            msg = GprScan()
            msg.header.stamp = rospy.Time.from_sec(100.0 + i / 126.0)
            msg.header.frame_id = "gpr_array"
            msg.channels, msg.samples = channels, samples
            msg.sample_interval_ns, msg.channel_spacing_m = 0.1, 0.075
            msg.data = (grid + i).ravel().tolist()
            bag.write("/gpr/scan", msg, msg.header.stamp)
    with rosbag.Bag(path) as bag:
        got = [m for _, m, _ in bag.read_messages(topics=["/gpr/scan"])]
    assert len(got) == 5
    for i, msg in enumerate(got):
        sweep = np.asarray(msg.data, dtype=np.float32).reshape(msg.channels, msg.samples)
        np.testing.assert_array_equal(sweep, grid + i)
        assert sweep[3, 7] == 3007 + i
        assert abs(msg.header.stamp.to_sec() - (100.0 + i / 126.0)) < 1e-6
