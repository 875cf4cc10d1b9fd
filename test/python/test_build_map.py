"""build_map end to end on a small survey: the map's descriptors equal what the PyTorch
model computes on the same windows exported by the scan core (map builder, training and
evaluation see identical windows); the file carries what the localizer will check; bad
arguments are named and leave no file behind."""
import hashlib
import os
import subprocess
import sys

import h5py
import numpy as np
import torch

from test_windows_export import ROOT, export, write_survey
from tools import devel_tool

sys.path.insert(0, os.path.join(ROOT, "scripts"))
from edenet.weights_io import load_model  # noqa: E402

WEIGHTS = os.path.join(ROOT, "config", "weights", "edenet_grounded_v1.edenet")
CONFIG = os.path.join(ROOT, "config", "localizer.yaml")


def build(bag, out, *extra):
    return subprocess.run([devel_tool("build_map"), "--bag", bag, "--weights", WEIGHTS, "--out", out,
                           "--config", CONFIG, "--quiet", *extra], capture_output=True, text=True)


def test_map_descriptors_equal_the_model_on_the_exported_windows(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, speed=2.0, seconds=8.0)
    out = str(tmp_path / "map.h5")
    r = build(bag, out, "--utm-zone", "19N", "--set", "window_spacing_m=0.05", "--stride-m", "0.5")
    assert r.returncode == 0, r.stderr
    with h5py.File(out, "r") as f:
        desc, east, stamp = f["descriptors"][:], f["easting"][:], f["stamp"][:]
        assert f.attrs["utm_zone"] == 19 and f.attrs["window_length"] == 100
        source = f.attrs["sources"].decode().strip()
        assert source == hashlib.sha256(open(bag, "rb").read()).hexdigest() + " " + bag
        model, _ = load_model(WEIGHTS)
        assert f.attrs["weights_fingerprint"].decode() == open(WEIGHTS, "rb").read()[-32:].hex()
    # 16 m driven, the first window full after 5 m, an entry every 0.5 m.
    assert 20 <= len(desc) <= 23
    np.testing.assert_allclose(np.diff(east), 0.5, atol=0.03)
    np.testing.assert_allclose(np.linalg.norm(desc, axis=1), 1.0, atol=1e-5)

    wf, _ = export(tmp_path, bag, "window_spacing_m=0.05")
    model.eval()
    for k in (0, len(desc) // 2, len(desc) - 1):
        end = int(np.argmin(np.abs(wf.stamp - stamp[k])))
        assert abs(wf.stamp[end] - stamp[k]) < 1e-6
        with torch.no_grad():
            ref = model(torch.from_numpy(wf.window(end)[None])).numpy()[0]
        np.testing.assert_allclose(desc[k], ref, atol=1e-4)


def test_bad_arguments_are_named_and_write_nothing(tmp_path):
    bag = str(tmp_path / "survey.bag")
    write_survey(bag, seconds=2.0)
    out = str(tmp_path / "map.h5")
    r = build(bag, out, "--set", "window_spacing_m=0.05")
    assert r.returncode == 1 and "--utm-zone" in r.stderr
    r = build(bag, out, "--utm-zone", "19N")  # the shipped config resamples by sweep count
    assert r.returncode == 1 and "trained with window_spacing_m = 0.05" in r.stderr
    r = build(bag, out, "--utm-zone", "19N", "--set", "window_spacing_m=0.05", "--set", "crop_end_ns=30")
    assert r.returncode == 1 and "crop_end_ns" in r.stderr  # preprocessing differs from training
    assert not os.path.exists(out)
