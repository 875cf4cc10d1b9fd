#!/usr/bin/python3
"""Single-window retrieval recall@1/5/10 of trained weights: query runs against a map run,
both exported by the C++ scan core (export_windows). A retrieval is correct when the
retrieved map window's true position lies within R of the query's (R = 3 m, the paper's
radius, and 1 m). Prints a table and writes JSON.

  scripts/eval_retrieval.py --weights config/weights/edenet_grounded_v1.edenet \
      --map WORLD/map_sunny.h5 --query WORLD/query_*.h5 [--json out.json] [--stride 0.5]

This is the offline retrieval half of the evaluation; the online filter's numbers come
from replays (localize_bag, scripts/evaluate.py --online).
"""
import argparse
import json
import os
import sys

import numpy as np
import torch

from edenet_localization.edenet.training import KS, embed
from edenet_localization.edenet.training_data import WindowSet, run_name
from edenet_localization.edenet.weights_io import load_model
from edenet_localization.atomic import atomic_open

RADII = (3.0, 1.0)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--weights", required=True)
    p.add_argument("--map", required=True, help="export_windows file of the mapping run")
    p.add_argument("--query", nargs="+", required=True, help="export_windows files of query runs")
    p.add_argument("--stride", type=float, default=0.5, help="m between evaluated windows")
    p.add_argument("--json", default=None)
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    model, header = load_model(a.weights)
    model.eval()
    ws = WindowSet([a.map] + a.query, a.stride)
    map_idx = np.flatnonzero(ws.run == 0)
    fm = embed(model, ws, map_idx)
    results = {}
    for r in range(1, len(ws.files)):
        q_idx = np.flatnonzero(ws.run == r)
        fq = embed(model, ws, q_idx)
        d = (fq ** 2).sum(1)[:, None] + (fm ** 2).sum(1)[None, :] - 2 * fq @ fm.T
        order = np.argsort(d, axis=1)[:, :max(KS)]
        err = np.hypot(*(ws.xy[map_idx][order] - ws.xy[q_idx][:, None, :]).transpose(2, 0, 1))
        # The best any method can do: the query's true place must be in the map at all.
        truth = np.hypot(*(ws.xy[map_idx][None, :, :] - ws.xy[q_idx][:, None, :]).transpose(2, 0, 1)).min(1)
        row = {f"r@{k}_{rad:g}m": float((err[:, :k] <= rad).any(1).mean()) for rad in RADII for k in KS}
        row["queries"] = int(len(q_idx))
        row["queries_with_map_within_3m"] = float((truth <= 3.0).mean())
        results[run_name(ws.files[r])] = row
    print(f"weights {os.path.basename(a.weights)}; map {run_name(ws.files[0])} ({len(map_idx)} windows, "
          f"{a.stride} m apart)")
    print(f"{'query':<18} {'R@1/5/10 (3 m)':>20} {'R@1/5/10 (1 m)':>20} {'queries':>8}")
    for name, row in results.items():
        three = "/".join(f"{row[f'r@{k}_3m']:.2f}" for k in KS)
        one = "/".join(f"{row[f'r@{k}_1m']:.2f}" for k in KS)
        print(f"{name:<18} {three:>20} {one:>20} {row['queries']:>8}")
    if a.json:
        with atomic_open(a.json) as f:
            json.dump({"weights": a.weights, "map": a.map, "stride_m": a.stride, "results": results}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
