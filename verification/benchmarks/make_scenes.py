#!/usr/bin/python3
"""Writes the benchmark suite's scene files (verification/benchmarks/scenes/*.toml).

    make_scenes.py [--check]

The scenes are committed files; this script is how they were made, so that they can be made
again (--check: exit 1 when a committed scene differs from what the script writes). The
published factors of safety are not here: their one home is
reference_solutions/published_values.h (`slope-exact published`), keys <case>_<code>.

Pruska (2003), "Comparison of geotechnic softwares - Geo FEM, Plaxis, Z-Soil", as reproduced in
the RS2 slope stability verification manual (Rocscience): a homogeneous slope of height H rising
over a 10 m horizontal run, 15 m of toe flat, 15 m of crest flat, 8 m of foundation below the
toe; E = 5000 kPa, psi = 0; three heights (7, 10.5, 14 m) and sets of (gamma, c, phi).
code_aster ssnp006 (a Plaxis test case): a 1:2 slope of H = 4.5 m in an 18 m x 6.5 m model.
Griffiths & Lane (1999) Example 4 in two materials: an undrained slope on a foundation of
strength cu2, at cu2/cu1 from 0.6 to 4.
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "scenes")
G = 10.0  # m/s2: the unit weight gamma (kN/m3) is density (kg/m3) x G / 1000, as the suite's other scenes

# Pruska's cases in the source's order: (H m, gamma kN/m3, c kPa, phi deg).
PRUSKA = [(7.0, 24, 20, 10), (7.0, 18, 5, 10), (7.0, 24, 20, 20), (7.0, 18, 5, 20), (7.0, 24, 20, 30)] + \
    [(h, g, c, phi) for h in (10.5, 14.0)
     for (g, c, phi) in ((18, 5, 10), (24, 20, 10), (18, 5, 20), (24, 20, 20), (18, 5, 30), (24, 20, 30))]

PRUSKA_HEADER = """\
# Pruska (2003), "Comparison of geotechnic softwares - Geo FEM, Plaxis, Z-Soil", as reproduced
# in the RS2 slope stability verification manual (Rocscience): homogeneous slope, H = {H:g} m,
# gamma = {g:g} kN/m3, c = {c:g} kPa, phi = {phi:g} deg, psi = 0 (non-associated), E = 5000 kPa.
# Published factors of safety (RS2, Z-Soil, PLAXIS, GEO FEM, Slide2), all from that one
# secondary (quoting) source: reference_solutions/published_values.h, keys {name}_<code>
# (`slope-exact published`). Written by verification/benchmarks/make_scenes.py.
#
# - Geometry (the source's): 15 m of crest flat, the face rising H = {H:g} m over a 10 m
#   horizontal run, 15 m of toe flat, 8 m of foundation below the toe. The crest lies on the
#   left as in the repository's other slopes: base (0,0)-(40,0), toe ({xt:g}, 8), crest edge
#   ({xc:g}, {top:g}), top left corner (0, {top:g}).
# - Poisson's ratio is not given in the quoting source: 0.3 is ours.
# - gamma from density and g = 10 m/s2 (density {rho:g} kg/m3).
# - Drucker-Prager with the plane-strain fit for psi = 0 (alpha_phi = sin(phi)/3,
#   k_c = c cos(phi)), which has the Mohr-Coulomb collapse load under plane-strain,
#   non-dilatant flow.
# - Fixed base, rollers (free_slip) on both sides; the crest, face and toe flat free.
# - Feature point: the crest edge, where the mechanism exits on top.
# - Search: SRF in [0.2, 3.0] (some published FOS lie below 1), step 0.1, tolerance 0.01.
"""

SSNP006_HEADER = """\
# code_aster validation case ssnp006 (a Plaxis test case; code_aster's document V6.03.006):
# a homogeneous 1:2 slope, H = 4.5 m (9 m horizontal), in a model 18 m wide and 6.5 m high,
# gamma = 16 kN/m3, c = 5 kPa, phi = 20 deg, psi = 0. Published factors of safety: Plaxis's
# strength reduction and Verruijt's simplified Bishop, as code_aster's own document gives them:
# reference_solutions/published_values.h, keys ssnp006_<method> (`slope-exact published`).
# Written by verification/benchmarks/make_scenes.py.
#
# - Placement (ours: the document gives the model's size and the slope, not where the slope
#   sits in it): the toe 4.5 m from the left edge with 2 m of foundation below it, the face
#   rising to the crest edge (13.5, 6.5), 4.5 m of crest flat to the right edge: base
#   (0,0)-(18,0), toe (4.5, 2), crest edge (13.5, 6.5). slope-lem's Bishop FOS on it is the
#   check of this placement against Verruijt's 1.534 (docs/benchmarks.md).
# - E = 10000 kPa and nu = 0.3 are ours (not given with the values quoted): the collapse load
#   of the strength reduction depends little on the elastic constants.
# - gamma from density and g = 10 m/s2 (density 1600 kg/m3).
# - Drucker-Prager with the plane-strain fit for psi = 0, as the Pruska scenes.
# - Fixed base, rollers (free_slip) on both sides. Feature point: the crest edge.
# - Search: SRF in [0.2, 3.0], step 0.1, tolerance 0.01.
"""


def p_wave_speed(e, nu, rho):
    return math.sqrt(e * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho))


def geostatic_time(height, e, nu, rho):
    """13 fundamental periods T1 = 4 H / c_p of the model's height, rounded up to the second
    (what the repository's other FOS scenes give their geostatic stage: 2 s = 13 T1 on G&L)."""
    return float(math.ceil(13 * 4 * height / p_wave_speed(e, nu, rho)))


def numerics(dx, tg, srf_min, srf_max):
    """The [sph], [fem] and [strength_reduction] tables every suite scene shares: SPH at dx with a
    geostatic stage of tg s, the default FEM element at h = 1 m, a bisection over [srf_min, srf_max]."""
    return f"""[sph]
dx = {dx:.1f}
plastic_factor = false
geostatic_time = {tg:g}
end_time = 2.0
kernel = "cubic_spline"

# FEM: the default element (Q9/P1 in plane strain) at h = 1 m.
[fem]
element_size = 1.0
degree = 2
max_iterations = 100
tolerance = 1e-6
load_steps = 4

[strength_reduction]
srf = 1.0
plan = "bisect"
min = {srf_min:.1f}
max = {srf_max:.1f}
step = 0.1
tolerance = 0.01
"""


def body(name, description, polygon, feature, walls, rho, e, nu, c, phi, tg):
    pts = ", ".join(f"[{x:g}, {y:g}]" for x, y in polygon)
    w = "".join(f'\n[[wall]]\nname = "{n}"\ntype = "{t}"\nfrom = [{a[0]:g}, {a[1]:g}]\nto = [{b[0]:g}, {b[1]:g}]\n'
                for n, t, a, b in walls)
    return f"""[scene]
name = "{name}"
description = "{description}"

[geometry]
polygon = [{pts}]
feature_point = [{feature[0]:g}, {feature[1]:g}]
{w}
[loading]
gravity = [0.0, -10.0]
plane = "strain"

[material]
model = "drucker_prager"
density = {rho:.1f}
youngs_modulus = {e:.4g}
poisson_ratio = {nu:g}
cohesion = {c:.4g}
friction_angle = {phi:.1f}
dilatancy_angle = 0.0
mc_fit = "plane_strain_psi0"

# SPH: dx = 0.5 m, the suite's coarse spacing (docs/benchmarks.md); geostatic stage {tg:g} s, about
# 13 fundamental periods 4 H / c_p of the model's height at critical damping; no plastic factor
# (a ductile continuum, as the published codes' Mohr-Coulomb models).
{numerics(0.5, tg, 0.2, 3.0)}"""


def pruska_name(h, g, c, phi):
    return f"pruska_h{h:g}_g{g}_c{c}_phi{phi}".replace(".", "p")


# Griffiths & Lane (1999) Example 4 in two materials: the ratios cu2/cu1 of the curve.
EX4_RATIOS = [0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 3.0, 4.0]
def ex4_tag(r):
    return ("%g" % r).replace(".", "p")
def ex4_scene(r):
    name = "griffiths_lane_ex4_cu2_" + ex4_tag(r)
    cu2 = 5.0e4 * r
    return name, f'''# Griffiths & Lane (1999) Example 4: an undrained (phi = psi = 0) 2:1 slope of height H = 10 m
# on a foundation of the same unit weight, depth factor D = 2 (the base H below the toe),
# cu1/(gamma H) = 0.25 in the slope and cu2 = {r:g} cu1 in the foundation, everything below the
# toe's level y = 10 m. Published: Griffiths & Lane's strength-reduction FE gave 1.448 at
# cu2/cu1 = 1 and 2.032 at cu2/cu1 = 1.5 and 4, where a toe mechanism above the foundation
# governs and the FOS no longer depends on cu2 (the values code_aster's validation case ssnp507
# takes from the paper): reference_solutions/published_values.h, keys {name}_<code>. The other
# ratios have no published value the suite can cite; they draw the curve. Written by
# verification/benchmarks/make_scenes.py.
#
# - The geometry, walls, loading, elasticity and numerical settings of
#   verification/scenes/griffiths_lane_ex4_undrained.toml (the one-material scene of
#   cu2/cu1 = 1): slope 2:1 from the toe (50, 10) to the crest edge (30, 20), 30 m of crest flat,
#   25 m in front of the toe, base at y = 0 fixed, rollers on both sides.
# - gamma = 20 kN/m3 (density 2000 kg/m3, g = 10 m/s2), E = 1e5 kPa, nu = 0.3 in both materials;
#   cu1 = 50 kPa, cu2 = {cu2 / 1e3:g} kPa; Drucker-Prager with the plane-strain fit (von Mises, Tresca
#   at collapse in plane strain).
# - The interface y = 10 lies between two rows of SPH particles at dx = 1 m and on a row line of
#   the FEM mesh, so no cell is cut.
# - Feature point: the crest edge (30, 20). Search: SRF in [0.5, 2.5], tolerance 0.01.
[scene]
name = "{name}"
description = "Griffiths & Lane Example 4, cu2/cu1 = {r:g}: undrained 2:1 slope, H = 10 m, D = 2, cu1/(gamma H) = 0.25"

[geometry]
polygon = [[0.0, 0.0], [75.0, 0.0], [75.0, 10.0], [50.0, 10.0], [30.0, 20.0], [0.0, 20.0]]
feature_point = [30.0, 20.0]

[[wall]]
name = "base"
type = "fixed"
from = [0.0, 0.0]
to = [75.0, 0.0]

[[wall]]
name = "left"
type = "free_slip"
from = [0.0, 0.0]
to = [0.0, 20.0]

[[wall]]
name = "right"
type = "free_slip"
from = [75.0, 0.0]
to = [75.0, 10.0]

[loading]
gravity = [0.0, -10.0]
plane = "strain"

[[material]]
name = "slope"
model = "drucker_prager"
density = 2000.0
youngs_modulus = 1.0e8
poisson_ratio = 0.3
cohesion = 5.0e4
friction_angle = 0.0
dilatancy_angle = 0.0
mc_fit = "plane_strain_psi0"

[[material]]
name = "foundation"
model = "drucker_prager"
density = 2000.0
youngs_modulus = 1.0e8
poisson_ratio = 0.3
cohesion = {cu2:.1f}
friction_angle = 0.0
dilatancy_angle = 0.0
mc_fit = "plane_strain_psi0"

[[region]]
name = "slope"
material = "slope"
bottom = [[0.0, 10.0], [75.0, 10.0]]

[[region]]
name = "foundation"
material = "foundation"
top = [[0.0, 10.0], [75.0, 10.0]]

# SPH: dx = 1 m (10 particle rows over H); no plastic factor (a ductile continuum).
'''+numerics(1.0, 2.0, 0.5, 2.5)


def scenes():
    out = {}
    e, nu = 5.0e6, 0.3
    for h, g, c, phi in PRUSKA:
        name = pruska_name(h, g, c, phi)
        top, xc, xt = 8.0 + h, 15.0, 25.0
        rho = g * 1000.0 / G
        poly = [(0, 0), (40, 0), (40, 8), (xt, 8), (xc, top), (0, top)]
        walls = [("base", "fixed", (0, 0), (40, 0)), ("left", "free_slip", (0, 0), (0, top)),
                 ("right", "free_slip", (40, 0), (40, 8))]
        desc = (f"Pruska (2003) via RS2 verification manual: H = {h:g} m over 10 m, gamma = {g} kN/m3, "
                f"c = {c} kPa, phi = {phi} deg, psi = 0, E = 5000 kPa")
        head = PRUSKA_HEADER.format(H=h, g=g, c=c, phi=phi, name=name, xt=xt, xc=xc, top=top, rho=rho)
        out[name] = head + body(name, desc, poly, (xc, top), walls, rho, e, nu, c * 1e3, phi,
                                geostatic_time(top, e, nu, rho))
    e, rho = 1.0e7, 1600.0
    poly = [(0, 0), (18, 0), (18, 6.5), (13.5, 6.5), (4.5, 2), (0, 2)]
    walls = [("base", "fixed", (0, 0), (18, 0)), ("left", "free_slip", (0, 0), (0, 2)),
             ("right", "free_slip", (18, 0), (18, 6.5))]
    out["ssnp006"] = SSNP006_HEADER + body(
        "ssnp006", "code_aster ssnp006 (Plaxis test): 1:2 slope, H = 4.5 m, gamma = 16 kN/m3, c = 5 kPa, phi = 20 deg",
        poly, (13.5, 6.5), walls, rho, e, nu, 5e3, 20.0, geostatic_time(6.5, e, nu, rho))
    for r in EX4_RATIOS:
        name, text = ex4_scene(r)
        out[name] = text
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true", help="compare with the committed scenes, write nothing")
    a = ap.parse_args()
    os.makedirs(SCENES, exist_ok=True)
    differ = []
    for name, text in scenes().items():
        path = os.path.join(SCENES, name + ".toml")
        if a.check:
            if not os.path.isfile(path) or open(path).read() != text:
                differ.append(name)
            continue
        with open(path, "w") as f:
            f.write(text)
    if differ:
        print("make_scenes: differ from the script: " + ", ".join(differ))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
