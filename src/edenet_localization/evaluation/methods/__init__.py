"""Retrieval methods. Each turns windows of a WindowSet (the scan core's normalised
[C, D', L] windows) into unit-norm feature rows; retrieval is then the same for every
method: the map windows with the largest dot product (for unit vectors: the smallest L2
distance; for NCC: the largest correlation), exhaustive over the whole map."""
import numpy as np
import torch


RERANKERS = ("ncc", "ncc_shift", "dec")  # what may follow a "+": LABEL+dec re-ranks LABEL's shortlist by DEC


def reranking(name):
    """(first, second) of a re-ranking method's name 'first+second', else None."""
    first, plus, second = name.rpartition("+")
    return (first, second) if plus and first and second in RERANKERS else None


def make(name, weights=None, threads=2, shortlist=10):
    """A method by name: ncc | ncc_abs | dec | edenet (with a weights file) | FIRST+dec,
    FIRST+ncc, FIRST+ncc_shift (FIRST's `shortlist` best re-ranked by DEC, NCC, or NCC
    searched over small depth and channel shifts) | FIRST*dec[W] (FIRST's descriptor and
    DEC's fused with DEC weight W, default 0.5)."""
    from .fused import Fused, fusion
    fused = fusion(name)
    if fused:
        return Fused(make(fused[0], weights, threads), fused[1], name)
    pair = reranking(name)
    if pair:
        from .rerank import Reranked
        return Reranked(make(pair[0], weights, threads), make(pair[1]), shortlist, name)
    if name == "ncc_shift":  # pairwise only (rerank.Reranked): no features for a whole-map search
        from .ncc_shift import NCCShift
        return NCCShift()
    if name == "ncc":
        from .ncc import NCC
        return NCC()
    if name == "ncc_abs":
        from .ncc_abs import NCCAbs
        return NCCAbs()
    if name == "dec":
        from .dec import DEC
        return DEC()
    if name.startswith("edenet"):
        from .edenet import EDENetMethod
        return EDENetMethod(weights, threads=threads)
    raise ValueError(f"unknown method {name!r} (ncc | ncc_abs | dec | edenet*)")


def unit_rows(x):
    x = np.asarray(x, dtype=np.float32)
    n = np.linalg.norm(x, axis=1, keepdims=True)
    return x / np.maximum(n, 1e-12)


class Similarity:
    """Dot products of query rows with every map row. Debian's numpy and torch matmul run
    on the reference BLAS (~1 GMAC/s here); a 1x1 convolution goes through oneDNN instead
    (~17 GMAC/s), which is what makes the exhaustive NCC search affordable."""

    def __init__(self, map_features):
        m = torch.from_numpy(np.ascontiguousarray(map_features, dtype=np.float32))
        self.n = len(m)
        self.map = m.T.contiguous().view(1, m.shape[1], self.n, 1)

    def __call__(self, queries):
        q = torch.from_numpy(np.ascontiguousarray(queries, dtype=np.float32))
        with torch.no_grad():
            out = torch.nn.functional.conv2d(self.map, q.view(len(q), q.shape[1], 1, 1))
        return out[0, :, :, 0].numpy()


def retrieve(method, ws, map_features, query_idx, k=25, chunk=512, progress=None, allowed=None, map_idx=None,
             views=None):
    """[Q, k] indices into the map's feature rows (best first) and their scores, chunked
    over the queries so a method with wide features (NCC: every value of the window)
    fits in memory. `allowed` (bool per map row, default all) limits the search to those
    rows (e.g. every run but the query's own); only those rows are compared (a two-way map's
    reversed half costs a one-way query nothing). A re-ranking method (rerank.Reranked)
    orders its first `shortlist` again by its second method's similarity (scores then are
    the second's for those, the first's below); it needs `map_idx`, the window of each map
    row. `views`: the query windows as searched (default [ws]; with WindowSet.at_shift views,
    the localizer's depth shifts): a map row scores the best of its similarities to every
    view, as the localizer keeps a map entry at its closest descriptor."""
    rescore = getattr(method, "rescore", None)
    if rescore is not None and map_idx is None:
        raise ValueError(f"{method.name}: re-ranking needs the map rows' windows (map_idx)")
    allowed = np.ones(len(map_features), bool) if allowed is None else np.asarray(allowed, bool)
    rows = np.flatnonzero(allowed)
    k = min(k, len(rows))
    similarity = Similarity(map_features if len(rows) == len(map_features) else map_features[rows])
    top = np.zeros((len(query_idx), k), dtype=np.int64)
    score = np.zeros((len(query_idx), k), dtype=np.float32)
    for s in range(0, len(query_idx), chunk):
        sim = None
        for view in views or [ws]:
            v = similarity(method.features(view, query_idx[s:s + chunk]))
            sim = v if sim is None else np.maximum(sim, v)
        if getattr(method, "absolute", False):  # polarity-blind (ncc_abs)
            sim = np.abs(sim)
        part = np.argpartition(-sim, k - 1, axis=1)[:, :k]
        ps = np.take_along_axis(sim, part, axis=1)
        order = np.argsort(-ps, axis=1, kind="stable")
        top[s:s + chunk] = rows[np.take_along_axis(part, order, axis=1)]
        score[s:s + chunk] = np.take_along_axis(ps, order, axis=1)
        if rescore is not None:
            n = min(method.shortlist, k)
            t, sc = top[s:s + chunk], score[s:s + chunk]
            second = rescore(ws, query_idx[s:s + chunk], np.asarray(map_idx)[t[:, :n]])
            again = np.argsort(-second, axis=1, kind="stable")
            t[:, :n] = np.take_along_axis(t[:, :n], again, axis=1)
            sc[:, :n] = np.take_along_axis(second, again, axis=1)
        if progress:
            progress(min(s + chunk, len(query_idx)))
    return top, score
