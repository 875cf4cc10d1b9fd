"""train_edenet.py end to end on two tiny surveys of the same road: its loss falls, it
validates, checkpoints, and writes a weights file that the C++ engine runs to the same
descriptors as PyTorch."""
import json
import os
import subprocess
import sys

import numpy as np
import torch

from test_windows_export import ROOT, export, write_survey
from tools import devel_tool

sys.path.insert(0, os.path.join(ROOT, "scripts"))
from edenet.weights_io import load_model  # noqa: E402


def test_training_writes_weights_the_engine_runs(tmp_path):
    world = tmp_path / "world_7"
    world.mkdir()
    files = []
    for name, speed in (("map", 2.0), ("query", 2.5)):
        bag = str(world / f"{name}.bag")
        write_survey(bag, speed=speed, seconds=8.0)
        out = tmp_path / name
        out.mkdir()
        wf, _ = export(out, bag, "window_spacing_m=0.05")
        files.append(wf.path)
    weights = str(tmp_path / "model.edenet")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "train_edenet.py"),
                        "--train", *files, "--val-map", files[0], "--val-query", files[1],
                        "--out", weights, "--epochs", "3", "--steps-per-epoch", "6", "--batch", "4",
                        "--negatives", "1", "--pool", "40", "--stride", "0.25", "--threads", "1"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    log = json.load(open(str(tmp_path / "model.json")))
    history = log["history"]
    assert len(history) == 3 and "r@1_3m" in history[0]["val"]
    assert history[-1]["loss"] < history[0]["loss"], [h["loss"] for h in history]  # it learns
    assert os.path.exists(str(tmp_path / "model.png")) and os.path.exists(weights + ".ckpt")

    model, header = load_model(weights)
    assert header["preprocess"]["depth_bins"] == 64 and header["meta"]["window_spacing_m"] == 0.05
    model.eval()
    from edenet.windows import WindowFile
    wf = WindowFile(files[1])
    x = np.stack([wf.window(int(e)) for e in wf.valid_ends()[:3]]).astype("<f4")
    x.tofile(str(tmp_path / "in.bin"))
    run = subprocess.run([devel_tool("edenet_forward"), weights, str(tmp_path / "in.bin"),
                          str(tmp_path / "out.bin")], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    cpp = np.fromfile(str(tmp_path / "out.bin"), "<f4").reshape(3, -1)
    with torch.no_grad():
        ref = model(torch.from_numpy(x)).numpy()
    np.testing.assert_allclose(cpp, ref, atol=1e-4)
