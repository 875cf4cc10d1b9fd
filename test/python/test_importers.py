#!/usr/bin/python3
"""import_gpr -> bag -> export_gpr -> numpy, checked against numpy's own reading of the
raw real files (np.fromfile), i.e. independently of the C++ readers.

Runs in the package environment (scripts/run_tests.sh wraps pytest in devel/env.sh), so
the tools are found under $CMAKE_PREFIX_PATH/lib/edenet_localization."""
import json
import os
import subprocess

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REAL = os.path.join(ROOT, "..", "shared", "data", "real")


def tool(name):
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        path = os.path.join(prefix, "lib", "edenet_localization", name)
        if os.access(path, os.X_OK):
            return path
    pytest.skip(name + " not built in any CMAKE_PREFIX_PATH prefix (run through devel/env.sh)")


def need_real():
    """Skip without ../shared/data/real (a user's clone); under CI=true that is a failure."""
    if not os.path.isfile(os.path.join(REAL, "README.md")):
        if os.environ.get("CI") == "true":
            pytest.fail("real GPR files not found at " + REAL + ", and CI=true requires them")
        pytest.skip("real GPR files not found at " + REAL)


def import_export(tmp_path, *args):
    bag = str(tmp_path / "run.bag")
    out = str(tmp_path / "arrays")
    subprocess.run([tool("import_gpr"), "--out", bag] + list(args), check=True, capture_output=True)
    subprocess.run([tool("export_gpr"), bag, out], check=True, capture_output=True)
    meta = json.load(open(os.path.join(out, "meta.json")))
    return np.load(os.path.join(out, "data.npy")), np.load(os.path.join(out, "stamps.npy")), meta, out


def test_dzt_sir3000_matches_numpy(tmp_path):
    need_real()
    path = os.path.join(REAL, "NSGeophysics_GPRPy", "GSSI", "FILE____032.DZT")
    data, stamps, meta, _ = import_export(tmp_path, path, "--keep-header-samples")
    raw = np.fromfile(path, dtype="<u2", offset=1024).reshape(-1, 512).astype(np.float32) - 32768
    assert data.shape == (1040, 1, 512)
    np.testing.assert_array_equal(data[:, 0, :], raw)
    assert meta["sample_interval_ns"] == pytest.approx(48.0 / 512)
    np.testing.assert_allclose(np.diff(stamps), 0.01, atol=1e-6)  # 100 scans/s


def test_dt1_matches_numpy(tmp_path):
    need_real()
    path = os.path.join(REAL, "NSGeophysics_GPRPy", "SnS_ComOffs", "XLINE00.DT1")
    data, _, meta, _ = import_export(tmp_path, path)
    rec = np.fromfile(path, dtype=np.uint8).reshape(531, 128 + 2 * 1500)
    raw = rec[:, 128:].copy().view("<i2").astype(np.float32)
    np.testing.assert_array_equal(data[:, 0, :], raw)
    assert meta["position_kind"] == "local"


def test_rd3_positions_exported(tmp_path):
    need_real()
    path = os.path.join(REAL, "dlilien_ImpDAR", "ten_col.rd3")
    data, _, meta, out = import_export(tmp_path, path)
    np.testing.assert_array_equal(data[:, 0, :], np.fromfile(path, dtype="<i2").reshape(10, 512))
    pos = np.load(os.path.join(out, "positions.npy"))
    assert pos.shape == (10, 5)
    np.testing.assert_array_equal(pos[:, 0], [0, 0, 0, 0, 0, 0, 1, 1, 1, 1])
    assert pos[6, 1] == pytest.approx(75.63203)
    assert meta["crs"] == "WGS84"


def test_grounded_npy_written_by_numpy(tmp_path):
    rng = np.random.default_rng(8)
    run = rng.integers(0, 256, size=(7, 369, 11), dtype=np.uint8)
    np.save(tmp_path / "run.npy", run)
    utm = np.zeros((7, 11, 2))
    utm[:, :, 0] = 330000.0 + np.arange(7)[:, None]             # driving east
    utm[:, :, 1] = 4690000.0 + (5 - np.arange(11))[None, :] * 0.15  # channel 0 north = left
    np.save(tmp_path / "run_UTM_point.npy", utm)
    data, stamps, meta, out = import_export(tmp_path, str(tmp_path / "run.npy"), "--sample-interval-ns", "0.1")
    np.testing.assert_array_equal(data, run.transpose(0, 2, 1).astype(np.float32))
    np.testing.assert_allclose(np.diff(stamps), 1 / 126.0, atol=1e-8)
    assert meta["channel_spacing_m"] == pytest.approx(0.15)
    pos = np.load(os.path.join(out, "positions.npy"))
    np.testing.assert_allclose(pos[:, 1], utm[:, 5, 0])
    np.testing.assert_allclose(pos[:, 4], 0.0, atol=1e-9)  # heading east


def test_failed_import_writes_nothing(tmp_path):
    bad = tmp_path / "bad.DZT"
    bad.write_bytes(b"\0" * 100)
    bag = tmp_path / "out.bag"
    r = subprocess.run([tool("import_gpr"), "--out", str(bag), str(bad)], capture_output=True, text=True)
    assert r.returncode == 1
    assert "bad.DZT" in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.DZT"]


def test_ipr_matches_numpy(tmp_path):
    need_real()
    path = os.path.join(REAL, "jhunziker_GPR_SEAL", "beach", "beach_0001_0.iprb")
    data, stamps, meta, out = import_export(tmp_path, path)
    raw = np.fromfile(path, dtype="<i4").reshape(-1, 351).astype(np.float32)
    assert data.shape == (834, 1, 351)
    np.testing.assert_array_equal(data[:, 0, :], raw)
    assert meta["sample_interval_ns"] == pytest.approx(109.688 / 351)
    pos = np.load(os.path.join(out, "positions.npy"))
    np.testing.assert_allclose(pos[:, 1], np.arange(834) * 0.018325, atol=1e-9)  # the wheel


def test_grid_folder_written_by_numpy(tmp_path):
    """Three ImpulseRadar lines written here with numpy -> one bag per line, line k at y = 0.2 k."""
    grid = tmp_path / "grid"
    grid.mkdir()
    rng = np.random.default_rng(3)
    lines = {}
    for k in (1, 2, 3):
        traces = rng.integers(-30000, 30000, size=(6 + k, 16), dtype=np.int16)
        lines[k] = traces
        traces.tofile(grid / ("survey_%03d_0.iprb" % k))
        (grid / ("survey_%03d_0.iprh" % k)).write_text(
            "DATA VERSION: 16\nSAMPLES: 16\nTIMEWINDOW: 8.0\nLAST TRACE: %d\nTRIG SOURCE: wheel\n"
            "DISTANCE INTERVAL: 0.05\nDATE: 2024-01-02\nSTART TIME: 10:00:00\nSTOP TIME: 10:00:10\n" % (6 + k))
    out = tmp_path / "bags"
    subprocess.run([tool("import_gpr"), "--grid", str(grid), "--line-spacing", "0.2", "--out", str(out)],
                   check=True, capture_output=True)
    for k, traces in lines.items():
        arrays = str(tmp_path / ("arrays%d" % k))
        subprocess.run([tool("export_gpr"), str(out / ("survey_%03d_0.bag" % k)), arrays], check=True, capture_output=True)
        np.testing.assert_array_equal(np.load(os.path.join(arrays, "data.npy"))[:, 0, :], traces.astype(np.float32))
        pos = np.load(os.path.join(arrays, "positions.npy"))
        np.testing.assert_allclose(pos[:, 1], np.arange(len(traces)) * 0.05, atol=1e-12)
        np.testing.assert_allclose(pos[:, 2], 0.2 * (k - 1), atol=1e-12)  # survey_001 is line 0
    assert (out / "lines.csv").read_text().count("\n") == 4
