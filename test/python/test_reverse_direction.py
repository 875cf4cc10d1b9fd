"""A road mapped in one direction and driven in the other, end to end on simulator bags:
gpr_simulate --reverse drives the mapped stretch from its far end back; build_map
--both-directions adds each bag's reversed pass as a second run (entries at the same
places, headings turned by pi, descriptors the model's on export_windows --reverse
windows); localize_bag finds the vehicle on such a map and not on the one-way map. Both
vehicles carry the array off-centre (1 m ahead when mapping, 1.5 m behind when driving
back), so the mounting is applied in the reversed direction too."""
import csv
import math
import os
import statistics
import subprocess

import h5py
import numpy as np
import pytest
import rosbag
import torch

from edenet_localization.edenet.weights_io import load_model
from edenet_localization.edenet.windows import WindowFile
from tools import devel_tool

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WEIGHTS = os.path.join(ROOT, "config", "weights", "edenet_grounded_v2.edenet")
STRIDE = 0.5  # build_map's default metres between entries


def run(tool, *args):
    r = subprocess.run([devel_tool(tool), *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    d = tmp_path_factory.mktemp("reverse")
    sim = ["--world-seed", "3", "--sensor", "grounded", "--quiet"]
    run("gpr_simulate", *sim, "--run-seed", "1", "--start", "50", "--length", "150", "--mount", "1.0,0",
        "--out", str(d / "map.bag"))
    run("gpr_simulate", *sim, "--run-seed", "9", "--start", "70", "--length", "100", "--mount", "-1.5,0",
        "--reverse", "--out", str(d / "back.bag"))
    for name, extra in (("both.h5", ["--both-directions"]), ("oneway.h5", [])):
        run("build_map", "--bag", str(d / "map.bag"), "--weights", WEIGHTS, "--out", str(d / name),
            "--utm-zone", "19N", "--quiet", *extra)
    return d


def truth(bag):
    rows = []
    with rosbag.Bag(str(bag)) as b:
        for _, m, _ in b.read_messages(topics=["/ground_truth/pose"]):
            q = m.pose.orientation
            rows.append((m.pose.position.x, m.pose.position.y, 2 * math.atan2(q.z, q.w)))
    return np.array(rows)


def angle(a, b):
    return np.abs(np.angle(np.exp(1j * (a - b))))


def test_the_simulator_drives_the_stretch_the_other_way(survey):
    forward, back = truth(survey / "map.bag"), truth(survey / "back.bag")
    # Starts near the far end of [70, 170] m and ends near its start; every pose heads
    # against the mapping run's direction at the nearest place.
    d = np.hypot(*(back[:, None, :2] - forward[None, :, :2]).transpose(2, 0, 1))
    nearest = d.argmin(axis=1)
    assert d.min(axis=1).max() < 0.6  # the same lane (0 vs wander)
    assert nearest[0] > nearest[-1]
    assert 95 < np.hypot(*(back[0, :2] - back[-1, :2])) < 105
    assert np.percentile(angle(back[:, 2], forward[nearest, 2]), 5) > math.pi - 0.05


def test_both_directions_adds_the_reversed_pass_at_the_same_places(survey):
    with h5py.File(survey / "both.h5", "r") as f:
        runs = f.attrs["runs"].decode().splitlines()
        run_of, east, north, head, stamp = (f[k][:] for k in ("run", "easting", "northing", "heading", "stamp"))
    assert runs == ["map.bag", "map.bag reversed"]
    fw, bw = run_of == 0, run_of == 1
    assert abs(int(fw.sum()) - int(bw.sum())) <= 1
    # Every reversed entry sits on the forward run's line of places (within a stride),
    # heading the other way; except where the forward run has no full window (its first
    # 5 m, and 5 m after the window reset at a burst of dropped sweeps) and the reversed
    # run, filling its window from the other side, has.
    d = np.hypot(east[bw, None] - east[None, fw], north[bw, None] - north[None, fw])
    nearest, gap = d.argmin(axis=1), d.min(axis=1)
    on_line = gap <= STRIDE / 2 + 0.05
    assert gap.max() <= 5.05 and on_line.mean() > 0.9
    assert angle(head[bw], head[fw][nearest]).min() > math.pi - 0.05
    # In the reversed run's own order (stamps increasing along its drive) the places run
    # from the forward run's end to its start.
    order = np.argsort(stamp[bw])
    assert np.all(np.diff(nearest[order]) <= 0)
    with h5py.File(survey / "oneway.h5", "r") as f:
        np.testing.assert_allclose(f["easting"][:], east[fw])  # the forward run is unchanged


def test_reversed_entries_are_the_model_on_the_reversed_export(survey):
    out = survey / "reversed_windows.h5"
    run("export_windows", "--bag", str(survey / "map.bag"), "--out", str(out), "--reverse", "--quiet")
    wf = WindowFile(str(out))
    with h5py.File(survey / "both.h5", "r") as f:
        bw = f["run"][:] == 1
        desc, stamp, east = f["descriptors"][:][bw], f["stamp"][:][bw], f["easting"][:][bw]
    model, _ = load_model(WEIGHTS)
    model.eval()
    for k in (0, len(desc) // 2, len(desc) - 1):
        end = int(np.argmin(np.abs(wf.stamp - stamp[k])))
        assert abs(wf.stamp[end] - stamp[k]) < 1e-6 and abs(wf.easting[end] - east[k]) < 1e-3
        with torch.no_grad():
            ref = model(torch.from_numpy(wf.window(end)[None])).numpy()[0]
        np.testing.assert_allclose(desc[k], ref, atol=1e-4)


def localize(survey, map_name):
    out = survey / (map_name + ".csv")
    run("localize_bag", "--map", str(survey / map_name), "--weights", WEIGHTS, "--bag", str(survey / "back.bag"),
        "--out", str(out), "--quiet")
    return list(csv.DictReader(open(out)))


def test_driving_back_localizes_on_the_two_way_map_and_not_on_the_one_way_map(survey):
    # Measured (world 3, the default weights, grounded_v2): two-way map median error 0.66 m
    # over all outputs, 0.50 m while TRACKING, 58 % TRACKING (with the four-input confidence
    # model: 52 %, 37 % once its match history started from a prior); one-way map median
    # 82 m, 1.2 % TRACKING (grounded_v1: 1.33 m, 0.54 m, 48 %; 82 m, 0.1 %).
    rows = localize(survey, "both.h5")
    tracking = [r for r in rows if r["status"] == "tracking"]
    assert statistics.median(float(r["error_m"]) for r in rows) < 0.9
    assert statistics.median(float(r["error_m"]) for r in tracking) < 0.6
    assert len(tracking) >= 0.45 * len(rows)
    rows = localize(survey, "oneway.h5")
    assert statistics.median(float(r["error_m"]) for r in rows) > 20.0
    assert sum(r["status"] == "tracking" for r in rows) <= 0.02 * len(rows)
