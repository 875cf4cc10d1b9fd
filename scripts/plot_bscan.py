#!/usr/bin/python3
"""B-scans of the same stretch under sunny / rainy / snowy, side by side, as a PNG.

Simulates the three runs with gpr_simulate (same world, same run seed, so the same
ground and the same driving) unless --bags gives existing bags, then draws one channel
as depth (two-way time after the ground-surface echo) x along-track distance.
Display processing only: DC removal and one symmetric colour clip (sunny's 99th
percentile below the direct wave) for all three, so amplitude changes stay visible.
Dropped sweeps show as red columns.

  build/devel/env.sh scripts/plot_bscan.py --out docs/bscan_conditions.png
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rosbag  # noqa: E402


def find_exe(build):
    path = os.path.join(build, "devel", "lib", "edenet_localization", "gpr_simulate")
    if not os.path.exists(path):
        sys.exit("gpr_simulate not found at %s (build first, or pass --bags)" % path)
    return path


def load(bag_path, channel):
    """(distance along track m, time ns, image [samples x sweeps]) of one channel."""
    poses, cols, stamps, dt = {}, [], [], None
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, t in bag.read_messages(topics=["/gpr/scan", "/ground_truth/pose"]):
            if topic == "/ground_truth/pose":
                poses[msg.header.stamp.to_nsec()] = (msg.pose.position.x, msg.pose.position.y)
            else:
                d = np.asarray(msg.data, dtype=np.float32).reshape(msg.channels, msg.samples)
                cols.append(d[min(channel, msg.channels - 1)])
                stamps.append(msg.header.stamp.to_nsec())
                dt = msg.sample_interval_ns
    xy = np.array([poses[s] for s in stamps])
    dist = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    img = np.array(cols).T
    img -= img.mean(axis=0, keepdims=True)  # DC per trace
    # Onto a uniform distance grid: speed varies, and dropped sweeps leave gaps (blank).
    step = float(np.median(np.diff(dist)))
    grid = np.arange(dist[0], dist[-1], step)
    idx = np.clip(np.searchsorted(dist, grid), 1, len(dist) - 1)
    idx = np.where(np.abs(dist[idx - 1] - grid) < np.abs(dist[idx] - grid), idx - 1, idx)
    out = img[:, idx]
    out[:, np.abs(dist[idx] - grid) > 2 * step] = np.nan
    return grid, np.arange(img.shape[0]) * dt, out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="PNG to write")
    ap.add_argument("--bags", nargs=3, metavar=("SUNNY", "RAINY", "SNOWY"), help="existing bags instead of simulating")
    ap.add_argument("--build", default="build", help="build folder holding devel/lib/... [build]")
    ap.add_argument("--world-seed", type=int, default=1)
    ap.add_argument("--sensor", default="grounded")
    ap.add_argument("--start", type=float, default=400.0)
    ap.add_argument("--length", type=float, default=60.0)
    ap.add_argument("--channel", type=int, default=5)
    args = ap.parse_args()
    conditions = ["sunny", "rainy", "snowy"]
    tmp = None
    bags = args.bags
    if not bags:
        exe = find_exe(args.build)
        tmp = tempfile.mkdtemp(prefix="edenet_bscan_")
        bags = []
        for c in conditions:
            path = os.path.join(tmp, c + ".bag")
            subprocess.check_call([exe, "--quiet", "--world-seed", str(args.world_seed), "--sensor", args.sensor,
                                   "--condition", c, "--run-seed", "1", "--start", str(args.start),
                                   "--length", str(args.length), "--out", path])
            bags.append(path)
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.5), sharey=True)
    clip = None
    for ax, c, path in zip(axes, conditions, bags):
        dist, t, img = load(path, args.channel)
        if clip is None:  # one grey scale for all three (from sunny): fading stays visible
            clip = np.nanpercentile(np.abs(img[int(len(t) * 0.15):]), 99)
        cmap = plt.get_cmap("gray").copy()
        cmap.set_bad("#c04040")  # dropped sweeps
        ax.imshow(img, aspect="auto", cmap=cmap, vmin=-clip, vmax=clip,
                  extent=[dist[0], dist[-1], t[-1], t[0]], interpolation="bilinear")
        ax.set_title("%s (channel %d)" % (c, args.channel))
        ax.set_xlabel("along-track distance (m)")
    axes[0].set_ylabel("two-way time in the record (ns)")
    fig.suptitle("Simulated %s B-scans, world %d, same stretch and driving: rain delays and fades "
                 "echoes, snow/frost move the surface up and the ground echoes earlier" % (args.sensor, args.world_seed),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out, dpi=80)
    if tmp:
        for p in bags:
            os.remove(p)
        os.rmdir(tmp)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
