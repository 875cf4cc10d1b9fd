"""NCC searched over small shifts: the largest Pearson correlation of two windows over depth
shifts of up to +-`depth` bins and channel shifts of up to +-`channels`, each on the rows
and channels the two windows share. Rain delays the echoes (wet ground is slower: they
arrive later the deeper they are, down to the wet front), snow adds an air-gap change, a
lane offset moves the ground across the array's channels; a plain NCC compares bin with bin
and loses the match to all three. Too costly for a whole map (every pair x every shift);
it orders a shortlist (rerank.Reranked)."""
import numpy as np


def _zscore_rows(x):
    x = x - x.mean(axis=-1, keepdims=True)
    return x / np.maximum(np.linalg.norm(x, axis=-1, keepdims=True), 1e-12)


class NCCShift:
    name = "ncc_shift"

    def __init__(self, depth=4, channels=1):
        self.depth, self.channels = depth, channels

    def pairwise(self, ws, query_idx, candidates):
        """[Q, K] best correlation of each query window with each of its K candidates."""
        q = ws.batch(np.asarray(query_idx))                        # [Q, C, D, L]
        c = np.asarray(candidates)
        m = ws.batch(c.reshape(-1)).reshape(c.shape + q.shape[1:])  # [Q, K, C, D, L]
        n_ch, n_d = q.shape[1], q.shape[2]
        best = np.full(c.shape, -1.0, dtype=np.float32)
        for dc in range(-min(self.channels, n_ch - 1), min(self.channels, n_ch - 1) + 1):
            for dd in range(-self.depth, self.depth + 1):
                # query rows/channels [a, b) against candidate rows/channels shifted by dd/dc
                qa = q[:, max(0, dc):n_ch + min(0, dc), max(0, dd):n_d + min(0, dd)]
                ma = m[:, :, max(0, -dc):n_ch + min(0, -dc), max(0, -dd):n_d + min(0, -dd)]
                qf = _zscore_rows(qa.reshape(len(q), -1))
                mf = _zscore_rows(ma.reshape(c.shape[0], c.shape[1], -1))
                best = np.maximum(best, np.einsum("qf,qkf->qk", qf, mf))
        return best
