"""Augmentation of z-scored [C, D', L] windows that mimics what changes between passes
over the same ground (numbers chosen to cover the simulator's run variation; see
docs/edenet.md):

- lane offset      -> shift the channels by one (0.15 m on a GROUNDED-style array);
- eps_r (moisture) -> stretch and shift the depth axis (echoes arrive later and spread);
- attenuation      -> a depth-dependent gain (wet soil fades the deep echoes);
- noise            -> additive Gaussian noise;
- interference     -> a horizontal ringing band or a burst of noisy columns;
- polarity         -> the window negated (off unless asked: real surveys recorded on
                      different days can come with the antenna pair turned round, so every
                      trace is the negative of the other day's; docs/evaluation.md, "Real grids").

The window is z-scored again afterwards, as the C++ scan core delivers it.
"""
import numpy as np

from .windows import normalize


def augment(w, rng, strength=1.0, flip_polarity=0.0):
    """A randomly changed copy of window `w` [C, D, L] (float32); negated with probability
    `flip_polarity`."""
    w = w.astype(np.float32, copy=True)
    if flip_polarity > 0.0 and rng.random() < flip_polarity:
        w = -w
    c, d, _ = w.shape
    if c > 1 and rng.random() < 0.5:
        shift = rng.choice([-1, 1])
        w = np.roll(w, shift, axis=0)
        w[0 if shift > 0 else -1] = w[1 if shift > 0 else -2]  # replicate the edge, no wrap
    if rng.random() < 0.6:
        stretch = 1.0 + strength * rng.uniform(-0.08, 0.08)
        offset = strength * rng.uniform(-2.0, 2.0)
        src = (np.arange(d) - offset) / stretch
        lo = np.clip(np.floor(src).astype(int), 0, d - 1)
        hi = np.clip(lo + 1, 0, d - 1)
        frac = np.clip(src - lo, 0.0, 1.0)[None, :, None]
        w = (1 - frac) * w[:, lo, :] + frac * w[:, hi, :]
    if rng.random() < 0.5:
        g = strength * rng.uniform(-0.7, 0.7)
        w = w * np.exp(g * np.linspace(0, 1, d, dtype=np.float32))[None, :, None]
    w = w + rng.normal(0.0, strength * rng.uniform(0.0, 0.25), w.shape).astype(np.float32)
    if rng.random() < 0.2 * strength:
        if rng.random() < 0.5:  # ringing: a band constant along the window
            row = rng.integers(0, d)
            w[:, row:row + 2, :] += rng.normal(0, 1.5)
        else:  # a burst of radio interference over a few columns
            col = rng.integers(0, w.shape[2] - 3)
            w[:, :, col:col + 3] += rng.normal(0, 1.0, (c, d, 3)).astype(np.float32)
    return normalize(w)
