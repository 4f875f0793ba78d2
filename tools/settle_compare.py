#!/usr/bin/env python3
"""Runs library cases with settle = "dynamics" and with their own settle mode,
side by side (docs/time-to-solution.md, issue 14 point 2).

  tools/settle_compare.py [--drycell build/app/drycell] [--out runs/settle_compare]
                          [--lowest-state 0.3] [--jobs 2] CASE.toml ...

For each case it writes OUT/<name>/dynamics.toml (the case with settle =
"dynamics" and its material path made absolute) and runs both, one thread
each, then prints one markdown row per state: steps, wall seconds and every
metric of sweep.csv from both runs, with the differences the issue names
(A/A0 and P/P0 within 1e-3, porosity/porosity0 within 2e-3).
"""
import argparse
import csv
import pathlib
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

METRICS = ["A_over_A0", "P_over_P0", "R_over_R0", "EL_over_EL0", "C_over_C0", "porosity_over_porosity0"]
LIMITS = {"A_over_A0": 1e-3, "P_over_P0": 1e-3, "porosity_over_porosity0": 2e-3}


def dynamics_copy(case: pathlib.Path, out: pathlib.Path) -> pathlib.Path:
    text = case.read_text()
    mat = re.search(r'^material\s*=\s*"([^"]+)"', text, re.M)
    text = text.replace(mat.group(0), f'material = "{(case.parent / mat.group(1)).resolve()}"')
    text = re.sub(r'^settle\s*=.*\n', '', text, flags=re.M)
    text = text.replace("[run]\n", '[run]\nsettle = "dynamics"\n', 1)
    name = re.search(r'^name\s*=\s*"([^"]+)"', text, re.M).group(1)
    path = out / name / "dynamics.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def run(drycell, case, folder, lowest):
    cmd = [drycell, "run", str(case), "--out", str(folder), "--threads", "1", "--quiet", "--lowest-state", str(lowest)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stderr.strip()


def rows(folder):
    with open(folder / "sweep.csv") as f:
        return list(csv.DictReader(f))


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--drycell", default="build/app/drycell")
    ap.add_argument("--out", default="runs/settle_compare")
    ap.add_argument("--lowest-state", type=float, default=0.3)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    jobs = []
    for c in a.cases:
        case = pathlib.Path(c)
        dyn = dynamics_copy(case, out)
        base = dyn.parent
        jobs.append((case.stem, (case, base / "own"), (dyn, base / "dynamics")))
    with ThreadPoolExecutor(a.jobs) as pool:
        futs = {(n, k): pool.submit(run, a.drycell, c, f, a.lowest_state)
                for n, own, dyn in jobs for k, (c, f) in (("own", own), ("dynamics", dyn))}
    failed = False
    print("| case | X/X0 | steps dynamics | steps own | wall s dynamics | wall s own | "
          + " | ".join(f"{m} dyn / own (diff)" for m in METRICS) + " | within the issue's limits |")
    print("|---" * (7 + len(METRICS)) + "|")
    for name, own, dyn in jobs:
        for k in ("own", "dynamics"):
            rc, err = futs[(name, k)].result()
            if rc != 0:
                print(f"{name} ({k}): exit {rc}: {err}", file=sys.stderr)
                failed = True
        ra = {r["x_over_x0_nominal"]: r for r in rows(dyn[1])} if (dyn[1] / "sweep.csv").exists() else {}
        rb = {r["x_over_x0_nominal"]: r for r in rows(own[1])} if (own[1] / "sweep.csv").exists() else {}
        for x in ra:
            if x not in rb:
                continue
            p, q = ra[x], rb[x]
            cells, ok = [], True
            for m in METRICS:
                u, v = num(p.get(m)), num(q.get(m))
                d = v - u
                if m in LIMITS and d == d and abs(d) > LIMITS[m]:
                    ok = False
                cells.append(f"{u:.5f} / {v:.5f} ({d:+.1e})" if u == u else "-")
            print(f"| {name} | {x} | {p['steps']} | {q['steps']} | {num(p['wall_time_s']):.0f} | "
                  f"{num(q['wall_time_s']):.0f} | " + " | ".join(cells) + f" | {'yes' if ok else 'NO'} |")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
