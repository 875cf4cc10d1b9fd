#!/usr/bin/python3
"""Generates a benchmark suite (config/suites/*.yaml) into a cache folder, or checks suites.

  scripts/generate_suite.py config/suites/grounded_v1.yaml --cache ~/.cache/edenet/suites
  scripts/generate_suite.py --check config/suites/*.yaml

Layout: <cache>/<suite>/<set>/world_<seed>/<run>.bag with <run>.bag.args beside it (the
exact gpr_simulate command line; a bag whose .args match is not generated again) and
<cache>/<suite>/manifest.yaml listing every bag with its role, condition and md5.
gpr_simulate writes each bag atomically, so an interrupted generation leaves no half bag.
The run seed of a run is world_seed * 1000 + run_seed (no two runs share their noise).
"""
import argparse
import hashlib
import os
import subprocess
import sys

import yaml
from edenet_localization.atomic import atomic_open

SUITE_KEYS = {"suite", "version", "sensor", "route_length_m", "test_worlds", "train_worlds", "runs"}
RUN_KEYS = {"name", "role", "condition", "lane_offset_m", "speed_mps", "gps", "run_seed", "start_m", "length_m"}
OPTIONAL_RUN_KEYS = {"reverse"}  # true: the stretch driven the other way (gpr_simulate --reverse)


def load(path):
    with open(path) as f:
        suite = yaml.safe_load(f)
    errors = []
    unknown = set(suite) - SUITE_KEYS
    missing = SUITE_KEYS - set(suite)
    if unknown:
        errors.append("unknown keys %s" % sorted(unknown))
    if missing:
        errors.append("missing keys %s" % sorted(missing))
    for run in suite.get("runs", []):
        bad = (set(run) - OPTIONAL_RUN_KEYS) ^ RUN_KEYS
        if bad:
            errors.append("run %s: keys %s unknown or missing" % (run.get("name"), sorted(bad)))
    return suite, errors


def check(paths):
    """Every rule a suite must satisfy; returns a list of error strings."""
    errors, test_seeds, train_seeds = [], {}, {}
    for path in paths:
        suite, errs = load(path)
        errors += ["%s: %s" % (path, e) for e in errs]
        if errs:
            continue
        name = suite["suite"]
        if os.path.basename(path) != name + ".yaml":
            errors.append("%s: file name must be %s.yaml" % (path, name))
        if suite["sensor"] not in ("grounded", "cmu"):
            errors.append("%s: sensor %r: allowed grounded | cmu" % (path, suite["sensor"]))
        tw, rw = set(suite["test_worlds"]), set(suite["train_worlds"])
        if tw & rw:
            errors.append("%s: worlds %s are both test and train" % (path, sorted(tw & rw)))
        for s in tw:
            test_seeds.setdefault(s, []).append(name)
        for s in rw:
            train_seeds.setdefault(s, []).append(name)
        runs = suite["runs"]
        if [r["role"] for r in runs].count("map") != 1:
            errors.append("%s: exactly one run must have role map" % path)
        if len({r["name"] for r in runs}) != len(runs):
            errors.append("%s: run names must be unique" % path)
        for r in runs:
            if r["role"] not in ("map", "query"):
                errors.append("%s: run %s: role %r: allowed map | query" % (path, r["name"], r["role"]))
            if r["condition"] not in ("sunny", "rainy", "snowy"):
                errors.append("%s: run %s: condition %r" % (path, r["name"], r["condition"]))
            if r.get("reverse") and r["role"] != "query":
                errors.append("%s: run %s: only a query run may be reverse" % (path, r["name"]))
            if r["gps"] not in ("rtk", "consumer"):
                errors.append("%s: run %s: gps %r" % (path, r["name"], r["gps"]))
            if r["start_m"] + r["length_m"] > suite["route_length_m"] - 20:
                errors.append("%s: run %s ends beyond the route" % (path, r["name"]))
        if not name.startswith("demo"):
            # A benchmark suite: >= 2 km runs, every weather, a multi-lane revisit.
            for r in runs:
                if r["length_m"] < 2000:
                    errors.append("%s: run %s is shorter than 2 km" % (path, r["name"]))
            queries = [r for r in runs if r["role"] == "query"]
            for c in ("sunny", "rainy", "snowy"):
                if not any(r["condition"] == c for r in queries):
                    errors.append("%s: no %s query run" % (path, c))
            if not any(abs(r["lane_offset_m"]) >= 1.5 for r in queries):
                errors.append("%s: no multi-lane query run (|lane_offset_m| >= 1.5)" % path)
    for s, names in test_seeds.items():
        if s in train_seeds:
            errors.append("world %d is a test world in %s and a train world in %s" % (s, names, train_seeds[s]))
    return errors


def command(exe, suite, world, run):
    return [exe, "--quiet", "--sensor", suite["sensor"], "--world-seed", str(world),
            "--route-length", str(suite["route_length_m"]), "--run-seed", str(world * 1000 + run["run_seed"]),
            "--condition", run["condition"], "--gps", run["gps"], "--lane-offset", str(run["lane_offset_m"]),
            "--speed", str(run["speed_mps"]), "--start", str(run["start_m"]), "--length", str(run["length_m"])] + \
        (["--reverse"] if run.get("reverse") else [])


def md5(path):
    h = hashlib.md5()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 22), b""):
            h.update(block)
    return h.hexdigest()


def generate(path, cache, exe, sets, only_worlds):
    suite, errs = load(path)
    errs += check([path])
    if errs:
        sys.exit("\n".join(errs))
    root = os.path.join(os.path.expanduser(cache), suite["suite"])
    manifest = {"suite": suite["suite"], "version": suite["version"], "sensor": suite["sensor"], "bags": []}
    jobs = [(s, w, r) for s in sets for w in suite[s + "_worlds"] for r in suite["runs"]
            if not only_worlds or w in only_worlds]
    for i, (s, world, run) in enumerate(jobs):
        folder = os.path.join(root, s, "world_%d" % world)
        os.makedirs(folder, exist_ok=True)
        bag = os.path.join(folder, run["name"] + ".bag")
        cmd = command(exe, suite, world, run)
        args_text = " ".join(cmd[1:]) + "\n"
        args_path = bag + ".args"
        fresh = os.path.exists(bag) and os.path.exists(args_path) and open(args_path).read() == args_text
        print("[%d/%d] %s world %d %s %s" % (i + 1, len(jobs), s, world, run["name"], "(cached)" if fresh else ""),
              flush=True)
        if not fresh:
            subprocess.check_call(cmd + ["--out", bag])
            with atomic_open(args_path) as f:
                f.write(args_text)
        manifest["bags"].append({"set": s, "world_seed": world, "run": run["name"], "role": run["role"],
                                 "condition": run["condition"], "lane_offset_m": run["lane_offset_m"],
                                 "reverse": bool(run.get("reverse", False)),
                                 "path": os.path.relpath(bag, root), "bytes": os.path.getsize(bag), "md5": md5(bag)})
    with atomic_open(os.path.join(root, "manifest.yaml")) as f:
        yaml.safe_dump(manifest, f, sort_keys=False)
    print("wrote", os.path.join(root, "manifest.yaml"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suites", nargs="+", help="suite yaml files")
    ap.add_argument("--check", action="store_true", help="only validate the suites (exit 1 on a fault)")
    ap.add_argument("--cache", default="~/.cache/edenet/suites", help="cache folder [~/.cache/edenet/suites]")
    ap.add_argument("--build", default="build", help="build folder with devel/lib/edenet_localization [build]")
    ap.add_argument("--sets", default="test,train", help="test,train | test | train [test,train]")
    ap.add_argument("--worlds", default="", help="comma-separated world seeds to restrict to")
    args = ap.parse_args()
    if args.check:
        errors = check(args.suites)
        for e in errors:
            print(e, file=sys.stderr)
        print("%d suite(s): %s" % (len(args.suites), "FAULTS" if errors else "ok"))
        sys.exit(1 if errors else 0)
    exe = os.path.join(args.build, "devel", "lib", "edenet_localization", "gpr_simulate")
    if not os.path.exists(exe):
        sys.exit("gpr_simulate not found at %s (build first, or pass --build)" % exe)
    only = {int(w) for w in args.worlds.split(",") if w}
    for path in args.suites:
        generate(path, args.cache, os.path.abspath(exe), [s for s in args.sets.split(",") if s], only)


if __name__ == "__main__":
    main()
