"""The real-grid benchmark (config/suites/real/real_grids_v1.yaml; make eval-real): imports each
site's lines with the suite's one import command per site, runs evaluate.py on the
adjacent-line revisit protocol for every method row, the plain reference NCC
(shared/tools/reference_ncc.py) beside it, and writes results.json + table.md.

  scripts/real_grids.py config/suites/real/real_grids_v1.yaml --out docs/results/real_grids_v1
  scripts/real_grids.py SUITE --subset train --out /tmp/train_scan \\
      --methods ncc --set crop_end_ns=100      # choosing settings: train lines only

--subset train runs the same protocol on the train lines (the only lines settings may be
chosen on); --set/--overlay add to every non-shipped row's export settings.
"""
import argparse
import hashlib
import json
import os
import re
import subprocess
import sys
import time

import yaml

from edenet_localization.defaults import localizer_config, package_root

from . import data, harness, real_online, report
from ..edenet.weights_io import redeclare_input
from ..atomic import atomic_open

ROOT = package_root()
REFERENCE = os.path.join(ROOT, "..", "shared", "tools", "reference_ncc.py")


def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("suite", help="config/suites/real/real_grids_v1.yaml")
    p.add_argument("--out", required=True)
    p.add_argument("--subset", choices=["test", "train"], default="test")
    p.add_argument("--sites", default="", help="comma list (default all)")
    p.add_argument("--methods", default="", help="comma list of row labels (default all)")
    p.add_argument("--cache", default=os.path.expanduser("~/.cache/edenet/real_grids"))
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE",
                   help="added to the export settings of every row with config real")
    p.add_argument("--overlay", action="append", default=[], help="added after the suite's real overlay")
    p.add_argument("--depth-shifts", action="store_true",
                   help="every EDENet row also searches the config's search_depth_shifts_ns as the localizer "
                        "does (choose them on the train lines: --subset train --set search_depth_shifts_ns=...)")
    p.add_argument("--no-reference", action="store_true", help="skip the plain reference NCC")
    p.add_argument("--no-online", action="store_true", help="skip the localizer on the lines (rows with online: true)")
    p.add_argument("--threads", type=int, default=1)
    return p.parse_args(argv)


def lines_of(site, subset):
    lo, hi = site[subset]
    return list(range(lo, hi + 1))


def hd_date(path):
    """Line 3 of a pulseEKKO .HD: the survey date (CR CR LF line ends are common)."""
    with open(re.sub(r"\.DT1$", ".HD", path, flags=re.I), "rb") as f:
        text = f.read().decode("latin-1").replace("\r", "\n")
    rows = [r.strip() for r in text.split("\n") if r.strip()]
    return rows[2] if len(rows) > 2 else ""


def import_lines(name, site, lines, data_dir, cache, build):
    """{line: bag} with the site's import command; the positions file per line holds
    x = trace index x step_m, y = line x spacing (one E N Z row per trace). A bag newer
    than its input and command is kept."""
    folder = os.path.join(cache, "bags", name)
    os.makedirs(folder, exist_ok=True)
    bags = {}
    for k in lines:
        src = os.path.join(data_dir, site["file"].format(line=k))
        out = os.path.join(folder, f"line{k:03d}.bag")
        cmd = site["import"]
        stamp = out + ".cmd"
        key = cmd + repr(sorted((kk, v) for kk, v in site.items() if kk in ("topo", "reversed_lines", "step_m",
                                                                        "line_spacing_m")))
        if os.path.exists(out) and os.path.exists(stamp) and open(stamp).read() == key and \
                os.path.getmtime(out) > os.path.getmtime(src):
            bags[k] = out
            continue
        if site.get("reversed_lines") == ("odd" if k % 2 else "even"):
            src = reversed_copy(src, os.path.join(folder, "reversed"))
        positions = os.path.join(folder, f"line{k:03d}_positions.txt")
        with open(positions, "w") as f:
            for x, y in line_positions(site, k, src, data_dir):
                f.write(f"{x:.6f} {y:.6f} 0\n")
        argv = cmd.format(out=out, input=src, positions=positions).split()
        data.run_tool(build, argv[0], argv[1:])
        with open(stamp, "w") as f:
            f.write(key)
        bags[k] = out
    return bags


def line_positions(site, k, src, data_dir):
    """(x, y) per trace of line k. Default: x = trace index x step_m from 0, y = line x
    line_spacing_m. With `topo` (a file of `N,E,Z` rows per trace): x = E, y = N."""
    n = trace_count(src)
    topo = site.get("topo")
    if not topo:
        y = site["line_spacing_m"] * (k - site.get("first_line", 0))
        return [(i * site["step_m"], y) for i in range(n)]
    import numpy as np
    rows = np.loadtxt(os.path.join(data_dir, topo.format(line=k)), delimiter=",", skiprows=1, ndmin=2)
    if len(rows) != n:
        raise ValueError(f"{topo.format(line=k)}: {len(rows)} rows for {n} traces")
    return [(float(e), float(nn)) for nn, e in rows[:, :2]]


def reversed_copy(path, folder):
    """A copy of a DT1 (+ its .HD) with the trace records in reverse order: a line walked
    the other way, fed as if walked like its neighbours (the import's --trace-rate gives
    the stamps, so the trace headers' clock is not used)."""
    import shutil
    os.makedirs(folder, exist_ok=True)
    out = os.path.join(folder, os.path.basename(path))
    if not (os.path.exists(out) and os.path.getmtime(out) > os.path.getmtime(path)):
        n = trace_count(path)
        raw = open(path, "rb").read()
        rec = len(raw) // n
        with atomic_open(out, "wb") as f:
            f.write(b"".join(raw[i * rec:(i + 1) * rec] for i in reversed(range(n))))
        hd = re.sub(r"\.DT1$", ".HD", path, flags=re.I)
        shutil.copyfile(hd, os.path.join(folder, os.path.basename(hd)))
    return out


def trace_count(path):
    """Traces of a line file: an ImpulseRadar .iprh says them (LAST TRACE); a DT1 is file
    size / (128 + 2 samples), samples from the first trace header."""
    import numpy as np
    if path.endswith(".iprh"):
        with open(path, errors="replace") as f:
            for line in f:
                if line.startswith("LAST TRACE:"):
                    return int(line.split(":", 1)[1])
        raise ValueError(f"{path}: no LAST TRACE in the header")
    with open(path, "rb") as f:
        head = np.frombuffer(f.read(128), np.float32)
    return os.path.getsize(path) // (128 + 2 * int(head[2]))


def groups(name, site, bags, subset, data_dir):
    """evaluate.py groups: every line against the others; the cross-day column."""
    out = [{"name": name, "map": [bags[k] for k in sorted(bags)],
            "queries": [{"path": bags[k], "condition": name} for k in sorted(bags)]}]
    if site.get("cross_day"):
        day = {k: hd_date(os.path.join(data_dir, site["file"].format(line=k))) for k in bags}
        for k in sorted(bags):
            if not any(j in day and day[j] != day[k] for j in (k - 1, k + 1)):
                continue
            others = [bags[j] for j in sorted(bags) if day[j] != day[k]]
            out.append({"name": f"{name} line {k} ({day[k]}) cross-day", "map": others,
                        "queries": [{"path": bags[k], "condition": f"{name} cross-day"}]})
    return out


def reference(name, site, lines, radius, cache):
    """The plain reference NCC on the same lines (its own windows: the site's default);
    kept in `cache` while reference_ncc.py is unchanged."""
    if not os.path.exists(REFERENCE):
        return None
    import hashlib
    key = hashlib.sha256(open(REFERENCE, "rb").read() + f"{name} {lines[0]} {lines[-1]} {radius}".encode())
    path = os.path.join(cache, "reference", key.hexdigest()[:16] + ".json")
    if os.path.exists(path):
        return json.load(open(path))
    out = _reference(name, lines, radius)
    if "r@1" in out:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        report.write_json(path, out)
    return out


def _reference(name, lines, radius):
    r = subprocess.run([sys.executable, REFERENCE, name, "--lines", str(lines[0]), str(lines[-1]),
                        "--radius", str(radius)], capture_output=True, text=True)
    m = re.search(r"recall@1/5/10 = ([\d.]+)/([\d.]+)/([\d.]+)", r.stdout)
    return {"r@1": float(m.group(1)), "r@5": float(m.group(2)), "r@10": float(m.group(3)),
            "output": r.stdout.strip()} if m else {"error": (r.stderr or r.stdout)[-500:]}


def runs_on(row, site):
    """A row with one weights file per site (leave-one-site-out) runs only on those sites."""
    return not isinstance(row.get("weights"), dict) or site in row["weights"]


def row_weights(row, site):
    """The weights file of a row on a site: its `weights`, or that site's entry when the row
    names one file per site; None for a method without weights."""
    weights = row.get("weights")
    return weights.get(site) if isinstance(weights, dict) else weights


def declared_copy(snap, declared):
    """`snap` declared for another input (`declared`: key=value texts; the row's
    `weights_input` for this site, scripts/weights_for_input.py's change): a copy beside it,
    named by the source and the change, so a cached export or map of the source is never
    taken for it."""
    changes = dict(kv.split("=", 1) for kv in declared)
    tag = hashlib.sha256(json.dumps(changes, sort_keys=True).encode()).hexdigest()[:12]
    out = f"{snap[:-len('.edenet')]}_input_{tag}.edenet"
    if not os.path.exists(out):
        redeclare_input(snap, out, changes)
    return out


def main(argv=None):
    a = parse(argv)
    with open(a.suite) as f:
        suite = yaml.safe_load(f)
    data_dir = os.path.join(ROOT, suite["data"])
    if not os.path.isdir(data_dir):
        raise SystemExit(f"{data_dir}: the real recordings are not here (see the suite's `data`)")
    os.makedirs(a.out, exist_ok=True)
    radii = [float(r) for r in suite["radii"]]
    sites = [s for s in suite["sites"] if not a.sites or s in a.sites.split(",")]
    rows = [m for m in suite["methods"] if not a.methods or m["label"] in a.methods.split(",")]
    results = {"suite": f"{suite['suite']} v{suite['version']}", "subset": a.subset, "radii_m": radii,
               "online_correct_m": suite["online_correct_m"], "online_false_fix_m": suite["online_false_fix_m"],
               "command": " ".join(["scripts/real_grids.py"] + (argv or sys.argv[1:])),
               "sites": {}, "skipped": []}
    t0 = time.time()
    for name in sites:
        site = suite["sites"][name]
        lines = lines_of(site, a.subset)
        entry = {"title": site["title"], "lines": [lines[0], lines[-1]], "methods": {}}
        results["sites"][name] = entry
        if not site.get("import"):
            entry["skipped"] = f"needs {site.get('needs', 'an import command')}"
            print(f"{name}: skipped ({entry['skipped']})", file=sys.stderr)
            continue
        bags = import_lines(name, site, lines, data_dir, os.path.join(a.cache, a.subset), a.build)
        gfile = os.path.join(a.cache, a.subset, f"{name}_groups.yaml")
        with open(gfile, "w") as f:
            yaml.safe_dump(groups(name, site, bags, a.subset, data_dir), f)
        for row in rows:
            label = row["label"]
            if not runs_on(row, name):
                continue
            weights = row_weights(row, name)
            if weights and not os.path.exists(os.path.join(ROOT, weights)):
                results["skipped"].append(f"{label}: {weights} does not exist")
                continue
            kind = row.get("method", label)  # evaluate.py's method (ncc, dec, or the weights' label)
            argv_e = ["--groups", gfile, "--methods", kind, "--leave-own-run-out", "--online", "off",
                      "--radii", *[f"{r:g}" for r in radii], "--query-stride", str(suite["query_stride_m"]),
                      "--threads", str(a.threads), "--top", "10", "--reuse",
                      "--depth-shift-methods", kind if a.depth_shifts else ""]
            fingerprint = None
            declared = row.get("weights_input", {}).get(name, [])  # the site's own input, if any
            if weights:  # a snapshot: a training still running may replace the file meanwhile
                blob = open(os.path.join(ROOT, weights), "rb").read()
                fingerprint = blob[-32:].hex()
                snap = os.path.join(a.cache, "weights", f"{label}_{fingerprint[:16]}.edenet")
                os.makedirs(os.path.dirname(snap), exist_ok=True)
                with open(snap, "wb") as f:
                    f.write(blob)
                if declared:  # the same tensors on the site's own input, declared in a copy
                    snap = declared_copy(snap, declared)
                argv_e += ["--weights", f"{label}={snap}"]
            if row["config"] == "real":
                sets = (list(site.get("sets", [])) + list(row.get("sets", [])) +
                        list(row.get("site_sets", {}).get(name, [])) +
                        list(declared) + a.sets)
                # A row's own overlays (e.g. the fused descriptor's) go over the suite's.
                overlays = ([os.path.join(ROOT, suite["real_overlay"])] +
                            [os.path.join(ROOT, o) for o in row.get("overlays", [])] + a.overlay)
                stride = site["map_stride_m"]
            else:  # the weights' own preprocessing (shipped config) and column spacing
                sets, overlays = [], []
                stride = max(site["map_stride_m"], 0.05)
            spacing = [s for s in sets if s.startswith("window_spacing_m=")]
            if spacing:
                stride = max(stride, float(spacing[-1].split("=")[1]))
            argv_e += ["--stride", f"{stride:g}"]
            for s in sets:
                argv_e += ["--set", s]
            for o in overlays:
                argv_e += ["--overlay", o]
            variant = f"{name}__{label}"
            out = os.path.join(a.out, variant)
            argv_e += ["--out", out, "--cache", os.path.join(a.cache, a.subset, "windows", label),
                       "--title", f"{site['title']}, {a.subset} lines {lines[0]}-{lines[-1]}"]
            print(f"[{time.time() - t0:5.0f} s] {variant}", file=sys.stderr, flush=True)
            harness.main(argv_e)
            res = json.load(open(os.path.join(out, "results.json")))
            pooled = res["pooled"][kind]
            entry["methods"][label] = {
                "sets": sets, "overlays": [os.path.relpath(o, ROOT) for o in overlays], "map_stride_m": stride,
                "window": window_of(out),
                "weights": weights, "weights_fingerprint": fingerprint,
                "weights_input": list(declared),
                "columns": {c: {k: v for k, v in cell.items()} for c, cell in pooled.items()}}
            if row.get("online") and not a.no_online:
                print(f"[{time.time() - t0:5.0f} s] {variant}: localize_bag on every line", file=sys.stderr, flush=True)
                lines_out, pooled_online = real_online.localize_groups(
                    a.build, os.path.join(a.cache, a.subset, "online", label), gfile, snap, localizer_config(),
                    sets, overlays, suite["utm_zone"], suite["online_correct_m"], suite["online_false_fix_m"])
                entry.setdefault("online", {})[label] = {
                    "per_line": [{k: v for k, v in r.items() if k != "calibration"} for r in lines_out],
                    "pooled": pooled_online}
        if not a.no_reference:
            entry["reference_ncc"] = {f"{r:g}m": reference(name, site, lines, r, a.cache) for r in radii}
    results["minutes"] = (time.time() - t0) / 60
    report.write_json(os.path.join(a.out, "results.json"), results)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write(table(results))
    print(open(os.path.join(a.out, "table.md")).read())
    return 0


def window_of(out):
    """'L columns x spacing m = length m' of an evaluate.py output (from its first export)."""
    res = json.load(open(os.path.join(out, "results.json")))
    sets = dict(s.split("=", 1) for s in res.get("sets", []))
    return {"window_length": sets.get("window_length"), "window_spacing_m": sets.get("window_spacing_m")}


def table(results):
    lines = [f"Real grids ({results['suite']}, {results['subset']} lines): adjacent-line revisit, map = the "
             "site's other lines, exhaustive single-window retrieval; cells recall@1/5/10.", ""]
    for r in results["radii_m"]:
        cols = []
        for name, e in results["sites"].items():
            if "skipped" in e:
                cols.append((name, None))
                continue
            for c in dict.fromkeys(c for m in e["methods"].values() for c in m["columns"]):
                cols.append((c, (name, c)))
        lines += [f"R = {r:g} m:", "", "| method | " + " | ".join(
            f"{c} ({results['sites'][c]['lines'][0]}-{results['sites'][c]['lines'][1]})" if s is None or c == s[0]
            else c for c, s in cols) + " |", "|" + "---|" * (len(cols) + 1)]
        labels = list(dict.fromkeys(lb for e in results["sites"].values() for lb in e.get("methods", {})))
        for lb in labels:
            cells = []
            for c, s in cols:
                m = s and results["sites"][s[0]]["methods"].get(lb)
                cell = m and m["columns"].get(s[1])
                cells.append("/".join(f"{cell[f'r@{k}_{r:g}m']:.2f}" for k in report.KS) if cell else
                             ("needs the ipr reader" if s is None else "–"))
            lines.append(f"| {report.LABELS.get(lb, lb)} | " + " | ".join(cells) + " |")
        cells = []
        for c, s in cols:
            ref = s and s[1] == s[0] and results["sites"][s[0]].get("reference_ncc", {}).get(f"{r:g}m")
            cells.append("/".join(f"{ref[f'r@{k}']:.2f}" for k in report.KS) if ref and "r@1" in ref else "–")
        lines.append("| reference NCC (shared/tools) | " + " | ".join(cells) + " |")
        cells = []
        for c, s in cols:
            m = s and next(iter(results["sites"][s[0]]["methods"].values()), None)
            cell = m and m["columns"].get(s[1])
            cells.append("/".join(f"{cell[f'chance_r@{k}_{r:g}m']:.3f}" for k in report.KS) if cell else "–")
        lines.append("| chance (first row's map) | " + " | ".join(cells) + " |")
        lines.append("")
    for lb in dict.fromkeys(lb for e in results["sites"].values() for lb in e.get("online", {})):
        merged = {c: v for e in results["sites"].values() for c, v in e.get("online", {}).get(lb, {}).get("pooled", {}).items()}
        lines += [f"The localizer (localize_bag, {report.LABELS.get(lb, lb)}) on every line, map = the column's "
                  f"other lines; correct within {results['online_correct_m']:g} m, confident >= 0.5, worst line "
                  "for percentiles:", "", report.online_table(merged, results["online_false_fix_m"]), ""]
    lines.append("Windows and settings per row: results.json (sites.<site>.methods.<row>; the localizer's "
                 "per line: sites.<site>.online.<row>).")
    return "\n".join(lines) + "\n"

