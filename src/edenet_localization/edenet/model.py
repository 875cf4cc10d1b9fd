"""EDENet reference model in PyTorch: the numbers the C++ engine is held equal to.

Input: a z-score normalised window x [B, C, D', L] (L fastest, as RollingWindow::copyTo
writes it). Axes: i = depth (rows), j = time (columns). Layers, decisions in docs/edenet.md:
  avg-pool (pool_depth x pool_time) -> 1x1 channel compression C -> C'
  per bank (kernel K): 1x1 mix C' -> n, one K x K kernel per direction ('same' in depth,
  'valid' in time), DAA, shift-invariant unit (conv, max-pool, conv)
  concat -> sigmoid(W eta + b) -> L2 normalisation.
Everything before the DAA is linear and 'valid' in time, which is what lets the C++ engine
update only the newest columns when the window slides.
"""
import math
from typing import Dict, List

import torch
import torch.nn as nn
import torch.nn.functional as F

from .config import EdenetConfig


def gabor_kernels(k: int, theta: torch.Tensor, lam: torch.Tensor, gamma: torch.Tensor,
                  phi: torch.Tensor, sigma: torch.Tensor) -> torch.Tensor:
    """The paper's LG(i, j) on centred K x K coordinates, made zero-DC: [n, K, K].

    i (rows) is depth, j (columns) is time; the centre is (K - 1) / 2 so odd K is exact.
    """
    c = torch.arange(k, dtype=lam.dtype, device=lam.device) - (k - 1) / 2.0
    i, j = torch.meshgrid(c, c, indexing="ij")
    th = theta.view(-1, 1, 1)
    ip = i * torch.cos(th) + j * torch.sin(th)
    jp = -i * torch.sin(th) + j * torch.cos(th)
    g2 = gamma.view(-1, 1, 1) ** 2
    s2 = sigma.view(-1, 1, 1) ** 2
    lg = -torch.exp(-(ip * ip * g2 + jp * jp) / (2.0 * s2)) * \
        torch.cos(2.0 * math.pi * ip / lam.view(-1, 1, 1) + phi.view(-1, 1, 1))
    return lg - lg.mean(dim=(1, 2), keepdim=True)


class DirectionalBank(nn.Module):
    """Mix C' -> n maps, then one K x K kernel per direction: out_k = G_k * (sum_c w_kc x_c).

    filter="gabor": G_k from (lambda_k, gamma_k, phi_k, shared sigma), theta_k = k pi / n
    fixed (a buffer: learning it collapses to one direction, the paper says).
    filter="conv": G_k a free K x K kernel (the ablation), same sizes, no zero-DC.
    Positive quantities are stored as logs so training cannot push them through zero.
    """

    def __init__(self, cfg: EdenetConfig, k: int):
        super().__init__()
        n, cc = cfg.directions, cfg.compressed_channels
        self.k, self.n, self.filter = k, n, cfg.filter
        self.mix = nn.Parameter(torch.randn(n, cc) / math.sqrt(cc))
        if cfg.filter == "gabor":
            self.register_buffer("theta", torch.arange(n, dtype=torch.float32) * math.pi / n)
            # sigma ~ K/4: the Gaussian's +-2 sigma fills the kernel; lambda ~ K/2 + 1 gives
            # about two cycles across it and stays above the Nyquist limit (2) for K = 5.
            self.log_sigma = nn.Parameter(torch.tensor([math.log(0.25 * k + 0.5)]))
            self.log_lambda = nn.Parameter(torch.full((n,), math.log(0.5 * k + 1.0)))
            self.log_gamma = nn.Parameter(torch.full((n,), math.log(0.5)))
            self.phi = nn.Parameter(torch.zeros(n))
        else:
            self.weight = nn.Parameter(torch.randn(n, k, k) / k)

    def kernels(self) -> torch.Tensor:
        if self.filter == "gabor":
            return gabor_kernels(self.k, self.theta, self.log_lambda.exp(), self.log_gamma.exp(),
                                 self.phi, self.log_sigma.exp())
        return self.weight

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        m = F.conv2d(x, self.mix.view(self.n, -1, 1, 1))
        w = self.kernels().view(self.n, 1, self.k, self.k)
        return F.conv2d(m, w, padding=(self.k // 2, 0), groups=self.n)


class DirectionAwareAttention(nn.Module):
    """Squeeze-excitation over directions with the paper's skip: V~ = T * V + V."""

    def __init__(self, cfg: EdenetConfig):
        super().__init__()
        n, hidden = cfg.directions, cfg.directions // cfg.daa_reduction
        self.squeeze = cfg.daa_squeeze
        self.f1 = nn.Parameter(torch.randn(hidden, n) / math.sqrt(n))
        self.f2 = nn.Parameter(torch.randn(n, hidden) / math.sqrt(hidden))

    def forward(self, v: torch.Tensor) -> torch.Tensor:
        d = (v.abs() if self.squeeze == "abs_mean" else v).mean(dim=(2, 3))
        t = torch.sigmoid(F.linear(F.relu(F.linear(d, self.f1)), self.f2))
        return v * t[:, :, None, None] + v


class ShiftInvariantUnit(nn.Module):
    """eta = W2 * maxpool(W1 * V~ + b1) + b2, 'same' zero padding for both convs."""

    def __init__(self, cfg: EdenetConfig):
        super().__init__()
        m, n = cfg.si_channels, cfg.directions
        self.w1 = nn.Conv2d(n, m, cfg.si_kernel1, padding=cfg.si_kernel1 // 2)
        self.w2 = nn.Conv2d(m, m, cfg.si_kernel2, padding=cfg.si_kernel2 // 2)
        self.pool = (cfg.si_pool_depth, cfg.si_pool_time)

    def forward(self, v: torch.Tensor) -> torch.Tensor:
        return self.w2(F.max_pool2d(self.w1(v), self.pool))


class EdeBlock(nn.Module):
    def __init__(self, cfg: EdenetConfig, k: int):
        super().__init__()
        self.bank = DirectionalBank(cfg, k)
        self.daa = DirectionAwareAttention(cfg) if cfg.daa else None
        self.si = ShiftInvariantUnit(cfg)

    def forward(self, x: torch.Tensor, trace: List = None) -> torch.Tensor:
        v = self.bank(x)
        vt = self.daa(v) if self.daa is not None else v
        if trace is not None:
            trace.append({"lgf": v, "daa": vt})
        return self.si(vt).flatten(1)


class EDENet(nn.Module):
    def __init__(self, cfg: EdenetConfig):
        super().__init__()
        cfg.validate()
        self.cfg = cfg
        self.compress = nn.Parameter(torch.randn(cfg.compressed_channels, cfg.channels)
                                     / math.sqrt(cfg.channels))
        self.blocks = nn.ModuleList([EdeBlock(cfg, k) for k in cfg.kernel_sizes])
        self.agg = nn.Linear(cfg.embedding_dim(), cfg.descriptor_dim)

    def forward(self, x: torch.Tensor, trace: List = None) -> torch.Tensor:
        """x [B, C, D', L] -> [B, d], unit L2 norm. `trace` gets {"lgf": V, "daa": V~} per bank."""
        cfg = self.cfg
        if tuple(x.shape[1:]) != (cfg.channels, cfg.depth_bins, cfg.length):
            raise ValueError(f"EDENet: input {tuple(x.shape)}, expected "
                             f"[B, {cfg.channels}, {cfg.depth_bins}, {cfg.length}]")
        if cfg.pool_depth > 1 or cfg.pool_time > 1:
            x = F.avg_pool2d(x, (cfg.pool_depth, cfg.pool_time))
        x = F.conv2d(x, self.compress.view(cfg.compressed_channels, cfg.channels, 1, 1))
        eta = torch.cat([b(x, trace) for b in self.blocks], dim=1)
        return F.normalize(torch.sigmoid(self.agg(eta)), dim=1)

    def export_tensors(self) -> Dict[str, torch.Tensor]:
        """Named tensors in file order, positive quantities as values (not logs)."""
        out = {"compress": self.compress}
        for b, blk in enumerate(self.blocks):
            p = f"bank{b}."
            out[p + "mix"] = blk.bank.mix
            if self.cfg.filter == "gabor":
                out[p + "lambda"] = blk.bank.log_lambda.exp()
                out[p + "gamma"] = blk.bank.log_gamma.exp()
                out[p + "phi"] = blk.bank.phi
                out[p + "sigma"] = blk.bank.log_sigma.exp()
            else:
                out[p + "kernel"] = blk.bank.weight
            if blk.daa is not None:
                out[p + "daa.f1"] = blk.daa.f1
                out[p + "daa.f2"] = blk.daa.f2
            out[p + "si.w1"] = blk.si.w1.weight
            out[p + "si.b1"] = blk.si.w1.bias
            out[p + "si.w2"] = blk.si.w2.weight
            out[p + "si.b2"] = blk.si.w2.bias
        out["agg.weight"] = self.agg.weight
        out["agg.bias"] = self.agg.bias
        return {k: v.detach().float().contiguous() for k, v in out.items()}

    @torch.no_grad()
    def import_tensors(self, tensors: Dict[str, torch.Tensor]) -> None:
        """Inverse of export_tensors (shapes must match exactly)."""
        mine = self.export_tensors()
        if set(mine) != set(tensors):
            raise ValueError(f"tensor names differ: missing {sorted(set(mine) - set(tensors))}, "
                             f"extra {sorted(set(tensors) - set(mine))}")
        for k, v in tensors.items():
            if tuple(v.shape) != tuple(mine[k].shape):
                raise ValueError(f"tensor {k}: shape {tuple(v.shape)}, expected {tuple(mine[k].shape)}")
        self.compress.copy_(tensors["compress"])
        for b, blk in enumerate(self.blocks):
            p = f"bank{b}."
            blk.bank.mix.copy_(tensors[p + "mix"])
            if self.cfg.filter == "gabor":
                blk.bank.log_lambda.copy_(tensors[p + "lambda"].log())
                blk.bank.log_gamma.copy_(tensors[p + "gamma"].log())
                blk.bank.phi.copy_(tensors[p + "phi"])
                blk.bank.log_sigma.copy_(tensors[p + "sigma"].log())
            else:
                blk.bank.weight.copy_(tensors[p + "kernel"])
            if blk.daa is not None:
                blk.daa.f1.copy_(tensors[p + "daa.f1"])
                blk.daa.f2.copy_(tensors[p + "daa.f2"])
            blk.si.w1.weight.copy_(tensors[p + "si.w1"])
            blk.si.w1.bias.copy_(tensors[p + "si.b1"])
            blk.si.w2.weight.copy_(tensors[p + "si.w2"])
            blk.si.w2.bias.copy_(tensors[p + "si.b2"])
        self.agg.weight.copy_(tensors["agg.weight"])
        self.agg.bias.copy_(tensors["agg.bias"])
