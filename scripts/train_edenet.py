#!/usr/bin/python3
"""Trains EDENet on windows exported by the C++ scan core (export_windows) and writes the
weights file the C++ engine runs.

  scripts/train_edenet.py --train RUN.h5 [RUN.h5 ...] --val-map MAP.h5 --val-query Q.h5 [...] \
      --out config/weights/edenet_grounded_v1.edenet [--minutes 35] [--seed 0]
  scripts/train_edenet.py --train site/line*.bag --val-map site/line1*.bag --val-query site/line1*.bag \
      --overlay config/localizer_real.yaml --set window_spacing_m=0.05 --val-radii 0.5 1 \
      --select r@1_0.5m --init config/weights/edenet_cmu_v1.edenet --out real.edenet

Inputs are export_windows files or bags (exported here with --config/--overlay/--set, the
scan core's one implementation); bags in one folder share a metric frame (one "world").
A validation query run that is also a validation map run is searched against the map
without its own windows (survey lines: each line against its neighbours).

Runs of the same world (the folder of their source bag) share a metric frame; every anchor
window is paired with windows of *other* runs: the positive is the one nearest to the
anchor's true position within --pos-radius (the simulator's ground truth is exact, so the
paper's "nearest in embedding space among those at the right place" reduces to this);
negatives are the nearest in embedding space to the anchor among a pool of --pool windows
farther than --neg-radius (hard negatives; the pool is re-drawn and re-embedded every
--refresh-steps), plus one random one.
Loss: max-margin triplet, mean over negatives of max(0, margin + d(a, p) - d(a, n)).
Every epoch: recall@1/5/10 at each --val-radii of the validation queries against the
validation map, each beside its chance level (the fraction of map windows within R of the
query, averaged: what recall@1 of a random retrieval is), a checkpoint (atomic), and the
best weights so far (by --select). A collapse warning is printed when the epoch's loss
sits at the margin (every descriptor alike) and recall@1 is at chance.
--init starts from existing weights (fine-tuning: their architecture, their tensors).
--world-set WORLD:KEY=VALUE exports one world's bags with their own input (a site of another
antenna: its depth crop, its background removal) beside the others'; the weights declare the
others' input, list each world's own under meta.world_inputs, and scripts/weights_for_input.py
writes the copy that declares a world's input for its maps and its localizer.
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import torch

from edenet_localization.defaults import localizer_config, package_root
from edenet_localization.edenet.augment import augment
from edenet_localization.edenet.config import EdenetConfig
from edenet_localization.edenet.model import EDENet
from edenet_localization.edenet.training import KS, collapse_warning, embed, recall, triplet_loss, with_chance
from edenet_localization.edenet.training_data import (NearPlaces, WindowSet, cross_run_neighbours,
                                                     preprocess_for_weights, world_of, world_of_bag)
from edenet_localization.edenet.weights_io import load_model, write_weights
from edenet_localization.evaluation import data as eval_data
from edenet_localization.atomic import atomic_path


def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--train", nargs="+", required=True, help="export_windows files or bags for training")
    p.add_argument("--val-map", nargs="+", required=True, help="validation map runs (.h5 or bags)")
    p.add_argument("--val-query", nargs="+", required=True, help="validation query runs (.h5 or bags)")
    p.add_argument("--out", required=True, help="weights file to write")
    p.add_argument("--init", default=None, metavar="W.edenet",
                   help="start from these weights (their architecture; --filter/--no-daa are ignored)")
    p.add_argument("--val-radii", type=float, nargs="+", default=[3.0, 1.0], help="m [3 1]")
    p.add_argument("--select", default=None,
                   help="validation metric that picks the weights written, e.g. r@1_0.5m [r@1 at the first radius]")
    p.add_argument("--cache", default=os.path.expanduser("~/.cache/edenet/train_windows"),
                   help="where bags given as inputs are exported")
    p.add_argument("--build", default=os.path.join(package_root(), "build"))
    p.add_argument("--config", default=localizer_config())
    p.add_argument("--overlay", action="append", default=[], metavar="YAML", help="partial config over --config")
    p.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE",
                   help="export_windows override for bags")
    p.add_argument("--world-set", action="append", default=[], dest="world_sets", metavar="WORLD:KEY=VALUE",
                   help="an override for the bags of one world only (the folder of the bag: a site "
                        "with its own antenna's input); the weights declare the other worlds' input "
                        "and list each world's own in their meta (scripts/weights_for_input.py "
                        "then writes the copy for that world's input)")
    p.add_argument("--checkpoint", default=None, help="checkpoint path (default: OUT.ckpt)")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoint")
    p.add_argument("--minutes", type=float, default=35.0, help="wall-clock budget")
    p.add_argument("--epochs", type=int, default=1000, help="at most this many epochs")
    p.add_argument("--steps-per-epoch", type=int, default=300)
    p.add_argument("--batch", type=int, default=16, help="anchors per step")
    p.add_argument("--negatives", type=int, default=4, help="hard negatives per anchor (+1 random)")
    p.add_argument("--margin", type=float, default=0.3)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--pos-radius", type=float, default=1.0, help="m: positives are this close")
    p.add_argument("--neg-radius", type=float, default=3.0, help="m: negatives are farther")
    p.add_argument("--near-negatives", type=int, default=0, metavar="K",
                   help="per anchor, K more negatives drawn from other runs' windows between "
                        "--neg-radius and --near-radius of it (places a few metres along the road) [0]")
    p.add_argument("--near-radius", type=float, default=10.0, help="m: outer radius of the near negatives [10]")
    p.add_argument("--stride", type=float, default=0.5, help="m between training windows")
    p.add_argument("--refresh-steps", type=int, default=100, help="re-draw the mining pool every N steps")
    p.add_argument("--pool", type=int, default=3000, help="windows in the hard-negative pool")
    p.add_argument("--flip-polarity", type=float, default=0.0, metavar="P",
                   help="negate each training window with probability P (real data: days recorded "
                        "with opposite polarity) [0]")
    p.add_argument("--augment-strength", type=float, default=1.0, metavar="S",
                   help="scale of the depth stretch and shift, depth gain and noise of the "
                        "augmentation (edenet/augment.py; 0: only channel shifts and flips) [1]")
    p.add_argument("--filter", default="gabor", choices=["gabor", "conv"], help="ablation: conv")
    p.add_argument("--no-daa", action="store_true", help="ablation: no direction-aware attention")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--curve", default=None, help="training curve PNG (default: OUT.png)")
    a = p.parse_args(argv)
    if not 0.0 <= a.augment_strength <= 4.0:
        p.error(f"--augment-strength {a.augment_strength:g}: must be in [0, 4]")
    per_world = {}
    for ws in a.world_sets:
        world, sep, kv = ws.partition(":")
        if not sep or not world or "=" not in kv:
            p.error(f"--world-set {ws}: expected WORLD:KEY=VALUE")
        per_world.setdefault(world, []).append(kv)
    a.world_sets = per_world
    a.select = a.select or f"r@1_{a.val_radii[0]:g}m"
    if a.near_negatives < 0 or (a.near_negatives and a.near_radius <= a.neg_radius):
        p.error(f"--near-negatives {a.near_negatives} --near-radius {a.near_radius:g}: need K >= 0 and "
                f"a near radius beyond --neg-radius {a.neg_radius:g}")
    if a.select not in {f"r@{k}_{r:g}m" for r in a.val_radii for k in KS}:
        p.error(f"--select {a.select}: one of r@1|5|10_<R>m with R in --val-radii")
    return a


def windows_files(a, paths):
    """export_windows files for the given inputs (bags are exported into --cache, a world's
    --world-set values after the --set ones)."""
    return [eval_data.windows_of(p, a.cache, a.build, a.config,
                                 a.sets + a.world_sets.get(world_of_bag(os.path.abspath(p)), []),
                                 a.overlay) for p in paths]


def declared_input(a, train):
    """The window file whose preprocessing the weights declare: one of a world without its
    own input."""
    common = [wf for wf in train.files if world_of(wf) not in a.world_sets]
    if not common:
        raise SystemExit("train_edenet: every training world has its own input (--world-set): the weights "
                         "declare the common one, so at least one world must be exported without")
    return common[0]


def make_model(a, cfg_data):
    """(model, note): a fresh model for the data's [C, D', L], or the --init weights
    (which must take that input)."""
    c, d, length = cfg_data
    if not a.init:
        cfg = EdenetConfig(channels=c, depth_bins=d, length=length, filter=a.filter, daa=not a.no_daa)
        return EDENet(cfg), "new"
    model, header = load_model(a.init)
    shape = [model.cfg.channels, model.cfg.depth_bins, model.cfg.length]
    if shape != [c, d, length]:
        raise SystemExit(f"--init {a.init}: input [C, D', L] = {shape} but the training windows are {[c, d, length]}")
    return model, f"from {a.init} (trained with preprocessing {header['preprocess']})"


class Progress:
    def __init__(self, total_s):
        self.start, self.total, self.tty = time.time(), total_s, sys.stderr.isatty()
        self.last = 0

    def show(self, text, force=False):
        now = time.time()
        if not force and now - self.last < (0.5 if self.tty else 30):
            return
        self.last = now
        el = now - self.start
        line = f"[{el / 60:5.1f}/{self.total / 60:.0f} min] {text}"
        sys.stderr.write(("\r" + line + " " * 8) if self.tty else line + "\n")
        sys.stderr.flush()


def save_checkpoint(path, model, opt, state):
    with atomic_path(path) as tmp:
        torch.save({"model": model.state_dict(), "opt": opt.state_dict(), "state": state}, tmp)


def plot_curve(path, history):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    steps = [h["step"] for h in history]
    ax[0].plot(steps, [h["loss"] for h in history], "-o", ms=3)
    ax[0].set_xlabel("step")
    ax[0].set_ylabel("triplet loss (epoch mean)")
    ax[0].grid(alpha=0.3)
    keys = [k for k in history[0]["val"] if k.startswith("r@1_") or k.startswith("chance_")] if history else []
    for key, style in zip(keys, ("-o", "-s", "-^", ":", ":", ":")):
        ax[1].plot(steps, [h["val"][key] for h in history], style, ms=3, label=key.replace("_", " R="))
    ax[1].set_xlabel("step")
    ax[1].set_ylabel("validation recall")
    ax[1].set_ylim(0, 1)
    ax[1].grid(alpha=0.3)
    ax[1].legend()
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110)


def main(argv=None):
    a = parse(argv)
    rng = np.random.default_rng(a.seed)
    torch.manual_seed(a.seed)
    torch.set_num_threads(a.threads)
    budget_s = 60 * a.minutes
    t0 = time.time()

    train = WindowSet(windows_files(a, a.train), a.stride, inputs_per_world=bool(a.world_sets))
    declared = preprocess_for_weights(declared_input(a, train))  # refused before any training
    vmap, vquery = windows_files(a, a.val_map), windows_files(a, a.val_query)
    vfiles = list(dict.fromkeys(vmap + vquery))  # a run in both is loaded once
    val = WindowSet(vfiles, a.stride, inputs_per_world=bool(a.world_sets))
    map_idx = np.flatnonzero(np.isin(val.run, [vfiles.index(p) for p in vmap]))
    query_idx = np.flatnonzero(np.isin(val.run, [vfiles.index(p) for p in vquery]))
    query_idx = query_idx[:: max(1, len(query_idx) // 2000)]  # a fixed, bounded query set
    positives = cross_run_neighbours(train, a.pos_radius)
    anchors = np.array([i for i, p in enumerate(positives) if len(p)])
    near = NearPlaces(train, a.neg_radius, a.near_radius) if a.near_negatives else None
    if len(anchors) < a.batch:
        raise SystemExit(f"only {len(anchors)} training windows have a window of another run of their world within "
                         f"--pos-radius {a.pos_radius} m (need at least --batch {a.batch})")
    wf0 = train.files[0]
    c, d = wf0.columns.shape[1:]
    model, origin = make_model(a, (c, d, wf0.length))
    cfg = model.cfg
    opt = torch.optim.Adam(model.parameters(), lr=a.lr)
    ckpt = a.checkpoint or a.out + ".ckpt"
    state = {"step": 0, "epoch": 0, "history": [], "best": -1.0}
    if a.resume and os.path.exists(ckpt):
        saved = torch.load(ckpt)
        model.load_state_dict(saved["model"])
        opt.load_state_dict(saved["opt"])
        state = saved["state"]
        # Adam's saved state carries the old learning rate; --lr on a resume must win (to anneal
        # a run: resume it with a lower --lr), not be silently replaced by the checkpoint's.
        before = {g["lr"] for g in opt.param_groups}
        for g in opt.param_groups:
            g["lr"] = a.lr
        if before != {a.lr}:
            print(f"resumed at step {state['step']} with --lr {a.lr:g} (the checkpoint's: "
                  f"{', '.join(f'{v:g}' for v in sorted(before))})", flush=True)
    print(f"train: {len(train)} windows in {len(train.files)} runs of {len(train.worlds)} worlds, "
          f"{len(anchors)} with a cross-run positive within {a.pos_radius} m; "
          f"val: {len(map_idx)} map / {len(query_idx)} query windows; model {origin} {cfg.to_dict()}", flush=True)
    if a.init and not a.resume:
        scores = recall(model, val, map_idx, query_idx, a.val_radii)
        print(f"step 0 (the --init weights): {with_chance(scores, a.val_radii)}", flush=True)

    progress = Progress(budget_s)
    pool = table = None
    while state["epoch"] < a.epochs and time.time() - t0 < budget_s:
        losses = []
        for _ in range(a.steps_per_epoch):
            if pool is None or state["step"] % a.refresh_steps == 0:
                progress.show("embedding the hard-negative pool", force=True)
                pool = rng.choice(len(train), min(a.pool, len(train)), replace=False)
                table = embed(model, train, pool)
            pick = rng.choice(anchors, a.batch, replace=False)
            anchor_f = embed(model, train, pick)
            batch, n_neg = [], a.negatives + 1 + a.near_negatives
            for i, fa in zip(pick, anchor_f):
                cand = positives[i]
                p = cand[np.argmin(np.hypot(*(train.xy[cand] - train.xy[i]).T))]
                far = (train.world[pool] == train.world[i]) & \
                      (np.hypot(*(train.xy[pool] - train.xy[i]).T) > a.neg_radius)
                far_idx, far_f = pool[far], table[far]
                hard = far_idx[np.argpartition(((far_f - fa) ** 2).sum(1), a.negatives)[:a.negatives]]
                batch += [i, p] + list(hard) + [rng.choice(far_idx)]
                if near:  # a ring of a few metres is empty only at a run's ends: far ones stand in
                    ring = near.of(i)
                    batch += list(rng.choice(ring if len(ring) else far_idx, a.near_negatives))
            x = torch.from_numpy(np.stack([augment(train.window(j), rng, strength=a.augment_strength, flip_polarity=a.flip_polarity) for j in batch]))
            loss = triplet_loss(model(x).view(a.batch, 2 + n_neg, -1), a.margin)
            opt.zero_grad()
            loss.backward()
            opt.step()
            losses.append(float(loss))
            state["step"] += 1
            progress.show(f"epoch {state['epoch'] + 1} step {state['step']} loss {np.mean(losses[-50:]):.4f}")
            if time.time() - t0 > budget_s:
                break
        state["epoch"] += 1
        scores = recall(model, val, map_idx, query_idx, a.val_radii)
        loss = float(np.mean(losses)) if losses else float("nan")
        state["history"].append({"epoch": state["epoch"], "step": state["step"], "loss": loss,
                                 "val": scores, "minutes": (time.time() - t0) / 60})
        progress.show(f"epoch {state['epoch']} loss {loss:.4f} val {with_chance(scores, a.val_radii)}", force=True)
        warning = collapse_warning(loss, a.margin, scores, a.val_radii) if losses else None
        if warning:
            sys.stderr.write("\n" + warning + "\n")
            state.setdefault("warnings", []).append(f"epoch {state['epoch']}: {warning}")
        if scores[a.select] > state["best"]:
            state["best"] = scores[a.select]
            meta = {"trained_steps": state["step"], "epoch": state["epoch"], "val": scores,
                    "window_spacing_m": train.spacing_m(), "train_files": [os.path.basename(p) for p in a.train],
                    "command": " ".join(sys.argv), "seed": a.seed, "selected_by": a.select,
                    "init": a.init and os.path.basename(a.init)}
            if a.world_sets:
                meta["world_inputs"] = a.world_sets
            fp = write_weights(a.out, model, declared, meta)
            state["best_fingerprint"] = fp
        save_checkpoint(ckpt, model, opt, state)
        plot_curve(a.curve or os.path.splitext(a.out)[0] + ".png", state["history"])
    sys.stderr.write("\n")
    with open(os.path.splitext(a.out)[0] + ".json", "w") as f:
        json.dump({"history": state["history"], "best": state["best"], "selected_by": a.select,
                   "warnings": state.get("warnings", []),
                   "fingerprint": state.get("best_fingerprint"), "command": " ".join(sys.argv)}, f, indent=1)
    print(f"best validation {a.select}: {state['best']:.3f} -> {a.out} "
          f"(fingerprint {state.get('best_fingerprint')}), {state['step']} steps in "
          f"{(time.time() - t0) / 60:.1f} min")
    return 0


if __name__ == "__main__":
    sys.exit(main())
