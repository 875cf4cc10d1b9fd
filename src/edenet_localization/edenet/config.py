"""EDENet architecture hyper-parameters: one dataclass, validated, JSON round-trippable.

The same keys are written into the weights file header and read by the C++ engine
(include/edenet_localization/model/weights_file.hpp), so a name here is a file-format name.
"""
from dataclasses import asdict, dataclass, field
from typing import List

FILTERS = ("gabor", "conv")          # "conv": the paper's ablation, plain learnable kernels
SQUEEZES = ("abs_mean", "mean")      # DAA squeeze; "mean" is the paper's literal GAP


@dataclass
class EdenetConfig:
    channels: int = 11               # C: antenna channels of the input window
    depth_bins: int = 64             # D': depth bins of the input window
    length: int = 100                # L: columns (sweeps) per window
    pool_depth: int = 2              # input average pooling (depth); 1 = off
    pool_time: int = 2               # input average pooling (time); must divide length
    compressed_channels: int = 4     # C': learnable 1x1 channel mixing C -> C'
    kernel_sizes: List[int] = field(default_factory=lambda: [15, 9, 5])  # one bank each
    directions: int = 16             # n: directions per bank, theta_k = k pi / n
    filter: str = "gabor"
    daa: bool = True                 # False: the paper's "no DAA" ablation
    daa_reduction: int = 4           # r: F1 is (n/r) x n
    daa_squeeze: str = "abs_mean"
    si_channels: int = 8             # shift-invariant unit: W1 n -> m, W2 m -> m
    si_kernel1: int = 1
    si_kernel2: int = 3
    si_pool_depth: int = 4
    si_pool_time: int = 4
    descriptor_dim: int = 256        # d

    def pooled_depth(self) -> int:
        return self.depth_bins // self.pool_depth

    def pooled_length(self) -> int:
        return self.length // self.pool_time

    def bank_width(self, k: int) -> int:
        """Output columns of a bank: 'valid' along time, so a new column changes one."""
        return self.pooled_length() - k + 1

    def si_shape(self, k: int):
        """(channels, depth, time) of one bank's shift-invariant output."""
        return (self.si_channels, self.pooled_depth() // self.si_pool_depth,
                self.bank_width(k) // self.si_pool_time)

    def embedding_dim(self) -> int:
        total = 0
        for k in self.kernel_sizes:
            c, h, w = self.si_shape(k)
            total += c * h * w
        return total

    def validate(self) -> None:
        def need(ok, what):
            if not ok:
                raise ValueError(f"EdenetConfig: {what}")
        for name in ("channels", "depth_bins", "length", "pool_depth", "pool_time",
                     "compressed_channels", "directions", "daa_reduction", "si_channels",
                     "si_pool_depth", "si_pool_time", "descriptor_dim"):
            need(int(getattr(self, name)) >= 1, f"{name} = {getattr(self, name)}: must be >= 1")
        need(self.length % self.pool_time == 0,
             f"length = {self.length} must be a multiple of pool_time = {self.pool_time} "
             "(else the newest column would be dropped by the pooling)")
        need(self.depth_bins % self.pool_depth == 0,
             f"depth_bins = {self.depth_bins} must be a multiple of pool_depth = {self.pool_depth}")
        need(len(self.kernel_sizes) >= 1, "kernel_sizes is empty")
        for k in self.kernel_sizes:
            need(k % 2 == 1, f"kernel size {k} must be odd (centred kernel, 'same' depth padding)")
            need(1 <= k <= self.pooled_length(), f"kernel size {k} exceeds pooled length")
            c, h, w = self.si_shape(k)
            need(h >= 1 and w >= 1, f"kernel size {k}: shift-invariant pooling leaves nothing")
        need(self.filter in FILTERS, f"filter = {self.filter!r}: one of {FILTERS}")
        need(self.daa_squeeze in SQUEEZES, f"daa_squeeze = {self.daa_squeeze!r}: one of {SQUEEZES}")
        need(self.directions % self.daa_reduction == 0,
             f"directions = {self.directions} must be a multiple of daa_reduction = {self.daa_reduction}")
        for name in ("si_kernel1", "si_kernel2"):
            v = getattr(self, name)
            need(v >= 1 and v % 2 == 1, f"{name} = {v}: must be odd and >= 1")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["kernel_sizes"] = [int(k) for k in self.kernel_sizes]
        return d

    @staticmethod
    def from_dict(d: dict) -> "EdenetConfig":
        known = set(EdenetConfig.__dataclass_fields__)
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"EdenetConfig: unknown keys {sorted(unknown)}")
        cfg = EdenetConfig(**d)
        cfg.kernel_sizes = list(cfg.kernel_sizes)
        cfg.validate()
        return cfg
