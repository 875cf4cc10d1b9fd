"""The online numbers: build_map makes the map file from the map bags, localize_bag (the
localizer core the nodelet runs, driven from a bag) writes one CSV row per output, and
edenet_localization.online_metrics scores it."""
import os

from .data import run_tool, tool, tool_files


def available(build):
    return os.access(tool(build, "localize_bag"), os.X_OK)


def _common(config, sets, overlays=()):
    args = ["--config", config]
    for path in overlays:
        args += ["--overlay", path]
    for kv in sets:
        args += ["--set", kv]
    return args + ["--quiet"]


def build_map(build, bags, weights, out, config, sets, utm_zone=None, overlays=(), both_directions=False):
    inputs = list(bags) + [weights] + [f for f in tool_files(build, "build_map") if os.path.exists(f)]
    if os.path.exists(out) and all(os.path.getmtime(out) > os.path.getmtime(p) for p in inputs):
        return out
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    args = sum((["--bag", b] for b in bags), []) + ["--weights", weights, "--out", out]
    if utm_zone:
        args += ["--utm-zone", utm_zone]
    if both_directions:
        args += ["--both-directions"]
    run_tool(build, "build_map", args + _common(config, sets, overlays))
    return out


def localize(build, map_file, weights, bag, out_csv, config, sets, overlays=()):
    os.makedirs(os.path.dirname(os.path.abspath(out_csv)), exist_ok=True)
    run_tool(build, "localize_bag", ["--map", map_file, "--weights", weights, "--bag", bag, "--out", out_csv]
             + _common(config, sets, overlays))
    return out_csv
