#!/usr/bin/env python3
"""How a run's cell walls folded: read off its snapshots (state_*/final.xyz).

For every dried state of a run folder (against its fresh state_1.00):
- tortuosity: wall length between two set-up hexagon corners over the
  straight distance between them, mean over the shared sides (double walls,
  bonded to a neighbour by pectin) and over the free sides (the tissue's
  outline, a single cell's whole wall); 1 is a straight side, a wrinkled
  side is longer than its chord;
- chord: that corner-to-corner distance over its fresh value;
- wall to fluid: each wall particle's distance to its own cell's nearest
  fluid particle, in set-up spacings x0, at the corners and along the sides;
- double-wall gap: each shared-side wall particle's distance to the
  neighbour's wall line (its polyline, not its particles) over T_p, median
  and 5th percentile: below 1 the two walls interlock (slid by half a
  spacing, docs/stability.md, D35);
- cells' share: the cells' wall-polygon areas over the tissue's outline area
  (summary.json), the rest being the pectin band and the junctions.

Usage: python3 tools/wall_shape.py RUN_FOLDER [RUN_FOLDER ...]
The wall particles per side are read from the run's summary.json. The corners
are every per_side-th wall particle of a cell, as the set-up lays them out
(model/geometry.cpp). Pure Python; a 39-cell paper tissue takes some seconds.
"""
import csv
import json
import math
import pathlib
import statistics
import sys

T_P = 8e-6  # the pectin gap of both materials (Table 1), m


def read_xyz(path):
    """Wall and fluid positions per cell from an extended-XYZ snapshot."""
    walls, fluid = {}, {}
    lines = path.read_text().split("\n")[2:]
    for line in lines:
        t = line.split()
        if len(t) < 5:
            continue
        xy = (float(t[1]), float(t[2]))
        (walls if t[0] == "W" else fluid).setdefault(int(t[4]), []).append(xy)
    return walls, fluid


def grid(points, size):
    g = {}
    for i, (p, _) in enumerate(points):
        g.setdefault((int(p[0] // size), int(p[1] // size)), []).append(i)
    return g


def nearest_by(p, points, g, size, measure):
    """Smallest measure(j) over the points within one grid ring of p (inf for a point it refuses)."""
    gx, gy = int(p[0] // size), int(p[1] // size)
    best = math.inf
    for a in (-1, 0, 1):
        for b in (-1, 0, 1):
            for j in g.get((gx + a, gy + b), []):
                best = min(best, measure(j))
    return best


def nearest(p, points, g, size, accept):
    """Distance from p to the nearest of points (within one grid ring) that accept() takes."""
    return nearest_by(p, points, g, size,
                      lambda j: math.dist(p, points[j][0]) if accept(points[j][1]) else math.inf)


def per_side(run):
    summary = json.loads((run / "state_1.00" / "summary.json").read_text())
    if "wall_particles_per_side" not in summary:
        sys.exit(f"{run}/state_1.00/summary.json: no wall_particles_per_side")
    return int(summary["wall_particles_per_side"])


def shared_sides(walls0, k, tp):
    """(cell, side) -> True where the side's middle particle has another cell's wall within 1.5 T_p."""
    pts = [(p, c) for c, w in walls0.items() for p in w]
    g = grid(pts, 2 * tp)
    out = {}
    for c, w in walls0.items():
        for q in range(6):
            mid = w[(q * k + k // 2) % len(w)]
            out[(c, q)] = nearest(mid, pts, g, 2 * tp, lambda cc, c=c: cc != c) < 1.5 * tp
    return out


def segment_distance(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    L2 = ax * ax + ay * ay
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / L2))
    return math.dist(p, (a[0] + t * ax, a[1] + t * ay))


def double_wall_gaps(walls, k, shared, tp):
    """Shared-side wall particles' distances to the nearest other cell's wall line, over tp."""
    pts = [(p, (c, i)) for c, w in walls.items() for i, p in enumerate(w)]
    g = grid(pts, 3 * tp)
    out = []
    for c, wc in walls.items():
        for i, p in enumerate(wc):
            if i % k == 0 or not shared[(c, (i // k) % 6)]:
                continue  # corners belong to two sides
            def to_line(j, p=p, c=c):
                oc, oi = pts[j][1]
                if oc == c:
                    return math.inf
                ow = walls[oc]
                return segment_distance(p, ow[oi], ow[(oi + 1) % len(ow)]) / tp

            best = nearest_by(p, pts, g, 3 * tp, to_line)
            if math.isfinite(best):
                out.append(best)
    return sorted(out)


def cells_share(state):
    summary = json.loads((state / "summary.json").read_text())
    outline = (summary.get("tissue") or {}).get("tissue_area_m2")
    cells = state / "cells.csv"
    if not outline or not cells.exists():
        return None
    with cells.open(newline="") as f:
        return sum(float(r["A_m2"]) for r in csv.DictReader(f)) / outline


def describe(run):
    k = per_side(run)
    walls0, _ = read_xyz(run / "state_1.00" / "final.xyz")
    w = next(iter(walls0.values()))
    x0 = statistics.median(math.dist(w[i], w[i - 1]) for i in range(len(w)))
    shared = shared_sides(walls0, k, T_P)
    rows = []
    for state in sorted(run.glob("state_*"), reverse=True):
        walls, fluid = read_xyz(state / "final.xyz")
        tort = {True: [], False: []}
        chord = []
        for c, wc in walls.items():
            w0 = walls0[c]
            n = len(wc)
            for q in range(6):
                a, b = q * k, (q + 1) * k
                length = sum(math.dist(wc[i % n], wc[(i + 1) % n]) for i in range(a, b))
                ch = math.dist(wc[a % n], wc[b % n])
                tort[shared[(c, q)]].append(length / ch)
                chord.append(ch / math.dist(w0[a % n], w0[b % n]))
        corner, side = [], []
        for c, wc in walls.items():
            pts = [(p, c) for p in fluid.get(c, [])]
            g = grid(pts, 3 * x0)
            for i, p in enumerate(wc):
                d = nearest(p, pts, g, 3 * x0, lambda _: True) / x0
                if math.isfinite(d):
                    (corner if i % k == 0 else side).append(d)

        def mean(v):
            return f"{statistics.mean(v):.4f}" if v else "-"

        line = (f"{state.name[6:]}: tortuosity shared {mean(tort[True])} ({len(tort[True])} sides), "
                f"free {mean(tort[False])} ({len(tort[False])}); chord/chord0 {mean(chord)}; "
                f"wall to fluid {mean(corner)} x0 at corners, {mean(side)} along sides")
        gaps = double_wall_gaps(walls, k, shared, T_P)
        if gaps:
            line += (f"; double-wall gap {gaps[len(gaps) // 2]:.3f} T_p median, "
                     f"{gaps[int(0.05 * (len(gaps) - 1))]:.3f} 5th percentile")
        share = cells_share(state)
        if share is not None and tort[True]:
            line += f"; cells' share {share:.4f}"
        rows.append(line)
    print(f"{run} ({k} a side)")
    for r in rows:
        print("  " + r)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for arg in sys.argv[1:]:
        describe(pathlib.Path(arg))
