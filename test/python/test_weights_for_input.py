"""weights_for_input.py: the same tensors declared for another input. Known answers: the new
header holds the changed values and every other key as before, the C++ engine gives the
same descriptors from both files (the forward pass does not read the preprocessing), the
fingerprints differ, and every refusal names the key and leaves no file."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

from edenet_localization.edenet.weights_io import read_weights
from tools import build_dir, devel_tool, load_script

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE = ROOT / "config" / "weights" / "edenet_real_v1.edenet"


@pytest.fixture(scope="module")
def tool():
    return load_script(str(ROOT / "scripts" / "weights_for_input.py"))


def forward(weights, windows, tmp_path):
    src, out = tmp_path / "in.bin", tmp_path / "out.bin"
    windows.astype("<f4").tofile(src)
    r = subprocess.run([devel_tool("edenet_forward"), str(weights), str(src), str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return np.fromfile(out, dtype="<f4")


def test_the_copy_declares_the_new_input_and_describes_alike(tool, tmp_path, capsys):
    out = tmp_path / "seal.edenet"
    assert tool.main([str(SOURCE), str(out), "--set", "crop_end_ns=40", "--set", "background_window=300",
                      "--set", "window_spacing_m=0.02", "--build", build_dir()]) == 0
    assert "fingerprint" in capsys.readouterr().out
    h0, t0 = read_weights(str(SOURCE))
    h1, t1 = read_weights(str(out))
    assert h1["preprocess"]["crop_end_ns"] == 40.0 and h1["preprocess"]["background_window"] == 300
    assert isinstance(h1["preprocess"]["background_window"], int)
    assert {k: v for k, v in h1["preprocess"].items() if k not in ("crop_end_ns", "background_window")} == \
        {k: v for k, v in h0["preprocess"].items() if k not in ("crop_end_ns", "background_window")}
    assert h1["meta"]["window_spacing_m"] == 0.02
    assert h1["meta"]["input_redeclared"]["from"] == SOURCE.read_bytes()[-32:].hex()
    assert out.read_bytes()[-32:] != SOURCE.read_bytes()[-32:]
    assert all(np.array_equal(t0[k].numpy(), t1[k].numpy()) for k in t0)
    c, d, length = h0["input_shape"]
    windows = np.random.default_rng(3).standard_normal((2, c, d, length)).astype(np.float32)
    np.testing.assert_array_equal(forward(SOURCE, windows, tmp_path), forward(out, windows, tmp_path))


@pytest.mark.parametrize("change, message", [
    ("depth_bins=32", "depth_bins: the model's input height"),
    ("crop_end=40", "crop_end: not a preprocessing key"),
    ("crop_end_ns=forty", "crop_end_ns=forty: not a number"),
    ("crop_end_ns=-4", "crop_end_ns = -4: must be > crop_start_ns"),  # the C++ engine's own check
    ("window_spacing_m=0", "window_spacing_m=0: must be > 0"),
])
def test_a_bad_change_is_named_and_leaves_no_file(tool, tmp_path, capsys, change, message):
    out = tmp_path / "bad.edenet"
    assert tool.main([str(SOURCE), str(out), "--set", change, "--build", build_dir()]) == 1
    err = capsys.readouterr().err
    assert message in err, err
    assert os.listdir(tmp_path) == []


def test_a_corrupted_source_is_refused(tool, tmp_path, capsys):
    src = tmp_path / "src.edenet"
    data = bytearray(SOURCE.read_bytes())
    data[100] ^= 0xFF
    src.write_bytes(bytes(data))
    assert tool.main([str(src), str(tmp_path / "out.edenet"), "--set", "crop_end_ns=40", "--build", build_dir()]) == 1
    assert "fingerprint mismatch" in capsys.readouterr().err
    assert os.listdir(tmp_path) == ["src.edenet"]
