# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""The three scenes of bench/workprec and the three LAMMPS variants (issue 15, item 4a).

Variants: 'new'   pair_style dust/jkr events located (the default), all channels inelastic, damping none;
          'old'   the same with events step (contact creation and break at the step, as the seed code does);
          'stock' pair_style granular jkr + tangential mindlin + rolling sds + twisting marshall, no damping, with the
                  parameters of examples/stock_comparison (equal stiffnesses and limits at equilibrium, from compute
                  dust/scales of the same atoms).
Every contact number is read from compute dust/scales (no contact formula is re-derived here)."""
import math, os, re, sys

# validation/unionfind.py: the one union-find of the repository's scripts
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "validation"))
from unionfind import UnionFind    # noqa: E402

R_MONO, RHO, MATERIAL = 0.6e-6, 2650.0, "silicate_seizinger2012"
VARIANTS = ("new", "old", "stock")


def closing(fn):
    """run fn(lm, ...) on a fresh instance and close it, also after a LAMMPS error (LAMMPS keeps one global plugin
    list: an instance left open would keep the next one from registering the styles)."""
    def wrapped(Lmp, L, *args):
        lm = Lmp(L)
        try:
            return fn(lm, *args)
        finally:
            lm.close()
    return wrapped


def material_constants(matfile, name):
    """E, nu, gamma of a dustagg.materials block (pair granular takes them as numbers)."""
    txt = open(matfile).read()
    m = re.search(r"^material\s+%s\s*\n(.*?)^end" % re.escape(name), txt, re.M | re.S)
    vals = dict(re.findall(r"^\s*(\w+)\s+(\S+)", m.group(1), re.M))
    return float(vals["E"]), float(vals["nu"]), float(vals["gamma"])


def box_lines(half):
    return ["units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
            f"region box block {-half!r} {half!r} {-half!r} {half!r} {-half!r} {half!r} units box",
            "create_box 1 box"]


def pair_lines(variant, ctx):
    """pair style, coefficients and the fixes a variant needs (after the atoms exist)."""
    if variant == "stock":
        s = ctx["S"]
        kt, mus, mur = s["ks"] / s["a0"], s["ks"] * s["zetac"] / (2 * s["Fc"]), s["kr"] * s["xic"] / (2 * s["Fc"])
        E, nu, g = ctx["Eng"]
        p = ["pair_style granular",
             f"pair_coeff * * jkr {E!r} 0.0 {nu!r} {g!r} tangential mindlin {kt!r} 0.0 {mus!r} "
             f"rolling sds {s['kr']!r} 0.0 {mur!r} twisting marshall"]
    else:
        ev = "located" if variant == "new" else "step"
        p = [f"pair_style dust/jkr events {ev} damping none", f"pair_coeff * * {ctx['mat']} {MATERIAL}",
             "fix q all dust/orient", "compute e all dust/energy"]
    return p + ["neighbor 5e-8 bin", "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere"]


@closing
def scales(lm, mat):
    """contact scales of the silicate pair (compute dust/scales row (1,1))."""
    lm.cmds(box_lines(4e-6) + ["create_atoms 1 single 0 0 0 units box", f"set type 1 diameter {2 * R_MONO!r}",
                               f"set type 1 density {RHO!r}", f"pair_style dust/jkr",
                               f"pair_coeff * * {mat} {MATERIAL}", "fix q all dust/orient",
                               "compute S all dust/scales", "timestep 1e-12", "run 0 post no"])
    cols = dict(Fc=5, a0=6, d0=7, dc=8, ehyst=9, vs=10, kr=12, ks=13, xic=15, zetac=16, Tn=18, Tshort=22, Eroll=24)
    s = {k: lm.eq(f"c_S[1][{c}]") for k, c in cols.items()}
    return s


# ---------------------------------------------------------------- 1. two monomers, head-on, over contact phases
@closing
def collide(lm, ctx, variant, dt, gap, v, nsteps):
    """two monomers approaching at relative speed v from a surface gap; returns (v_out/v_in, separated, cpu)."""
    half = R_MONO + 0.5 * gap
    lm.cmds(box_lines(6e-6) + [f"create_atoms 1 single {-half!r} 0 0 units box",
                               f"create_atoms 1 single {half!r} 0 0 units box",
                               f"set type 1 diameter {2 * R_MONO!r}", f"set type 1 density {RHO!r}",
                               "group a id 1", "group b id 2",
                               f"velocity a set {0.5 * v!r} 0 0 units box",
                               f"velocity b set {-0.5 * v!r} 0 0 units box"] + pair_lines(variant, ctx) +
            [f"timestep {dt!r}", "thermo 0", "run 0 post no"])
    cpu = lm.timed(f"run {nsteps} pre no post no")
    vr, d = lm.eq("vx[2]-vx[1]"), lm.eq("x[2]-x[1]")
    s = ctx["S"]
    # separated: beyond the break distance (dust: delta = -delta_c; stock jkr breaks at the pull-off point,
    # -0.48 delta_c, and a bound stock pair never stretches beyond it)
    dbreak = 2 * R_MONO + (0.55 if variant == "stock" else 1.0) * s["dc"]
    return vr / v, (d > dbreak and vr > 0), cpu


# ---------------------------------------------------------------- 2. a chain hit at one end (rolling)
def chain_positions(n, cd):
    """n monomers along -y at the equilibrium spacing cd, an impactor at +x of monomer 0 (surface gap 0.02 r)."""
    return [(0.0, -k * cd, 0.0) for k in range(n)] + [(2.02 * R_MONO, 0.0, 0.0)]


def chain_observables(xs):
    """bend angle at monomer 1 (pi for the straight chain) and the angle of the impactor about monomer 0."""
    def ang(a, b, c):
        u = [a[i] - b[i] for i in range(3)]
        w = [c[i] - b[i] for i in range(3)]
        cu = sum(p * q for p, q in zip(u, w)) / math.sqrt(sum(p * p for p in u) * sum(q * q for q in w))
        return math.acos(max(-1.0, min(1.0, cu)))
    return ang(xs[0], xs[1], xs[2]), ang(xs[-1], xs[0], xs[1])


@closing
def chain(lm, ctx, variant, dt, n, v, tend):
    s = ctx["S"]
    cd = 2 * R_MONO - s["d0"]
    pos = chain_positions(n, cd)
    lm.cmds(box_lines(4 * n * R_MONO) + [f"create_atoms 1 single {x!r} {y!r} {z!r} units box" for x, y, z in pos] +
            [f"set type 1 diameter {2 * R_MONO!r}", f"set type 1 density {RHO!r}", f"group imp id {n + 1}",
             f"velocity imp set {-v!r} 0 0 units box"] + pair_lines(variant, ctx) +
            [f"timestep {dt!r}", "thermo_style custom step ke" + ("" if variant == "stock" else " c_e[6]"),
             "thermo 0", "run 0 post no"])
    nsteps = int(round(tend / dt))
    if variant != "stock":
        e0 = lm.eq("c_e[6]")
    cpu = lm.timed(f"run {nsteps} pre no post no")
    xs = [(lm.eq(f"x[{i}]"), lm.eq(f"y[{i}]"), lm.eq(f"z[{i}]")) for i in range(1, n + 2)]
    th1, th0 = chain_observables(xs)
    r = dict(bend_angle=th1, impactor_angle=th0, cpu_s=cpu, steps=nsteps,
             ekin=lm.eq("ke") if variant == "stock" else lm.eq("c_e[1]"))
    if variant != "stock":
        r.update(e_roll=lm.eq("c_e[10]"), e_slide=lm.eq("c_e[11]"), e_twist=lm.eq("c_e[12]"),
                 e_break=lm.eq("c_e[3]"), e_create=lm.eq("c_e[4]"),
                 closure=(lm.eq("c_e[6]") - e0))
    return r


# ---------------------------------------------------------------- 3. aggregate collision
@closing
def build_aggregates(lm, ctx, n, seed, datafile):
    """two BAM1 aggregates of n monomers (dust_aggregate, pair dust/jkr), gap 0.05 r, written to datafile."""
    rest = R_MONO * (n / 0.08) ** (1 / 3)
    lm.cmds(["units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
             f"region box block {-20 * rest!r} {20 * rest!r} {-10 * rest!r} {10 * rest!r} {-10 * rest!r} "
             f"{10 * rest!r} units box", "create_box 1 box",
             "pair_style dust/jkr damping none", f"pair_coeff * * {ctx['mat']} {MATERIAL}",
             f"neighbor {0.2 * R_MONO!r} bin", "fix q all dust/orient",
             f"dust_aggregate bam1 {n} type 1 radius {R_MONO!r} center 0 0 0 seed {seed} group a1",
             f"dust_aggregate bam1 {n} type 1 radius {R_MONO!r} center {8 * rest!r} 0 0 seed {seed + 1} group a2",
             "compute g1 a1 dust/aggregate", "compute g2 a2 dust/aggregate", "timestep 1e-15", "run 0 post no"])
    rg = lm.eq("c_g1[2]") + lm.eq("c_g2[2]")
    gap = 0.05 * R_MONO
    lm.cmds([f"displace_atoms a1 move {-lm.eq('bound(a1,xmax)') - R_MONO - gap!r} 0 0 units box",
             f"displace_atoms a2 move {gap + R_MONO - lm.eq('bound(a2,xmin)')!r} 0 0 units box",
             f"write_data {datafile} nocoeff"])
    return math.sqrt(5.0 / 3.0) * rg     # R_1 + R_2 (characteristic radii)


def graph_observables(xs, cut):
    """contacts (pairs closer than cut) and the largest connected part (mass fraction) from positions."""
    n = len(xs)
    cell = {}
    for i, p in enumerate(xs):
        cell.setdefault(tuple(int(math.floor(c / cut)) for c in p), []).append(i)
    uf = UnionFind(n)
    nc = 0
    c2 = cut * cut
    for (cx, cy, cz), members in cell.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in cell.get((cx + dx, cy + dy, cz + dz), ()):
                        for i in members:
                            if i < j and sum((xs[i][k] - xs[j][k]) ** 2 for k in range(3)) < c2:
                                nc += 1
                                uf.union(i, j)
    sizes = {}
    for root in uf.labels():
        sizes[root] = sizes.get(root, 0) + 1
    return nc, max(sizes.values()) / n


@closing
def aggregate(lm, ctx, variant, dt, datafile, v, tend, dumpfile):
    s = ctx["S"]
    lm.cmds(["units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
             f"read_data {datafile}", "variable xx atom x", "variable left atom x<0",
             "group a1 variable left", "group a2 subtract all a1",
             f"velocity a1 set {0.5 * v!r} 0 0 units box", f"velocity a2 set {-0.5 * v!r} 0 0 units box"] +
            pair_lines(variant, ctx)[:-3] + [f"neighbor {0.2 * R_MONO!r} bin",
                                            "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere",
                                            f"timestep {dt!r}", "compute ket all ke",
                                            "compute rot all erotate/sphere", "variable ekin equal c_ket+c_rot"] +
            (["thermo_style custom step v_ekin"] if variant == "stock" else
             ["compute agg all dust/aggregate", "thermo_style custom step v_ekin c_e[6] c_agg[6]"]) +
            ["thermo 0", "run 0 post no"])
    nsteps = int(round(tend / dt))
    ek0 = lm.eq("v_ekin")
    if variant != "stock":
        e0 = lm.eq("c_e[6]")
    cpu = lm.timed(f"run {nsteps} pre no post no")
    r = dict(cpu_s=cpu, steps=nsteps, ekin_left=lm.eq("v_ekin") / ek0)
    lm.cmd(f"write_dump all custom {dumpfile} id x y z modify sort id")
    xs = [tuple(map(float, line.split()[1:4])) for line in open(dumpfile).read().split("ITEM: ATOMS")[1]
          .splitlines()[1:] if line.strip()]
    # geometric contacts for every variant (closer than the break distance of the model: dust 2r + delta_c,
    # stock pull-off 2r + 0.48 delta_c)
    cut = 2 * R_MONO + (0.48 if variant == "stock" else 1.0) * s["dc"]
    r["contacts_geom"], r["largest_geom"] = graph_observables(xs, cut)
    if variant != "stock":
        nat = lm.eq("count(all)")
        r.update(contacts=lm.eq("c_agg[4]") * nat / 2, largest=lm.eq("c_agg[6]"), fragments=lm.eq("c_agg[5]"),
                 e_break=lm.eq("c_e[3]"), e_create=lm.eq("c_e[4]"), e_roll=lm.eq("c_e[10]"),
                 e_slide=lm.eq("c_e[11]"), e_twist=lm.eq("c_e[12]"))
        ed = r["e_break"] + r["e_create"] + r["e_roll"] + r["e_slide"] + r["e_twist"]
        r["e_diss"] = ed
        r["closure"] = abs(lm.eq("c_e[6]") - e0) / ed if ed > 0 else float("nan")
    else:
        r.update(contacts=r["contacts_geom"], largest=r["largest_geom"])
    os.remove(dumpfile)
    return r
