"""Windows for training and validation, taken from export_windows files.

Every window comes from the C++ scan core through WindowFile (no preprocessing here).
A window is labelled with the ground-truth position of its newest column (what an online
localizer reports). Runs of the same world share one metric frame (UTM for the
simulator); positives and negatives are always taken from *other* runs of the same world
than the anchor, since a run trivially matches itself.
"""
import copy
import os

import numpy as np

from .weights_io import typed_preprocess_value
from .windows import WindowFile


def world_of_bag(bag):
    """The world of a bag: its folder (world_<seed> for the simulator suites; one folder per
    surveyed area for a user's bags)."""
    return os.path.basename(os.path.dirname(bag)) or "default"


def world_of(wf):
    """The world a run belongs to: that of its source bag."""
    return world_of_bag(wf.attrs["source_bag"])


def run_name(wf):
    return os.path.splitext(os.path.basename(wf.attrs["source_bag"]))[0]


class WindowSet:
    """All usable windows of a group of runs: (run, end column) with their positions."""

    def __init__(self, paths, stride_m=0.5, inputs_per_world=False):
        """`inputs_per_world`: runs of different worlds may differ in preprocessing (sites of
        different antennas, each on its own input); runs of one world never do."""
        self.files = [WindowFile(p) for p in paths]
        if not self.files:
            raise ValueError("no window files given")
        lengths = {wf.length for wf in self.files}
        pre = {}
        for wf in self.files:
            pre.setdefault(world_of(wf) if inputs_per_world else None, set()).add(wf.attrs["preprocessing"])
        if len(lengths) != 1 or any(len(p) != 1 for p in pre.values()):
            raise ValueError("window files disagree in window length or preprocessing"
                             + (" within a world" if inputs_per_world else "") +
                             ": export them all with the same config")
        worlds = sorted({world_of(wf) for wf in self.files})
        runs, ends, xy = [], [], []
        self.world_ids = []
        for r, wf in enumerate(self.files):
            spacing = float(wf.attrs["window_spacing_m"])
            step = max(1, int(round(stride_m / spacing))) if spacing > 0 else 1
            e = wf.valid_ends()[::step]
            e = e[np.isfinite(wf.easting[e]) & np.isfinite(wf.northing[e])]
            runs.append(np.full(len(e), r))
            ends.append(e)
            xy.append(np.stack([wf.easting[e], wf.northing[e]], axis=1))
            self.world_ids.append(worlds.index(world_of(wf)))
        self.run = np.concatenate(runs)
        self.end = np.concatenate(ends)
        self.xy = np.concatenate(xy)
        self.world = np.array(self.world_ids)[self.run]
        self.worlds = worlds
        self.shift = None  # at_shift(): windows of the depth-shifted columns

    def __len__(self):
        return len(self.end)

    def window(self, i):
        return self.files[self.run[i]].window(int(self.end[i]), self.shift)

    def at_shift(self, k):
        """The same windows made of the columns moved by the k-th of their files'
        depth_shifts_ns (export_windows --depth-shifts), as the localizer's engine for
        that shift sees them."""
        view = copy.copy(self)
        view.shift = k
        return view

    def batch(self, indices):
        return np.stack([self.window(i) for i in indices])

    def preprocessing(self):
        return self.files[0].preprocessing()

    def spacing_m(self):
        return float(self.files[0].attrs["window_spacing_m"])

    def runs_named(self, predicate):
        """Window indices of the runs whose name satisfies `predicate`."""
        keep = [r for r, wf in enumerate(self.files) if predicate(run_name(wf))]
        return np.flatnonzero(np.isin(self.run, keep))


class NearPlaces:
    """Windows of other runs of the same world in a ring around a window: farther than
    r_min and within r_max. With r_min < 0 the whole disc (a window's positives: the same
    place on other runs); with r_min = --neg-radius places a few metres along the road,
    which a retrieval confuses most (on validation worlds a quarter of the queries' best
    match lies 3-10 m from the truth) and a pool drawn at random over a world rarely holds.
    A grid hash with r_max cells, built once."""

    def __init__(self, ws, r_min, r_max):
        if not r_min < r_max or r_max <= 0:
            raise ValueError(f"near places: need r_min < r_max and r_max > 0, got {r_min:g}, {r_max:g}")
        self.ws, self.r_min, self.r_max = ws, r_min, r_max
        self.grid = np.floor(ws.xy / r_max).astype(np.int64)
        self.cells = {}
        for i, (gx, gy) in enumerate(self.grid):
            self.cells.setdefault((ws.world[i], gx, gy), []).append(i)

    def of(self, i):
        """Index array of the windows in window i's ring."""
        ws, (gx, gy) = self.ws, self.grid[i]
        cand = np.array([j for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                         for j in self.cells.get((ws.world[i], gx + dx, gy + dy), [])], dtype=np.int64)
        d = np.hypot(*(ws.xy[cand] - ws.xy[i]).T)
        return cand[(d > self.r_min) & (d <= self.r_max) & (ws.run[cand] != ws.run[i])]


def cross_run_neighbours(ws, radius_m):
    """For each window, the windows of other runs in the same world within radius_m
    (a list of index arrays)."""
    disc = NearPlaces(ws, -1.0, radius_m)
    return [disc.of(i) for i in range(len(ws))]


def preprocess_for_weights(ws):
    """The export's preprocessing (PreprocessConfig::canonical) typed for the weights file."""
    return {k: typed_preprocess_value(k, v) for k, v in ws.preprocessing().items()}
