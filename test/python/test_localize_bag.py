"""localize_bag (the localizer class replayed offline) end to end on simulator bags: a
sunny revisit of a mapped road localizes within a metre nearly all the time; a map made
with other weights, or no map at all, is refused by name and writes nothing. The two
vehicles carry the array off-centre (1 m ahead of base_link when mapping, 1.5 m behind
when localizing, both on /tf_static): the map holds the array's places and the outputs
are the vehicle's."""
import csv
import json
import os
import re
import statistics
import subprocess
import sys

import numpy as np
import pytest

from edenet_localization import online_metrics
from edenet_localization.defaults import localizer_defaults
from edenet_localization.evaluation import nodelet_replay
from tools import build_dir, devel_tool, load_script

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WEIGHTS = os.path.join(ROOT, "config", "weights", "edenet_grounded_v2.edenet")
OTHER_WEIGHTS = os.path.join(ROOT, "config", "weights", "edenet_grounded_conv_v1.edenet")
MAP_MOUNT_X, QUERY_MOUNT_X = 1.0, -1.5  # the array ahead of / behind base_link (m)


def run(tool, *args):
    return subprocess.run([devel_tool(tool), *args], capture_output=True, text=True)


SIM = ["--world-seed", "3", "--sensor", "grounded", "--quiet"]  # the survey's world


def simulate_query(path, length_m):
    """The survey's query drive (run 9 from 70 m along the map's 150 m), length_m long."""
    return run("gpr_simulate", *SIM, "--run-seed", "9", "--start", "70", "--length", str(length_m), "--mount",
               f"{QUERY_MOUNT_X},0", "--out", str(path))


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    d = tmp_path_factory.mktemp("localize_bag")
    r = run("gpr_simulate", *SIM, "--run-seed", "1", "--start", "50", "--length", "150", "--mount", f"{MAP_MOUNT_X},0",
            "--out", str(d / "map.bag"))
    assert r.returncode == 0, r.stderr
    r = simulate_query(d / "query.bag", 100)
    assert r.returncode == 0, r.stderr
    r = run("build_map", "--bag", str(d / "map.bag"), "--weights", WEIGHTS, "--out", str(d / "map.h5"),
            "--utm-zone", "19N", "--quiet")
    assert r.returncode == 0, r.stderr
    return d


def test_a_sunny_revisit_localizes_within_a_metre(survey):
    out = survey / "estimates.csv"
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--weights", WEIGHTS, "--bag", str(survey / "query.bag"),
            "--out", str(out), "--quiet")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(out)))
    assert list(rows[0]) == ["stamp", "status", "easting", "northing", "confidence", "stddev_m", "map_entry",
                             "descriptor_distance", "truth_easting", "truth_northing", "error_m", "latency_ms",
                             "raw_confidence", "base_confidence", "match_distance_mean", "held_m", "match_gap_mean",
                             "off_map"]
    # 100 m driven, the first window full after 5 m: ~95 m of estimates at ~8 m/s, 126 Hz.
    assert 1000 < len(rows) < 1700
    tracking = [r for r in rows if r["status"] == "tracking"]
    # Measured 96.7 % (79 % with the four-input model of the morning of 24 Dec, whose prior-started
    # match history held the first ~20 m back; the match gap speaks for a right place sooner).
    assert len(tracking) >= 0.9 * len(rows)
    assert statistics.median(float(r["error_m"]) for r in tracking) < 1.0
    assert max(float(r["error_m"]) for r in rows[len(rows) // 2:]) < 3.0  # converged, stays
    assert all(0.0 <= float(r["confidence"]) <= 1.0 and 0.0 <= float(r["off_map"]) <= 1.0 for r in rows)
    assert "tracking" in r.stdout  # the summary line


def test_the_csv_is_the_online_metrics_schema_and_scores(survey):
    """localize_bag writes exactly online_metrics.COLUMNS; score_replay.py (the one place the
    online numbers are computed) reads that file and finds the sunny revisit tracked."""
    out = survey / "schema.csv"
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--weights", WEIGHTS, "--bag", str(survey / "query.bag"),
            "--out", str(out), "--quiet")
    assert r.returncode == 0, r.stderr
    with open(out) as f:
        assert next(csv.reader(f)) == list(online_metrics.COLUMNS)
    summary = survey / "summary.json"
    figure = survey / "replay.png"
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "score_replay.py"), str(out),
                        "--json", str(summary), "--png", str(figure)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    s = json.load(open(summary))
    assert s["outputs"] > 1000 and s["fraction_localized"] >= 0.7 and s["error_p50_m"] < 1.0, r.stdout
    assert "error while tracking" in r.stdout
    with open(figure, "rb") as f:  # the demo's picture: a PNG, two panels' worth of pixels
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and int.from_bytes(head[16:20], "big") > 800, head


def test_calibrate_confidence_maps_raw_confidence_as_the_localizer_does(survey):
    """The knots calibrate_confidence.py scores held-out replays with act as in the filter:
    with hand-set knots (and no confidence model), its mapping of each output's raw confidence
    is the confidence the localizer published (to the CSV's 4 decimals; the steepest knot
    segment, slope 2, turns the raw column's rounding into at most 1.5e-4)."""
    cal = load_script(os.path.join(ROOT, "scripts", "calibrate_confidence.py"))
    knots = [(0.5, 0.3), (0.6, 0.5), (0.75, 0.8), (0.9, 0.95)]
    out = survey / "calibrated.csv"
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--weights", WEIGHTS, "--bag", str(survey / "query.bag"),
            "--out", str(out), "--quiet",
            "--set", "filter_confidence_calibration=" + " ".join("%g:%g" % k for k in knots),
            "--set", "filter_confidence_model=")
    assert r.returncode == 0, r.stderr
    cols = online_metrics.read_csv(out)
    raw = cols["raw_confidence"]
    assert raw.min() < 0.6 and raw.max() > 0.9, "the replay should cross every knot segment"
    assert np.abs(cal.apply(knots, raw) - cols["confidence"]).max() <= 1.5e-4
    assert np.array_equal(cols["base_confidence"], cols["confidence"])  # no model: the base is published


def test_fit_confidence_model_applies_a_model_as_the_localizer_does(survey):
    """fit_confidence_model.py scores a model with the localizer's formula: with a hand-set
    model, its value on each output's recorded features is the confidence published (where
    the base is in [0.05, 0.95], the CSV's rounding of base, match distance and held travel
    moves it by at most 3e-4), and the features are what they say: the match history starts
    at the prior (filter_null_distance: the first output comes before any travel), the held
    travel grows by at most a window's travel per output. The query drives 125 m: past the
    held cap (100 m), from where the confidence no longer rises with held travel."""
    fit = load_script(os.path.join(ROOT, "scripts", "fit_confidence_model.py"))
    model = [0.3, 0.5, -2.0, 1.5]
    out = survey / "modelled.csv"
    long_query = survey / "long_query.bag"
    r = simulate_query(long_query, 125)
    assert r.returncode == 0, r.stderr
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--weights", WEIGHTS, "--bag", str(long_query),
            "--out", str(out), "--quiet", "--set", "filter_confidence_model=" + " ".join("%g" % w for w in model))
    assert r.returncode == 0, r.stderr
    cols = online_metrics.read_csv(out)
    base, match, held = cols["base_confidence"], cols["match_distance_mean"], cols["held_m"]
    inner = (base >= 0.05) & (base <= 0.95)
    assert inner.sum() > 50
    assert np.abs(fit.apply(model, base, match, held) - cols["confidence"])[inner].max() <= 3e-4
    assert match[0] == pytest.approx(localizer_defaults()["filter_null_distance"], abs=1e-4)
    assert cols["descriptor_distance"][0] < match[0]
    assert held.max() > fit.HELD_CAP_M and np.all(np.diff(held)[np.diff(held) > 0] < 1.0)
    # The held cap is the localizer's: beyond it the confidence no longer rises with held.
    # (There the base sits at the knots' top, 0.995: its rounding moves the confidence by
    # ~5e-5, against ~2.6e-3 between capped and uncapped at 90 m.)
    far = held > fit.HELD_CAP_M
    capped = fit.apply(model, base[far], match[far], np.full(far.sum(), 1e3))
    assert far.sum() > 10 and np.abs(capped - cols["confidence"][far]).max() <= 3e-4


def test_a_map_from_other_weights_or_no_map_is_refused_and_writes_nothing(survey):
    out = survey / "refused.csv"
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--weights", OTHER_WEIGHTS,
            "--bag", str(survey / "query.bag"), "--out", str(out), "--quiet")
    assert r.returncode == 1
    assert "the map was built with" in r.stderr and "rebuild the map" in r.stderr, r.stderr
    r = run("localize_bag", "--weights", WEIGHTS, "--bag", str(survey / "query.bag"), "--out", str(out), "--quiet")
    assert r.returncode == 1 and "parameter map is empty" in r.stderr, r.stderr
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--bag", str(survey / "query.bag"), "--out", str(out),
            "--set", "window_spacing_m=0.1")
    assert r.returncode == 1 and "trained with window_spacing_m = 0.05" in r.stderr, r.stderr
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--bag", str(survey / "query.bag"), "--out", str(out),
            "--set", "filter_particles=3")
    assert r.returncode == 1 and "filter_particles = 3" in r.stderr, r.stderr
    assert not out.exists()


def test_two_builds_and_two_replays_give_identical_outputs(survey):
    """The map is rebuilt from the same bag, and each map replayed: every output column but
    the measured latency is identical (a world-7 rainy replay once gave an error p95 of
    204 m against one build and 11.8 m against another)."""
    r = run("build_map", "--bag", str(survey / "map.bag"), "--weights", WEIGHTS, "--out", str(survey / "again.h5"),
            "--utm-zone", "19N", "--quiet")
    assert r.returncode == 0, r.stderr
    outputs = []
    for m in ("map.h5", "again.h5", "again.h5"):
        out = survey / f"replay_{len(outputs)}.csv"
        r = run("localize_bag", "--map", str(survey / m), "--weights", WEIGHTS, "--bag", str(survey / "query.bag"),
                "--out", str(out), "--quiet")
        assert r.returncode == 0, r.stderr
        rows = list(csv.DictReader(open(out)))
        outputs.append([{k: v for k, v in row.items() if k != "latency_ms"} for row in rows])
    assert len(outputs[0]) > 1000
    assert outputs[0] == outputs[1] == outputs[2]


def node_and_bag_outputs(survey, name, sets):
    """The query replayed at its recorded rate (or EDENET_REPLAY_RATE's, as the replay
    rostests: the sanitizer build's node is slower than a bag plays) into the shipped launch
    file (the nodelet in its manager, on a private master) and read by localize_bag, both
    with `sets`: the rows of each, stamp as a number, the other columns as printed."""
    config = os.path.join(ROOT, "config", "localizer.yaml")
    node_csv, bag_csv = survey / f"{name}_node.csv", survey / f"{name}_bag.csv"
    nodelet_replay.localize(build_dir(), str(survey / "map.h5"), WEIGHTS, str(survey / "query.bag"),
                            str(node_csv), config, sets, rate=float(os.environ.get("EDENET_REPLAY_RATE", "1.0")))
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--bag", str(survey / "query.bag"), "--out", str(bag_csv),
            "--quiet", *[a for s in sets for a in ("--set", s)])
    assert r.returncode == 0, r.stderr
    # The stamp to the microsecond (the node's passes through ros::Time's nanoseconds and
    # may print one microsecond off) and the confidence to its last printed digit (the node's
    # passes through the message's float32, which may round to the other side of a printed
    # boundary): compared as numbers; every other column as printed.
    def rows(path):
        return [(float(row["stamp"]), float(row["confidence"])) + tuple(row[k] for k in PRINTED)
                for row in csv.DictReader(open(path))]
    return rows(node_csv), rows(bag_csv)


# The columns node_and_bag_outputs keeps as printed, after (stamp, confidence).
PRINTED = ("status", "easting", "northing", "stddev_m", "map_entry")
EASTING, NORTHING = 2 + PRINTED.index("easting"), 2 + PRINTED.index("northing")


def differing(node, bag):
    """The rows that are not the same output: stamps more than a microsecond apart,
    confidences more than one printed digit (1e-4) apart, any other column different."""
    return [(i, a, b) for i, (a, b) in enumerate(zip(node, bag))
            if abs(a[0] - b[0]) > 1.5e-6 or abs(a[1] - b[1]) > 1.01e-4 or a[2:] != b[2:]]


def test_the_running_nodelet_and_localize_bag_give_the_same_outputs(survey):
    """Both feed the localizer through the same input adapter (odometry -> distance, sweeps
    that wait for the odometry covering them, the array's mounting from /tf_static), so
    every output is the same, row for row."""
    node, bag = node_and_bag_outputs(survey, "plain", [])
    assert len(bag) > 1000 and len(node) == len(bag), (len(node), len(bag))
    differ = differing(node, bag)
    assert not differ, differ[0]


def test_the_gps_prior_works_offline(survey):
    """gps_prior: true makes localize_bag read the bag's fixes, as the node subscribes to
    them: every fix of the simulator's GPS is usable and the prior changes the estimates."""
    outputs = {}
    for prior in ("false", "true"):
        out = survey / f"prior_{prior}.csv"
        r = run("localize_bag", "--map", str(survey / "map.h5"), "--bag", str(survey / "query.bag"), "--out", str(out),
                "--set", f"gps_prior={prior}", "--quiet")
        assert r.returncode == 0, r.stderr
        assert ("GPS prior from" in r.stdout) == (prior == "true"), r.stdout
        outputs[prior] = [(row["easting"], row["northing"], row["confidence"]) for row in csv.DictReader(open(out))]
    used, read = (int(v) for v in re.search(r"GPS prior from (\d+) of (\d+) fixes", r.stdout).groups())
    assert read > 50 and used == read, r.stdout
    assert outputs["true"] != outputs["false"]


def test_map_entries_are_the_arrays_places(survey):
    """Each entry sits MAP_MOUNT_X ahead of the mapping vehicle's true pose at its stamp."""
    import h5py
    import math
    import numpy as np
    import rosbag
    rows = []
    with rosbag.Bag(str(survey / "map.bag")) as bag:
        for _, m, _ in bag.read_messages(topics=["/ground_truth/pose"]):
            q = m.pose.orientation
            rows.append((m.header.stamp.to_sec(), m.pose.position.x, m.pose.position.y, 2 * math.atan2(q.z, q.w)))
    t, x, y, yaw = (np.array(c) for c in zip(*rows))
    yaw = np.unwrap(yaw)
    with h5py.File(survey / "map.h5", "r") as f:
        frame = f.attrs["entry_frame"]
        stamp, easting, northing = f["stamp"][:], f["easting"][:], f["northing"][:]
    assert (frame.decode() if isinstance(frame, bytes) else frame) == "gpr_array"
    # Entries are stamped at resampled columns, between sweeps: the truth interpolated there.
    tx, ty, tyaw = (np.interp(stamp, t, v) for v in (x, y, yaw))
    along = (easting - tx) * np.cos(tyaw) + (northing - ty) * np.sin(tyaw)
    across = -(easting - tx) * np.sin(tyaw) + (northing - ty) * np.cos(tyaw)
    offsets = list(zip(along, across))
    assert len(offsets) > 100
    assert all(abs(a - MAP_MOUNT_X) < 1e-2 and abs(b) < 1e-2 for a, b in offsets), offsets[:3]


def along_track_errors(rows):
    """Signed error along the direction of travel (m), the truth's heading from its own track."""
    import math
    errors = []
    for a, b in zip(rows, rows[10:]):
        hx = float(b["truth_easting"]) - float(a["truth_easting"])
        hy = float(b["truth_northing"]) - float(a["truth_northing"])
        n = math.hypot(hx, hy)
        if n > 1e-6:
            errors.append(((float(a["easting"]) - float(a["truth_easting"])) * hx +
                           (float(a["northing"]) - float(a["truth_northing"])) * hy) / n)
    return errors


def test_without_the_mounting_the_outputs_are_the_arrays_places(survey):
    """The query bag without its /tf_static: localize_bag says the array is taken to be at
    base_link, and every estimate moves by the mounting, to where the array was; with it
    they are the vehicle's (the mapped-revisit test above)."""
    import rosbag
    stripped = survey / "query_no_tf.bag"
    with rosbag.Bag(str(survey / "query.bag")) as src, rosbag.Bag(str(stripped), "w") as dst:
        for topic, m, t in src.read_messages(raw=True):
            if topic != "/tf_static":
                dst.write(topic, m, t, raw=True)
    along = {}
    for name, bag in (("mounted", survey / "query.bag"), ("unmounted", stripped)):
        out = survey / f"{name}.csv"
        r = run("localize_bag", "--map", str(survey / "map.h5"), "--bag", str(bag), "--out", str(out), "--quiet")
        assert r.returncode == 0, r.stderr
        assert ("no tf from base_link to the array frame gpr_array" in r.stderr) == (name == "unmounted"), r.stderr
        along[name] = statistics.median(
            along_track_errors([row for row in csv.DictReader(open(out)) if row["status"] == "tracking"]))
    assert abs(along["unmounted"] - along["mounted"] - QUERY_MOUNT_X) < 0.1, along


def test_the_gps_prior_works_in_the_running_node(survey):
    """gps_prior: true in the running nodelet: it subscribes to the bag's fixes and the prior
    changes its outputs as it changes localize_bag's. Not row for row: a fix travels on its
    own connection, so the node weighs a sweep by whichever fix has arrived, offline by the
    newest one stamped before it: the positions agree to centimetres."""
    import statistics as st
    node, bag = node_and_bag_outputs(survey, "prior", ["gps_prior=true"])
    assert len(bag) > 1000 and abs(len(node) - len(bag)) <= 0.01 * len(bag), (len(node), len(bag))
    at = {round(b[0], 5): b for b in bag}
    pairs = [(a, at[round(a[0], 5)]) for a in node if round(a[0], 5) in at]
    assert len(pairs) >= 0.9 * len(bag), len(pairs)
    gap = [((float(a[EASTING]) - float(b[EASTING])) ** 2 + (float(a[NORTHING]) - float(b[NORTHING])) ** 2) ** 0.5
           for a, b in pairs]
    assert st.median(gap) < 0.05, st.median(gap)
    out = survey / "no_prior.csv"
    r = run("localize_bag", "--map", str(survey / "map.h5"), "--bag", str(survey / "query.bag"), "--out", str(out),
            "--quiet")
    assert r.returncode == 0, r.stderr
    plain = {round(float(row["stamp"]), 5): (row["easting"], row["northing"]) for row in csv.DictReader(open(out))}
    changed = sum(1 for a in node if round(a[0], 5) in plain and (a[EASTING], a[NORTHING]) != plain[round(a[0], 5)])
    assert changed > 0.5 * len(node), changed  # the prior reached the node's filter
