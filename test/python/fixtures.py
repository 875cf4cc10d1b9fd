"""Helper shared by the EDENet tests: non-trivial random weights."""
import numpy as np
import torch

from edenet_localization.edenet.model import EDENet


@torch.no_grad()
def randomize_weights(model: EDENet, seed: int) -> EDENet:
    """Spreads every parameter away from its initial value (so a wrong index or a missing
    term in the engine shows), keeping the Gabor parameters in a sensible range."""
    g = torch.Generator().manual_seed(seed)
    for name, p in model.named_parameters():
        u = torch.rand(p.shape, generator=g)
        if name.endswith("log_lambda"):
            p.copy_(torch.log(2.5 + 5.5 * u))
        elif name.endswith("log_gamma"):
            p.copy_(torch.log(0.3 + 0.9 * u))
        elif name.endswith("log_sigma"):
            p.copy_(torch.log(1.0 + 2.0 * u))
        elif name.endswith("phi"):
            p.copy_(2.0 * u - 1.0)
        elif name.startswith("agg.weight"):
            p.copy_((2.0 * u - 1.0) * 3.0 / np.sqrt(p.shape[1]))
        else:
            fan_in = max(1, p[0].numel()) if p.dim() > 1 else 1
            p.copy_((2.0 * u - 1.0) / np.sqrt(fan_in))
    return model


class Windows:
    """[N, C, D', L] windows in memory as an evaluation method's window set (batch(idx))."""

    def __init__(self, windows):
        self.windows = np.asarray(windows, np.float32)

    def batch(self, idx):
        return self.windows[np.asarray(idx)]
