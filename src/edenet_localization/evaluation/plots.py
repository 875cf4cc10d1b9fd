"""The harness's PNG figures (matplotlib, Agg backend), each written atomically."""
import os

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from ..atomic import atomic_path


def _save(fig, path):
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=100)
    plt.close(fig)


def recall_curves(path, curves, radius_m):
    """curves: {condition: {method: recall@N array (N = 1..)}} -> one panel per condition."""
    conds = list(curves)
    fig, axes = plt.subplots(1, len(conds), figsize=(3.6 * len(conds), 3.4), squeeze=False)
    for ax, cond in zip(axes[0], conds):
        for method, curve in curves[cond].items():
            ax.plot(np.arange(1, len(curve) + 1), curve, "-", label=method)
        ax.set_title(f"{cond} (R = {radius_m:g} m)")
        ax.set_xlabel("N (retrieved map windows)")
        ax.set_ylim(0, 1)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("recall@N")
    axes[0][-1].legend(fontsize=8)
    _save(fig, path)


def trajectory(path, map_xy, panels, title, clip_m=20.0):
    """panels: {condition: (query_xy [Q, 2], top-1 error [Q])}: the query positions over
    the map (grey), coloured by the error of the retrieved position, clipped at clip_m;
    the larger errors are drawn first so the correct retrievals stay visible."""
    conds = list(panels)
    cols = min(2, len(conds))
    rows = (len(conds) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.2 * cols, 4.6 * rows), squeeze=False, constrained_layout=True)
    origin = map_xy.min(axis=0)
    sc = None
    for ax, cond in zip(axes.ravel(), conds):
        q, err = panels[cond]
        order = np.argsort(-err)
        ax.plot(*(map_xy - origin).T, "-", color="0.6", lw=0.8, zorder=1, label="map run")
        sc = ax.scatter(*(q[order] - origin).T, c=np.minimum(err[order], clip_m), s=14, cmap="viridis_r", zorder=2,
                        vmin=0, vmax=clip_m)
        ax.set_title(f"{cond}: top-1 error (within 3 m: {(err <= 3).mean():.0%})")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("easting - min (m)")
        ax.set_ylabel("northing - min (m)")
    for ax in axes.ravel()[len(conds):]:
        ax.axis("off")
    fig.colorbar(sc, ax=axes.ravel().tolist(), shrink=0.7,
                 label=f"error of the retrieved position (m, clipped at {clip_m:g})")
    fig.suptitle(title)
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=90)
    plt.close(fig)


def error_cdf(path, errors, xlabel="error (m)", title="online output: error CDF"):
    """errors: {label: array of metres}."""
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for label, e in errors.items():
        e = np.sort(e[np.isfinite(e)])
        if len(e):
            ax.plot(e, np.arange(1, len(e) + 1) / len(e), label=label)
    ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("fraction of outputs")
    ax.set_ylim(0, 1)
    ax.grid(alpha=0.3, which="both")
    ax.set_title(title)
    ax.legend(fontsize=8)
    _save(fig, path)


def confidence_vs_error(path, series, xlabel="confidence", title="online output: confidence vs. error",
                        correct_m=3.0, max_points=4000, bins=10):
    """series: {label: (confidence, error)}: a scatter (at most max_points per label, evenly
    subsampled), error on a log axis, and the calibration curve: per confidence bin the
    fraction of outputs within correct_m against the bin's mean confidence."""
    fig, (ax, cal) = plt.subplots(1, 2, figsize=(10, 3.8))
    edges = np.linspace(0, 1, bins + 1) if xlabel == "confidence" else None
    for label, (c, e) in series.items():
        ok = np.isfinite(c) & np.isfinite(e)
        c, e = c[ok], e[ok]
        step = max(1, len(c) // max_points)
        ax.scatter(c[::step], np.maximum(e[::step], 1e-2), s=2, alpha=0.4, label=label)
        b = edges if edges is not None else np.quantile(c, np.linspace(0, 1, bins + 1)) if len(c) else []
        xs, ys = [], []
        for lo, hi in zip(b[:-1], b[1:]):
            sel = (c >= lo) & (c <= hi)
            if sel.sum() >= 20:
                xs.append(c[sel].mean())
                ys.append((e[sel] <= correct_m).mean())
        cal.plot(xs, ys, "-o", ms=3, label=label)
    ax.axhline(5.0, color="r", lw=0.8, ls="--", label="5 m")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("error (m)")
    ax.grid(alpha=0.3, which="both")
    ax.set_title(title)
    ax.legend(fontsize=7, markerscale=4)
    if edges is not None:
        cal.plot([0, 1], [0, 1], "k:", lw=0.8, label="calibrated")
    cal.set_xlabel(f"mean {xlabel} in the bin")
    cal.set_ylabel(f"fraction within {correct_m:g} m")
    cal.set_ylim(0, 1)
    cal.grid(alpha=0.3)
    cal.set_title("calibration")
    cal.legend(fontsize=7)
    _save(fig, path)


def replay(path, cols, title, clip_m=10.0):
    """One replay (online_metrics columns): the estimates over the true track, coloured by
    their error (clipped at clip_m), and the error over time with the filter's status."""
    t = cols["stamp"] - cols["stamp"][0]
    truth = np.stack([cols["truth_easting"], cols["truth_northing"]], axis=1)
    est = np.stack([cols["easting"], cols["northing"]], axis=1)
    err = cols["error_m"]
    known = np.isfinite(truth).all(axis=1)
    origin = truth[known].min(axis=0) if known.any() else est.min(axis=0)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12.5, 4.8), gridspec_kw={"width_ratios": [1.1, 1]})
    ax.plot(*(truth[known] - origin).T, "-", color="0.55", lw=1.2, label="truth")
    order = np.argsort(-np.nan_to_num(err, nan=clip_m))
    sc = ax.scatter(*(est[order] - origin).T, c=np.minimum(np.nan_to_num(err[order], nan=clip_m), clip_m), s=6,
                    cmap="viridis_r", vmin=0, vmax=clip_m, label="estimate")
    fig.colorbar(sc, ax=ax, label=f"error (m, clipped at {clip_m:g})")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("easting - min (m)")
    ax.set_ylabel("northing - min (m)")
    ax.legend(fontsize=8, loc="best")
    ax.set_title("estimated trajectory against the truth")
    colours = {"TRACKING": "tab:green", "RELOCALIZING": "tab:orange", "LOST": "tab:red", "INITIALIZING": "0.5"}
    for status, colour in colours.items():
        sel = cols["status"] == status
        if sel.any():
            bx.scatter(t[sel], err[sel], s=3, color=colour, label=status.lower())
    bx.set_yscale("symlog", linthresh=1.0)
    bx.set_xlabel("time since the first output (s)")
    bx.set_ylabel("error (m)")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=8, markerscale=3)
    bx.set_title("error over time, by status")
    fig.suptitle(title)
    _save(fig, path)
