#!/usr/bin/python3
"""One table: C++ engine (bench_edenet) vs PyTorch single-threaded, on the same weights.

Usage (make bench runs it in the devel space):
  bench/bench_compare.py BENCH_EDENET [--weights FILE | --random]
Without --weights: the default weights of config/localizer.yaml; --random writes a random
model of the default architecture to a temporary file and times that.
"""
import argparse
import os
import re
import subprocess
import tempfile
import time

import torch

from edenet_localization.defaults import default_weights, preprocess_defaults
from edenet_localization.edenet.config import EdenetConfig
from edenet_localization.edenet.macs import count_macs
from edenet_localization.edenet.model import EDENet
from edenet_localization.edenet.weights_io import load_model, write_weights


def torch_forward_ms(model: EDENet, reps: int = 200) -> float:
    torch.set_num_threads(1)
    cfg = model.cfg
    x = torch.randn(1, cfg.channels, cfg.depth_bins, cfg.length)
    best = float("inf")
    with torch.no_grad():
        for _ in range(5):
            model(x)
        for _ in range(reps):
            t0 = time.perf_counter()
            model(x)
            best = min(best, time.perf_counter() - t0)
    return 1e3 * best


def core_peak_gmacs():
    """Assumed FP32 peak of one core: MACs per cycle from the SIMD flags (2 FMA pipes:
    16 with AVX2 + FMA, 8 without) times the clock /proc/cpuinfo reports (nominal)."""
    flags, mhz = "", 0.0
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("flags") and not flags:
                flags = line
            if line.startswith("cpu MHz") and not mhz:
                mhz = float(line.split(":")[1])
    per_cycle = 16 if (" avx2" in flags and " fma" in flags) else 8
    return per_cycle * mhz / 1e3, per_cycle, mhz / 1e3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bench", help="path to bench_edenet")
    which = ap.add_mutually_exclusive_group()
    which.add_argument("--weights", help="weights file [the default of config/localizer.yaml]")
    which.add_argument("--random", action="store_true", help="a random model of the default architecture")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = args.weights or default_weights()
        if args.random:
            torch.manual_seed(0)
            path = os.path.join(tmp, "random.edenet")
            write_weights(path, EDENet(EdenetConfig()), preprocess_defaults())
        model, _ = load_model(path)
        model.eval()
        out = subprocess.run([args.bench, "--benchmark_min_time=0.5"], capture_output=True, text=True,
                             env=dict(os.environ, EDENET_BENCH_WEIGHTS=path), check=True).stdout
    m = re.search(r"thread CPU time\s*: full p50 ([\d.]+) us p99 ([\d.]+) us; "
                  r"incremental p50 ([\d.]+) us p99 ([\d.]+) us", out)
    if not m:
        raise SystemExit("bench_edenet output not understood:\n" + out)
    full50, full99, inc50, inc99 = (float(v) for v in m.groups())
    torch_ms = torch_forward_ms(model)
    macs = count_macs(model.cfg)
    print(out)
    print(f"{'':34s}{'p50':>10s}{'p99':>10s}")
    print(f"{'C++ incremental per column (us)':34s}{inc50:10.1f}{inc99:10.1f}")
    print(f"{'C++ full forward per window (us)':34s}{full50:10.1f}{full99:10.1f}")
    print(f"{'PyTorch 1 thread per window (us)':34s}{1e3 * torch_ms:10.1f}{'(min)':>10s}")
    print(f"C++ full vs PyTorch: {1e3 * torch_ms / full50:.2f} x faster; "
          f"MACs per window {macs['window']:,}, per column {macs['column']:,}")
    peak, per_cycle, ghz = core_peak_gmacs()
    for name, us, n in (("full forward", full50, macs["window"]), ("incremental", inc50, macs["column"])):
        rate = n / us / 1e3
        print(f"{name}: {rate:.1f} GMAC/s = {100 * rate / peak:.0f} % of one core's assumed peak "
              f"({per_cycle} MAC/cycle x {ghz:.2f} GHz = {peak:.1f} GMAC/s)")


if __name__ == "__main__":
    main()
