"""EDENet (and its ablations: they differ only in the weights file) through the PyTorch
reference model on the same windows; descriptors are L2-normalised by the model."""
import numpy as np
import torch

from edenet_localization.edenet.training import embed
from edenet_localization.edenet.weights_io import load_model


class EDENetMethod:
    def __init__(self, weights, threads=2):
        if not weights:
            raise ValueError("an EDENet method needs a weights file")
        torch.set_num_threads(threads)
        self.model, self.header = load_model(weights)
        self.model.eval()
        self.weights = weights
        self.name = "edenet"

    def check_input(self, ws):
        """The weights' preprocessing and column spacing must be the export's (else the
        descriptors mean nothing): raises naming the first difference."""
        shape = list(self.header.get("input_shape", []))
        have_shape = list(ws.files[0].columns.shape[1:]) + [ws.files[0].length]
        if shape and shape != have_shape:
            raise ValueError(f"{self.weights}: input [C, D', L] = {shape} but the windows are {have_shape}")
        want = dict(self.header.get("preprocess", {}))
        have = ws.preprocessing()
        spacing = self.header.get("meta", {}).get("window_spacing_m")
        if spacing is not None:
            want["window_spacing_m"], have["window_spacing_m"] = spacing, ws.spacing_m()
        for key, value in want.items():
            if key in have and not _same(value, have[key]):
                raise ValueError(f"{self.weights}: {key}={value} but the windows have {have[key]} "
                                 "(export with the weights' settings, e.g. --set window_spacing_m=0.05)")

    def features(self, ws, idx):
        return np.ascontiguousarray(embed(self.model, ws, np.asarray(idx)), dtype=np.float32)


def _same(a, b):
    try:
        return abs(float(a) - float(b)) < 1e-9
    except ValueError:
        return str(a) == str(b)
