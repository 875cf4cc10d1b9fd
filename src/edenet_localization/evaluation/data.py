"""Inputs of the harness: bags go through the C++ export_windows (the scan core the map
builder and the localizer run, so every method sees the same windows); an export_windows
file (.h5) is taken as it is. Suites (scripts/generate_suite.py) are read from their
manifest."""
import glob
import hashlib
import os
import subprocess

import h5py
import yaml

TOOLS = os.path.join("devel", "lib", "edenet_localization")

# Table columns, the paper's layout: map run sunny at the lane centre.
CONDITIONS = ("sunny/sunny", "sunny/rainy", "sunny/snowy", "multi-lane", "reverse")
# The column of a query driven against the map run's direction. Its map holds every map
# run twice, as recorded and reversed (build_map --both-directions); a map path with this
# suffix names a bag's reversed pass (export_windows --reverse), which only these queries
# search, so the other columns keep the forward map they were measured on.
REVERSE = "reverse"
REVERSED_SUFFIX = "@reversed"


def tool(build, name):
    return os.path.join(build, TOOLS, name)


def tool_files(build, name):
    """The files a tool's output depends on: the tool and the package's libraries (a
    result cached from an older build must not stand for this one's)."""
    libs = sorted(glob.glob(os.path.join(build, "devel", "lib", "libedenet*.so*")))
    return [tool(build, name)] + libs


def build_identity(build, *names):
    """Text that changes whenever one of the named tools or the package's libraries is
    rebuilt (their paths, sizes and modification times), for the caches' keys."""
    files = dict.fromkeys(f for n in names for f in tool_files(build, n))
    return ";".join(f"{f} {os.stat(f).st_size} {os.stat(f).st_mtime_ns}" for f in files if os.path.exists(f))


def run_tool(build, name, args):
    """Runs a package tool through the devel space's env.sh; raises with its stderr."""
    cmd = [os.path.join(build, "devel", "env.sh"), tool(build, name)] + args
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{name} failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr.strip()}")
    return r.stdout


def export_bag(bag, cache, build, config, sets, overlays=(), reverse=False, depth_shifts=False):
    """The window file of `bag` in `cache` (<cache>/<world folder>/<run>.h5, or
    <run>.reversed.h5 for its reversed pass), exported again when the bag or the settings
    (config, overlays, --set values, `depth_shifts`: export_windows --depth-shifts) are
    newer."""
    bag = os.path.abspath(bag)
    out = os.path.join(cache, os.path.basename(os.path.dirname(bag)),
                       os.path.basename(bag)[:-4] + (".reversed.h5" if reverse else ".h5"))
    stamp = out + ".settings"
    settings = f"config={os.path.abspath(config)} mtime={os.path.getmtime(config)} set={' '.join(sets)}"
    for o in overlays:
        settings += f" overlay={os.path.abspath(o)} sha256={hashlib.sha256(open(o, 'rb').read()).hexdigest()}"
    settings += " depth-shifts\n" if depth_shifts else "\n"
    fresh = (os.path.exists(out) and os.path.getmtime(out) > os.path.getmtime(bag)
             and os.path.exists(stamp) and open(stamp).read() == settings)
    if not fresh:
        os.makedirs(os.path.dirname(out), exist_ok=True)
        args = ["--bag", bag, "--out", out, "--config", config, "--quiet"] + (["--reverse"] if reverse else []) + \
            (["--depth-shifts"] if depth_shifts else [])
        for o in overlays:
            args += ["--overlay", o]
        for kv in sets:
            args += ["--set", kv]
        run_tool(build, "export_windows", args)
        with open(stamp, "w") as f:
            f.write(settings)
    return out


def is_reversed(path):
    return path.endswith(REVERSED_SUFFIX)


def windows_of(path, cache, build, config, sets, overlays=(), depth_shifts=False):
    if is_reversed(path):
        return export_bag(path[:-len(REVERSED_SUFFIX)], cache, build, config, sets, overlays, True, depth_shifts)
    return path if path.endswith(".h5") else export_bag(path, cache, build, config, sets, overlays,
                                                        depth_shifts=depth_shifts)


def map_sources(map_file):
    """The bags a build_map file came from (its `sources` attribute: 'sha256 path' lines)."""
    with h5py.File(map_file, "r") as f:
        text = f.attrs["sources"]
    text = text.decode() if isinstance(text, bytes) else text
    return [line.split(" ", 1)[1] for line in text.splitlines() if " " in line]


def condition_of(run):
    """Table column of a query run (a manifest entry or a bare name)."""
    name = run.get("run", "")
    if run.get("reverse") or "reverse" in name:
        return REVERSE
    if abs(float(run.get("lane_offset_m", 0.0))) >= 1.5 or "multilane" in name:
        return "multi-lane"
    cond = run.get("condition") or next((c for c in ("sunny", "rainy", "snowy") if c in name), None)
    return f"sunny/{cond}" if cond else name


def groups_file(path):
    """[(name, [map paths], [(query path, condition), ...]), ...] from a groups yaml: a
    list of {name, map: [paths], queries: [{path, condition}]} (paths relative to the
    yaml's folder unless absolute)."""
    with open(path) as f:
        spec = yaml.safe_load(f)
    base = os.path.dirname(os.path.abspath(path))
    def full(p):
        return p if os.path.isabs(p) else os.path.join(base, p)
    groups = []
    for g in spec:
        unknown = set(g) - {"name", "map", "queries"}
        if unknown or not g.get("map") or not g.get("queries"):
            raise ValueError(f"{path}: group {g.get('name')!r} needs name, map, queries (unknown keys "
                             f"{sorted(unknown)})")
        groups.append((str(g["name"]), [full(p) for p in g["map"]],
                       [(full(q["path"]), str(q.get("condition", g["name"]))) for q in g["queries"]]))
    return groups


def suite_groups(suite_dir, subset="test"):
    """[(world, map bag, [(query bag, condition), ...]), ...] of a generated suite."""
    with open(os.path.join(suite_dir, "manifest.yaml")) as f:
        manifest = yaml.safe_load(f)
    worlds = {}
    for b in manifest["bags"]:
        if b["set"] == subset:
            worlds.setdefault(b["world_seed"], []).append(b)
    groups = []
    for w, bags in sorted(worlds.items()):
        maps = [os.path.join(suite_dir, b["path"]) for b in bags if b["role"] == "map"]
        queries = [(os.path.join(suite_dir, b["path"]), condition_of(b)) for b in bags if b["role"] == "query"]
        if any(c == REVERSE for _, c in queries):
            maps += [m + REVERSED_SUFFIX for m in maps]
        groups.append((f"world_{w}", maps, queries))
    return manifest, groups
