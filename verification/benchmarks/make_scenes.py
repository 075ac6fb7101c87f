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
[sph]
dx = 0.5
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
min = 0.2
max = 3.0
step = 0.1
tolerance = 0.01
"""


def pruska_name(h, g, c, phi):
    return f"pruska_h{h:g}_g{g}_c{c}_phi{phi}".replace(".", "p")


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
