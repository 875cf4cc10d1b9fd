"""NCC that ignores polarity: |Pearson correlation| of the preprocessed windows. A GPR
trace's sign flips when the antenna pair is turned round or its cables are swapped; on the
flagogna grid, neighbouring lines of different days correlate at about -0.55 (same-day
neighbours +0.57..+0.91), so signed NCC never retrieves a cross-day neighbour. Same
features and exhaustive search as NCC; retrieve() ranks by |similarity| for this method."""

from .ncc import NCC


class NCCAbs(NCC):
    name = "ncc_abs"
    absolute = True
