"""The real-grid benchmark's pieces on the shared recordings (../shared/data/real): the
flagogna geometry (odd lines walked back) and the GPR-O adjacent-line protocol through the
package's NCC. Skipped with a message when the recordings are absent; a failure under CI=true."""
import os

import numpy as np
import pytest
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from edenet_localization.evaluation import real_grids

SUITE = os.path.join(ROOT, "config", "suites", "real", "real_grids_v1.yaml")
REAL = os.path.join(ROOT, "..", "shared", "data", "real")


def need_real():
    if not os.path.isdir(REAL):
        if os.environ.get("CI") == "true":
            pytest.fail(f"{REAL} is missing, and CI=true needs the real recordings")
        pytest.skip(f"{REAL} is absent (the shared real recordings; not part of the repository)")


def test_flagogna_odd_lines_reversed_correlate_with_their_neighbours():
    need_real()
    site = yaml.safe_load(open(SUITE))["sites"]["flagogna"]

    def traces(k):
        path = os.path.join(REAL, site["file"].format(line=k))
        if site["reversed_lines"] == ("odd" if k % 2 else "even"):
            path = real_grids.reversed_copy(path, os.path.join(os.environ.get("TMPDIR", "/tmp"), "rg_test_rev"))
        raw = open(path, "rb").read()
        n = real_grids.trace_count(path)
        rec = len(raw) // n
        x = np.stack([np.frombuffer(raw[i * rec + 128:(i + 1) * rec], np.int16) for i in range(n)]).astype(float)
        x = x[:, 10:] - x[:, 10:].mean(0)
        return (x - x.mean(1, keepdims=True)) / (x.std(1, keepdims=True) + 1e-9)

    def at_positions(k):  # traces on the line's positions (the suite's geometry), 0.25 m grid
        pos = real_grids.line_positions(site, k, os.path.join(REAL, site["file"].format(line=k)), REAL)
        return {round(x / 0.25): t for (x, _), t in zip(pos, traces(k))}

    a, b = at_positions(2), at_positions(3)  # day 1 (train lines)
    common = sorted(set(a) & set(b))
    corr = np.mean([np.mean(a[i] * b[i]) for i in common])
    assert len(common) > 150 and corr > 0.7, corr  # 0.25 m apart: nearly the same ground


def test_hd_date_reads_line_3():
    need_real()
    site = yaml.safe_load(open(SUITE))["sites"]["flagogna"]
    assert real_grids.hd_date(os.path.join(REAL, site["file"].format(line=10))) == "10/08/2011"
    assert real_grids.hd_date(os.path.join(REAL, site["file"].format(line=67))) == "10/09/2011"


def test_an_impulseradar_line_counts_its_traces_from_the_header():
    need_real()
    site = yaml.safe_load(open(SUITE))["sites"]["gpr-seal"]
    header = os.path.join(REAL, site["file"].format(line=1))
    samples, bytes_per_sample = 351, 4  # the header's SAMPLES and DATA VERSION 32 (int32)
    assert real_grids.trace_count(header) == 834
    assert os.path.getsize(header[:-1] + "b") == 834 * samples * bytes_per_sample
    positions = real_grids.line_positions(site, 2, header, REAL)
    assert len(positions) == 834 and positions[1] == (site["step_m"], 0.2)  # line 2 at y = 0.2 (k - 1)


@pytest.mark.parametrize("overlays", [["localizer_real.yaml"], ["localizer_real.yaml", "localizer_real_fused.yaml"]])
def test_the_real_weights_localize_a_gpr_o_line_between_its_neighbours(overlays, tmp_path):
    """The shipped real-ground weights with their overlay (and with the fused descriptor's
    over it), end to end on real data: GPR-O validation line 13 (never trained on) localized
    by localize_bag on a map of lines 12 and 14 (0.2 m either side). Measured: 105 outputs,
    TRACKING 50 %, every TRACKING output within 0.5 m of the truth (the overlay's confidence
    radius), none more than 2 m off; fused, within the same bounds."""
    import csv
    import subprocess
    from tools import build_dir, devel_tool
    need_real()
    site = yaml.safe_load(open(SUITE))["sites"]["gpr-o"]
    build = build_dir()
    bags = real_grids.import_lines("gpr-o", site, [12, 13, 14], REAL, str(tmp_path), build)
    weights = os.path.join(ROOT, "config", "weights", "edenet_real_v1.edenet")
    common = ["--weights", weights, "--quiet"]
    for o in overlays:
        common += ["--overlay", os.path.join(ROOT, "config", o)]
    r = subprocess.run([devel_tool("build_map"), "--bag", bags[12], "--bag", bags[14], "--utm-zone", "33N",
                        "--out", str(tmp_path / "map.h5")] + common, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "line13.csv"
    r = subprocess.run([devel_tool("localize_bag"), "--map", str(tmp_path / "map.h5"), "--bag", bags[13],
                        "--out", str(out)] + common, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(out)))
    tracking = [float(x["error_m"]) for x in rows if x["status"] == "tracking"]
    assert len(rows) > 80 and len(tracking) >= 0.33 * len(rows)
    assert sum(e <= 0.5 for e in tracking) >= 0.9 * len(tracking) and max(tracking) <= 2.0


def test_the_online_rows_localize_every_line_on_a_map_of_the_others(tmp_path):
    """real_online (make eval-real's localizer rows): GPR-O lines 12-14, each localized on a
    map of the other two. Measured: ~105 outputs a line, TRACKING 50 %, no TRACKING or
    confident output more than 2 m off (one confident with the knots fitted before the
    off-map blend); line 13 (between its neighbours) within 0.5 m while tracking (p95 0.12
    m). The CSVs are kept, the map files not, and a second call reads the CSVs."""
    from tools import build_dir
    from edenet_localization.defaults import localizer_config
    from edenet_localization.evaluation import real_online
    need_real()
    suite = yaml.safe_load(open(SUITE))
    build = build_dir()
    bags = real_grids.import_lines("gpr-o", suite["sites"]["gpr-o"], [12, 13, 14], REAL, str(tmp_path), build)
    groups = tmp_path / "groups.yaml"
    groups.write_text(yaml.safe_dump([{"name": "gpr-o", "map": [bags[k] for k in (12, 13, 14)],
                                       "queries": [{"path": bags[k], "condition": "gpr-o"} for k in (12, 13, 14)]}]))
    weights = os.path.join(ROOT, "config", "weights", "edenet_real_v1.edenet")
    overlay = [os.path.join(ROOT, "config", "localizer_real.yaml")]
    cache = tmp_path / "online"
    args = (build, str(cache), str(groups), weights, localizer_config(), [], overlay, suite["utm_zone"],
            suite["online_correct_m"], suite["online_false_fix_m"])
    rows, pooled = real_online.localize_groups(*args)
    assert [r["query"] for r in rows] == ["line012", "line013", "line014"]
    assert all(r["outputs"] > 80 and r["fraction_localized"] >= 0.33 for r in rows)
    assert pooled["gpr-o"]["query_runs"] == 3 and pooled["gpr-o"]["confident_false_fixes"] <= 1
    assert pooled["gpr-o"]["false_tracking_rate"] == 0.0 and rows[1]["error_p95_m"] <= 0.5
    assert sorted(p.suffix for p in cache.iterdir()) == [".csv"] * 3
    again, _ = real_online.localize_groups(*args)
    assert [r["fraction_localized"] for r in again] == [r["fraction_localized"] for r in rows]


def test_a_leave_one_site_out_row_takes_each_sites_own_weights():
    rows = {r["label"]: r for r in yaml.safe_load(open(SUITE))["methods"]}
    loso = rows["edenet_loso"]
    for site in ("gpr-o", "gpr-seal", "flagogna"):
        assert real_grids.runs_on(loso, site)
        assert real_grids.row_weights(loso, site).endswith(f"edenet_real_without_{site}.edenet")
    assert not real_grids.runs_on(loso, "another-site")
    # a row with one file (or none) runs on every site with it
    assert real_grids.runs_on(rows["edenet_cmu"], "another-site")
    assert real_grids.row_weights(rows["edenet_cmu"], "gpr-o") == "config/weights/edenet_cmu_v1.edenet"
    assert real_grids.row_weights(rows["ncc"], "gpr-o") is None


def test_a_row_declares_its_weights_for_a_sites_own_input(tmp_path):
    """`weights_input`: a copy of the snapshot with the site's preprocessing, named by the
    change (a cached export or map of the source never stands for it), reused when present."""
    from edenet_localization.edenet.weights_io import read_weights
    rows = {r["label"]: r for r in yaml.safe_load(open(SUITE))["methods"]}
    declared = rows["edenet_loso"]["weights_input"]["gpr-seal"]
    snap = tmp_path / "edenet_loso_0123456789abcdef.edenet"
    snap.write_bytes(open(os.path.join(ROOT, "config", "weights", "edenet_real_v1.edenet"), "rb").read())
    out = real_grids.declared_copy(str(snap), declared)
    assert out != str(snap) and os.path.dirname(out) == str(tmp_path)
    header, _ = read_weights(out)
    for kv in declared:
        key, value = kv.split("=")
        assert float(header["preprocess"][key]) == float(value)
    assert header["meta"]["input_redeclared"]["from"] == snap.read_bytes()[-32:].hex()
    stamp = os.stat(out).st_mtime_ns
    assert real_grids.declared_copy(str(snap), declared) == out and os.stat(out).st_mtime_ns == stamp
    assert real_grids.declared_copy(str(snap), ["crop_end_ns=50"]) != out
    assert "weights_input" not in rows["edenet_real"] and "weights_input" not in rows["edenet_real_agc"]
