"""The README's results table, made from the committed results files and nothing else:
rows = methods, columns = the grounded suite's conditions then the cmu suite's, cells
recall@1/5/10 at 3 m (multi-lane from the map route's footpoint, as in table.md), then
chance and the online filter's row. `make eval` prints it after the runs;
test/python/test_readme_results.py holds the README equal to it.

  scripts/readme_table.py [docs/results/grounded_v1/results.json docs/results/cmu_v1/results.json]
"""
import argparse
import json
import os

from edenet_localization.defaults import package_root

from .data import CONDITIONS
from .report import KS, LABELS, cell, key

DEFAULT = [os.path.join(package_root(), "docs", "results", s, "results.json") for s in ("grounded_v1", "cmu_v1")]
RADIUS = 3.0


def _prefix(results):
    sensor = (results.get("suite") or {}).get("sensor", "")
    return "" if sensor in ("", "grounded") else sensor + " "


def build(paths=DEFAULT):
    suites = []
    for p in paths:
        with open(p) as f:
            suites.append(json.load(f))
    columns = [(i, c) for i, r in enumerate(suites) for c in CONDITIONS
               if any(c in per for per in r["pooled"].values())]
    methods = list(dict.fromkeys(m for r in suites for m in r["pooled"]))
    label = {m: next((r["methods"][m].get("label") for r in suites if m in r["methods"]
                      and r["methods"][m].get("label")), LABELS.get(m, m)) for m in methods}
    lines = ["| method | " + " | ".join(_prefix(suites[i]) + c for i, c in columns) + " |",
             "|" + "---|" * (len(columns) + 1)]
    for m in methods:
        lines.append(f"| {label[m]} | " + " | ".join(cell(suites[i]["pooled"].get(m, {}).get(c), RADIUS, c)
                                                      for i, c in columns) + " |")
    chance = []
    for i, c in columns:
        row = next(iter(suites[i]["pooled"].values())).get(c)
        chance.append("/".join(f"{row[key(c, f'chance_r@{k}_{RADIUS:g}m')]:.3f}" for k in KS) if row else "–")
    lines.append("| chance | " + " | ".join(chance) + " |")
    online = []
    for i, c in columns:
        o = (suites[i].get("online_pooled") or {}).get(c)
        online.append(f"{o['fraction_localized']:.2f} / {o['error_p50_m']:.2f} / {o['error_p95_m']:.1f}"
                      if o and o.get("error_p50_m") is not None else "–")
    lines.append("| online filter (localize_bag, the suite's EDENet): TRACKING / error p50 / p95 (m), worst world | "
                 + " | ".join(online) + " |")
    return "\n".join(lines)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("results", nargs="*", default=DEFAULT, help="results.json files, one per suite [the committed two]")
    print(build(p.parse_args(argv).results))
    return 0
