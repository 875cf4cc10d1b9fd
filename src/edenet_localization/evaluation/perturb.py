"""A perturbed copy of a survey bag, for known-answer checks: Gaussian noise on every
trace (relative to the first trace's standard deviation), a time shift of the samples,
and dropping the first traces (the query then starts later along the same line).
Every other message is copied unchanged, so the ground truth stays the bag's own.

  scripts/perturb_bag.py IN.bag OUT.bag [--noise 0.05] [--sample-shift 3] [--drop 50] [--seed 0]
"""
import argparse

import numpy as np
import rosbag

SCAN = "/gpr/scan"
POSE = "/ground_truth/pose"


def rewrite(src, out, topic, replace):
    """A copy of bag `src` whose messages on `topic` are replace(index, msg) (None: drop)."""
    i = 0
    with rosbag.Bag(src) as inp, rosbag.Bag(out, "w") as dst:
        for t, msg, stamp in inp.read_messages():
            if t == topic:
                msg = replace(i, msg)
                i += 1
                if msg is None:
                    continue
            dst.write(t, msg, stamp)


def messages(bag, topic):
    with rosbag.Bag(bag) as b:
        return [m for _, m, _ in b.read_messages(topics=[topic])]


def perturb_scans(rng, sigma, sample_shift=0, drop=0):
    """replace() for rewrite(): noise N(0, sigma), samples delayed by sample_shift (the
    first ones repeat the first sample), the first `drop` scans removed."""
    def f(i, msg):
        if i < drop:
            return None
        d = np.asarray(msg.data, dtype=np.float32).reshape(msg.channels, msg.samples)
        if sample_shift:
            d = np.concatenate([np.repeat(d[:, :1], sample_shift, axis=1), d[:, :-sample_shift]], axis=1)
        if sigma:
            d = d + rng.normal(0, sigma, d.shape).astype(np.float32)
        msg.data = d.ravel().tolist()
        return msg
    return f


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("inp")
    p.add_argument("out")
    p.add_argument("--noise", type=float, default=0.05, help="sigma / std of the first trace")
    p.add_argument("--sample-shift", type=int, default=0, help="delay every trace by N samples")
    p.add_argument("--drop", type=int, default=0, help="drop the first N traces")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    scale = float(np.std(messages(a.inp, SCAN)[0].data))
    rewrite(a.inp, a.out, SCAN, perturb_scans(np.random.default_rng(a.seed), a.noise * scale, a.sample_shift, a.drop))
    print(f"{a.out}: noise sigma {a.noise * scale:.4g} ({a.noise} x first-trace std), "
          f"shift {a.sample_shift} samples, first {a.drop} traces dropped")
    return 0

