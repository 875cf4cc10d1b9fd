"""The re-ranked shortlist (evaluation.methods.rerank): the first method's best candidates
ordered again by the second's similarity, the rest of the list left in the first's order,
and the candidates looked up as windows through map_idx."""
import numpy as np
import pytest

from edenet_localization.evaluation.methods import make, retrieve
from edenet_localization.evaluation.methods.rerank import Reranked


class Table:
    """A method whose features are rows of a table, by window index."""

    def __init__(self, rows, name):
        self.rows, self.name = np.asarray(rows, np.float32), name

    def features(self, ws, idx):
        return self.rows[np.asarray(idx)]


def test_the_shortlist_is_ordered_by_the_second_method():
    # Windows 0-1 are queries, 10-14 the map (map row i = window 10 + i). The first method
    # ranks the map 12 > 11 > 10 > 13 > 14 for query 0; the second prefers 10, then 11.
    first = np.zeros((15, 5), np.float32)
    first[0] = [1, 0, 0, 0, 0]
    for w, s in zip((10, 11, 12, 13, 14), (0.7, 0.8, 0.9, 0.5, 0.4)):
        first[w] = [s, np.sqrt(1 - s * s), 0, 0, 0]
    second = np.zeros((15, 3), np.float32)
    second[0] = [1, 0, 0]
    for w, s in zip((10, 11, 12, 13, 14), (0.95, 0.6, 0.1, 0.99, 0.99)):
        second[w] = [s, np.sqrt(1 - s * s), 0]
    first[1], second[1] = first[0], second[0]
    map_idx = np.arange(10, 15)
    fm = first[map_idx]
    plain, _ = retrieve(Table(first, "a"), None, fm, np.array([0, 1]), k=5)
    assert plain[0].tolist() == [2, 1, 0, 3, 4]
    method = Reranked(Table(first, "a"), Table(second, "b"), shortlist=3)
    top, score = retrieve(method, None, fm, np.array([0, 1]), k=5, map_idx=map_idx)
    # 13 and 14 match the second best of all but lie outside the first's shortlist of 3
    assert top[0].tolist() == [0, 1, 2, 3, 4] and top[1].tolist() == top[0].tolist()
    assert score[0, :3] == pytest.approx([0.95, 0.6, 0.1]) and score[0, 3:] == pytest.approx([0.5, 0.4])
    one, _ = retrieve(Reranked(Table(first, "a"), Table(second, "b"), shortlist=1), None, fm,
                      np.array([0]), k=5, map_idx=map_idx)
    assert one[0].tolist() == plain[0].tolist()
    with pytest.raises(ValueError, match="map_idx"):
        retrieve(method, None, fm, np.array([0]), k=5)


def test_make_builds_a_reranked_edenet_and_refuses_an_empty_shortlist():
    from edenet_localization.evaluation.methods import reranking
    assert reranking("edenet_real_v2_dec+dec") == ("edenet_real_v2_dec", "dec")
    assert reranking("edenet+ncc_shift") == ("edenet", "ncc_shift")
    assert reranking("edenet+unknown") is None and reranking("edenet") is None and reranking("+dec") is None
    assert make("ncc+dec").shortlist == 10 and make("ncc+dec", shortlist=3).second.name == "dec"
    with pytest.raises(ValueError, match="weights"):
        make("edenet+ncc")  # the EDENet half still needs its weights
    with pytest.raises(ValueError, match="shortlist 0"):
        Reranked(Table([[1.0]], "a"), Table([[1.0]], "b"), shortlist=0)


class Windows:
    """The one call of a WindowSet the shift search makes: batch(indices) -> [N, C, D, L]."""

    def __init__(self, windows):
        self.windows = np.asarray(windows, np.float32)

    def batch(self, idx):
        return self.windows[np.asarray(idx)]


def test_the_shift_search_finds_a_window_moved_in_depth_and_across_channels():
    from edenet_localization.evaluation.methods.ncc_shift import NCCShift
    rng = np.random.default_rng(3)
    ground = rng.normal(size=(5, 40, 30)).astype(np.float32)
    query = ground[1:4, 3:35]                  # channels 1-3, rows 3-34
    same_place = ground[0:3, 1:33]             # the same ground 1 channel and 2 rows over
    elsewhere = rng.normal(size=query.shape).astype(np.float32)
    ws = Windows([query, same_place, elsewhere])
    s = NCCShift(depth=2, channels=1).pairwise(ws, np.array([0]), np.array([[1, 2]]))
    assert s[0, 0] == pytest.approx(1.0, abs=1e-5) and s[0, 1] < 0.3
    unshifted = NCCShift(depth=0, channels=0).pairwise(ws, np.array([0]), np.array([[1, 2]]))
    assert unshifted[0, 0] < 0.3  # bin against bin, the moved ground does not correlate
    short = NCCShift(depth=1, channels=1).pairwise(ws, np.array([0]), np.array([[1]]))
    assert short[0, 0] < 0.3      # the search must reach the 2-row move
