"""What training and its validation compute (scripts/train_edenet.py drives them): the
descriptors of a WindowSet's windows, single-window recall against a map with its chance
level, the triplet loss, and the warning for collapsed descriptors."""
import numpy as np
import torch

from edenet_localization.evaluation.metrics import chance_recall

KS = (1, 5, 10)


@torch.no_grad()
def embed(model, ws, indices, batch=64):
    """Descriptors [N, d] of windows `indices` of `ws`, in eval mode (the model's mode is
    restored afterwards: training calls this between steps)."""
    was_training = model.training
    model.eval()
    out = []
    for s in range(0, len(indices), batch):
        out.append(model(torch.from_numpy(ws.batch(indices[s:s + batch]))).numpy())
    model.train(was_training)
    return np.concatenate(out) if out else np.zeros((0, model.cfg.descriptor_dim), np.float32)


def recall(model, val, map_idx, query_idx, radii=(3.0, 1.0), ks=KS):
    """recall@k of each query against the map (the retrieved entry within R of the truth;
    a query's own run excluded from its map; an entry of another world is wrong wherever
    its local coordinates lie: survey grids of several sites each start at 0, 0) and
    chance_r@<k>_<R>m beside each."""
    m = embed(model, val, map_idx)
    q = embed(model, val, query_idx)
    d = ((q[:, None, :] - m[None, :, :]) ** 2).sum(-1)
    allowed = val.run[map_idx][None, :] != val.run[query_idx][:, None]
    same_frame = val.world[map_idx][None, :] == val.world[query_idx][:, None]
    d[~allowed] = np.inf
    order = np.argsort(d, axis=1, kind="stable")[:, :max(ks)]
    err = np.hypot(*(val.xy[map_idx][order] - val.xy[query_idx][:, None, :]).transpose(2, 0, 1))
    err[~np.take_along_axis(same_frame, order, axis=1)] = np.inf
    out = {f"r@{k}_{r:g}m": float((err[:, :k] <= r).any(axis=1).mean()) for r in radii for k in ks}
    for r in radii:
        for k in ks:
            out[f"chance_r@{k}_{r:g}m"] = chance_recall(val.xy[query_idx], val.xy[map_idx], r, k, allowed,
                                                        same_frame)
    return out


def triplet_loss(f, margin):
    """f [B, 2 + N, d]: anchor, positive, N negatives per row; the mean over negatives of
    max(0, margin + d(a, p) - d(a, n)). Every descriptor alike gives exactly `margin`."""
    dp = (f[:, 0] - f[:, 1]).norm(dim=1, keepdim=True)
    dn = (f[:, :1] - f[:, 2:]).norm(dim=2)
    return torch.relu(margin + dp - dn).mean()


def with_chance(scores, radii):
    """'r@1_3m 0.412 (chance 0.031) r@5_3m ...': every recall beside its radius' chance level."""
    return " ".join(f"r@{k}_{r:g}m {scores[f'r@{k}_{r:g}m']:.3f} (chance {scores[f'chance_r@{k}_{r:g}m']:.3f})"
                    for r in radii for k in KS)


def collapse_warning(loss, margin, scores, radii, tolerance=0.02):
    """A warning text when the descriptors have collapsed (every window mapped alike: the
    triplet loss stays at the margin, d(a, p) = d(a, n)) and recall@1 is no better than
    chance at every radius; None otherwise."""
    at_margin = abs(loss - margin) <= tolerance * margin
    at_chance = all(scores[f"r@1_{r:g}m"] <= scores[f"chance_r@1_{r:g}m"] + 0.02 for r in radii)
    if not (at_margin and at_chance):
        return None
    return (f"WARNING: collapse? loss {loss:.4f} is at the margin {margin:g} and validation recall@1 is at "
            f"chance ({with_chance(scores, radii)}): every window gets the same descriptor; try a lower "
            "--lr, other --init weights, or check that positives really overlap")
