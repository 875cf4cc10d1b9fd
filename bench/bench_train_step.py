#!/usr/bin/python3
"""Times one EDENet training step (forward + backward + Adam) for a batch of windows.

Usage (in the devel space: build/devel/env.sh bench/bench_train_step.py ...):
  bench/bench_train_step.py [--batch 16] [--threads 2] [--steps 10] [--filter gabor|conv] [--weights FILE]
Also prints the single-thread inference time per window.
"""
import argparse
import time

import torch

from edenet_localization.edenet.config import EdenetConfig
from edenet_localization.edenet.macs import count_macs
from edenet_localization.edenet.model import EDENet
from edenet_localization.edenet.weights_io import load_model


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--filter", default="gabor")
    ap.add_argument("--weights", help="time this weights file's model instead of a random default")
    args = ap.parse_args()
    torch.manual_seed(0)
    if args.weights:
        model, _ = load_model(args.weights)
        cfg = model.cfg
    else:
        cfg = EdenetConfig(filter=args.filter)
        model = EDENet(cfg)
    opt = torch.optim.Adam(model.parameters(), lr=1e-4)
    x = torch.randn(args.batch, cfg.channels, cfg.depth_bins, cfg.length)
    torch.set_num_threads(args.threads)
    times = []
    for step in range(args.steps + 2):  # two warm-up steps
        t0 = time.perf_counter()
        opt.zero_grad()
        out = model(x)
        loss = (out[: args.batch // 2] * out[args.batch // 2:]).sum()  # any scalar
        loss.backward()
        opt.step()
        if step >= 2:
            times.append(time.perf_counter() - t0)
    times.sort()
    print(f"train step batch {args.batch}, {args.threads} threads: "
          f"median {1e3 * times[len(times) // 2]:.1f} ms, min {1e3 * times[0]:.1f} ms")
    torch.set_num_threads(1)
    model.eval()
    with torch.no_grad():
        one = x[:1]
        for _ in range(3):
            model(one)
        t0 = time.perf_counter()
        reps = 20
        for _ in range(reps):
            model(one)
        print(f"inference 1 window, 1 thread: {1e3 * (time.perf_counter() - t0) / reps:.2f} ms")
    print("MACs:", count_macs(cfg))


if __name__ == "__main__":
    main()
