"""scripts/evaluate.py end to end on a tiny suite with known answers: a query that is the
map run itself with 1 % noise added is retrieved perfectly by NCC and EDENet (recall@1 = 1),
and a query from another world (its radar and odometry, labelled with the map run's poses)
is retrieved no better than chance."""
import json
import os
import subprocess
import sys

import numpy as np

from tools import devel_tool

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from edenet_localization.evaluation.perturb import POSE, SCAN, messages, perturb_scans, rewrite


def simulate(out, world, start=50):
    os.makedirs(os.path.dirname(out), exist_ok=True)
    subprocess.run([devel_tool("gpr_simulate"), "--quiet", "--world-seed", str(world), "--route-length", "1000",
                    "--run-seed", str(world * 1000 + 1), "--start", str(start), "--length", "200", "--out", out],
                   check=True)


def test_copy_with_noise_is_found_and_another_world_is_chance(tmp_path):
    world = tmp_path / "world_11"
    map_bag = str(world / "map_sunny.bag")
    simulate(map_bag, 11)
    other = str(tmp_path / "world_12" / "map_sunny.bag")
    simulate(other, 12, start=600)
    rng = np.random.default_rng(0)
    scale = float(np.std(messages(map_bag, SCAN)[0].data))
    noisy = str(world / "query_sunny.bag")
    rewrite(map_bag, noisy, SCAN, perturb_scans(rng, 0.01 * scale))
    # Another world's run (its radar and odometry) labelled with the map run's poses, in order.
    poses = messages(map_bag, POSE)
    foreign = str(world / "query_foreign.bag")
    rewrite(other, foreign, POSE, lambda i, msg: poses[i] if i < len(poses) else None)

    out = tmp_path / "out"
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "evaluate.py"), "--map", map_bag,
                        "--query", noisy, foreign, "--methods", "ncc,dec,edenet", "--out", str(out),
                        "--cache", str(tmp_path / "cache"), "--set", "window_spacing_m=0.05",
                        "--query-stride", "1.0", "--online", "off", "--threads", "1"],
                       capture_output=True, text=True, timeout=300, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    res = json.load(open(str(out / "results.json")))
    rows = {(x["method"], x["query"]): x for x in res["per_query_run"]}
    for method in ("ncc", "edenet"):
        assert rows[(method, "query_sunny")]["r@1_3m"] == 1.0, rows[(method, "query_sunny")]
    assert rows[("ncc", "query_sunny")]["r@1_1m"] == 1.0  # EDENet: neighbours 0.5-1.5 m off score alike
    for method in ("ncc", "dec", "edenet"):
        row = rows[(method, "query_foreign")]
        assert row["queries"] > 150
        # no better than chance, with room for the sampling noise of ~200 queries whose
        # neighbours overlap (a window is 5 m of road, queries are 1 m apart)
        assert row["r@1_3m"] <= row["chance_r@1_3m"] + 0.1, row
        assert row["r@10_3m"] <= row["chance_r@10_3m"] + 0.15, row
    for f in ("results.csv", "table.md", "recall_curves_3m.png", "trajectory_edenet.png"):
        assert os.path.getsize(str(out / f)) > 0
    assert "| NCC (raw, exhaustive) | 1.00/1.00/1.00 |" in open(str(out / "table.md")).read()


def test_online_numbers_from_the_real_nodelet_match_localize_bag(tmp_path):
    """--online nodelet replays the query into the shipped localizer.launch on a private
    roscore; scored by the same metrics, it must agree with localize_bag (the same core
    driven from the bag) on a query whose answer is known: the map run with 1 % noise."""
    world = tmp_path / "world_13"
    map_bag = str(world / "map_sunny.bag")
    simulate(map_bag, 13)
    rng = np.random.default_rng(1)
    noisy = str(world / "query_sunny.bag")
    rewrite(map_bag, noisy, SCAN, perturb_scans(rng, 0.01 * float(np.std(messages(map_bag, SCAN)[0].data))))
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    online = {}
    for mode in ("on", "nodelet"):
        out = tmp_path / mode
        r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "evaluate.py"), "--map", map_bag,
                            "--query", noisy, "--methods", "ncc", "--out", str(out), "--cache", str(tmp_path / "cache"),
                            "--set", "window_spacing_m=0.05", "--utm-zone", "19N", "--online", mode, "--threads", "1"],
                           capture_output=True, text=True, timeout=300, env=env)
        assert r.returncode == 0, r.stderr[-3000:]
        res = json.load(open(str(out / "results.json")))
        assert not res["online_errors"], res["online_errors"]
        online[mode] = res["online_per_query_run"][0]
    assert json.load(open(str(tmp_path / "nodelet" / "results.json")))["online"].startswith("nodelet")
    bag, node = online["on"], online["nodelet"]
    assert bag["outputs"] > 200
    assert node["outputs"] >= 0.95 * bag["outputs"], (node["outputs"], bag["outputs"])  # no sweep lost
    assert abs(node["fraction_localized"] - bag["fraction_localized"]) < 0.1, (node, bag)
    for run in (bag, node):
        assert run["fraction_localized"] > 0.5 and run["error_p50_m"] < 1.0, run
    assert node["latency_p50_ms"] > 0  # end to end, measured by the monitor


def test_a_reverse_query_searches_the_reversed_pass_and_only_it_does(tmp_path):
    """A map bag named with @reversed is its reversed pass (export_windows --reverse): the
    reverse-direction query searches it beside the forward pass; the other queries keep the
    forward map. NCC's known answer: the road driven back is found as well as the sunny
    revisit on the two-way map (measured 0.93 vs 0.94 R@1 within 3 m) and near chance on the
    one-way map (0.09, chance 0.03)."""
    world = tmp_path / "world_11"
    sim = [devel_tool("gpr_simulate"), "--quiet", "--world-seed", "11", "--route-length", "1000"]
    os.makedirs(world)
    subprocess.run(sim + ["--run-seed", "11001", "--start", "50", "--length", "200",
                          "--out", str(world / "map_sunny.bag")], check=True)
    for name, seed, extra in (("query_sunny", "11002", []), ("query_reverse", "11006", ["--reverse"])):
        subprocess.run(sim + ["--run-seed", seed, "--start", "60", "--length", "180", "--lane-offset", "0.3",
                              "--out", str(world / (name + ".bag"))] + extra, check=True)
    groups = tmp_path / "groups.yaml"
    groups.write_text(
        "- {name: two_way, map: [world_11/map_sunny.bag, world_11/map_sunny.bag@reversed],\n"
        "   queries: [{path: world_11/query_sunny.bag, condition: sunny/sunny},\n"
        "             {path: world_11/query_reverse.bag, condition: reverse}]}\n"
        "- {name: one_way, map: [world_11/map_sunny.bag], queries: [{path: world_11/query_reverse.bag, condition: reverse}]}\n")
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "evaluate.py"), "--groups", str(groups),
                        "--methods", "ncc", "--out", str(out), "--cache", str(tmp_path / "cache"),
                        "--set", "window_spacing_m=0.05", "--query-stride", "1.0", "--online", "off", "--threads", "1"],
                       capture_output=True, text=True, timeout=300, env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
    assert r.returncode == 0, r.stderr[-3000:]
    rows = {(x["world"], x["query"]): x for x in json.load(open(str(out / "results.json")))["per_query_run"]}
    forward = rows[("one_way", "query_reverse")]["map_windows"]
    assert rows[("two_way", "query_sunny")]["map_windows"] == forward
    assert abs(rows[("two_way", "query_reverse")]["map_windows"] - 2 * forward) <= 4
    assert rows[("two_way", "query_reverse")]["r@1_3m"] >= 0.8
    assert rows[("two_way", "query_reverse")]["r@1_3m"] >= rows[("two_way", "query_sunny")]["r@1_3m"] - 0.1
    one_way = rows[("one_way", "query_reverse")]
    assert one_way["r@1_3m"] <= one_way["chance_r@1_3m"] + 0.15
