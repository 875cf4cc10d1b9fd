"""build_map end to end on small surveys: the map's descriptors equal what the PyTorch
model computes on the same windows exported by the scan core (map builder, training and
evaluation see identical windows); the file carries what the localizer will check; the
validation pass and its verdicts; extending a map; the launch wrapper; bad arguments and
bad inputs are named and leave no file behind. (Simulator bag, GeographicLib and zone
tests: test/map_builder/*.cpp.)"""
import hashlib
import os
import socket
import subprocess

import h5py
import numpy as np
import torch

import rosbag
import rospy
from nav_msgs.msg import Odometry
from geometry_msgs.msg import PoseStamped

from edenet_localization.msg import GprScan
from test_windows_export import ROOT, export, write_survey
from tools import devel_tool

from edenet_localization.edenet.weights_io import load_model, write_weights

WEIGHTS = os.path.join(ROOT, "config", "weights", "edenet_grounded_v2.edenet")
CONFIG = os.path.join(ROOT, "config", "localizer.yaml")


SPACING = ("--set", "window_spacing_m=0.05")  # what the default weights were trained with


def build(bag, out, *extra, weights=WEIGHTS):
    return subprocess.run([devel_tool("build_map"), "--bag", bag, "--weights", weights, "--out", out,
                           "--config", CONFIG, "--quiet", *extra], capture_output=True, text=True)


def write_faulty(path, seconds=4.0, channels_after_half=None, positions=True):
    """Scans (11 x 64, 126 Hz) with odometry; ground-truth poses unless not `positions`;
    from half way on `channels_after_half` channels if given."""
    with rosbag.Bag(path, "w") as bag:
        n = int(seconds * 126)
        for i in range(n):
            t = rospy.Time.from_sec(1000.0 + i / 126.0)
            c = channels_after_half if channels_after_half and i >= n // 2 else 11
            m = GprScan(channels=c, samples=64, sample_interval_ns=0.1, channel_spacing_m=0.075)
            m.header.stamp, m.data = t, [1.0] * (c * 64)
            bag.write("/gpr/scan", m, t)
            if i % 3:
                continue
            o = Odometry()
            o.header.stamp, o.pose.pose.position.x, o.pose.pose.orientation.w = t, 0.02 * i, 1.0
            bag.write("/odom", o, t)
            if positions:
                p = PoseStamped()
                p.header.stamp, p.header.frame_id = t, "utm"
                p.pose.position.x, p.pose.position.y, p.pose.orientation.w = 330000.0 + 0.02 * i, 4690000.0, 1.0
                bag.write("/ground_truth/pose", p, t)


def arrays(path):
    with h5py.File(path, "r") as f:
        return {k: f[k][:] for k in ("descriptors", "easting", "northing", "heading", "run", "stamp")}, \
            {k: f.attrs[k] for k in f.attrs}


def test_map_descriptors_equal_the_model_on_the_exported_windows(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, speed=2.0, seconds=8.0)
    out = str(tmp_path / "map.h5")
    r = build(bag, out, "--utm-zone", "19N", "--set", "window_spacing_m=0.05", "--stride", "0.5")
    assert r.returncode == 0, r.stderr
    with h5py.File(out, "r") as f:
        desc, east, stamp = f["descriptors"][:], f["easting"][:], f["stamp"][:]
        assert f.attrs["utm_zone"] == 19 and f.attrs["window_length"] == 100
        source = f.attrs["sources"].decode().strip()
        assert source == hashlib.sha256(open(bag, "rb").read()).hexdigest() + " " + bag
        model, _ = load_model(WEIGHTS)
        assert f.attrs["weights_fingerprint"].decode() == open(WEIGHTS, "rb").read()[-32:].hex()
    # 16 m driven, the first window full after 5 m, an entry every 0.5 m.
    assert 20 <= len(desc) <= 23
    np.testing.assert_allclose(np.diff(east), 0.5, atol=0.03)
    np.testing.assert_allclose(np.linalg.norm(desc, axis=1), 1.0, atol=1e-5)

    wf, _ = export(tmp_path, bag, "window_spacing_m=0.05")
    model.eval()
    for k in (0, len(desc) // 2, len(desc) - 1):
        end = int(np.argmin(np.abs(wf.stamp - stamp[k])))
        assert abs(wf.stamp[end] - stamp[k]) < 1e-6
        with torch.no_grad():
            ref = model(torch.from_numpy(wf.window(end)[None])).numpy()[0]
        np.testing.assert_allclose(desc[k], ref, atol=1e-4)


def test_bad_arguments_are_named_and_write_nothing(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, seconds=2.0)
    out = str(tmp_path / "map.h5")
    r = build(bag, out, "--set", "window_spacing_m=0.05")
    assert r.returncode == 1 and "--utm-zone" in r.stderr
    r = build(bag, out, "--utm-zone", "19N", "--set", "window_spacing_m=0")  # one column per sweep
    assert r.returncode == 1 and "trained with window_spacing_m = 0.05" in r.stderr
    r = build(bag, out, "--utm-zone", "19N", "--set", "window_spacing_m=0.05", "--set", "crop_end_ns=30")
    assert r.returncode == 1 and "crop_end_ns" in r.stderr  # preprocessing differs from training
    assert not os.path.exists(out)


def test_validate_only_reports_counts_and_exits_zero(tmp_path):
    bag = str(tmp_path / "gps.bag")
    write_survey(bag, seconds=8.0, gps_only=True)  # every 10th fix (i % 30 == 15) has no fix
    r = subprocess.run([devel_tool("build_map"), "--validate-only", "--bag", bag, "--config", CONFIG],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"bag {bag}: 1008 sweeps over 7.99 s, 336 odometry, 0 poses, 336 fixes (302 usable); " \
           "poses from GPS /gps/fix" in r.stdout
    assert "minor GPS no-fix run: 34 times, first at t = 1000.119" in r.stdout
    assert "FATAL" not in r.stdout and not (tmp_path / "map.h5").exists()


def test_channel_count_change_half_way_is_fatal_and_named(tmp_path):
    bag, out = str(tmp_path / "switch.bag"), str(tmp_path / "map.h5")
    write_faulty(bag, channels_after_half=8)
    r = build(bag, out, "--utm-zone", "19N", *SPACING)
    assert r.returncode == 1
    assert "validation failed, nothing built" in r.stderr
    assert f"bag {bag}: channel count change: 1 time, first at t = 1002.000 (+2.00 s) (11 -> 8 channels)" \
        in r.stderr, r.stderr
    assert not os.path.exists(out)
    v = subprocess.run([devel_tool("build_map"), "--validate-only", "--bag", bag, "--config", CONFIG],
                       capture_output=True, text=True)
    assert v.returncode == 1 and "FATAL channel count change" in v.stdout


def test_bag_without_gps_is_fatal_and_named(tmp_path):
    bag, out = str(tmp_path / "nogps.bag"), str(tmp_path / "map.h5")
    write_faulty(bag, positions=False)
    r = build(bag, out, "--utm-zone", "19N", *SPACING)
    assert r.returncode == 1
    assert f"bag {bag}: no usable pose source" in r.stderr, r.stderr
    assert "0 poses on /ground_truth/pose, 0 usable of 0 fixes on /gps/fix" in r.stderr
    assert not os.path.exists(out)


def test_extending_keeps_the_old_entries_and_appends_the_new_run(tmp_path):
    a, b = str(tmp_path / "a.bag"), str(tmp_path / "b.bag")
    write_survey(a, speed=2.0, seconds=7.0)
    write_survey(b, speed=1.5, seconds=8.0)
    map_a, map_b, map_ab = (str(tmp_path / n) for n in ("a.h5", "b.h5", "ab.h5"))
    for bag, out in ((a, map_a), (b, map_b)):
        r = build(bag, out, "--utm-zone", "19N", *SPACING)
        assert r.returncode == 0, r.stderr
    r = build(b, map_ab, "--utm-zone", "19N", "--extend", map_a, *SPACING)
    assert r.returncode == 0, r.stderr
    (xa, ma), (xb, _), (xab, mab) = arrays(map_a), arrays(map_b), arrays(map_ab)
    na, nb = len(xa["easting"]), len(xb["easting"])
    assert na > 5 and nb > 5 and len(xab["easting"]) == na + nb
    for k in xa:
        if k != "run":  # old entries bit-identical, new ones equal to a map of b alone
            assert np.array_equal(xab[k][:na], xa[k]) and np.array_equal(xab[k][na:], xb[k]), k
    assert np.array_equal(xab["run"], np.r_[np.zeros(na), np.ones(nb)])
    assert mab["runs"].decode().split() == ["a.bag", "b.bag"]
    assert mab["sources"].decode().splitlines()[0] == ma["sources"].decode().strip()
    assert mab["sources"].decode().splitlines()[1].endswith(" " + b)
    # In place: the same result written over the map being extended.
    r = build(b, map_a, "--utm-zone", "19N", "--extend", map_a, *SPACING)
    assert r.returncode == 0, r.stderr
    assert all(np.array_equal(arrays(map_a)[0][k], xab[k]) for k in xab)


def test_extension_refusals_are_named_and_write_nothing(tmp_path):
    a, b = str(tmp_path / "a.bag"), str(tmp_path / "b.bag")
    write_survey(a, seconds=7.0)
    write_survey(b, speed=1.5, seconds=7.0)
    base = str(tmp_path / "a.h5")
    assert build(a, base, "--utm-zone", "19N", *SPACING).returncode == 0
    out = str(tmp_path / "out.h5")

    def refused(bag, *extra, map_path=base, weights=WEIGHTS):
        r = build(bag, out, "--extend", map_path, *SPACING, *extra, weights=weights)
        assert r.returncode == 1 and not os.path.exists(out), r.stderr
        return r.stderr

    assert f"bag {a} is already in the map (source " in refused(a, "--utm-zone", "19N")
    assert "UTM zone: the map is in zone 19N, --utm-zone says 18N" in refused(b, "--utm-zone", "18N")
    model, header = load_model(WEIGHTS)
    other = str(tmp_path / "other.edenet")
    fingerprint = write_weights(other, model, header["preprocess"], dict(header["meta"], note="retrained"))
    assert f"weights fingerprint: the map was built with {open(WEIGHTS, 'rb').read()[-32:].hex()}, " \
           f"these weights are {fingerprint}" in refused(b, "--utm-zone", "19N", weights=other)
    data = open(base, "rb").read()
    flipped, truncated = str(tmp_path / "flipped.h5"), str(tmp_path / "truncated.h5")
    with h5py.File(base, "r") as f:
        offset = f["descriptors"].id.get_offset()
    open(flipped, "wb").write(data[:offset + 9] + bytes([data[offset + 9] ^ 0x04]) + data[offset + 10:])
    open(truncated, "wb").write(data[:len(data) // 2])
    assert f"map file {flipped}: checksum mismatch" in refused(b, "--utm-zone", "19N", map_path=flipped)
    assert f"map file {truncated}" in refused(b, "--utm-zone", "19N", map_path=truncated)


def test_index_settings_are_config_and_checked(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, seconds=7.0)
    out = str(tmp_path / "map.h5")
    r = build(bag, out, "--utm-zone", "19N", *SPACING, "--index-trees", "0")
    assert r.returncode == 2 and "--index-trees: index_trees = 0: must be in [1, 64]" in r.stderr
    r = build(bag, out, "--utm-zone", "19N", *SPACING, "--index-checks", "lots")
    assert r.returncode == 2 and "--index-checks 'lots': not a number" in r.stderr
    assert not os.path.exists(out)
    r = build(bag, out, "--utm-zone", "19N", *SPACING, "--index-type", "kmeans", "--index-branching", "8",
              "--index-checks", "64")
    assert r.returncode == 0, r.stderr
    with h5py.File(out, "r") as f:
        assert f.attrs["index_type"].decode() == "kmeans" and f.attrs["index_branching"] == 8
        assert f.attrs["index_checks"] == 64 and f["index"].shape[0] > 0
    r = build(bag, out, "--utm-zone", "19N", *SPACING, "--index-type", "linear")
    assert r.returncode == 0, r.stderr
    with h5py.File(out, "r") as f:
        assert f.attrs["index_type"].decode() == "linear" and "index" not in f


def free_port():
    with socket.socket() as sock:
        sock.bind(("localhost", 0))
        return sock.getsockname()[1]


def test_launch_wrapper_runs_build_map(tmp_path):
    """roslaunch for real (its own master on a free port): the bags list, topics and extra
    flags reach build_map as roslaunch splits them, with roslaunch's __name:= appended."""
    a, b = str(tmp_path / "a.bag"), str(tmp_path / "b.bag")
    write_survey(a, seconds=7.0)
    write_survey(b, speed=1.5, seconds=7.0)
    out = str(tmp_path / "map.h5")
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOSTNAME="localhost",
               ROS_HOME=os.environ.get("ROS_HOME", str(tmp_path)))
    r = subprocess.run(["roslaunch", "-p", str(port), os.path.join(ROOT, "launch", "build_map.launch"),
                        f"bags:={a} {b}", f"out:={out}", "utm_zone:=19N", f"config:={CONFIG}", "stride:=1.0",
                        "extra:=--set window_spacing_m=0.05 --quiet"],
                       capture_output=True, text=True, env=env, timeout=120)
    assert "process has finished cleanly" in r.stdout + r.stderr, r.stdout + r.stderr
    x, meta = arrays(out)
    assert meta["runs"].decode().split() == ["a.bag", "b.bag"]
    np.testing.assert_allclose(np.diff(x["easting"][x["run"] == 0]), 1.0, atol=0.06)  # stride:=1.0


def test_the_same_bag_weights_and_config_give_the_same_map(tmp_path):
    """Two builds are identical but for their creation time (and the checksum that covers
    it): before, FLANN shuffled its kd-trees from std::random_device, so every build had
    another index and replays against it differed."""
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, speed=2.0, seconds=20.0)
    for index in (("--index-type", "kdtree", "--index-trees", "4"),
                  ("--index-type", "kmeans", "--index-branching", "4")):
        maps = []
        for k in range(2):
            out = str(tmp_path / f"map{k}.h5")
            r = build(bag, out, "--utm-zone", "19N", *SPACING, "--stride", "0.2", *index)
            assert r.returncode == 0, r.stderr
            with h5py.File(out, "r") as f:
                maps.append(({k: f[k][:] for k in f}, dict(f.attrs)))
        (data_a, attrs_a), (data_b, attrs_b) = maps
        assert sorted(data_a) == sorted(data_b) and "index" in data_a and len(data_a["descriptors"]) > 50
        for name in data_a:
            np.testing.assert_array_equal(data_a[name], data_b[name], err_msg=f"{index}: dataset {name}")
        for name in set(attrs_a) | set(attrs_b):
            if name in ("build_time", "checksum"):
                continue
            assert attrs_a[name] == attrs_b[name], f"{index}: attribute {name}"
