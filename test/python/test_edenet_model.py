"""EDENet reference model: the paper's equations (zero-DC Gabor kernels, fixed theta),
shapes, unit-norm output, the ablation variants, the 'valid' time axis that makes the
incremental forward exact, the MAC count, and the weights file round trip / rejection."""
import math
import os
import struct

import numpy as np
import pytest
import torch

from edenet_localization.defaults import preprocess_defaults
from edenet_localization.edenet.config import EdenetConfig
from edenet_localization.edenet.macs import count_macs
from edenet_localization.edenet.model import EDENet, gabor_kernels
from edenet_localization.edenet.weights_io import load_model, read_weights, write_weights
from fixtures import randomize_weights


def model_for(seed=0, **kw):
    torch.manual_seed(seed)
    return randomize_weights(EDENet(EdenetConfig(**kw)), seed).eval()


def test_gabor_kernel_matches_the_formula_by_hand():
    # K = 3, theta = 0, lambda = 4: cos(2 pi i / 4) vanishes at i = +-1, so only the middle
    # row is non-zero before DC removal: LG(0, j) = -exp(-j^2 / (2 sigma^2)).
    one = torch.ones(1)
    g = gabor_kernels(3, torch.zeros(1), 4 * one, 0.5 * one, 0 * one, one)[0].double()
    e1 = math.exp(-0.5)
    mean = -(1 + 2 * e1) / 9
    assert g[1, 1].item() == pytest.approx(-1 - mean, abs=1e-6)
    assert g[1, 0].item() == pytest.approx(-e1 - mean, abs=1e-6)
    assert g[0, 1].item() == pytest.approx(-mean, abs=1e-6)


def test_bank_kernels_are_zero_mean_and_quarter_turn_is_transpose():
    m = model_for(directions=8)
    for blk in m.blocks:
        k = blk.bank.kernels()
        assert k.sum(dim=(1, 2)).abs().max().item() < 1e-5
        assert k.abs().max().item() > 1e-2
    th = torch.tensor([0.0, math.pi / 2])
    g = gabor_kernels(9, th, torch.full((2,), 4.0), torch.full((2,), 0.6), torch.full((2,), 0.3),
                      torch.tensor([2.0]))
    assert torch.allclose(g[1], g[0].t(), atol=1e-6)


def test_theta_is_a_fixed_buffer_k_pi_over_n():
    m = model_for(directions=16)
    names = dict(m.named_parameters())
    assert not any("theta" in n for n in names)
    theta = m.blocks[0].bank.theta
    assert "blocks.0.bank.theta" in dict(m.named_buffers())
    assert torch.allclose(theta, torch.arange(16) * math.pi / 16)
    opt = torch.optim.SGD(m.parameters(), lr=0.1)
    lam0 = m.blocks[0].bank.log_lambda.detach().clone()
    m(torch.randn(2, 11, 64, 100)).sum().backward()
    for p in ("log_lambda", "log_gamma", "phi", "log_sigma"):
        assert getattr(m.blocks[0].bank, p).grad.abs().sum() > 0, p
    opt.step()
    assert torch.equal(m.blocks[0].bank.theta, theta)
    assert not torch.equal(m.blocks[0].bank.log_lambda, lam0)


def test_shapes_and_unit_norm():
    m = model_for()
    trace = []
    out = m(torch.randn(3, 11, 64, 100), trace)
    assert out.shape == (3, 256)
    assert torch.allclose(out.norm(dim=1), torch.ones(3), atol=1e-6)
    for t, k in zip(trace, [15, 9, 5]):
        assert t["lgf"].shape == (3, 16, 32, 50 - k + 1)
    assert m.cfg.embedding_dim() == 8 * 8 * (9 + 10 + 11)
    with pytest.raises(ValueError, match="expected"):
        m(torch.randn(1, 11, 64, 99))


def test_ablation_variants_build_and_differ():
    x = torch.randn(2, 11, 64, 100)
    base, conv, nodaa = model_for(), model_for(filter="conv"), model_for(daa=False)
    names = lambda m: {n for n, _ in m.named_parameters()}  # noqa: E731
    assert "blocks.0.bank.weight" in names(conv) and "blocks.0.bank.log_lambda" not in names(conv)
    assert not any(".daa." in n for n in names(nodaa)) and any(".daa." in n for n in names(base))
    outs = [m(x) for m in (base, conv, nodaa)]
    for o in outs:
        assert torch.allclose(o.norm(dim=1), torch.ones(2), atol=1e-6)
    assert (outs[0] - outs[1]).abs().max() > 1e-3 and (outs[0] - outs[2]).abs().max() > 1e-3
    # Without DAA, V~ is V; with it, V~ = (1 + T) V with T in (0, 1).
    t_no, t_yes = [], []
    nodaa(x, t_no)
    base(x, t_yes)
    assert torch.equal(t_no[0]["lgf"], t_no[0]["daa"])
    ratio = t_yes[0]["daa"] / t_yes[0]["lgf"]
    assert ratio.min() > 1.0 and ratio.max() < 2.0


def test_valid_time_axis_a_new_column_changes_only_the_newest_outputs():
    m = model_for(pool_time=1)
    x = torch.randn(1, 11, 64, 101)
    t_old, t_new = [], []
    with torch.no_grad():
        m(x[..., :100], t_old)
        m(x[..., 1:], t_new)
    for a, b in zip(t_old, t_new):
        assert torch.allclose(a["lgf"][..., 1:], b["lgf"][..., :-1], atol=1e-5)
        assert (a["lgf"][..., -1] - b["lgf"][..., -1]).abs().max() > 1e-3


def test_count_macs_by_hand():
    cfg = EdenetConfig(channels=2, depth_bins=4, length=8, pool_depth=1, pool_time=1,
                       compressed_channels=1, kernel_sizes=[3], directions=2, daa_reduction=2,
                       si_channels=1, si_kernel1=1, si_kernel2=1, si_pool_depth=2, si_pool_time=2,
                       descriptor_dim=3)
    # compress 1*2*4 = 8 and mix 2*1*4 = 8 per column; LGF 2*4*9 = 72 per column, W = 6;
    # global: DAA 2*2*1, W1 1*2*4*6 = 48, W2 1*1*(2*3) = 6, aggregation 6*3 = 18.
    macs = count_macs(cfg)
    assert macs["lgf_column"] == 72 and macs["lgf_window"] == 432
    assert macs["global"] == 4 + 48 + 6 + 18
    assert macs["column"] == 8 + 8 + 72 + 76
    assert macs["window"] == 16 * 8 + 432 + 76
    default = count_macs(EdenetConfig())
    assert (default["window"], default["column"]) == (7993472, 1315072)  # as docs/edenet.md


def test_config_rejects_what_the_engine_cannot_run_exactly():
    with pytest.raises(ValueError, match="multiple of pool_time"):
        EdenetConfig(length=101).validate()
    with pytest.raises(ValueError, match="odd"):
        EdenetConfig(kernel_sizes=[14]).validate()
    with pytest.raises(ValueError, match="unknown keys"):
        EdenetConfig.from_dict({"channels": 11, "chanels": 3})


def test_weights_file_round_trip(tmp_path):
    m = model_for(filter="gabor")
    path = str(tmp_path / "w.edenet")
    fp = write_weights(path, m, preprocess_defaults(), meta={"note": "test"})
    loaded, header = load_model(path)
    x = torch.randn(2, 11, 64, 100)
    with torch.no_grad():
        assert torch.allclose(loaded(x), m(x), atol=1e-6)
    assert header["input_shape"] == [11, 64, 100]
    assert header["preprocess"]["time_zero_mode"] == "first_break_common"
    assert header["arch"] == m.cfg.to_dict()
    assert open(path, "rb").read()[-32:].hex() == fp
    assert not [f for f in os.listdir(tmp_path) if ".tmp" in f]  # atomic write left nothing


def test_weights_file_carries_the_agc_and_reads_it_as_off_where_absent(tmp_path):
    """An export's canonical text names the AGC only when it is on: weights written from one
    without it say it was off; weights trained with it carry window and cap."""
    m = model_for(filter="gabor")
    pre = preprocess_defaults()
    without = {k: v for k, v in pre.items() if k not in ("agc_window_ns", "agc_max_gain")}
    write_weights(str(tmp_path / "old.edenet"), m, without)
    _, header = load_model(str(tmp_path / "old.edenet"))
    assert header["preprocess"]["agc_window_ns"] == 0.0
    assert header["preprocess"]["agc_max_gain"] == pre["agc_max_gain"]
    write_weights(str(tmp_path / "agc.edenet"), m, dict(pre, agc_window_ns=20.0, agc_max_gain=3.0))
    _, header = load_model(str(tmp_path / "agc.edenet"))
    assert (header["preprocess"]["agc_window_ns"], header["preprocess"]["agc_max_gain"]) == (20.0, 3.0)


def test_weights_file_rejections(tmp_path):
    m = model_for(descriptor_dim=8)
    path = str(tmp_path / "w.edenet")
    write_weights(path, m, preprocess_defaults())
    good = open(path, "rb").read()

    def fails(data, pattern):
        p = tmp_path / "bad.edenet"
        p.write_bytes(data)
        with pytest.raises(ValueError, match=pattern):
            read_weights(str(p))

    for cut in (0, 20, len(good) // 3, len(good) - 1):
        fails(good[:cut], "truncated")
    flipped = bytearray(good)
    flipped[len(good) - 100] ^= 1
    fails(bytes(flipped), "fingerprint mismatch")
    header_byte = bytearray(good)  # a header that is not even text is named, not parsed
    header_byte[20] = 0xFF
    fails(bytes(header_byte), "fingerprint mismatch")
    fails(good[:8] + struct.pack("<I", 2) + good[12:], "format version 2")
    fails(b"NOTEDENE" + good[8:], "bad magic")
    pre = preprocess_defaults()
    del pre["gain_max"]
    with pytest.raises(ValueError, match="missing keys \\['gain_max'\\]"):
        write_weights(path, m, pre)
    with pytest.raises(ValueError, match="depth bins"):
        write_weights(path, m, preprocess_defaults(depth_bins=32))
