#!/usr/bin/env python3
"""Writes the case library in cases/ from one template per scene.

cases/single_cell and cases/tissue hold the library under the paper's
protocol (prescribed moisture, D10); cases/turgor/ their turgor-controlled
twins (<material>_<variant>_turgor_<resolution>).

The generated .toml files are committed: they are the data a user reads and
edits. Run this after changing a template (python3 tools/make_cases.py).
"""
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent / "cases"

# Resolutions: wall particles per hexagon side, and the fixed time step that
# goes with them (the paper's 2e-9 s at 16 a side; the acoustic limit
# 0.25 h/c grows with the spacing, so coarser runs take a larger step).
RES = {
    "paper": dict(per_side=16, dt="2e-9", max_steps=1000000, max_time="2e-3", tol="1e-4"),
    "quick": dict(per_side=8, dt="4e-9", max_steps=500000, max_time="2e-3", tol="1e-4"),
    "coarse": dict(per_side=6, dt="5e-9", max_steps=400000, max_time="2e-3", tol="1e-4"),
}
# Tissues: "quick" is 6 a side (about 4,000 particles) so that the whole
# library fits in `make validate`; its equilibrium tolerance on area and mass
# creep is 3e-4 per window (a creep rate of 30/s; with the ~3e-4 s creep time
# seen in tissues that leaves about 1 % of area to come). Paper: 1e-4.
TISSUE_RES = {
    "paper": dict(RES["paper"], dt='"auto"\ndt_factor = 0.8', max_steps=4000000, max_time="5e-3"),
    "quick": dict(RES["coarse"], tol="3e-4", dt='"auto"\ndt_factor = 0.8', max_steps=1000000),
}
# Paper tissues take the adaptive step too: the paper's fixed 2e-9 s is above
# the grape tissues' limit from X/X0 = 0.2 on (docs/stability.md mechanisms 7
# and 9); set dt = 2e-9 to run the paper's setting. The grape dense tissue
# needs 1.37e6 steps at X/X0 = 0.1 to settle (mechanism 10): max_steps 4e6.
# (quick tissues take 0.8 of the stability limit, re-evaluated every check:
# about 5.8e-9 s fresh, set by the combined wall springs (cell-cell contact
# the stiffest), falling as sqrt(X/X0) with the wall mass to ~1.6e-9 s at
# X/X0 = 0.1, where a state needs ~450,000 steps: hence max_steps 1e6.)
# Tissues have lightly damped collective modes (cells rattling on their
# pectin springs: nothing in the paper's force set damps a cell's rigid
# motion), so their cases add relaxation damping (docs/model-decisions.md D13).
RELAXATION_TIME = "1e-5"
# The turgor-controlled mini tissue (6 wall particles a side) takes twice the
# damping: without its pore (the dense variant a study plans from it) it keeps
# a limit cycle at 1e-5 under the wall-line contact (D35) - the double walls
# flap, the SPH pressure feeding them +3e-6 W net, wall drift 1.0-1.6 x the
# 2 mm/s tolerance for 250,000 steps, no equilibrium by max_time; at 5e-6 it
# settles in 39,000 steps (docs/stability.md, "The mini tissue's limit cycle").
# The cycle is fed by the paper's one-way height coupling: with the option
# `cell_height_reaction` (D36) it settles at 1e-5 too; the cases keep the
# paper's coupling and the extra damping.
MINI_TURGOR_RELAXATION_TIME = "5e-6"

SINGLE_EFFECTS = [
    "continuity", "equation_of_state", "pressure_force", "viscous_force",
    "wall_stiffness", "wall_damping", "wall_bending", "wall_fluid_repulsion",
    "wall_fluid_attraction", "wall_wall_repulsion", "cell_height", "smoothing_length",
    "wall_contraction", "wall_drying", "osmotic_mass_transfer",
]
# Cell-cell contact against the neighbour's wall line (D35), not eq. A.22's
# particle pairs: pairs let two walls spaced wider than T_p nest by half a
# spacing at no cost, and at quick resolution that band is lost as the tissue
# dries; the paper-resolution tissues agree under both (docs/model-decisions.md
# D35). Set "cell_cell_repulsion" to run the paper's eq. A.22.
CELL_CONTACT = "cell_cell_repulsion_segment"
TISSUE_EFFECTS = SINGLE_EFFECTS + ["pectin", CELL_CONTACT, "relaxation_damping"]

# Removed interior cells (row-major slots of the 7-row 6/5/6/5/6/5/6
# honeycomb, bottom row first): point-symmetric about the tissue centre,
# no two touching, none on the boundary, each set inside the next.
PORES = {
    "dense": [],
    "porous05": [8, 30],
    "porous10": [12, 15, 23, 26],
    "porous15": [8, 12, 15, 23, 26, 30],
    "porous20": [8, 12, 15, 19, 23, 26, 30],
}

STATES_SINGLE = {"fresh": [1.0], "x08": [1.0, 0.8], "x06": [1.0, 0.6], "x04": [1.0, 0.4], "x03": [1.0, 0.3]}
SWEEP = [1.0, 0.8, 0.6, 0.4, 0.3]
# The stability map's cases (issue 6) go on below the paper's 0.3.
SWEEP_DEEP = SWEEP + [0.2, 0.1]
DEEP_VARIANTS = ("dense", "porous20")


def effects_block(effects):
    items = ",\n        ".join(", ".join(f'"{e}"' for e in effects[i:i + 4]) for i in range(0, len(effects), 4))
    return f"[effects]\nlist = [{items}]\n"


def run_block(r, relaxation=None, checkpoint=None, turgor=False):
    extra = f"relaxation_time = {relaxation}\n" if relaxation else ""
    # Every library case, both readings (issue 13 point 1). The lagged update
    # (still an option) was the turgor-controlled default while per-particle
    # osmosis damped the density mode it feeds; with the library's equal-mass
    # osmosis (D25, bulk_mean) a fresh cell inflating under it runs away
    # within 1,000 steps.
    if turgor:
        extra += ('# The half-step density update (D24), as under prescribed moisture: with\n'
                  '# equal-mass osmosis (D25) the lagged one runs away in the fresh inflation.\n'
                  'density_update = "half_step"\n')
    else:
        extra += ('# The half-step density update (D24): the prescribed-moisture reading is\n'
                  '# unstable with the lagged one (docs/stability.md).\n'
                  'density_update = "half_step"\n')
    if checkpoint:
        extra += ("# A long sweep: OUT/checkpoint.bin every so many steps; continue an\n"
                  "# interrupted run with `drycell run CASE --out OUT --resume`.\n"
                  f"checkpoint_interval = {checkpoint}\n")
    return f"""[run]
dt = {r['dt']}
max_steps = {r['max_steps']}
max_time = {r['max_time']}
check_interval = 100
sample_interval = 1000
{extra}
# Turgor equilibrium (docs/model-decisions.md D12): over two consecutive
# windows of 1e-5 s, every cell's |P + Pi|/|Pi| < 1 %, window means of fluid
# mass and cell areas change by < {r['tol']}, and walls drift slower than 2 mm/s.
[run.equilibrium]
window = 1e-5
windows = 2
pressure_tol = 0.01
mass_tol = {r['tol']}
area_tol = {r['tol']}
speed_tol = 2e-3
"""


# The turgor-controlled reading (D10) is an option: its twins of the library
# cases live in cases/turgor/, named <material>_<variant>_turgor_<resolution>.
TURGOR_NOTE = """# The turgor-controlled reading (an option, D10): osmosis runs in every state
# and pins the fluid density at rho0, so a dried cell holds more water than
# its X/X0 (issue 13); the library's default is the paper's prescribed
# moisture (cases/single_cell, cases/tissue). Kept for the side-by-side of
# the two readings and as the reference of the tests that pin its dynamics.
"""


def tissue_geometry(per_side, rows, removed):
    """The [geometry] block of a honeycomb tissue (rows of 6/5 or 4/3 cells)."""
    per_row = "[6, 5]" if rows == 7 else "[4, 3]"
    return f"""[geometry]
scene = "tissue"
wall_particles_per_side = {per_side}
fluid_wall_gap = 1.0
rows = {rows}
cells_per_row = {per_row}
removed_cells = {removed}
"""


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def single_cells():
    for mat in ("apple", "grape"):
        for variant, states in STATES_SINGLE.items():
            for res in ("paper", "coarse", "quick"):
                r = RES[res]
                name = f"{mat}_{variant}_turgor_{res}"
                what = "fresh" if variant == "fresh" else f"dried to X/X0 = {states[-1]} from the fresh equilibrium"
                write(ROOT / "turgor" / "single_cell" / f"{name}.toml", f"""# Single {mat} cell, {what}, turgor-controlled reading;
# {r['per_side']} wall particles a side ({6 * r['per_side']} wall particles). Generated by tools/make_cases.py.
{TURGOR_NOTE}[case]
name = "{name}"
description = "Single {mat} cell, {what}, turgor-controlled reading, {res} resolution"
material = "../../materials/{mat}.toml"

[geometry]
scene = "single_cell"
wall_particles_per_side = {r['per_side']}
fluid_wall_gap = 1.0

[drying]
states = {states}
reading = "turgor_controlled"
turgor_exponent = 1.0
ramp_time = 2e-5

{run_block(r, turgor=True)}
{effects_block(SINGLE_EFFECTS)}""")


def tissues():
    for mat in ("apple", "grape"):
        for variant, removed in PORES.items():
            for res in ("paper", "quick"):
                r = TISSUE_RES[res]
                name = f"{mat}_{variant}_turgor_{res}"
                what = "dense 39-cell tissue" if not removed else f"porous tissue, {len(removed)} cells removed"
                sweep = SWEEP_DEEP if variant in DEEP_VARIANTS else SWEEP
                write(ROOT / "turgor" / "tissue" / f"{name}.toml", f"""# {mat.capitalize()} {what}, turgor-controlled reading, drying sweep {sweep};
# {r['per_side']} wall particles a side. Generated by tools/make_cases.py.
{TURGOR_NOTE}[case]
name = "{name}"
description = "{mat.capitalize()} {what}, turgor-controlled reading, {res} resolution"
material = "../../materials/{mat}.toml"

{tissue_geometry(r['per_side'], 7, removed)}
[drying]
states = {sweep}
reading = "turgor_controlled"
turgor_exponent = 1.0
ramp_time = 2e-5
on_failure = "stop"

{run_block(r, RELAXATION_TIME, 50000 if res == 'paper' else None, turgor=True)}
{effects_block(TISSUE_EFFECTS)}""")


def mini_tissue():
    """An 18-cell tissue with one pore: the smoke profile's tissue, seconds to run."""
    r = TISSUE_RES["quick"]
    for mat in ("apple", "grape"):
        name = f"{mat}_mini_turgor_quick"
        write(ROOT / "turgor" / "tissue" / f"{name}.toml", f"""# {mat.capitalize()} mini tissue: 5 rows of 4/3 cells, one interior cell removed,
# turgor-controlled reading; a small tissue for the smoke profile and the
# tests (a dried state settles in some 40,000 steps, the prescribed one's in
# some 200,000). Generated by tools/make_cases.py.
{TURGOR_NOTE}[case]
name = "{name}"
description = "{mat.capitalize()} 18-slot tissue with one pore, turgor-controlled reading, coarse resolution"
material = "../../materials/{mat}.toml"

{tissue_geometry(r['per_side'], 5, [8])}
[drying]
states = [1.0, 0.6]
reading = "turgor_controlled"
turgor_exponent = 1.0
ramp_time = 2e-5
on_failure = "stop"

{run_block(r, MINI_TURGOR_RELAXATION_TIME, turgor=True)}
{effects_block(TISSUE_EFFECTS)}""")


PRESCRIBED_NOTE = """# The paper's protocol (prescribed moisture, D10), the library's default
# reading: each dried state holds the fluid mass of its X/X0; osmosis runs
# in the fresh state only. Its turgor-controlled twin is in cases/turgor/.
# fluid_cohesion (D30) keeps the fluid of a cell that has lost its turgor in
# compression, where SPH is stable: without it the fluid pairs up below
# X/X0 = 0.6 and the tissues stop at 0.4 (docs/consistency.md).
# The adaptive ramp (D32) lets water leave no faster than the walls close in,
# spares fluid particles stretched below its density floor, lands on the
# named X/X0 exactly, and stops a state whose wall can no longer close
# around less fluid as a physical limit (docs/stability.md mechanism 11).
"""
DRY_END_NOTE = """# The sweep goes on below the paper's 0.3 to where the experiments end
# (0.01): how low each case gets is the stability map's (the `stability`
# profile); the quick profile runs it to 0.3.
"""
SERIES_NOTE = """# The paper's sweep, 1.0 to 0.3: this porosity level is there for the
# paper's porosity series (claims 1, 3 and 5).
"""
DRIED_LISTS = 'fresh_only = ["osmotic_mass_transfer"]\ndried_only = ["moisture_removal"]\n'
# Below 0.1 the states the experiments reach (docs/stability.md mechanism 11).
SWEEP_DRY_END = SWEEP_DEEP + [0.05, 0.01]
DRYING_PRESCRIBED = """reading = "prescribed_moisture"
turgor_exponent = 1.0
ramp_time = 2e-5
ramp = "adaptive"
on_failure = "stop"
"""
# The tissues name the physical limit at a higher density than the cells
# (D32; the loader's 0.95 is the cells'): with 0.95 the quick grape dense and
# 20 % porous tissues ran away on the way to 0.05, a wall snapping while its
# cell's fluid was at mean rho/rho0 0.9635 / 0.9649 (-4.4 / -4.2 MPa), above
# the floor; with 0.97 both stop at the physical limit, and no state above
# 0.3 changes (docs/stability.md).
DRYING_PRESCRIBED_TISSUE = DRYING_PRESCRIBED.replace(
    'ramp = "adaptive"\n',
    'ramp = "adaptive"\n# A cell\'s water waits below 0.97 rho0 (about -3.6 MPa): see tools/make_cases.py.\n'
    'ramp_density_floor = 0.97\n')
assert DRYING_PRESCRIBED_TISSUE != DRYING_PRESCRIBED, "the tissue floor's anchor line moved"


def drying_one_state(x):
    """A single-cell case dried from fresh to x in one state dries at the
    sweep's pace, 0.2 of X/X0 per 2e-5 s: the ramp lasts 1e-4 (1 - x) s. At
    the sweep's 2e-5 s for the whole way the cell dried to 0.3 ended at
    +3.4 % interior consistency (apple) against the sweep's -1.0 %
    (docs/consistency.md)."""
    ramp = round(1e-4 * (1 - x), 12)
    return DRYING_PRESCRIBED.replace("ramp_time = 2e-5", f"ramp_time = {ramp:g}\n# (the sweep's pace, 0.2 of X/X0 per 2e-5 s: tools/make_cases.py)")
PRESCRIBED_EFFECTS = [e for e in SINGLE_EFFECTS if e != "osmotic_mass_transfer"] + ["fluid_cohesion"]


def prescribed_cell(mat, res, variant, states, what):
    # Single cells take the adaptive step as the tissues do: the wall mass
    # falls with X/X0, and the fixed 4e-9 s is above the grape cell's
    # limit at 0.1 (runaway_speed 2,527 steps in; mechanism 7).
    r = dict(RES[res], dt='"auto"\ndt_factor = 0.8')
    name = f"{mat}_{variant}_{res}"
    write(ROOT / "single_cell" / f"{name}.toml", f"""# Single {mat} cell, {what};
# {r['per_side']} wall particles a side. Generated by tools/make_cases.py.
{PRESCRIBED_NOTE}{DRY_END_NOTE if variant == "sweep" else ""}[case]
name = "{name}"
description = "Single {mat} cell, {what}, {res} resolution"
material = "../materials/{mat}.toml"

[geometry]
scene = "single_cell"
wall_particles_per_side = {r['per_side']}
fluid_wall_gap = 1.0

[drying]
states = {states}
{DRYING_PRESCRIBED if variant == "sweep" or len(states) == 1 else drying_one_state(states[-1])}
{run_block(r)}
{effects_block(PRESCRIBED_EFFECTS)}{DRIED_LISTS}""")


def prescribed():
    """The library's default reading: single cells (one dried state each, and
    a sweep to the dry end), the tissues of every porosity level, and the mini
    tissue, under the paper's prescribed moisture."""
    for mat in ("apple", "grape"):
        for res in ("paper", "coarse", "quick"):
            for variant, states in STATES_SINGLE.items():
                what = "fresh" if variant == "fresh" else f"dried to X/X0 = {states[-1]} from the fresh equilibrium"
                prescribed_cell(mat, res, variant, states, what)
            if res != "coarse":
                prescribed_cell(mat, res, "sweep", SWEEP_DRY_END, f"drying sweep {SWEEP_DRY_END}")
        # A dried prescribed tissue's settling time depends on how its walls
        # fold: the apple dense tissue took 323,000 steps (1.5e-3 s) at 0.4 on
        # the fixed ramp and 565,000 (2.6e-3 s) on the adaptive one as shipped:
        # the paper tissues' 5e-3 s, and 2e6 steps (paper: 4e6).
        tissue_effects = PRESCRIBED_EFFECTS + ["pectin", CELL_CONTACT, "relaxation_damping"]
        for res in ("quick", "paper"):
            r = dict(TISSUE_RES[res], max_time="5e-3", max_steps=2000000 if res == "quick" else 4000000)
            # Every porosity level: the paper's porosity claims compare the
            # series; the dense and 20 % tissues go on to the dry end.
            for variant in PORES:
                name = f"{mat}_{variant}_{res}"
                label = "dense 39-cell tissue" if variant == "dense" else f"{int(variant[-2:])} % porous tissue"
                sweep = SWEEP_DRY_END if variant in DEEP_VARIANTS else SWEEP
                write(ROOT / "tissue" / f"{name}.toml", f"""# {mat.capitalize()} {label}, drying sweep {sweep};
# {r['per_side']} wall particles a side. Generated by tools/make_cases.py.
{PRESCRIBED_NOTE}{DRY_END_NOTE if variant in DEEP_VARIANTS else SERIES_NOTE}[case]
name = "{name}"
description = "{mat.capitalize()} {label}, {res} resolution"
material = "../materials/{mat}.toml"

{tissue_geometry(r['per_side'], 7, PORES[variant])}
[drying]
states = {sweep}
{DRYING_PRESCRIBED_TISSUE}
{run_block(r, RELAXATION_TIME, 50000)}
{effects_block(tissue_effects)}{DRIED_LISTS}""")
        r = dict(TISSUE_RES["quick"], max_steps=2000000)
        name = f"{mat}_mini_quick"
        write(ROOT / "tissue" / f"{name}.toml", f"""# {mat.capitalize()} mini tissue: 5 rows of 4/3 cells, one interior cell removed,
# drying sweep [1.0, 0.6]; a small tissue to try the default reading on.
# Generated by tools/make_cases.py.
{PRESCRIBED_NOTE}[case]
name = "{name}"
description = "{mat.capitalize()} 18-slot tissue with one pore, coarse resolution"
material = "../materials/{mat}.toml"

{tissue_geometry(r['per_side'], 5, [8])}
[drying]
states = [1.0, 0.6]
{drying_one_state(0.6)}
{run_block(r, RELAXATION_TIME)}
{effects_block(tissue_effects)}{DRIED_LISTS}""")


if __name__ == "__main__":
    single_cells()
    tissues()
    mini_tissue()
    prescribed()
