"""Retrieval metrics with known answers (test/python/test_evaluate_metrics.py): a query's
retrieval at rank k is correct when the k-th retrieved map window's true position lies
within R metres of the query's true position; recall@N is the fraction of queries with a
correct retrieval among the first N. The online metrics are edenet_localization.online_metrics.
"""
import numpy as np


def retrieval_errors(query_xy, map_xy, topk):
    """[Q, K] metres between each query's true position and its k-th retrieved map window."""
    return np.hypot(*(map_xy[topk] - query_xy[:, None, :]).transpose(2, 0, 1))


def route_reference(query_xy, map_xy):
    """Each query's footpoint on the map route: the nearest map window position. A query
    from another lane (3.5 m over) is never within 3 m of any map window, so for the
    multi-lane condition correctness is measured from this point (docs/evaluation.md)."""
    out = np.empty_like(query_xy)
    for s in range(0, len(query_xy), 1024):
        q = query_xy[s:s + 1024]
        d = ((map_xy[None, :, :] - q[:, None, :]) ** 2).sum(-1)
        out[s:s + 1024] = map_xy[np.argmin(d, axis=1)]
    return out


def recall_curve(errors, radius_m, n_max=None):
    """recall@N for N = 1..n_max (index N-1) at radius_m."""
    n_max = n_max or errors.shape[1]
    hit = np.cumsum(errors[:, :n_max] <= radius_m, axis=1) > 0
    return hit.mean(axis=0) if len(errors) else np.zeros(n_max)


def recall_at(errors, radii, ks=(1, 5, 10)):
    """{"r@k_Rm": value} for every k and radius."""
    out = {}
    for r in radii:
        curve = recall_curve(errors, r, max(ks))
        for k in ks:  # a map with fewer than k windows: all of them are retrieved
            out[f"r@{k}_{r:g}m"] = float(curve[min(k, len(curve)) - 1]) if len(curve) else 0.0
    return out


def chance_recall(query_xy, map_xy, radius_m, k, allowed=None, same_frame=None):
    """Expected recall@k of a retrieval that draws k distinct map windows at random (of
    those `allowed` [queries x map] for each query, e.g. all but its own run's). A map
    window outside the query's frame (`same_frame` False: another world, whose local
    coordinates may overlap the query's) is drawn but never within R."""
    d = np.hypot(*(map_xy[None, :, :] - query_xy[:, None, :]).transpose(2, 0, 1))
    allowed = np.ones_like(d, bool) if allowed is None else allowed
    near = d <= radius_m if same_frame is None else (d <= radius_m) & same_frame
    good = (near & allowed).sum(axis=1)
    m = allowed.sum(axis=1)
    # P(no good one among k draws without replacement) = prod_i (m - g - i) / (m - i)
    miss = np.ones(len(good))
    for i in range(k):
        # once all m are drawn (i >= m) nothing changes: a query with no window misses
        miss *= np.where(m > i, np.clip((m - good - i) / np.maximum(m - i, 1), 0.0, None), 1.0)
    return float(1.0 - miss.mean()) if len(miss) else 0.0
