"""The evaluation harness's metrics on inputs with known answers (edenet_localization.evaluation)."""
import csv

import numpy as np
import pytest

from edenet_localization import online_metrics
from edenet_localization.evaluation import metrics, report
from edenet_localization.evaluation.methods import Similarity, retrieve
from edenet_localization.evaluation.methods.dec import dec_descriptor


def test_recall_at_radius_and_rank():
    # 4 queries; retrieved errors per rank (m)
    err = np.array([[0.5, 9, 9], [9, 2.0, 9], [9, 9, 0.9], [9, 9, 9]])
    r = metrics.recall_at(err, radii=(3.0, 1.0), ks=(1, 2, 3))
    assert r["r@1_3m"] == 0.25 and r["r@2_3m"] == 0.5 and r["r@3_3m"] == 0.75
    assert r["r@1_1m"] == 0.25 and r["r@2_1m"] == 0.25 and r["r@3_1m"] == 0.5
    np.testing.assert_allclose(metrics.recall_curve(err, 3.0), [0.25, 0.5, 0.75])


def test_retrieval_errors_and_footpoint():
    map_xy = np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]])
    q = np.array([[10.0, 3.5], [19.0, 0.0]])
    top = np.array([[1, 0], [0, 2]])
    np.testing.assert_allclose(metrics.retrieval_errors(q, map_xy, top), [[3.5, np.hypot(10, 3.5)], [19, 1]])
    np.testing.assert_allclose(metrics.route_reference(q, map_xy), [[10, 0], [20, 0]])


def test_chance_recall_by_hand():
    map_xy = np.array([[float(i), 0.0] for i in range(10)])
    q = np.array([[0.0, 0.0]])        # one good map window (itself) within 0.5 m
    assert metrics.chance_recall(q, map_xy, 0.5, 1) == pytest.approx(0.1)
    assert metrics.chance_recall(q, map_xy, 0.5, 5) == pytest.approx(0.5)
    assert metrics.chance_recall(q, map_xy, 1.5, 2) == pytest.approx(1 - (8 / 10) * (7 / 9))
    assert metrics.chance_recall(q, map_xy, 100, 1) == 1.0


def test_retrieve_ranks_by_dot_product_like_numpy():
    rng = np.random.default_rng(1)
    m = rng.normal(size=(50, 7)).astype(np.float32)
    q = rng.normal(size=(13, 7)).astype(np.float32)
    np.testing.assert_allclose(Similarity(m)(q), q @ m.T, rtol=1e-5, atol=1e-5)

    class Rows:
        def features(self, ws, idx):
            return q[idx]
    top, score = retrieve(Rows(), None, m, np.arange(13), k=5, chunk=4)
    np.testing.assert_array_equal(top, np.argsort(-(q @ m.T), axis=1)[:, :5])
    assert (np.diff(score, axis=1) <= 0).all()


def test_dec_descriptor_is_unit_and_gain_invariant():
    rng = np.random.default_rng(2)
    w = rng.normal(size=(3, 11, 64, 100)).astype(np.float32)
    d = dec_descriptor(w)
    assert d.shape == (3, 400)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1, rtol=1e-5)
    # energy concentrated in the first depth band shows in that band's curve
    w2 = w.copy()
    w2[:, :, :8] *= 10
    assert dec_descriptor(w2)[:, :50].mean() > dec_descriptor(w)[:, :50].mean()


HEADER = list(online_metrics.COLUMNS)


def write_rows(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(HEADER)
        for r in rows:
            w.writerow(r)


def test_online_metrics_known_answers(tmp_path):
    rows = []
    # 10 outputs at 1 s spacing: 2 initialising, then tracking with errors 1..8 m
    for i in range(10):
        t = 100.0 + i
        if i < 2:
            rows.append([t, "INITIALIZING", "nan", "nan", 0.0, "nan", -1, "nan", 0, 0, "nan", 2.0])
            continue
        e = float(i - 1)                      # 1, 2, ..., 8
        conf = 0.9 if i in (8, 9) else 0.2    # errors 7 and 8 m are confident -> false fixes
        rows.append([t, "TRACKING", e, 0.0, conf, 1.0, i, 0.1, 0.0, 0.0, e, 2.0 + i])
    path = str(tmp_path / "out.csv")
    write_rows(path, rows)
    m = online_metrics.summarize(online_metrics.read_csv(path), confident=0.5, false_fix_m=5.0,
                                 correct_m=3.0, bins=2)
    assert m["outputs"] == 10 and m["fraction_localized"] == 0.8
    assert m["time_to_first_fix_s"] == 2.0
    assert m["error_p50_m"] == pytest.approx(4.5) and m["error_p99_m"] == pytest.approx(np.percentile(range(1, 9), 99))
    assert m["confident_false_fixes"] == 2 and m["confident_false_fix_rate"] == 0.2
    # calibration: bin [0, 0.5): 6 outputs at 0.2, 3 of them within 3 m; bin [0.5, 1]: 2 at 0.9, none
    low, high = m["calibration"]
    assert low["count"] == 6 and low["fraction_within_m"] == 0.5 and low["mean_confidence"] == pytest.approx(0.2)
    assert high["count"] == 2 and high["fraction_within_m"] == 0.0
    assert m["expected_calibration_error"] == pytest.approx(6 / 8 * 0.3 + 2 / 8 * 0.9)
    assert m["latency_p50_ms"] == pytest.approx(np.percentile([2, 2] + [2.0 + i for i in range(2, 10)], 50))
    assert m["status_counts"] == {"INITIALIZING": 2, "TRACKING": 8}


def test_online_metrics_never_localized(tmp_path):
    path = str(tmp_path / "out.csv")
    write_rows(path, [[1.0 + i, "lost", "nan", "nan", 0.0, "nan", -1, "nan", 0, 0, "nan", 1.0] for i in range(3)])
    m = online_metrics.summarize(online_metrics.read_csv(path))
    assert m["fraction_localized"] == 0.0 and m["time_to_first_fix_s"] is None
    assert m["confident_false_fixes"] == 0 and np.isnan(m["error_p50_m"])
    assert m["status_counts"] == {"LOST": 3}  # status is read case-insensitively


def test_online_csv_missing_column_is_named(tmp_path):
    path = str(tmp_path / "bad.csv")
    with open(path, "w") as f:
        f.write("stamp,status\n1,TRACKING\n")
    with pytest.raises(ValueError, match="missing columns"):
        online_metrics.read_csv(path)


def test_table_layout():
    row = {"r@1_3m": 0.5, "r@5_3m": 0.75, "r@10_3m": 1.0, "route_r@1_3m": 0.25, "route_r@5_3m": 0.5,
           "route_r@10_3m": 0.5, "queries": 4}
    pooled = report.pooled([dict(row, method="ncc", condition=c, world="w") for c in ("multi-lane", "sunny/rainy")])
    t = report.table(pooled, 3.0, {"ncc": "NCC"}).splitlines()
    assert t[0] == "| method | sunny/rainy | multi-lane |"
    assert t[2] == "| NCC | 0.50/0.75/1.00 | 0.25/0.50/0.50 |"


def test_online_table_layout():
    m = {"fraction_localized": 0.5, "error_p50_m": 1.0, "error_p95_m": 2.0, "error_p99_m": 3.0,
         "time_to_first_fix_s": None, "confident_false_fix_rate": 0.25, "expected_calibration_error": 0.1,
         "latency_p50_ms": 0.5, "latency_p99_ms": 1.5}
    t = report.online_table({"multi-lane": m, "sunny/sunny": m}).splitlines()
    assert t[0] == "| online | sunny/sunny | multi-lane |"
    assert t[3] == "| error p50 / p95 / p99 (m, worst run) | 1.00 / 2.00 / 3.00 | 1.00 / 2.00 / 3.00 |"
    assert t[2] == "| fraction of outputs TRACKING (all runs / worst run) | 0.50 / – | 0.50 / – |"
    assert t[4] == "| time to first fix (s, from the first output) | – | – |"


def test_pooled_online_merges_calibration_bins_and_names_the_worst_run():
    """Two runs of one condition, each 10 outputs in the 0.9-1.0 bin at mean confidence 0.95:
    one right 85 % of the time (gap 0.10), one 100 % (gap 0.05). Pooled, the bin is right
    92.5 % of the time: the condition's ECE is 0.025 (averaging the runs' ECEs would say
    0.075); the worst run's is 0.10. NEES pools over the tracked outputs."""
    from edenet_localization.evaluation import harness

    def run(world, frac, tracking, nees_mean, outputs=10):
        return {"world": world, "condition": "sunny/sunny", "outputs": outputs, "fraction_localized": tracking,
                "confident_false_fixes": 1 if world == "a" else 0,
                "confident_false_fix_rate": (1 if world == "a" else 0) / outputs,
                "false_tracking": 2 if world == "b" else 0, "false_tracking_rate": (2 if world == "b" else 0) / outputs,
                "calibration": [{"bin": [0.9, 1.0], "count": 10, "mean_confidence": 0.95, "fraction_within_m": frac}],
                "expected_calibration_error": abs(frac - 0.95), "nees_outputs": int(tracking * outputs),
                "nees_mean": nees_mean, "nees_above_p95": 0.1, "nees_consistent": nees_mean < 3,
                "first_status": "TRACKING" if world == "b" else "RELOCALIZING",
                "error_p50_m": 0.5, "error_p95_m": 2.0 if world == "a" else 1.0, "error_p99_m": 3.0,
                "time_to_first_fix_s": 1.0, "latency_p50_ms": 0.5, "latency_p99_ms": 1.0}
    p = harness.pooled_online([run("a", 0.85, 0.4, 8.0), run("b", 1.0, 0.8, 2.0)])["sunny/sunny"]
    assert p["expected_calibration_error"] == pytest.approx(0.025)
    assert p["worst_expected_calibration_error"] == pytest.approx(0.10)
    assert p["fraction_localized"] == pytest.approx(0.6) and p["worst_fraction_localized"] == pytest.approx(0.4)
    assert p["confident_false_fix_rate"] == pytest.approx(0.05) and p["worst_confident_false_fix_rate"] == 0.1
    assert p["false_tracking_rate"] == pytest.approx(0.1) and p["worst_false_tracking_rate"] == 0.2
    assert p["nees_mean"] == pytest.approx((4 * 8.0 + 8 * 2.0) / 12) and p["worst_nees_mean"] == 8.0
    assert p["nees_consistent_runs"] == 1 and p["first_output_tracking_runs"] == 1
    assert p["error_p95_m"] == 2.0


def test_leave_own_run_out_searches_only_the_other_runs_and_pools_them():
    """Three identical 'lines' 1 m apart: with its own run in the map every query finds
    itself (0 m); left out, the nearest allowed window is a neighbour line 1 m away, so
    recall@1 is 0 at R = 0.5 m and 1 at R = 1 m; the pooled column holds all queries."""
    from edenet_localization.evaluation import harness, report
    from edenet_localization.evaluation.methods import retrieve

    class Lines:
        xy = np.stack([np.tile(np.arange(10.0), 3), np.repeat([0.0, 1.0, 2.0], 10)], axis=1)
        run = np.repeat([0, 1, 2], 10)

        def batch(self, idx):  # the same texture (one-hot of x) on every line, plus a small
            e = np.eye(10, dtype=np.float32)  # line-specific term: a run matches itself best
            return np.stack([e[int(self.xy[i, 0])] + 0.3 * e[(int(self.xy[i, 0]) + 1 + self.run[i]) % 10]
                             for i in idx])

    class Method:
        def features(self, ws, idx):
            return ws.batch(idx)

    ws, m = Lines(), Method()
    feats = m.features(ws, np.arange(30))
    q = np.arange(10, 20)  # line 1
    top, _ = retrieve(m, ws, feats, q, k=3)
    assert (top[:, 0] == q).all()  # itself
    top, _ = retrieve(m, ws, feats, q, k=3, allowed=ws.run != 1)
    assert set(ws.run[top[:, :2]].ravel()) == {0, 2}  # the two neighbour lines, never its own
    err = metrics.retrieval_errors(ws.xy[q], ws.xy, top)
    r = metrics.recall_at(err, (0.5, 1.0), (1,))
    assert r == {"r@1_0.5m": 0.0, "r@1_1m": 1.0}
    files, map_runs, q_runs = harness.run_files(["a.h5", "b.h5"], ["b.h5", "c.h5"])
    assert files == ["a.h5", "b.h5", "c.h5"] and map_runs == [0, 1] and q_runs == [1, 2]
    rows = [{"method": "ncc", "condition": c, "queries": n, "r@1_1m": v}
            for c, n, v in (("site a", 10, 1.0), ("site a cross-day", 30, 0.0))]
    pooled = report.pooled(rows, pool_all=True)["ncc"]
    assert pooled[report.POOLED]["r@1_1m"] == 0.25 and pooled[report.POOLED]["queries"] == 40
    assert report.POOLED not in report.pooled(rows)["ncc"]


def test_polarity_blind_ncc_finds_an_inverted_copy_that_ncc_ranks_last():
    from edenet_localization.evaluation.methods import make
    rng = np.random.default_rng(1)
    m = rng.standard_normal((5, 32)).astype(np.float32)
    m /= np.linalg.norm(m, axis=1, keepdims=True)

    class WS:
        def batch(self, idx):
            return np.concatenate([m, -m[:1]])[idx].reshape(len(idx), 1, 4, 8)

    q = np.array([5])  # window 0 with its sign flipped
    top, score = retrieve(make("ncc"), WS(), m, q, k=5)
    assert top[0, -1] == 0 and score[0, -1] == pytest.approx(-1.0, abs=1e-5)
    top, score = retrieve(make("ncc_abs"), WS(), m, q, k=5)
    assert top[0, 0] == 0 and score[0, 0] == pytest.approx(1.0, abs=1e-5)


def test_cached_online_results_follow_the_build(tmp_path):
    # A localize_bag CSV or a map cached from an older build must not stand for a new one:
    # the cache key changes when the tool or one of the package's libraries is rebuilt.
    import os

    from edenet_localization.evaluation import data

    tools = tmp_path / data.TOOLS
    tools.mkdir(parents=True)
    (tools / "localize_bag").write_bytes(b"tool")
    lib = tmp_path / "devel" / "lib" / "libedenet_localize.so"
    lib.write_bytes(b"lib")
    before = data.build_identity(str(tmp_path), "localize_bag")
    assert str(lib) in before and str(tools / "localize_bag") in before
    assert data.build_identity(str(tmp_path), "localize_bag") == before
    st = os.stat(lib)
    os.utime(lib, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))  # the library rebuilt
    assert data.build_identity(str(tmp_path), "localize_bag") != before
