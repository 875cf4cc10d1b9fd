"""The committed weights (the default, the cmu sensor's, the two ablations, the real-ground
ones): small, consistent with the shipped configuration (plus their overlay), trained, and run
by the C++ engine (full and incremental) to PyTorch's descriptors within 1e-4."""
import os
import subprocess

import numpy as np
import pytest
import torch
import yaml

from tools import devel_tool

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from edenet_localization.defaults import PREPROCESS_KEYS
from edenet_localization.edenet.weights_io import load_model
from edenet_localization.edenet.windows import zscore_window

# file -> input channels (grounded: the 11-channel array; cmu, real: one channel)
COMMITTED = {"edenet_grounded_v2.edenet": 11, "edenet_grounded_v1.edenet": 11, "edenet_cmu_v2.edenet": 1,
             "edenet_cmu_v1.edenet": 1,
             "edenet_grounded_conv_v1.edenet": 11, "edenet_grounded_nodaa_v1.edenet": 11,
             "edenet_real_v1.edenet": 1}
# The overlay a file's preprocessing is the shipped one's plus (none: config/localizer.yaml alone).
OVERLAY = {"edenet_real_v1.edenet": "localizer_real.yaml", "edenet_grounded_v1.edenet": "localizer_grounded_v1.yaml"}
# What training bought, on each file's own validation: an untrained model scores ~0.04 at
# r@1_3m (simulated worlds); the cmu weights, the real ones' start, scored 0.60 at r@1_0.5m.
TRAINED = {"edenet_real_v1.edenet": ("r@1_0.5m", 0.8)}


def test_every_committed_weights_file_is_checked():
    shipped = {f for f in os.listdir(os.path.join(ROOT, "config", "weights")) if f.endswith(".edenet")}
    assert shipped == set(COMMITTED)


@pytest.mark.parametrize("name", sorted(COMMITTED))
def test_weights_are_small_trained_and_match_the_shipped_preprocessing(name):
    WEIGHTS = os.path.join(ROOT, "config", "weights", name)
    assert os.path.getsize(WEIGHTS) <= 10 * 1024 * 1024
    _, header = load_model(WEIGHTS)
    with open(os.path.join(ROOT, "config", "localizer.yaml")) as f:
        shipped = yaml.safe_load(f)
    if name in OVERLAY:
        with open(os.path.join(ROOT, "config", OVERLAY[name])) as f:
            shipped.update(yaml.safe_load(f))
    for key in PREPROCESS_KEYS:
        assert header["preprocess"][key] == shipped[key], key
    assert header["input_shape"] == [COMMITTED[name], 64, shipped["window_length"]]
    assert header["meta"]["window_spacing_m"] == shipped["window_spacing_m"]
    # Trained, not just initialised.
    metric, floor = TRAINED.get(name, ("r@1_3m", 0.15))
    assert header["meta"]["val"][metric] > floor


@pytest.mark.parametrize("name", sorted(COMMITTED))
def test_engine_runs_the_weights_like_pytorch(name, tmp_path):
    WEIGHTS = os.path.join(ROOT, "config", "weights", name)
    model, _ = load_model(WEIGHTS)
    model.eval()
    cfg = model.cfg
    rng = np.random.default_rng(3)
    steps = cfg.length + 5
    cols = (1.0 + 2.0 * rng.standard_normal((steps, cfg.channels, cfg.depth_bins))).astype(np.float32)
    windows = np.stack([zscore_window(cols[t - cfg.length + 1:t + 1]) for t in range(cfg.length - 1, steps)])
    with torch.no_grad():
        ref = model(torch.from_numpy(windows)).numpy()
    tool = devel_tool("edenet_forward")
    windows.astype("<f4").tofile(str(tmp_path / "win.bin"))
    cols.astype("<f4").tofile(str(tmp_path / "cols.bin"))
    for mode, src in (("full", "win.bin"), ("stream", "cols.bin")):
        args = [tool, WEIGHTS, str(tmp_path / src), str(tmp_path / f"{mode}.bin")]
        r = subprocess.run(args + (["--stream"] if mode == "stream" else []), capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        got = np.fromfile(str(tmp_path / f"{mode}.bin"), "<f4").reshape(ref.shape)
        assert np.abs(got - ref).max() < 1e-4, mode
