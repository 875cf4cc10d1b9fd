"""Replay evaluation: single-window retrieval recall@N of several methods (EDENet and its
ablations, DEC, raw NCC) on the scan core's windows, plus the online localizer's numbers
(localize_bag) when that tool is built; results JSON + CSV, PNG plots, the Markdown table.

  scripts/evaluate.py --suite ~/.cache/edenet/suites/grounded_v1 --out docs/results/grounded_v1 \
      --set window_spacing_m=0.05 --utm-zone 19N [--methods ncc,dec,edenet] [--weights LABEL=W.edenet]
  scripts/evaluate.py --map MAP.bag [MAP2.bag] --query Q.bag [...] --out DIR      # own bags
  scripts/evaluate.py --map-file MAP.h5 --query Q.bag --out DIR   # a build_map file: its source bags
  scripts/evaluate.py --map L1.bag L2.bag L3.bag --query L1.bag L2.bag L3.bag --leave-own-run-out \
      --condition site --radii 0.5 1 --out DIR       # survey lines: each line against the others
  scripts/evaluate.py --groups GROUPS.yaml --out DIR  # several maps, each with its own queries

Bags are exported with export_windows (the same scan core and windows as build_map and
the localizer) into --cache; an export_windows .h5 may be given instead of a bag. A
retrieval is correct when the retrieved map window's true position is within R of the
query's (R = 3 m, the paper's radius, and 1 m). Decisions: docs/evaluation.md.
"""
import argparse
import hashlib
import os
import re
import sys
import time

import numpy as np

from edenet_localization import online_metrics
from edenet_localization.defaults import default_weights, localizer_config, package_root
from edenet_localization.edenet.training_data import WindowSet, run_name

from . import data, metrics, online, plots, report
from .methods import make, reranking, retrieve
from .methods.fused import SEGMENTS as FUSED_SEGMENTS, fusion
from .report import key as key_of
from ..atomic import atomic_path


def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    src = p.add_argument_group("inputs (a suite, or map + queries)")
    src.add_argument("--suite", help="a generate_suite.py folder (<cache>/<suite>) with manifest.yaml")
    src.add_argument("--subset", default="test", help="suite set to evaluate [test]")
    src.add_argument("--worlds", default="", help="comma-separated world seeds of the suite (default all)")
    src.add_argument("--map", nargs="+", default=[], help="map bag(s) or export_windows .h5")
    src.add_argument("--map-file", help="a build_map file: its source bags are the map")
    src.add_argument("--query", nargs="+", default=[], help="query bag(s) (with ground truth) or .h5")
    src.add_argument("--groups", help="yaml: a list of {name, map: [paths], queries: [{path, condition}]}, "
                                      "one map (and its own queries) each; relative paths from the yaml's folder")
    src.add_argument("--condition", default=None,
                     help="table column of every --query run (default: from each run's name); runs of one "
                          "column are pooled")
    src.add_argument("--leave-own-run-out", action="store_true",
                     help="a query run that is also a map run is searched against the map without its own "
                          "windows (survey grids: each line against the other lines)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--methods", default="ncc,dec,edenet", help="comma list: ncc, dec and EDENet labels")
    p.add_argument("--weights", action="append", default=[], metavar="LABEL=W.edenet",
                   help="an EDENet method (default edenet=the weights of config/localizer.yaml)")
    p.add_argument("--radii", type=float, nargs="+", default=[3.0, 1.0], help="m [3 1]")
    p.add_argument("--stride", type=float, default=0.5, help="m between map windows [0.5]")
    p.add_argument("--query-stride", type=float, default=1.0, help="m between evaluated query windows [1]")
    p.add_argument("--top", type=int, default=25, help="recall@N curves up to this N")
    p.add_argument("--rerank-shortlist", type=int, default=10,
                   help="LABEL+dec / LABEL+ncc / LABEL+ncc_shift methods: how many of LABEL's best are ordered again [10]")
    p.add_argument("--cache", default=os.path.expanduser("~/.cache/edenet/eval_windows"), help="window exports")
    p.add_argument("--build", default=os.path.join(package_root(), "build"))
    p.add_argument("--config", default=localizer_config())
    p.add_argument("--overlay", action="append", default=[], metavar="YAML",
                   help="partial config over --config for export_windows / build_map / localize_bag "
                        "(config/localizer_cmu.yaml with the cmu weights, config/localizer_real.yaml for real grids)")
    p.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE",
                   help="config override for export_windows / build_map / localize_bag")
    p.add_argument("--online", choices=["auto", "on", "off", "nodelet"], default="auto",
                   help="online numbers from localize_bag (on; auto: when it is built) or from the real "
                        "nodelet fed by rosbag play on a private roscore (nodelet)")
    p.add_argument("--online-rate", type=float, default=1.0,
                   help="--online nodelet: rosbag play rate (1 = the recorded rate, what a vehicle sends)")
    p.add_argument("--online-method", default="edenet", help="EDENet label whose weights the localizer runs")
    p.add_argument("--depth-shift-methods", default=None, metavar="LABELS",
                   help="comma list of EDENet labels whose query windows are also searched at the config's "
                        "search_depth_shifts_ns, each map window at the closest of the variants, as the localizer "
                        "searches (default: --online-method, the weights the config is for; '' for none)")
    p.add_argument("--utm-zone", default=None, help="build_map --utm-zone (19N for the simulator)")
    p.add_argument("--confidence-threshold", type=float, default=online_metrics.CONFIDENT,
                   help="an output is confident at or above this (confident false fixes) [0.5]")
    p.add_argument("--calibration-m", type=float, default=online_metrics.CORRECT_M,
                   help="calibration: an output is correct within this (the localizer's confidence radius) [2]")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--reuse", action="store_true",
                   help="keep each method's retrievals in --cache and reuse them when nothing changed")
    p.add_argument("--title", default=None, help="name of the data in the table header")
    a = p.parse_args(argv)
    if not a.suite and not a.groups and not ((a.map or a.map_file) and a.query):
        p.error("give --suite, --groups, or --map/--map-file and --query")
    return a


class Progress:
    """One status line (rewritten on a terminal, a line every 5 s otherwise)."""

    def __init__(self):
        self.t0, self.tty, self.last = time.time(), sys.stderr.isatty(), 0.0

    def __call__(self, text, done=None, total=None, force=False):
        now = time.time()
        if not force and now - self.last < (0.2 if self.tty else 5.0) and done != total:
            return
        self.last = now
        bar = ""
        if total:
            n = int(30 * done / total)
            bar = f" [{'#' * n}{'.' * (30 - n)}] {done}/{total}"
        line = f"[{now - self.t0:6.0f} s] {text}{bar}"
        sys.stderr.write(("\r" + line + "\033[K") if self.tty else line + "\n")
        if self.tty and (done is None or done == total):
            sys.stderr.write("\n")
        sys.stderr.flush()


def groups_of(a):
    """[(world, [map path], [(query path, condition)])] and the suite manifest (or None)."""
    if a.suite:
        manifest, groups = data.suite_groups(a.suite, a.subset)
        if a.worlds:
            keep = {f"world_{w}" for w in a.worlds.split(",")}
            groups = [g for g in groups if g[0] in keep]
        return groups, manifest
    if a.groups:
        return data.groups_file(a.groups), None
    maps = data.map_sources(a.map_file) if a.map_file else a.map
    queries = [(q, a.condition or data.condition_of({"run": os.path.basename(q).rsplit(".", 1)[0]}))
               for q in a.query]
    return [("own", maps, queries)], None


def method_specs(a):
    weights = dict(kv.split("=", 1) for kv in a.weights)
    weights.setdefault("edenet", default_weights())
    specs = []
    for name in [m for m in a.methods.split(",") if m]:
        first, second = reranking(name) or (None, None)
        fused = fusion(name)
        if name in ("ncc", "ncc_abs", "dec"):
            specs.append((name, name, None))
        elif name in weights:
            specs.append((name, "edenet", weights[name]))
        elif first in weights:  # an EDENet label's shortlist re-ranked by `second`
            specs.append((name, "edenet+" + second, weights[first]))
        elif fused and fused[0] in weights:  # an EDENet label's descriptor fused with DEC's
            specs.append((name, f"edenet*dec{fused[1]:g}", weights[fused[0]]))
        else:
            raise SystemExit(f"method {name!r}: not ncc/dec and no --weights {name}=FILE")
    return specs


def depth_shift_labels(a, specs):
    """The method labels whose retrieval searches the depth shifts (a re-ranking LABEL+x
    when LABEL does)."""
    chosen = {m for m in (a.online_method if a.depth_shift_methods is None else a.depth_shift_methods).split(",") if m}
    return {label for label, kind, _ in specs
            if kind.startswith("edenet") and (label in chosen or (reranking(label) or fusion(label) or ("",))[0] in chosen)}


def searched_shifts(rows, label):
    """', searching depth shifts 0 -1 0.5 ns' when the label's retrievals searched more than
    the windows as recorded (for its row's name in the tables), else ''."""
    used = sorted({r["depth_shifts_ns"] for r in rows if r["method"] == label} - {"0"})
    return f", searching depth shifts {' / '.join(used)} ns" if used else ""


def query_windows(ws, run, a):
    """Window indices of one query run, every --query-stride metres."""
    idx = np.flatnonzero(ws.run == run)
    return idx[::max(1, int(round(a.query_stride / a.stride)))]


def run_files(maps, queries):
    """(unique export paths, map run indices, query run index per query): a query that is
    also a map run is one run of the WindowSet, loaded once."""
    files = list(dict.fromkeys(maps))
    for q in queries:
        if q not in files:
            files.append(q)
    return files, list(range(len(dict.fromkeys(maps)))), [files.index(q) for q in queries]


def window_digest(wf):
    """Content identity of an export (columns, segments, positions, attributes other than
    the bag's path): a re-export that changes nothing keeps it."""
    # The depth-shifted columns are derived from these (shiftDepth of the columns): a file
    # exported with them keeps the identity its plain export had.
    h = hashlib.sha256(repr(sorted((k, str(v)) for k, v in wf.attrs.items()
                                   if k not in ("source_bag", "depth_shifts_ns", "search_depth_shifts_ns"))).encode())
    for array in (wf.columns, wf.segment, wf.easting, wf.northing):
        h.update(np.ascontiguousarray(array).tobytes())
    return h.hexdigest()


def cache_key(a, label, weights, digests, shifts=()):
    """Identity of one method's retrievals for one query run: method, weights content,
    window contents (map files + the query file), strides, N, a re-ranking's shortlist and
    the depth shifts searched."""
    rerank = f" shortlist {a.rerank_shortlist}" if reranking(label) else ""
    rerank += f" depth shifts {' '.join(f'{x:g}' for x in shifts)}" if shifts else ""
    rerank += f" dec segments {FUSED_SEGMENTS}" if fusion(label) else ""  # retrievals of 50 segments are stale
    h = hashlib.sha256(f"{label} {a.stride} {a.query_stride} {a.top}{rerank} v2;{';'.join(digests)}".encode())
    if weights:
        h.update(open(weights, "rb").read())
    return h.hexdigest()


def retrieval_cache(a, key, value=None):
    """With --reuse: the cached (top, score) of `key`, or stores `value`."""
    if not a.reuse:
        return None
    path = os.path.join(a.cache, "retrievals", key + ".npz")
    if value is None:
        if not os.path.exists(path):
            return None
        with np.load(path) as f:
            return f["top"], f["score"]
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with atomic_path(path, suffix=".npz") as tmp:
        np.savez(tmp, top=value[0], score=value[1])
    return None


def evaluate_group(a, world, maps, queries, specs, progress, keep):
    """Rows (one per method x query run) of one map and its queries; keeps per-query data
    for the plots in `keep`."""
    shifted = depth_shift_labels(a, specs)
    # Every file with the shifted columns when any method searches them: a survey line is
    # a map run and a query run of one file (--leave-own-run-out).
    export = dict(cache=a.cache, build=a.build, config=a.config, sets=a.sets, overlays=a.overlay,
                  depth_shifts=bool(shifted))
    paths = [data.windows_of(p, **export) for p in maps]
    qpaths = []
    for i, (q, _) in enumerate(queries):
        progress(f"{world}: exporting windows", i, len(queries), force=True)
        qpaths.append(data.windows_of(q, **export))
    files, map_runs, q_runs = run_files(paths, qpaths)
    ws = WindowSet(files, a.stride)
    map_idx = np.flatnonzero(np.isin(ws.run, map_runs))
    for r, p in enumerate(files):
        if not (ws.run == r).any():
            raise ValueError(f"{p}: no full window with a position (window_resets "
                             f"{ws.files[r].attrs.get('window_resets')}; see export_windows' settings)")
    map_xy = ws.xy[map_idx]
    # Per query run: the map rows it may retrieve (all, or all but its own run's; reversed
    # passes only for the reverse-direction queries).
    reversed_runs = [r for r, p in enumerate(maps) if data.is_reversed(p)]
    allowed = {r: (ws.run[map_idx] != q_runs[r]) if a.leave_own_run_out else np.ones(len(map_idx), bool)
               for r in range(len(queries))}
    for r, (_, cond) in enumerate(queries):
        if cond != data.REVERSE:
            allowed[r] &= ~np.isin(ws.run[map_idx], reversed_runs)
    for r in allowed:
        if not allowed[r].any():
            raise ValueError(f"{qpaths[r]}: the map holds no other run to search (--leave-own-run-out)")
    rows = []
    chance = {}
    digests = [window_digest(wf) for wf in ws.files] if a.reuse else [""] * len(ws.files)
    map_digests = [digests[r] for r in map_runs]
    for r, (q, cond) in enumerate(queries):
        q_idx = query_windows(ws, q_runs[r], a)
        mxy = map_xy[allowed[r]]
        foot = metrics.route_reference(ws.xy[q_idx], mxy)
        chance[r] = {f"{pre}chance_r@{k}_{rad:g}m": metrics.chance_recall(ref, mxy, rad, k)
                     for pre, ref in (("", ws.xy[q_idx]), ("route_", foot)) for rad in a.radii for k in report.KS}
        chance[r]["reachable_3m"] = float((np.hypot(*(foot - ws.xy[q_idx]).T) <= 3.0).mean())
        chance[r]["lateral_offset_p50_m"] = float(np.median(np.hypot(*(foot - ws.xy[q_idx]).T)))
        chance[r]["_foot"] = foot
    for label, kind, weights in specs:
        method = make(kind, weights, a.threads, a.rerank_shortlist)
        if kind.startswith("edenet"):
            method.check_input(ws)
        t0 = time.time()
        fm = None
        for r, (q, cond) in enumerate(queries):
            q_idx = query_windows(ws, q_runs[r], a)
            name = run_name(ws.files[q_runs[r]])
            qf = ws.files[q_runs[r]]
            shifts = [0.0]
            if label in shifted:
                if qf.search_depth_shifts_ns is None:
                    raise ValueError(f"{qf.path}: exported without --depth-shifts, but {label} searches the "
                                     "depth shifts (export the bag again, or --depth-shift-methods '')")
                shifts = qf.search_depth_shifts_ns
            key = cache_key(a, label, weights, map_digests + [digests[q_runs[r]]] +
                            (["leave-own-run-out"] if a.leave_own_run_out else []), shifts if shifts != [0.0] else ())
            hit = retrieval_cache(a, key)
            if hit is not None:
                top, score = hit
                progress(f"{world} {label} {name}: retrievals from the cache {key[:12]}", force=True)
            else:
                if fm is None:
                    progress(f"{world} {label}: map features ({len(map_idx)} windows)", force=True)
                    fm = method.features(ws, map_idx)
                top, score = retrieve(method, ws, fm, q_idx, a.top, allowed=allowed[r], map_idx=map_idx,
                                      progress=lambda d, n=len(q_idx), t=f"{world} {label} {name}": progress(t, d, n),
                                      views=[ws if x == 0 else ws.at_shift(qf.depth_shifts_ns.index(x)) for x in shifts])
                retrieval_cache(a, key, (top, score))
            err = metrics.retrieval_errors(ws.xy[q_idx], map_xy, top)
            row = {"world": world, "query": name, "condition": cond, "method": label, "queries": int(len(q_idx)),
                   "map_windows": int(allowed[r].sum()),
                   "depth_shifts_ns": " ".join(f"{x:g}" for x in shifts)}
            row.update(metrics.recall_at(err, a.radii, report.KS))
            route_err = metrics.retrieval_errors(chance[r]["_foot"], map_xy, top)
            row.update({"route_" + key: v for key, v in metrics.recall_at(route_err, a.radii, report.KS).items()})
            row.update({key: v for key, v in chance[r].items() if not key.startswith("_")})
            if cond in report.ROUTE_CONDITIONS:
                err = route_err  # the plots of this condition use the footpoint too
            rows.append(row)
            k = keep.setdefault(label, {}).setdefault(cond, {"xy": [], "err": [], "score": [], "curves": {}, "n": 0})
            for rad in a.radii:
                c = metrics.recall_curve(err, rad, a.top) * len(q_idx)
                k["curves"][rad] = k["curves"].get(rad, 0) + c
            k["n"] += len(q_idx)
            k["err"].append(err[:, 0])
            k["score"].append(score[:, 0])
            k["xy"].append(ws.xy[q_idx])
            k.setdefault("map_xy", map_xy)
        rows_m = [x for x in rows if x["method"] == label]
        r1 = f"r@1_{a.radii[0]:g}m"
        progress(f"{world} {label}: done in {time.time() - t0:.0f} s; R@1 ({a.radii[0]:g} m) " +
                 ", ".join(f"{x['condition']} {x[key_of(x['condition'], r1)]:.2f}" for x in rows_m
                           if x["world"] == world), force=True)
    return rows


def localize_cached(a, map_file, weights, bag):
    """Path of localize_bag's CSV for one query bag (in the cache: one row per sweep is too
    big for the results folder); with --reuse an existing one is taken when the map file,
    weights, bag, config content, overrides and the build of localize_bag are unchanged."""
    h = hashlib.sha256()
    h.update(data.build_identity(a.build, "localize_bag").encode())
    for p in (map_file, weights, bag):
        st = os.stat(p)
        h.update(f"{os.path.abspath(p)} {st.st_size} {st.st_mtime_ns};".encode())
    for path in [a.config] + a.overlay:
        h.update(open(path, "rb").read())
    h.update(" ".join(a.sets).encode())
    if a.online == "nodelet":
        h.update(f" nodelet {a.online_rate:g}".encode())
    cached = os.path.join(a.cache, "online", h.hexdigest() + ".csv")
    if not (a.reuse and os.path.exists(cached)):
        os.makedirs(os.path.dirname(cached), exist_ok=True)
        with atomic_path(cached, suffix=".csv") as tmp:
            if a.online == "nodelet":
                from . import nodelet_replay  # needs ROS (rosbag, roslaunch): only here
                nodelet_replay.localize(a.build, map_file, weights, bag, tmp, a.config, a.sets, a.overlay,
                                        a.online_rate)
            else:
                online.localize(a.build, map_file, weights, bag, tmp, a.config, a.sets, a.overlay)
    return cached


def online_source(a):
    if a.online == "nodelet":
        return f"nodelet (localizer.launch, rosbag play at {a.online_rate:g}x)"
    return "localize_bag"


def run_online(a, groups, specs, progress):
    weights = dict((lbl, w) for lbl, kind, w in specs if kind == "edenet").get(a.online_method, default_weights())
    rows, series, errors = [], {}, []
    for world, maps, queries in groups:
        bags = [m for m in maps if m.endswith(".bag")]
        both = any(data.is_reversed(m) for m in maps)
        if len(bags) != len(maps) - sum(data.is_reversed(m) for m in maps) or \
                not all(q.endswith(".bag") for q, _ in queries):
            progress(f"{world}: online skipped (needs bags, not window files)", force=True)
            continue
        # The reverse-direction queries run on a map of both directions, the others on the
        # forward map (as in the retrieval columns).
        map_files = {}
        try:
            for two_way in ([False, True] if both else [False]):
                name = os.path.basename(weights) + (".both.map.h5" if two_way else ".map.h5")
                progress(f"{world}: build_map{' --both-directions' if two_way else ''}", force=True)
                map_files[two_way] = online.build_map(a.build, bags, weights, os.path.join(a.cache, "maps", world, name),
                                                      a.config, a.sets, a.utm_zone, a.overlay, both_directions=two_way)
        except RuntimeError as e:  # recorded; the offline results still get written
            errors.append(f"{world}: {e}")
            progress(f"{world}: online skipped: {str(e).splitlines()[0]}", force=True)
            continue
        for i, (q, cond) in enumerate(queries):
            map_file = map_files[cond == data.REVERSE]
            progress(f"{world}: {a.online if a.online == 'nodelet' else 'localize_bag'} {os.path.basename(q)}",
                     i, len(queries), force=True)
            try:
                out = localize_cached(a, map_file, weights, q)
            except RuntimeError as e:
                errors.append(f"{world} {os.path.basename(q)}: {e}")
                progress(f"{world}: online run failed: {str(e).splitlines()[0]}", force=True)
                continue
            cols = online_metrics.read_csv(out)
            m = online_metrics.summarize(cols, a.confidence_threshold, correct_m=a.calibration_m)
            rows.append({"world": world, "query": os.path.basename(q)[:-4], "condition": cond, **m, "csv": out})
            s = series.setdefault(cond, {"err": [], "conf": []})
            s["err"].append(cols["error_m"][cols["status"] == online_metrics.TRACKING])
            s["conf"].append(cols["confidence"])
            s.setdefault("all_err", []).append(cols["error_m"])
    return rows, series, errors


def pooled_online(rows):
    """Per condition over the worlds: online_metrics.pool of that condition's query runs."""
    return {c: online_metrics.pool([r for r in rows if r["condition"] == c])
            for c in dict.fromkeys(r["condition"] for r in rows)}


def make_plots(a, keep, online_series, pool_all=False):
    cat = np.concatenate
    main_radius = a.radii[0]
    for rad in a.radii:
        curves = {}
        for label, per in keep.items():
            for cond, k in per.items():
                curves.setdefault(cond, {})[label] = k["curves"][rad] / k["n"]
            if pool_all and len(per) > 1:  # the pooled panel: every query of the method
                curves.setdefault(report.POOLED, {})[label] = (sum(k["curves"][rad] for k in per.values()) /
                                                               sum(k["n"] for k in per.values()))
        plots.recall_curves(os.path.join(a.out, f"recall_curves_{rad:g}m.png"), curves, rad)
    for label, per in keep.items():
        panels = {c: (k["xy"][0], k["err"][0]) for c, k in per.items()}  # first world's runs
        map_xy = next(iter(per.values()))["map_xy"]
        # A label may hold '+' or '*' (re-ranked, fused): file names keep to [A-Za-z0-9._-].
        safe = re.sub(r"[^A-Za-z0-9._-]", "_", label)
        plots.trajectory(os.path.join(a.out, f"trajectory_{safe}.png"), map_xy, panels,
                         f"{report.LABELS.get(label, label)}: queries over the map (first world)")
    series = {f"{label} {c}": (cat(k["score"]), cat(k["err"])) for label, per in keep.items()
              for c, k in per.items() if label == a.online_method or len(keep) == 1}
    if series:
        plots.confidence_vs_error(os.path.join(a.out, "retrieval_score_vs_error.png"), series,
                                  xlabel="top-1 similarity (dot product of unit descriptors)",
                                  title=f"offline top-1: score vs. error (R = {main_radius:g} m)")
    if online_series:
        plots.error_cdf(os.path.join(a.out, "online_error_cdf.png"),
                        {c: cat(s["err"]) for c, s in online_series.items()})
        plots.confidence_vs_error(os.path.join(a.out, "online_confidence_vs_error.png"),
                                  {c: (cat(s["conf"]), cat(s["all_err"])) for c, s in online_series.items()},
                                  correct_m=a.calibration_m)


def main(argv=None):
    a = parse(argv)
    os.makedirs(a.out, exist_ok=True)
    progress = Progress()
    groups, manifest = groups_of(a)
    specs = method_specs(a)
    keep, rows = {}, []
    for world, maps, queries in groups:
        rows += evaluate_group(a, world, maps, queries, specs, progress, keep)
    pooled = report.pooled(rows, pool_all=manifest is None)
    use_online = a.online in ("on", "nodelet") or (a.online == "auto" and online.available(a.build))
    online_rows, online_series, online_errors = run_online(a, groups, specs, progress) if use_online else ([], {}, [])
    online_pooled = pooled_online(online_rows) if online_rows else {}
    make_plots(a, keep, online_series, pool_all=manifest is None)
    title = a.title or (f"{manifest['suite']} (version {manifest['version']}, {a.subset} worlds "
                        f"{', '.join(g[0] for g in groups)})" if manifest else "own bags")
    labels = {lbl: report.LABELS.get(lbl, lbl) + searched_shifts(rows, lbl) for lbl, _, _ in specs}
    tables = {f"{rad:g}m": report.table(pooled, rad, labels) for rad in a.radii}
    results = {
        "data": title, "suite": manifest and {k: manifest[k] for k in ("suite", "version", "sensor")},
        "command": " ".join([os.path.relpath(sys.argv[0], package_root()) if sys.argv[0] else "evaluate.py"]
                            + (argv if argv is not None else sys.argv[1:])),
        "map_stride_m": a.stride, "query_stride_m": a.query_stride, "radii_m": a.radii, "sets": a.sets,
        "leave_own_run_out": a.leave_own_run_out,
        "overlays": a.overlay,
        "methods": {lbl: {"kind": kind, "label": labels[lbl], "weights": w and os.path.relpath(w, package_root())}
                    for lbl, kind, w in specs},
        "per_query_run": rows, "pooled": pooled, "online_per_query_run": online_rows, "online_pooled": online_pooled,
        "online_errors": online_errors,
        "online": online_source(a) if use_online else "not run (localize_bag not built)" if a.online == "auto" else "off",
    }
    report.write_json(os.path.join(a.out, "results.json"), results)
    report.write_csv(os.path.join(a.out, "results.csv"), rows)
    report.write_csv(os.path.join(a.out, "online.csv"), [{k: v for k, v in r.items() if k != "calibration"}
                                                         for r in online_rows])
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write(f"Data: {title}; single-window retrieval, exhaustive search, cells recall@1/5/10.\n\n")
        for rad, t in tables.items():
            f.write(f"R = {rad}:\n\n{t}\n\n")
        if online_pooled:
            f.write(f"Online filter ({online_source(a)}, {a.online_method} weights; confident = confidence >= "
                    f"{a.confidence_threshold:g}; calibration: correct = within {a.calibration_m:g} m; "
                    "worst world for percentiles):\n\n"
                    f"{report.online_table(online_pooled)}\n\n")
    print(open(os.path.join(a.out, "table.md")).read())
    return 0

