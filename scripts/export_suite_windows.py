#!/usr/bin/python3
"""Runs export_windows on every bag of a generated suite (scripts/generate_suite.py), so
training and evaluation get the C++ scan core's windows. A window file newer than its bag
is kept. Layout: <out>/<set>/world_<seed>/<run>.h5.

  scripts/export_suite_windows.py ~/.cache/edenet/suites/grounded_v1 --out ~/.cache/edenet/windows \
      [--build build] [--set window_spacing_m=0.05 ...] [--sets train]
"""
import argparse
import os
import subprocess
import sys

from edenet_localization.defaults import localizer_config, package_root


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("suite_dir", help="<cache>/<suite> folder written by generate_suite.py")
    p.add_argument("--out", required=True)
    p.add_argument("--build", default=os.path.join(package_root(), "build"))
    p.add_argument("--config", default=localizer_config())
    p.add_argument("--set", action="append", default=[], dest="sets_kv", help="key=value override")
    p.add_argument("--sets", default=None, help="comma-separated sets (train,test); default all")
    a = p.parse_args()
    tool = os.path.join(a.build, "devel", "lib", "edenet_localization", "export_windows")
    env = os.path.join(a.build, "devel", "env.sh")
    wanted = set(a.sets.split(",")) if a.sets else None
    done = 0
    for dirpath, _, files in sorted(os.walk(a.suite_dir)):
        rel = os.path.relpath(dirpath, a.suite_dir)
        if wanted and rel.split(os.sep)[0] not in wanted:
            continue
        for name in sorted(f for f in files if f.endswith(".bag")):
            bag = os.path.join(dirpath, name)
            out = os.path.join(a.out, rel, name[:-4] + ".h5")
            if os.path.exists(out) and os.path.getmtime(out) > os.path.getmtime(bag):
                continue
            os.makedirs(os.path.dirname(out), exist_ok=True)
            cmd = [env, tool, "--bag", bag, "--out", out, "--config", a.config, "--quiet"]
            for kv in a.sets_kv:
                cmd += ["--set", kv]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                sys.stderr.write(r.stderr)
                return 1
            print(r.stdout.strip().splitlines()[0], flush=True)
            done += 1
    print(f"{done} window files written under {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
