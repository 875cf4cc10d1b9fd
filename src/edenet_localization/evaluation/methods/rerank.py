"""A shortlist re-ranked: the first method (a descriptor) retrieves its best `shortlist` map
windows, the second (DEC's energy curves, or raw NCC) orders those again by its own
similarity. The descriptor makes the search cheap (a k-d tree over 256 numbers per place);
the second, too costly or too weak over a whole map, is affordable over a few candidates
and keeps what the descriptor compressed away (measured on real grids: NCC on the very
windows EDENet sees finds GPR_SEAL's neighbours far more often than the descriptor; DEC
re-ranks without losing rain or another day's lines; docs/evaluation.md, "Re-ranking the
shortlist")."""
import numpy as np


class Reranked:
    def __init__(self, first, second, shortlist=10, name=None):
        if shortlist < 1:
            raise ValueError(f"re-ranking shortlist {shortlist}: must be at least 1")
        self.first, self.second, self.shortlist = first, second, shortlist
        self.name = name or f"{first.name}+{second.name}"

    def check_input(self, ws):
        if hasattr(self.first, "check_input"):
            self.first.check_input(ws)

    def features(self, ws, idx):
        return self.first.features(ws, idx)

    def rescore(self, ws, query_idx, candidates, chunk=16):
        """[Q, K] similarities of the second method between each query window and its K
        candidate windows (window indices of `ws`), a few queries at a time (NCC features
        are whole windows): its `pairwise` where it has one (a shift search), else the dot
        product of its features."""
        candidates = np.asarray(candidates)
        out = np.zeros(candidates.shape, dtype=np.float32)
        for s in range(0, len(query_idx), chunk):
            q_idx, c = query_idx[s:s + chunk], candidates[s:s + chunk]
            if hasattr(self.second, "pairwise"):
                out[s:s + chunk] = self.second.pairwise(ws, q_idx, c)
                continue
            q = self.second.features(ws, q_idx)
            m = self.second.features(ws, c.reshape(-1)).reshape(c.shape[0], c.shape[1], -1)
            out[s:s + chunk] = np.einsum("qf,qkf->qk", q, m)
        return out
