"""The C++ engine (edenet_forward) equals the PyTorch reference to 1e-4 for every variant:
descriptors of whole windows, each bank's LGF and DAA outputs, the incremental
(streaming) forward against PyTorch on the z-scored windows, and the localizer's fused
descriptor (EDENet and DEC, --dec-weight) against the evaluation's Fused method."""
import os
import subprocess

import numpy as np
import pytest
import torch

from edenet_localization.defaults import preprocess_defaults
from edenet_localization.edenet.config import EdenetConfig
from edenet_localization.edenet.model import EDENet
from edenet_localization.edenet.weights_io import write_weights
from edenet_localization.edenet.windows import normalize, zscore_window
from edenet_localization.evaluation.methods.fused import Fused
from fixtures import Windows, randomize_weights

TOL = 1e-4
VARIANTS = {
    "gabor_daa": {},
    "plain_conv": {"filter": "conv"},
    "no_daa": {"daa": False},
    "paper_squeeze_si3_pool4": {"daa_squeeze": "mean", "si_kernel1": 3, "pool_time": 4,
                                "kernel_sizes": [7, 3]},
}


def find_tool() -> str:
    """edenet_forward from the devel space: $EDENET_FORWARD, else each CMAKE_PREFIX_PATH
    entry's lib/edenet_localization/ (run_tests.sh runs pytest inside devel/env.sh)."""
    explicit = os.environ.get("EDENET_FORWARD")
    candidates = [explicit] if explicit else []
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        if prefix:
            candidates.append(os.path.join(prefix, "lib", "edenet_localization", "edenet_forward"))
    for c in candidates:
        if c and os.access(c, os.X_OK):
            return c
    pytest.fail("edenet_forward not found (looked in: " + ", ".join(candidates or ["<none>"]) +
                "); build it and run inside build*/devel/env.sh, or set EDENET_FORWARD")


def run_tool(*args):
    r = subprocess.run([find_tool(), *args], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, f"edenet_forward failed: {r.stderr}"


def make_model(variant: str, seed: int = 7) -> EDENet:
    torch.manual_seed(seed)
    model = EDENet(EdenetConfig(**VARIANTS[variant])).eval()
    return randomize_weights(model, seed)


def to_engine_layout(v: torch.Tensor) -> np.ndarray:
    """[B, n, D'p, W] -> [B][x][y][k] as the engine dumps it."""
    return v.detach().permute(0, 3, 2, 1).contiguous().numpy()


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_full_forward_and_intermediates_match(variant, tmp_path):
    model = make_model(variant)
    cfg = model.cfg
    wpath = str(tmp_path / "w.edenet")
    write_weights(wpath, model, preprocess_defaults(cfg.depth_bins))
    rng = np.random.default_rng(3)
    windows = rng.standard_normal((3, cfg.channels, cfg.depth_bins, cfg.length)).astype(np.float32)
    windows[1] += np.sin(np.arange(cfg.length) * 0.2).astype(np.float32)  # some structure
    (tmp_path / "in.bin").write_bytes(windows.tobytes())
    run_tool(wpath, str(tmp_path / "in.bin"), str(tmp_path / "out.bin"), "--dump", str(tmp_path / "d"))
    trace = []
    with torch.no_grad():
        ref = model(torch.from_numpy(windows), trace).numpy()
    got = np.fromfile(tmp_path / "out.bin", dtype="<f4").reshape(ref.shape)
    assert np.abs(got - ref).max() < TOL
    assert np.abs(ref[0] - ref[2]).max() > 1e-3, "descriptors do not depend on the input"
    for b, t in enumerate(trace):
        for key in ("lgf", "daa"):
            want = to_engine_layout(t[key])
            dumped = np.fromfile(tmp_path / f"d.{key}{b}.bin", dtype="<f4").reshape(want.shape)
            scale = max(1.0, np.abs(want).max())
            assert np.abs(dumped - want).max() < TOL * scale, f"bank {b} {key}"
    if not cfg.daa:
        assert all(np.array_equal(t["lgf"].numpy(), t["daa"].numpy()) for t in trace)


@pytest.mark.parametrize("variant", ["gabor_daa", "plain_conv", "paper_squeeze_si3_pool4"])
def test_incremental_stream_matches_reference_on_zscored_windows(variant, tmp_path):
    model = make_model(variant, seed=11)
    cfg = model.cfg
    wpath = str(tmp_path / "w.edenet")
    write_weights(wpath, model, preprocess_defaults(cfg.depth_bins))
    rng = np.random.default_rng(5)
    steps = cfg.length + 9
    cols = (2.5 + 1.5 * rng.standard_normal((steps, cfg.channels, cfg.depth_bins))).astype(np.float32)
    (tmp_path / "cols.bin").write_bytes(cols.tobytes())
    run_tool(wpath, str(tmp_path / "cols.bin"), str(tmp_path / "out.bin"), "--stream")
    windows = np.stack([zscore_window(cols[t - cfg.length + 1:t + 1]) for t in range(cfg.length - 1, steps)])
    with torch.no_grad():
        ref = model(torch.from_numpy(windows)).numpy()
    got = np.fromfile(tmp_path / "out.bin", dtype="<f4").reshape(ref.shape)
    assert np.abs(got - ref).max() < TOL


class Torch:
    """The PyTorch model as an evaluation method on windows in memory."""
    name = "torch"

    def __init__(self, model):
        self.model = model

    def features(self, ws, idx):
        with torch.no_grad():
            return self.model(torch.from_numpy(ws.batch(idx))).numpy()


@pytest.mark.parametrize("normalization", ["zscore", "none"])
def test_fused_stream_matches_the_evaluation_fusion(normalization, tmp_path):
    model = make_model("gabor_daa", seed=13)
    cfg = model.cfg
    wpath = str(tmp_path / "w.edenet")
    write_weights(wpath, model, dict(preprocess_defaults(cfg.depth_bins), normalization=normalization))
    rng = np.random.default_rng(9)
    steps = cfg.length + 6
    # An offset, depth bands of different energy and echoes that move along the track:
    # every DEC cell differs, and the z-score's offset must cancel as in the reference.
    depth = np.linspace(0.3, 3.0, cfg.depth_bins, dtype=np.float32)[None, None, :]
    track = np.sin(np.arange(steps) * 0.13).astype(np.float32)[:, None, None]
    cols = (2.5 + depth * (1.0 + track) + rng.standard_normal((steps, cfg.channels, cfg.depth_bins))).astype(np.float32)
    (tmp_path / "cols.bin").write_bytes(cols.tobytes())
    windows = np.stack([normalize(np.ascontiguousarray(cols[t - cfg.length + 1:t + 1].transpose(1, 2, 0)), normalization)
                        for t in range(cfg.length - 1, steps)])
    for w in (0.3, 0.8):
        run_tool(wpath, str(tmp_path / "cols.bin"), str(tmp_path / "out.bin"), "--stream", "--dec-weight", str(w))
        ref = Fused(Torch(model), w).features(Windows(windows), np.arange(len(windows)))
        got = np.fromfile(tmp_path / "out.bin", dtype="<f4").reshape(ref.shape)
        assert ref.shape[1] == cfg.descriptor_dim + 8 * 25
        assert np.abs(got - ref).max() < TOL, (w, np.abs(got - ref).max())
        assert np.abs(ref[0, cfg.descriptor_dim:] - ref[-1, cfg.descriptor_dim:]).max() > 1e-3, "DEC ignores the input"


def test_engine_refuses_corrupted_file(tmp_path):
    model = make_model("gabor_daa")
    wpath = tmp_path / "w.edenet"
    write_weights(str(wpath), model, preprocess_defaults())
    data = bytearray(wpath.read_bytes())
    data[len(data) // 2] ^= 0x10
    wpath.write_bytes(bytes(data))
    (tmp_path / "in.bin").write_bytes(np.zeros(11 * 64 * 100, np.float32).tobytes())
    r = subprocess.run([find_tool(), str(wpath), str(tmp_path / "in.bin"), str(tmp_path / "o.bin")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1
    assert str(wpath) in r.stderr and "fingerprint mismatch" in r.stderr
