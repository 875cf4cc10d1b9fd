"""EDENet's descriptor and DEC's energy curves as one descriptor: each unit vector scaled by
the square root of its weight and the two concatenated, so the dot product of two fused
rows is (1 - w) times the EDENet similarity plus w times DEC's, and the result is again a
unit vector (one nearest-neighbour search, as the localizer's map would need). DEC averages
the channels' energy over coarse depth bands: it ignores the polarity, a depth shift within
a band, and which side of the array saw an echo, where the learned descriptor, trained on
few real lines, does not (measured on the real grids' train lines with weights that never
saw them, and on the validation worlds' drive back; docs/evaluation.md, "EDENet and DEC
fused")."""
import copy
import re

import numpy as np

from .dec import DEC

# DEC's along-track segments in the fusion: the localizer's (kDecSegments of
# model/dec_curves.hpp), as good as the baseline's 50 on the validation sets at half the size.
SEGMENTS = 25
PATTERN = re.compile(r"^(?P<first>.+)\*dec(?P<weight>[0-9]*\.?[0-9]+)?$")
DEFAULT_WEIGHT = 0.5


def fusion(name):
    """(first, DEC weight) of a fused method's name 'FIRST*dec' (weight 0.5) or
    'FIRST*decW' (0 < W < 1), else None."""
    m = PATTERN.match(name)
    if not m:
        return None
    weight = float(m.group("weight")) if m.group("weight") else DEFAULT_WEIGHT
    return m.group("first"), checked_weight(weight, f"method {name!r}")


def checked_weight(weight, what):
    """`weight` if it is a DEC weight in (0, 1), else a ValueError naming `what`."""
    if not 0.0 < weight < 1.0:
        raise ValueError(f"{what}: the DEC weight {weight:g} must be in (0, 1)")
    return weight


class Fused:
    def __init__(self, first, weight, name=None):
        self.first, self.second, self.weight = first, DEC(SEGMENTS), checked_weight(weight, "fused method")
        self.name = name or f"{first.name}*dec{weight:g}"

    def check_input(self, ws):
        if hasattr(self.first, "check_input"):
            self.first.check_input(ws)

    def features(self, ws, idx):
        a = self.first.features(ws, idx)
        a = a / np.maximum(np.linalg.norm(a, axis=1, keepdims=True), 1e-12)
        # DEC from the windows as recorded, also in a depth-shifted view (WindowSet.at_shift):
        # its depth bands already absorb the shift the search is for, and the best of several
        # views would otherwise also take the best of several noisy DEC similarities.
        b = self.second.features(as_recorded(ws), idx)
        return np.ascontiguousarray(np.hstack([np.sqrt(1.0 - self.weight) * a, np.sqrt(self.weight) * b]),
                                    dtype=np.float32)


def as_recorded(ws):
    """The windows of `ws` at the depth they were recorded (a WindowSet view of shifted
    columns back to its own columns; anything else as it is)."""
    if getattr(ws, "shift", None) is None:
        return ws
    view = copy.copy(ws)
    view.shift = None
    return view
