"""The harness's PNG figures (matplotlib, Agg backend), each written atomically."""
import os

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def _save(fig, path):
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)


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
    the map (grey), coloured by the error of the retrieved position, clipped at clip_m."""
    conds = list(panels)
    fig, axes = plt.subplots(1, len(conds), figsize=(3.8 * len(conds), 3.8), squeeze=False)
    origin = map_xy.min(axis=0)
    sc = None
    for ax, cond in zip(axes[0], conds):
        q, err = panels[cond]
        ax.plot(*(map_xy - origin).T, ".", color="0.8", ms=1, label="map")
        sc = ax.scatter(*(q - origin).T, c=np.minimum(err, clip_m), s=2, cmap="viridis_r", vmin=0, vmax=clip_m)
        ax.set_title(f"{cond}: top-1 error")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("easting - min (m)")
    axes[0][0].set_ylabel("northing - min (m)")
    fig.colorbar(sc, ax=axes[0].tolist(), shrink=0.8, label=f"error (m, clipped at {clip_m:g})")
    fig.suptitle(title)
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)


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


def confidence_vs_error(path, series, xlabel="confidence", title="online output: confidence vs. error"):
    """series: {label: (confidence, error)} scatter, error on a log axis."""
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for label, (c, e) in series.items():
        ok = np.isfinite(c) & np.isfinite(e)
        ax.scatter(c[ok], np.maximum(e[ok], 1e-2), s=2, alpha=0.4, label=label)
    ax.axhline(5.0, color="r", lw=0.8, ls="--", label="5 m")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("error (m)")
    ax.grid(alpha=0.3, which="both")
    ax.set_title(title)
    ax.legend(fontsize=8, markerscale=4)
    _save(fig, path)
