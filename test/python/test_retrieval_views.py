"""Retrieval over several views of the query windows (the localizer's depth shifts): a map
row scores the best of its similarities to every view, as the localizer keeps a map entry
at its closest descriptor; the harness names the shifts a row searched."""
import numpy as np
import pytest

from edenet_localization.evaluation.harness import depth_shift_labels, searched_shifts
from edenet_localization.evaluation.methods import retrieve


class View:
    """A view of the query windows: its own feature row per window index."""

    def __init__(self, rows):
        self.rows = np.asarray(rows, np.float32)


class ByView:
    name = "by_view"

    def features(self, view, idx):
        return view.rows[np.asarray(idx)]


def unit(*v):
    v = np.asarray(v, np.float32)
    return v / np.linalg.norm(v)


def test_each_map_row_counts_at_its_best_view():
    fm = np.stack([unit(1, 0, 0), unit(0, 1, 0), unit(0, 0, 1), unit(1, 1, 1)])
    as_recorded = View([unit(0.2, 0.5, 0.8)])  # closest to row 3, then 2
    shifted = View([unit(0.1, 0.95, 0.1)])     # closest to row 1
    top, score = retrieve(ByView(), as_recorded, fm, np.array([0]), k=4)
    assert top[0].tolist() == [3, 2, 1, 0]
    top, score = retrieve(ByView(), as_recorded, fm, np.array([0]), k=4, views=[as_recorded, shifted])
    best = np.maximum(fm @ as_recorded.rows[0], fm @ shifted.rows[0])
    assert top[0].tolist() == list(np.argsort(-best)) and top[0, 0] == 1
    assert score[0] == pytest.approx(np.sort(best)[::-1], abs=1e-6)
    # Only the shifted view (a list without 0 ns): the windows as recorded are not searched.
    top, _ = retrieve(ByView(), as_recorded, fm, np.array([0]), k=4, views=[shifted])
    assert top[0].tolist() == list(np.argsort(-(fm @ shifted.rows[0])))


class Args:
    def __init__(self, online_method="edenet", depth_shift_methods=None):
        self.online_method, self.depth_shift_methods = online_method, depth_shift_methods


def test_the_localizers_weights_search_the_shifts_by_default_and_others_on_request():
    specs = [("ncc", "ncc", None), ("dec", "dec", None), ("edenet", "edenet", "w"), ("edenet_v1", "edenet", "v"),
             ("edenet+dec", "edenet+dec", "w")]
    assert depth_shift_labels(Args(), specs) == {"edenet", "edenet+dec"}
    assert depth_shift_labels(Args(depth_shift_methods=""), specs) == set()
    assert depth_shift_labels(Args(depth_shift_methods="edenet_v1,ncc"), specs) == {"edenet_v1"}  # NCC: no


def test_a_row_names_the_shifts_it_searched():
    rows = [{"method": "edenet", "depth_shifts_ns": "0 -1 0.5"}, {"method": "dec", "depth_shifts_ns": "0"}]
    assert searched_shifts(rows, "edenet") == ", searching depth shifts 0 -1 0.5 ns"
    assert searched_shifts(rows, "dec") == ""
