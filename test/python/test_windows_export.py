"""export_windows (the C++ scan core) and edenet_localization.edenet.windows (the training side)
produce the same windows; distance resampling and segments behave as specified."""
import math
import os
import subprocess

import numpy as np
import pytest
import rosbag
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import NavSatFix, NavSatStatus

from edenet_localization.msg import GprScan
from tools import devel_tool

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from edenet_localization.edenet.windows import WindowFile


M_PER_DEG_LAT_42 = 111061.0  # metres per degree of latitude at 42 deg (WGS84 meridian arc)


def write_survey(path, speed=2.0, seconds=6.0, gap_at=None, gps_only=False):
    """An 11 x 369 survey at 126 Hz driving east at `speed` (ground varies with x); with
    `gps_only`, positions come as GPS fixes driving north near Cambridge, MA instead."""
    rng = np.random.default_rng(0)
    with rosbag.Bag(path, "w") as bag:
        t0 = 1000.0
        for i in range(int(seconds * 126)):
            t = t0 + i / 126.0
            if gap_at is not None and gap_at <= t - t0 < gap_at + 1.0:
                continue  # the radar drops out for a second
            x = speed * (t - t0)
            d = np.arange(369)
            trace = np.zeros((11, 369), np.float32)
            trace[:, 30] = 1000.0  # direct wave: time zero
            for c in range(11):
                trace[c] += 50 * np.sin(0.3 * d + 0.7 * x + c) * np.exp(-d / 200.0)
            trace += rng.normal(0, 1.0, trace.shape).astype(np.float32)
            m = GprScan()
            m.header.stamp = rospy.Time.from_sec(t)
            m.header.frame_id = "gpr_array"
            m.channels, m.samples, m.sample_interval_ns, m.channel_spacing_m = 11, 369, 0.1, 0.075
            m.data = trace.ravel().tolist()
            bag.write("/gpr/scan", m, m.header.stamp)
            if i % 3 == 0:  # odometry and truth at 42 Hz
                o = Odometry()
                o.header.stamp = m.header.stamp
                o.pose.pose.position.x = x
                o.pose.pose.orientation.w = 1.0
                bag.write("/odom", o, o.header.stamp)
                if gps_only:
                    fix = NavSatFix()
                    fix.header.stamp = m.header.stamp
                    fix.status.status = NavSatStatus.STATUS_NO_FIX if i % 30 == 15 else NavSatStatus.STATUS_FIX
                    fix.latitude = 42.36 + x / M_PER_DEG_LAT_42
                    fix.longitude = -71.09
                    if fix.status.status == NavSatStatus.STATUS_NO_FIX:
                        fix.latitude, fix.longitude = 42.0, -71.0  # no fix: garbage to be skipped
                    bag.write("/gps/fix", fix, fix.header.stamp)
                    continue
                p = PoseStamped()
                p.header.stamp = m.header.stamp
                p.header.frame_id = "utm"
                p.pose.position.x, p.pose.position.y = 330000.0 + x, 4690000.0
                p.pose.orientation.w = 1.0
                bag.write("/ground_truth/pose", p, p.header.stamp)


def export(tmp_path, bag, *sets, flags=()):
    out = str(tmp_path / "windows.h5")
    cmd = [devel_tool("export_windows"), "--bag", bag, "--out", out, "--quiet",
           "--config", os.path.join(ROOT, "config", "localizer.yaml")] + list(flags)
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return WindowFile(out), r.stdout


def test_python_windows_equal_the_cpp_core(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag)
    wf, _ = export(tmp_path, bag, "window_spacing_m=0.05")
    assert len(wf.reference_end) >= 4
    for end, ref in zip(wf.reference_end, wf.reference_windows):
        np.testing.assert_allclose(wf.window(int(end)), ref, atol=1e-4)
    assert abs(wf.window(int(wf.reference_end[0])).std() - 1.0) < 1e-3


def test_depth_shifts_store_the_columns_moved_as_the_localizer_searches_them(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, seconds=3.0)
    # 32 ns into 64 bins: -1 ns is two bins earlier, 0.5 ns one bin later (edge values repeated).
    wf, _ = export(tmp_path, bag, "search_depth_shifts_ns=0 -1 0.5", flags=["--depth-shifts"])
    assert wf.search_depth_shifts_ns == [0.0, -1.0, 0.5] and wf.depth_shifts_ns == [-1.0, 0.5]
    c = wf.columns
    assert wf.shifted_columns.shape == (2,) + c.shape
    np.testing.assert_array_equal(wf.shifted_columns[0][:, :, :62], c[:, :, 2:])
    np.testing.assert_array_equal(wf.shifted_columns[0][:, :, 62:], np.repeat(c[:, :, 63:], 2, axis=2))
    np.testing.assert_array_equal(wf.shifted_columns[1][:, :, 1:], c[:, :, :63])
    np.testing.assert_array_equal(wf.shifted_columns[1][:, :, 0], c[:, :, 0])
    end = int(wf.reference_end[0])
    assert np.abs(wf.window(end, 0) - wf.window(end)).max() > 0.1  # the window is made of the moved columns
    with pytest.raises(IndexError, match="no depth shift 2"):
        wf.window(end, 2)
    plain, _ = export(tmp_path, bag)  # without the flag: no variants, and nothing says which were searched
    assert plain.shifted_columns is None and plain.search_depth_shifts_ns is None
    np.testing.assert_array_equal(plain.columns, c)
    unshifted, _ = export(tmp_path, bag, "search_depth_shifts_ns=0", flags=["--depth-shifts"])
    assert unshifted.search_depth_shifts_ns == [0.0] and unshifted.shifted_columns is None


def test_distance_resampling_and_labels(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, speed=2.0, seconds=6.0)
    wf, _ = export(tmp_path, bag, "window_spacing_m=0.05")
    # 2 m/s over ~6 s at 5 cm spacing: ~240 columns, 5 cm apart, labelled with the truth.
    assert 230 <= len(wf.stamp) <= 241
    np.testing.assert_allclose(np.diff(wf.distance), 0.05, atol=1e-6)
    np.testing.assert_allclose(wf.easting - 330000.0, wf.distance, atol=0.02)
    assert wf.preprocessing()["depth_bins"] == "64"
    assert wf.columns.shape[1:] == (11, 64)


def test_a_dropout_starts_a_new_segment(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, seconds=8.0, gap_at=3.0)
    wf, out = export(tmp_path, bag)  # time mode: one column per sweep
    assert "reset time_gap: 1" in out
    assert set(np.unique(wf.segment)) == {0, 1}
    ends = wf.valid_ends()
    assert all(wf.segment[e] == wf.segment[e - wf.length + 1] for e in ends)
    first_of_second = int(np.argmax(wf.segment == 1))
    assert first_of_second + wf.length - 2 not in set(ends.tolist())  # would straddle the gap


def test_bad_config_is_named(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, seconds=1.0)
    r = subprocess.run([devel_tool("export_windows"), "--bag", bag, "--out", str(tmp_path / "x.h5"),
                        "--config", os.path.join(ROOT, "config", "localizer.yaml"),
                        "--set", "depth_bins=1"], capture_output=True, text=True)
    assert r.returncode == 1
    assert "depth_bins = 1" in r.stderr
    assert not (tmp_path / "x.h5").exists()


def test_gps_fixes_become_utm_poses_when_there_is_no_pose_topic(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, speed=2.0, seconds=6.0, gps_only=True)
    wf, _ = export(tmp_path, bag, "window_spacing_m=0.05")
    assert wf.attrs["pose_frame"] == "utm_19N"  # -71.09 deg lies in UTM zone 19
    assert np.isfinite(wf.easting).all() and np.isfinite(wf.northing).all()
    assert 4.69e6 < wf.northing[0] < 4.70e6 and 3.2e5 < wf.easting[0] < 3.4e5
    # Driving north: northing advances with the travelled distance (UTM scale ~1.0001 here),
    # easting stays (the meridian is not a grid line: convergence ~1.3 deg).
    travelled = wf.distance[-1] - wf.distance[0]
    moved = np.hypot(wf.easting[-1] - wf.easting[0], wf.northing[-1] - wf.northing[0])
    assert abs(moved - travelled) < 0.005 * travelled
