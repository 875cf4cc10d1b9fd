"""DEC, the hand-crafted dense energy curve baseline, built from the paper's description
("compresses the original echo sequence", "describes energy changes in underground
scenes", 400-dimensional on CMU-GPR). Our reading, every choice in docs/evaluation.md:
energy = square of the scan core's normalised window, averaged over the channels (DEC is a
single-channel method); summed into BANDS depth bands x SEGMENTS along-track segments, so
the descriptor is one dense energy curve along the track per depth band (8 x 50 = 400
values; the largest divisors of D' and L up to 8 and 50 for other window sizes);
log(1 + e) compresses the dynamic range; the curves are centred and scaled to unit norm,
so the dot product is their correlation."""
import numpy as np

from . import unit_rows

BANDS = 8
SEGMENTS = 50


def dec_descriptor(windows, bands=BANDS, segments=SEGMENTS):
    """[N, C, D', L] windows -> [N, bands * segments] unit-norm DEC descriptors."""
    n, _, d, l = windows.shape
    bands, segments = _divisor(d, bands), _divisor(l, segments)
    e = (windows.astype(np.float32) ** 2).mean(axis=1)                       # [N, D', L]
    e = e.reshape(n, bands, d // bands, segments, l // segments).sum(axis=(2, 4))
    e = np.log1p(e).reshape(n, -1)
    return unit_rows(e - e.mean(axis=1, keepdims=True))


def _divisor(n, at_most):
    """The largest divisor of n not above at_most (a window of other size still splits evenly)."""
    return max(k for k in range(1, min(n, at_most) + 1) if n % k == 0)


class DEC:
    name = "dec"

    def __init__(self, segments=SEGMENTS):
        self.segments = segments

    def features(self, ws, idx):
        return dec_descriptor(ws.batch(idx), segments=self.segments)
