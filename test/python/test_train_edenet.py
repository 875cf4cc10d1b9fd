"""train_edenet.py end to end on two tiny surveys of the same road: its loss falls, it
validates, checkpoints, and writes a weights file that the C++ engine runs to the same
descriptors as PyTorch."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from test_windows_export import ROOT, export, write_survey
from tools import build_dir, devel_tool

from edenet_localization.edenet import training
from edenet_localization.edenet.weights_io import load_model
from edenet_localization.evaluation import metrics


def survey_windows(tmp_path, world_name, names):
    """Two surveys of one world (2 and 2.5 m/s, 8 s) exported as window files; their paths."""
    world = tmp_path / world_name
    world.mkdir()
    files = []
    for name, speed in zip(names, (2.0, 2.5)):
        bag = str(world / f"{name}.bag")
        write_survey(bag, speed=speed, seconds=8.0)
        out = tmp_path / name
        out.mkdir()
        wf, _ = export(out, bag, "window_spacing_m=0.05")
        files.append(wf.path)
    return files


def test_training_writes_weights_the_engine_runs(tmp_path):
    files = survey_windows(tmp_path, "world_7", ("map", "query"))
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
    from edenet_localization.edenet.windows import WindowFile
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


# --- validation radius, chance level, collapse warning, --init -------------------------


def test_chance_level_on_a_known_layout():
    # Map windows at x = 0..9 m; queries at 0 and 5; R = 1.5 m: 2 of 10 and 3 of 10 map
    # windows are within R, so chance recall@1 = (0.2 + 0.3) / 2 = 0.25. With the first
    # query's own run (map windows 0-4) left out: 0 of 5 and 3 of 10 -> 0.15; recall@2 then
    # (0 + 1 - 7/10 x 6/9) / 2 = 0.2667 (two distinct draws).
    map_xy = np.stack([np.arange(10.0), np.zeros(10)], axis=1)
    query_xy = np.array([[0.0, 0.0], [5.0, 0.0]])
    assert abs(metrics.chance_recall(query_xy, map_xy, 1.5, 1) - 0.25) < 1e-12
    allowed = np.ones((2, 10), bool)
    allowed[0, :5] = False
    assert abs(metrics.chance_recall(query_xy, map_xy, 1.5, 1, allowed) - 0.15) < 1e-12
    assert abs(metrics.chance_recall(query_xy, map_xy, 1.5, 2, allowed) - (1 - 0.7 * 6 / 9) / 2) < 1e-12


class _Layout:
    """A WindowSet stand-in: two runs (lines 0.2 m apart) of 30 windows, 0.5 m apart."""

    def __init__(self):
        x = np.tile(np.arange(30) * 0.5, 2)
        self.xy = np.stack([x, np.repeat([0.0, 0.2], 30)], axis=1)
        self.run = np.repeat([0, 1], 30)
        self.world = np.zeros(60, int)

    def batch(self, idx):
        # "windows" that encode their along-line position: a working descriptor
        return np.stack([np.full((1, 4, 4), self.xy[i, 0], np.float32) for i in idx])


class _Constant(torch.nn.Module):
    """A collapsed model: the same descriptor for every window."""
    cfg = type("cfg", (), {"descriptor_dim": 8})

    def forward(self, x):
        return torch.nn.functional.normalize(torch.ones(len(x), 8), dim=1)


class _Position(torch.nn.Module):
    """A working model: a descriptor that varies with the window's position."""
    cfg = type("cfg", (), {"descriptor_dim": 2})

    def forward(self, x):
        v = x.reshape(len(x), -1)[:, :1] / 15.0
        return torch.cat([torch.cos(v), torch.sin(v)], dim=1)


def test_collapse_warning_fires_on_a_constant_descriptor_model():
    layout, margin = _Layout(), 0.3
    idx = np.arange(60)
    scores = training.recall(_Constant(), layout, idx, idx, radii=(0.5,))
    # all distances tie: the first map window of the other line is retrieved for every query
    assert scores["chance_r@1_0.5m"] == pytest.approx(1 / 30)  # only the same x is within 0.5 m
    assert scores["r@1_0.5m"] <= scores["chance_r@1_0.5m"] + 0.02
    loss = float(training.triplet_loss(_Constant()(torch.zeros(4 * 6, 1)).view(4, 6, -1), margin))
    assert loss == pytest.approx(margin)
    warning = training.collapse_warning(loss, margin, scores, (0.5,))
    assert warning and "collapse" in warning and "chance" in warning
    good = training.recall(_Position(), layout, idx, idx, radii=(0.5,))
    assert good["r@1_0.5m"] == 1.0  # the other line's window at the same x
    assert training.collapse_warning(0.05, margin, good, (0.5,)) is None
    assert training.collapse_warning(loss, margin, good, (0.5,)) is None  # recall far above chance


def test_a_retrieval_in_another_world_is_wrong_wherever_its_coordinates_lie():
    # Two sites whose survey grids both start at 0, 0 (world 0: runs 0, 1; world 1: runs 2,
    # 3, the same positions). The position model ties every window at the same x; the stable
    # order retrieves the lowest-numbered other run: world 1's queries get world 0's run 0,
    # at the right local x, in the wrong place.
    layout = _Layout()
    layout.xy, layout.run = np.concatenate([layout.xy, layout.xy]), np.concatenate([layout.run, layout.run + 2])
    layout.world = np.repeat([0, 1], 60)
    layout.batch = lambda idx: np.stack([np.full((1, 4, 4), layout.xy[i, 0], np.float32) for i in idx])
    idx = np.arange(120)
    scores = training.recall(_Position(), layout, idx, idx, radii=(0.5,), ks=(1, 5))
    assert scores["r@1_0.5m"] == 0.5 and scores["r@5_0.5m"] == 1.0
    assert scores["chance_r@1_0.5m"] == pytest.approx(1 / 90)  # 1 of 90 windows of other runs


def test_near_places_are_the_other_runs_windows_in_the_ring():
    # Two lines 0.2 m apart, windows every 0.5 m; window 10 of line 0 sits at x = 5. Its ring
    # (3, 10] m holds line 1's windows whose distance sqrt(dx^2 + 0.04) lies in it: dx = 3
    # (3.007 > 3) to dx = 9.5 on each side, clipped at the line's ends x = 0 and 14.5 ->
    # x in {0, .., 2} and {8, .., 14.5}: 5 + 14 windows; none of its own line.
    from edenet_localization.edenet.training_data import NearPlaces
    layout = _Layout()
    ring = NearPlaces(layout, 3.0, 10.0).of(10)
    assert set(layout.run[ring]) == {1}
    assert sorted(layout.xy[ring, 0]) == [0.0, 0.5, 1.0, 1.5, 2.0] + list(np.arange(8.0, 14.6, 0.5))
    other_world = _Layout()
    other_world.world = np.repeat([0, 1], 30)  # the other line is another site: nothing near
    assert len(NearPlaces(other_world, 3.0, 10.0).of(10)) == 0
    with pytest.raises(ValueError, match="r_min < r_max"):
        NearPlaces(layout, 3.0, 3.0)


def test_init_reproduces_the_loaded_weights_descriptors_at_step_0(tmp_path):
    from edenet_localization.edenet.config import EdenetConfig
    from fixtures import randomize_weights
    from edenet_localization.edenet.model import EDENet
    from edenet_localization.defaults import preprocess_defaults
    from edenet_localization.edenet.weights_io import write_weights
    files = survey_windows(tmp_path, "world_3", ("a", "b"))
    from edenet_localization.edenet.windows import WindowFile
    wf = WindowFile(files[1])
    c, d = wf.columns.shape[1:]
    init = randomize_weights(EDENet(EdenetConfig(channels=c, depth_bins=d, length=wf.length,
                                                 kernel_sizes=[9, 5], directions=8)), seed=5)
    init_path = str(tmp_path / "init.edenet")
    write_weights(init_path, init, preprocess_defaults(d), {"window_spacing_m": 0.05})
    weights = str(tmp_path / "tuned.edenet")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "train_edenet.py"),
                        "--train", *files, "--val-map", files[0], "--val-query", files[1], "--out", weights,
                        "--init", init_path, "--epochs", "1", "--steps-per-epoch", "0", "--batch", "2",
                        "--stride", "0.25", "--threads", "1", "--val-radii", "1", "0.5", "--select", "r@5_1m"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "step 0 (the --init weights)" in r.stdout and "(chance " in r.stdout
    tuned, header = load_model(weights)
    assert header["arch"]["kernel_sizes"] == [9, 5] and header["meta"]["selected_by"] == "r@5_1m"
    x = torch.from_numpy(np.stack([wf.window(int(e)) for e in wf.valid_ends()[:4]]))
    init.eval()
    tuned.eval()
    with torch.no_grad():
        np.testing.assert_array_equal(tuned(x).numpy(), init(x).numpy())
    log = json.load(open(str(tmp_path / "tuned.json")))
    assert "chance_r@1_1m" in log["history"][0]["val"] and "r@5_0.5m" in log["history"][0]["val"]


def test_polarity_flip_negates_the_window_and_is_off_by_default():
    from edenet_localization.edenet.augment import augment
    w = np.random.default_rng(1).normal(size=(3, 16, 20)).astype(np.float32)
    # The same seed with and without the flip (no additive noise: strength 0): every other
    # change draws the same numbers, so the flipped window is the negative of the other.
    always = augment(w, np.random.default_rng(7), strength=0.0, flip_polarity=1.0)
    rng = np.random.default_rng(7)
    rng.random()  # the flip's own draw
    never = augment(w, rng, strength=0.0)
    np.testing.assert_allclose(always, -never, atol=1e-5)
    # Off by default: the default draws nothing for it (the simulator recipe is unchanged).
    a, b = augment(w, np.random.default_rng(3)), augment(w, np.random.default_rng(3), flip_polarity=0.0)
    np.testing.assert_array_equal(a, b)
    flips = [np.sign(np.sum(augment(w, np.random.default_rng(s), strength=0.0, flip_polarity=0.5) * w))
             for s in range(200)]
    assert 70 < sum(f < 0 for f in flips) < 130


def test_a_resume_takes_the_new_learning_rate(tmp_path):
    """Resuming with a lower --lr anneals the run: the optimizer runs at it (the checkpoint's
    Adam state would otherwise bring back the old one) and says so."""
    files = survey_windows(tmp_path, "world_5", ("a", "b"))
    weights = str(tmp_path / "model.edenet")

    def train(epochs, lr, *extra):
        r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "train_edenet.py"),
                            "--train", *files, "--val-map", files[0], "--val-query", files[1], "--out", weights,
                            "--epochs", str(epochs), "--steps-per-epoch", "2", "--batch", "4", "--negatives", "1",
                            "--pool", "40", "--stride", "0.25", "--threads", "1", "--lr", str(lr), *extra],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr[-2000:]
        return r.stdout
    train(1, 1e-3)
    out = train(2, 1e-4, "--resume")
    assert "resumed at step 2 with --lr 0.0001 (the checkpoint's: 0.001)" in out, out
    saved = torch.load(weights + ".ckpt")
    assert saved["state"]["step"] == 4 and saved["state"]["epoch"] == 2
    assert [g["lr"] for g in saved["opt"]["param_groups"]] == [1e-4]


def test_augment_strength_scales_the_changes_and_zero_leaves_a_single_channel_window():
    from edenet_localization.edenet.augment import augment
    from edenet_localization.edenet.windows import normalize
    w = normalize(np.random.default_rng(2).normal(size=(1, 32, 40)).astype(np.float32))
    # One channel: no channel shift to draw; strength 0 stretches by 1, shifts by 0, adds no
    # gain, noise or interference, so the window comes back as it went in.
    np.testing.assert_allclose(augment(w, np.random.default_rng(5), strength=0.0), w, atol=1e-5)

    def change(strength):
        return np.mean([np.mean(np.abs(augment(w, np.random.default_rng(s), strength=strength) - w))
                        for s in range(60)])
    weak, default, strong = change(0.5), change(1.0), change(2.0)
    assert weak < default < strong, (weak, default, strong)


def test_augment_strength_out_of_range_is_refused_by_name():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "train_edenet.py"), "--train", "a.h5",
                        "--val-map", "a.h5", "--val-query", "a.h5", "--out", "w.edenet", "--augment-strength", "5"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "--augment-strength 5: must be in [0, 4]" in r.stderr, r.stderr


def test_a_world_on_its_own_input_trains_beside_the_others_and_is_listed(tmp_path):
    """--world-set: one world's bags exported with their own crop, trained with the others';
    the weights declare the common input and list the world's own in their meta. Runs of one
    world on two inputs are still refused."""
    from edenet_localization.edenet.training_data import WindowSet
    from edenet_localization.edenet.windows import WindowFile
    bags = []
    for world in ("site_a", "site_b"):
        (tmp_path / world).mkdir()
        for name, speed in (("l1", 2.0), ("l2", 2.5)):
            bags.append(str(tmp_path / world / f"{name}.bag"))
            write_survey(bags[-1], speed=speed, seconds=8.0)
    build = build_dir()
    weights, cache = str(tmp_path / "w.edenet"), tmp_path / "cache"
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "train_edenet.py"),
                        "--train", *bags, "--val-map", *bags, "--val-query", *bags, "--out", weights,
                        "--cache", str(cache), "--build", build, "--set", "window_spacing_m=0.05",
                        "--world-set", "site_b:crop_end_ns=20", "--epochs", "1", "--steps-per-epoch", "0",
                        "--batch", "2", "--stride", "0.25", "--threads", "1"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    _, header = load_model(weights)
    assert header["preprocess"]["crop_end_ns"] == 32.0  # site_a's: config/localizer.yaml's
    assert header["meta"]["world_inputs"] == {"site_b": ["crop_end_ns=20"]}
    crops = {w: WindowFile(str(cache / w / "l1.h5")).preprocessing()["crop_end_ns"] for w in ("site_a", "site_b")}
    assert float(crops["site_a"]) == 32.0 and float(crops["site_b"]) == 20.0
    mixed = [str(cache / "site_a" / "l1.h5"), str(cache / "site_b" / "l1.h5")]
    with pytest.raises(ValueError, match="disagree in window length or preprocessing: "):
        WindowSet(mixed)
    assert len(WindowSet(mixed, inputs_per_world=True)) > 0
    (tmp_path / "one").mkdir()
    for name, crop in (("x", 32), ("y", 20)):
        out = tmp_path / f"exp_{name}"
        out.mkdir()
        wf, _ = export(out, bags[0], "window_spacing_m=0.05", f"crop_end_ns={crop}")
        os.replace(wf.path, str(tmp_path / "one" / f"{name}.h5"))
    same_world = [str(tmp_path / "one" / "x.h5"), str(tmp_path / "one" / "y.h5")]
    with pytest.raises(ValueError, match="preprocessing within a world"):
        WindowSet(same_world, inputs_per_world=True)
