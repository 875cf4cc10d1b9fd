"""A corrupted map file is refused by name, by the offline tool and by the nodelet, and
never crashes the process that hosts it: one changed byte in the stored FLANN index used
to kill the whole nodelet manager with SIGSEGV (FLANN parsed the index before the
checksum was checked). Now the file's seal is checked before any parser reads a byte. Corruptions: a byte of the index, a byte of the descriptors, a
metadata attribute edited without its checksum."""
import os
import shutil
import signal
import subprocess
import time

import h5py
import numpy as np
import pytest

from test_build_map import CONFIG, SPACING, WEIGHTS, build, free_port
from test_windows_export import ROOT, write_survey
from tools import devel_tool


def dataset_offset(path, name):
    with h5py.File(path, "r") as f:
        return f[name].id.get_offset()


def corrupt_byte(src, dst, name, fraction, value):
    shutil.copy(src, dst)
    with h5py.File(src, "r") as f:
        size = f[name].id.get_storage_size()
    at = dataset_offset(src, name) + int(fraction * (size - 1))
    with open(dst, "r+b") as f:
        f.seek(at)
        old = f.read(1)
        f.seek(at)
        f.write(bytes([value if old != bytes([value]) else value ^ 0xFF]))


@pytest.fixture(scope="module")
def maps(tmp_path_factory):
    d = tmp_path_factory.mktemp("corrupted_map")
    bag = str(d / "survey.bag")
    write_survey(bag, speed=2.0, seconds=20.0)
    good = str(d / "good.h5")
    r = build(bag, good, "--utm-zone", "19N", *SPACING, "--stride", "0.1")
    assert r.returncode == 0, r.stderr
    bad = {}
    for k, fraction in enumerate((0.1, 0.35, 0.5, 0.8)):
        bad[f"index byte {fraction}"] = (str(d / f"index{k}.h5"), "checksum mismatch")
        corrupt_byte(good, bad[f"index byte {fraction}"][0], "index", fraction, 0x45)
    bad["descriptor byte"] = (str(d / "descriptors.h5"), "checksum mismatch")
    corrupt_byte(good, bad["descriptor byte"][0], "descriptors", 0.5, 0x45)
    meta = str(d / "metadata.h5")
    shutil.copy(good, meta)
    with h5py.File(meta, "r+") as f:
        f.attrs["window_spacing_m"] = 0.5
    bad["edited metadata"] = (meta, ("checksum mismatch", "truncated or extended"))  # h5py may grow the file
    return d, bag, good, bad


def test_localize_bag_refuses_each_corruption_by_name(maps):
    d, bag, good, bad = maps
    for what, (path, fault) in bad.items():
        r = subprocess.run([devel_tool("localize_bag"), "--map", path, "--weights", WEIGHTS, "--bag", bag,
                            "--config", CONFIG, "--out", str(d / "out.csv"), "--quiet"],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 1, f"{what}: exit {r.returncode} {r.stderr}"
        faults = fault if isinstance(fault, tuple) else (fault,)
        assert path in r.stderr and any(f in r.stderr for f in faults), f"{what}: {r.stderr}"
        assert not os.path.exists(d / "out.csv")


def test_the_nodelet_manager_survives_a_corrupted_map(maps):
    """The shipped launch file with a corrupted map: the load fails with the fault named
    and the manager is still alive when roslaunch shuts it down (no SIGSEGV)."""
    d, _, _, bad = maps
    path, fault = bad["index byte 0.35"]
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOSTNAME="localhost",
               ROS_HOME=os.environ.get("ROS_HOME", str(d)))
    launch = subprocess.Popen(["roslaunch", "-p", str(port), os.path.join(ROOT, "launch", "localizer.launch"),
                               f"map:={path}", "bond:=false"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                              start_new_session=True)
    try:
        out, _ = launch.communicate(timeout=60)  # the loader is required: its failure ends the launch
    except subprocess.TimeoutExpired:
        os.killpg(launch.pid, signal.SIGINT)
        out, _ = launch.communicate(timeout=30)
    assert fault in out, out
    assert "exit code -11" not in out and "gpr_manager-1] process has died" not in out, out
