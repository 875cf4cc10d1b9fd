"""Training windows from an export_windows file (format "edenet_windows" v1).

The C++ scan core did all preprocessing and resampling; this module only slices
consecutive columns of one segment into [C, D', L] windows and applies the per-window
normalisation exactly as RollingWindow::copyTo does (z-score over every value of the
window, population std, a constant window left unscaled). test_windows_export.py holds
the two equal on the reference windows the C++ side stores in the same file.
"""
import h5py
import numpy as np


def normalize(w, mode="zscore"):
    """A [C, D', L] window normalised exactly as RollingWindow::copyTo does: z-score over
    every value (float64 sums, population std, float32 result); a constant window is only
    shifted."""
    if mode != "zscore":
        return w.astype(np.float32)
    values = w.astype(np.float64)
    mean = values.mean()
    std = np.sqrt(max(0.0, (values * values).mean() - mean * mean))
    scale = np.float32(1.0 / std) if std > 1e-12 else np.float32(1.0)
    return ((w.astype(np.float32) - np.float32(mean)) * scale).astype(np.float32)


def zscore_window(cols):
    """Raw columns [L, C, D'] (as RollingWindow holds them) -> the model input [C, D', L]."""
    return normalize(np.ascontiguousarray(cols.transpose(1, 2, 0)))


class WindowFile:
    """Columns [M, C, D'] with their labels, loaded into memory."""

    def __init__(self, path):
        with h5py.File(path, "r") as f:
            fmt = f.attrs["format"]
            fmt = fmt.decode() if isinstance(fmt, bytes) else fmt
            if fmt != "edenet_windows" or int(f.attrs["version"]) != 1:
                raise ValueError(f"{path}: not an edenet_windows v1 file (format {fmt!r})")
            self.columns = f["columns"][:]
            self.segment = f["segment"][:]
            self.stamp = f["stamp"][:]
            self.distance = f["distance"][:]
            self.easting = f["easting"][:]
            self.northing = f["northing"][:]
            self.heading = f["heading"][:]
            self.reference_end = f["reference_end"][:]
            self.reference_windows = f["reference_windows"][:]
            self.attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
            # export_windows --depth-shifts: the columns moved along depth by each non-zero
            # shift of the localizer's list (search_depth_shifts_ns, as searched).
            self.depth_shifts_ns = [float(x) for x in str(self.attrs.get("depth_shifts_ns", "")).split()]
            searched = self.attrs.get("search_depth_shifts_ns")  # None: exported without them
            self.search_depth_shifts_ns = None if searched is None else [float(x) for x in str(searched).split()]
            self.shifted_columns = f["shifted_columns"][:] if self.depth_shifts_ns else None
        self.length = int(self.attrs["window_length"])
        self.normalization = self.attrs["normalization"]
        self.path = path
        want = (len(self.depth_shifts_ns),) + self.columns.shape
        if self.depth_shifts_ns and self.shifted_columns.shape != want:
            raise ValueError(f"{path}: shifted_columns has shape {self.shifted_columns.shape}, expected {want} "
                             f"(depth_shifts_ns {self.attrs['depth_shifts_ns']!r})")

    def preprocessing(self):
        """The scan core's PreprocessConfig::canonical() as a dict of strings."""
        return dict(item.split("=", 1) for item in self.attrs["preprocessing"].split(";"))

    def valid_ends(self):
        """Indices j whose window (columns j-L+1 .. j) lies within one segment."""
        L = self.length
        if len(self.segment) < L:
            return np.zeros(0, dtype=np.int64)
        ends = np.arange(L - 1, len(self.segment))
        return ends[self.segment[ends] == self.segment[ends - L + 1]]

    def window(self, end, shift=None):
        """The [C, D', L] window ending at column `end`, normalised like the C++ core; with
        `shift` (an index into depth_shifts_ns) made of the columns moved by that shift."""
        L = self.length
        if end < L - 1 or self.segment[end] != self.segment[end - L + 1]:
            raise IndexError(f"no full window ends at column {end}")
        if shift is not None and not 0 <= shift < len(self.depth_shifts_ns):
            raise IndexError(f"{self.path}: no depth shift {shift} (depth_shifts_ns {self.depth_shifts_ns}; "
                             "export_windows --depth-shifts stores them)")
        columns = self.columns if shift is None else self.shifted_columns[shift]
        w = np.ascontiguousarray(columns[end - L + 1:end + 1].transpose(1, 2, 0))
        return normalize(w, self.normalization)
