"""Raw normalised cross-correlation (the classic LGPR matcher) of the preprocessed window
against every map window: the scan core's window is z-scored over all its values, so
flattening it and dividing by sqrt(C * D' * L) gives a unit vector whose dot product with
another such vector is their Pearson correlation. Search: exhaustive over all map windows
(no prior), no lateral (channel) or depth shift search; see docs/evaluation.md."""

from . import unit_rows


class NCC:
    name = "ncc"

    def features(self, ws, idx):
        return unit_rows(ws.batch(idx).reshape(len(idx), -1))
