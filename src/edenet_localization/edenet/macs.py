"""Multiply-accumulates of EDENet per window (full forward) and per new column (the C++
incremental forward), counted from the config so docs/edenet.md can quote them.

Counted: every multiply-add of the convolutions, mixes and linear layers (zero-padding
taps included, as the engine computes them). Not counted: pooling, activations, the
z-score rescale and the L2 norm (O(size) each, below 2 % here).
"""
from .config import EdenetConfig


def count_macs(cfg: EdenetConfig) -> dict:
    cfg.validate()
    dp, lp, n, cc = cfg.pooled_depth(), cfg.pooled_length(), cfg.directions, cfg.compressed_channels
    m, hidden = cfg.si_channels, cfg.directions // cfg.daa_reduction
    banks = len(cfg.kernel_sizes)
    compress_col = cc * cfg.channels * dp            # one pooled column
    mix_col = banks * n * cc * dp
    lgf_window = lgf_col = 0
    glob = 0
    for k in cfg.kernel_sizes:
        w = cfg.bank_width(k)
        lgf_col += n * dp * k * k
        lgf_window += n * dp * k * k * w
        if cfg.daa:
            glob += 2 * n * hidden
        glob += m * n * cfg.si_kernel1 ** 2 * dp * w
        _, h2, w2 = cfg.si_shape(k)
        glob += m * m * cfg.si_kernel2 ** 2 * h2 * w2
    agg = cfg.embedding_dim() * cfg.descriptor_dim
    glob += agg
    window = (compress_col + mix_col) * lp + lgf_window + glob
    column = compress_col + mix_col + lgf_col + glob
    return {"window": window, "column": column, "lgf_window": lgf_window, "lgf_column": lgf_col,
            "global": glob, "aggregation": agg,
            "parameters": sum(int(t.numel()) for t in _param_shapes(cfg))}


def _param_shapes(cfg):
    import torch
    from .model import EDENet
    return list(EDENet(cfg).export_tensors().values())
