"""The localizer on the real grids (make eval-real, the suite's rows with `online: true`):
each line of a site's groups is localized by localize_bag on a map of the group's other
lines (build_map), the retrieval columns' leave-own-line-out protocol, and scored by
online_metrics per column (site, cross-day) and pooled, with the suite's radius for a
correct output (the real overlay's confidence radius) and its false-fix distance.

A line's CSV is kept in the cache under the hash of everything it depends on (the build
of the tools, weights, config and overlay contents, settings, the map's bags and the query bag); the map file is
removed once its line is localized (one per line would fill gigabytes)."""
import hashlib
import os

from edenet_localization import online_metrics

from . import data, online
from ..atomic import atomic_path


def _identity(build, weights, config, overlays, sets, utm_zone, maps, query):
    h = hashlib.sha256()
    h.update(data.build_identity(build, "build_map", "localize_bag").encode())
    for path in [weights, config] + list(overlays):
        h.update(open(path, "rb").read())
    h.update(f"sets {' '.join(sets)} zone {utm_zone} v1;".encode())
    for bag in list(maps) + [query]:
        st = os.stat(bag)
        h.update(f"{os.path.abspath(bag)} {st.st_size} {st.st_mtime_ns};".encode())
    return h.hexdigest()[:24]


def localize_groups(build, cache, groups_yaml, weights, config, sets, overlays, utm_zone,
                    correct_m, false_fix_m, progress=None):
    """(per-line summaries, {column: pooled summary}) of every query line of the groups."""
    rows = []
    for _, maps, queries in data.groups_file(groups_yaml):
        for q, cond in queries:
            own = [m for m in maps if os.path.abspath(m) != os.path.abspath(q)]
            if not own:
                raise ValueError(f"{groups_yaml}: {q} has no other line to map")
            key = _identity(build, weights, config, overlays, sets, utm_zone, own, q)
            csv = os.path.join(cache, key + ".csv")
            if not os.path.exists(csv):
                map_file = os.path.join(cache, key + ".map.h5")
                try:
                    online.build_map(build, own, weights, map_file, config, sets, utm_zone, overlays)
                    with atomic_path(csv, suffix=".csv") as tmp:
                        online.localize(build, map_file, weights, q, tmp, config, sets, overlays)
                finally:
                    if os.path.exists(map_file):
                        os.remove(map_file)
            if progress:
                progress(f"{cond}: {os.path.basename(q)}")
            m = online_metrics.summarize(online_metrics.read_csv(csv), online_metrics.CONFIDENT,
                                         false_fix_m=false_fix_m, correct_m=correct_m)
            rows.append({"query": os.path.basename(q)[:-4], "condition": cond, **m})
    pooled = {c: online_metrics.pool([r for r in rows if r["condition"] == c])
              for c in dict.fromkeys(r["condition"] for r in rows)}
    return rows, pooled
