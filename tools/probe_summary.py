#!/usr/bin/env python3
"""Reads a `drycell probe` CSV and says where the kinetic energy comes from.

    python3 tools/probe_summary.py PROBE.csv [--top N] [--rise R]

Prints, over the whole probe: each effect's mean power into all cells (its
sources and sinks), the energy balance (sum of the powers against the
kinetic energy's own change), and for each kinetic-energy burst in a cell
(a local peak RISE times the cell's low of the WINDOW samples before, and a
real share of the tissue's) the effects whose work fed the rise.
"""
import csv
import sys
from collections import defaultdict

WINDOW = 50  # samples
RISE = 5.0


def main():
    global RISE
    args = sys.argv[1:]
    top = 5
    for flag in ("--top", "--rise"):
        if flag in args:
            k = args.index(flag)
            if flag == "--top":
                top = int(args[k + 1])
            else:
                RISE = float(args[k + 1])
            del args[k:k + 2]
    if len(args) != 1:
        sys.exit(__doc__)
    with open(args[0]) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{args[0]}: no rows")
    effects = [k[:-len("_fluid_W")] for k in rows[0] if k.endswith("_fluid_W")]
    by_step = defaultdict(dict)
    for r in rows:
        by_step[int(r["step"])][int(r["cell"])] = r
    steps = sorted(by_step)
    cells = sorted(by_step[steps[0]])

    def power(r, e):
        return float(r[e + "_fluid_W"]) + float(r[e + "_wall_W"])

    def ke(r):
        return float(r["ke_fluid_J"]) + float(r["ke_wall_J"])

    n = len(steps)
    t0, t1 = float(by_step[steps[0]][cells[0]]["time_s"]), float(by_step[steps[-1]][cells[0]]["time_s"])
    print(f"{args[0]}: steps {steps[0]} to {steps[-1]} ({n} samples, {t1 - t0:.3g} s), {len(cells)} cells")
    mean = {e: sum(power(by_step[s][c], e) for s in steps for c in cells) / n for e in effects}
    absmean = {e: sum(abs(power(by_step[s][c], e)) for s in steps for c in cells) / n for e in effects}
    print("\nmean power into all cells by effect (W; mean |per cell| beside it):")
    for e in sorted(effects, key=lambda e: mean[e]):
        if absmean[e] > 0:
            print(f"  {e:24s} {mean[e]:+.3e}   {absmean[e]:.3e}")
    ke_tot = [sum(ke(by_step[s][c]) for c in cells) for s in steps]
    print(f"\ntissue kinetic energy: {ke_tot[0]:.3e} J at the start, {ke_tot[-1]:.3e} J at the end, "
          f"max {max(ke_tot):.3e} J")
    # Balance: d(KE)/dt against the sum of all powers (trapezoid over the samples).
    work = 0.0
    for a, b in zip(steps, steps[1:]):
        dt = float(by_step[b][cells[0]]["time_s"]) - float(by_step[a][cells[0]]["time_s"])
        pa = sum(power(by_step[a][c], e) for c in cells for e in effects)
        pb = sum(power(by_step[b][c], e) for c in cells for e in effects)
        work += 0.5 * (pa + pb) * dt
    print(f"energy balance: kinetic energy changed by {ke_tot[-1] - ke_tot[0]:+.3e} J, "
          f"the effects' work over the samples {work:+.3e} J")

    # Bursts: a cell's kinetic energy at a local peak (the largest within
    # WINDOW samples either side) at least RISE times its lowest in the WINDOW
    # samples before, and at least 5 % of the tissue's. What fed it: each
    # effect's work into the cell from that low to the peak.
    bursts = []
    kc = {c: [ke(by_step[s][c]) for s in steps] for c in cells}
    for c in cells:
        k = kc[c]
        for i in range(WINDOW, n - 1):
            lo_i = min(range(i - WINDOW, i), key=lambda j: k[j])
            if k[i] < RISE * k[lo_i] or k[i] < 0.05 * ke_tot[i]:
                continue
            if k[i] < max(k[max(0, i - WINDOW):i + WINDOW + 1]):
                continue
            bursts.append((steps[i], c, lo_i, i))
    bursts.sort()
    print(f"\nbursts (a cell's kinetic energy peaking at >= {RISE:g} times its low of the {WINDOW} samples before, "
          f">= 5 % of the tissue's): {len(bursts)}")
    fed_by = defaultdict(int)
    for s, c, a, b in bursts:
        work = defaultdict(float)
        for i in range(a, b):
            dt = float(by_step[steps[i + 1]][c]["time_s"]) - float(by_step[steps[i]][c]["time_s"])
            for e in effects:
                work[e] += 0.5 * (power(by_step[steps[i]][c], e) + power(by_step[steps[i + 1]][c], e)) * dt
        feed = sorted(((w, e) for e, w in work.items() if w > 0), reverse=True)
        drain = sorted((w, e) for e, w in work.items() if w < 0)
        fed_by[feed[0][1] if feed else "none"] += 1
        ra, rb = by_step[steps[a]][c], by_step[s][c]
        print(f"  step {steps[a]}-{s} cell {c}{' (boundary)' if rb['on_boundary'] == '1' else ''}: "
              f"KE {kc[c][a]:.2e} -> {kc[c][b]:.2e} J, pressure residual {float(ra['pressure_residual']):+.2e} -> "
              f"{float(rb['pressure_residual']):+.2e}, area x{float(rb['area_m2']) / float(ra['area_m2']):.6f}, "
              f"contacts {ra['contacts']} -> {rb['contacts']}")
        print("      work in: " + ", ".join(f"{e} {w:+.2e} J" for w, e in feed[:3]) +
              "; out: " + ", ".join(f"{e} {w:+.2e} J" for w, e in drain[:3]))
    if bursts:
        print("  largest source of the rise: " + ", ".join(f"{e} in {m}" for e, m in sorted(fed_by.items(), key=lambda t: -t[1])))

    # The cells with the most kinetic energy on average, and what feeds them.
    avg = {c: sum(ke(by_step[s][c]) for s in steps) / n for c in cells}
    print(f"\nthe {top} cells with the most kinetic energy on average, and their mean power by effect (W):")
    for c in sorted(cells, key=lambda c: -avg[c])[:top]:
        m = {e: sum(power(by_step[s][c], e) for s in steps) / n for e in effects}
        pos = sorted(((v, e) for e, v in m.items() if v > 0), reverse=True)
        neg = sorted((v, e) for e, v in m.items() if v < 0)
        print(f"  cell {c} (KE {avg[c]:.2e} J): sources " + ", ".join(f"{e} {v:+.2e}" for v, e in pos[:3]) +
              "; sinks " + ", ".join(f"{e} {v:+.2e}" for v, e in neg[:3]))


if __name__ == "__main__":
    main()
