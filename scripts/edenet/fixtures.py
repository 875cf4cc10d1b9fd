"""Helpers shared by the EDENet tests: non-trivial random weights, and the window
z-score exactly as the C++ RollingWindow::copyTo computes it."""
import numpy as np
import torch

from .model import EDENet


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


def zscore_window(cols: np.ndarray) -> np.ndarray:
    """cols [L, C, D'] raw -> model input [C, D', L] float32, as RollingWindow::copyTo."""
    x = cols.astype(np.float64)
    mean = x.mean()
    sd = np.sqrt(max(0.0, (x * x).mean() - mean * mean))
    offset = np.float32(mean)
    scale = np.float32(1.0 / sd) if sd > 1e-12 else np.float32(1.0)
    out = (cols.astype(np.float32) - offset) * scale
    return np.ascontiguousarray(out.transpose(1, 2, 0))
