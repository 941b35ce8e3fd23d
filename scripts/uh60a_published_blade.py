#!/usr/bin/env python3
"""The UH-60A blade from its published property tables, as a rotor file of inline stations
(examples/rotors/uh60a_published.yaml): the reference the composite UH-60A-like blade is compared with
(issue 17, VALIDATION.md part C).

Source: Davis, 'Predesign Study for a Modern 4-Bladed Rotor for the RSRA', NASA CR-166155 (Sikorsky,
1981), as transcribed in SONATA's jobs/VariSpeed/uh60a_data_blade (git history of ptrbortolotti/SONATA,
commits 08b8806/d15da89, files mass.dat, flapping_stiffness.dat, edgewise_stiffness2.dat,
torsional_stiffness.dat, torsional_inertia.dat "about C.G.", cg.dat), step tables from the hinge
(0.381 m) to the tip (8.1786 m). The same numbers sit in the DYMORE UH-60A deck SONATA keeps
(dymore_uh60a_rotor_blade.dat, 'from DYMORE UH-60A (Yeo)'), except the bending stiffnesses, which there
are the SONATA values divided by 1.450 (a unit slip in one of the two; the DYMORE values are the
consistent conversion, so they are used here: flapwise and chordwise EI = SONATA / 1.450; assumed).
What the tables do not give, assumed as the DYMORE deck does:
  - EA = 2.7035e7 N per kg/m of mass, shear stiffness EA / 20 (the deck's synthetic values; the
    frequencies below 6/rev do not depend on them);
  - the polar inertia about the c.g. split 25 % flapwise (M55) and 75 % chordwise (M66);
  - tension and shear centres on the pitch axis.
The root hardware (the 3.48 kg and 0.21 kg segments at the hinge) is a lumped non-structural mass.
Steps are kept as steps: two stations 0.1 mm apart at every break of any table.

Run: python3 scripts/uh60a_published_blade.py > examples/rotors/uh60a_published.yaml
     python3 scripts/uh60a_published_blade.py --inboard   # the same tables inboard of the first layup
        section (0.25R) as the `inboard_stations` of layups/uh60a_rotor.yaml (r = r/R there)
"""
import sys
R, HUB = 8.1786, 0.381  # [m]
EI_SLIP = 1.450          # SONATA / DYMORE bending stiffness (see above)

# (r0, r1 [m], value) step tables.
mass = [(0.3855, 0.8255, 47.92), (0.8255, 1.2700, 30.06), (1.2700, 1.9050, 10.34), (1.9050, 2.3317, 10.27),
        (2.3317, 2.7584, 10.20), (2.7584, 4.0385, 10.34), (4.0385, 4.4827, 10.62), (4.4827, 4.9269, 10.41),
        (4.9269, 5.3711, 10.55), (5.3711, 5.8153, 11.65), (5.8153, 6.2192, 13.17), (6.2192, 6.6231, 13.10),
        (6.6231, 7.0270, 13.03), (7.0270, 7.3564, 16.27), (7.3564, 7.6858, 17.79), (7.6858, 7.8814, 16.75),
        (7.8814, 8.0770, 12.55), (8.0770, 8.1786, 3.99)]
ei_flap = [(0.3855, 0.8255, 3.68e5), (0.8255, 1.2700, 3.9e5), (1.2700, 1.9050, 1.149e5), (1.9050, 3.6118, 9.24e4),
           (3.6118, 4.0385, 9.33e4), (4.0385, 4.9269, 9.61e4), (4.9269, 5.3711, 9.64e4), (5.3711, 6.6231, 9.78e4),
           (6.6231, 7.0270, 9.45e4), (7.0270, 7.3564, 9.29e4), (7.3564, 7.6858, 8.26e4), (7.6858, 7.8814, 6.14e4),
           (7.8814, 8.0770, 3.7e4), (8.0770, 8.1786, 3.08e4)]
ei_lag = [(0.3855, 0.8255, 3.71e5), (0.8255, 1.2700, 1.579e6), (1.2700, 1.9050, 1.952e6), (1.9050, 3.6118, 3.476e6),
          (3.6118, 4.0385, 3.482e6), (4.0385, 4.4827, 3.499e6), (4.4827, 4.9269, 3.5e6), (4.9269, 5.3711, 3.365e6),
          (5.3711, 5.8153, 2.903e6), (5.8153, 6.2192, 2.968e6), (6.2192, 6.6231, 2.905e6), (6.6231, 7.0270, 2.738e6),
          (7.0270, 7.6858, 1.952e6), (7.6858, 7.8814, 1.619e6), (7.8814, 8.0770, 1.523e6), (8.0770, 8.1786, 1.852e6)]
gj = [(0.3810, 0.9320, 2.87e5), (0.9320, 1.4830, 1.429e5), (1.4830, 2.0340, 7.428e4), (2.0340, 3.6870, 6.976e4),
      (3.6870, 4.2380, 7.049e4), (4.2380, 6.4420, 7.111e4), (6.4420, 6.9930, 7.077e4), (6.9930, 8.1786, 6.976e4)]
i_cg = [(0.3810, 0.5918, 0.0), (0.5918, 0.6629, 0.02128), (0.6629, 0.7620, 0.03657), (0.7620, 1.1641, 0.08185),
        (1.1641, 1.9050, 0.1066), (1.9050, 4.0390, 0.1413), (4.0390, 5.5880, 0.1544), (5.5880, 5.8156, 0.1765),
        (5.8156, 6.0960, 0.2066), (6.0960, 7.0272, 0.1935), (7.0272, 7.3406, 0.1502), (7.3406, 7.3914, 0.3043),
        (7.3914, 7.5946, 0.2604), (7.5946, 7.8359, 0.2543), (7.8359, 8.1786, 0.1691)]
# c.g. offset [mm], toward the leading edge, a step value from each radius [mm] on.
cg = [(0, 0.0), (1048, 0.0), (1588, -5.53), (2118, -20.88), (3825, -20.88), (4259, -16.94), (4704, -16.94),
      (5149, -11.9), (5593, -17.74), (6018, 7.45), (6421, 7.72), (6825, 7.86), (7192, 9.35), (7521, 53.31),
      (7784, 9.81), (7979, -80.81), (8178, -145.49)]


def step(table, r):
    for r0, r1, v in table:
        if r0 <= r < r1:
            return v
    return table[0][2] if r < table[0][0] else table[-1][2]


def cg_at(r):
    value = cg[0][1]
    for rr, v in cg:
        if rr <= r * 1000.0:
            value = v
    return value / 1000.0


def matrices(r):
    m, e, icg = step(mass, r), cg_at(r), step(i_cg, r)
    ea = 2.7035e7 * m
    k = [[0.0] * 6 for _ in range(6)]
    k[0][0], k[1][1], k[2][2] = ea, ea / 20, ea / 20
    k[3][3], k[4][4], k[5][5] = step(gj, r), step(ei_flap, r) / EI_SLIP, step(ei_lag, r) / EI_SLIP
    M = [[0.0] * 6 for _ in range(6)]
    M[0][0] = M[1][1] = M[2][2] = m
    M[0][5] = M[5][0] = -m * e
    M[2][3] = M[3][2] = m * e
    M[3][3] = icg + m * e * e
    M[4][4] = 0.25 * icg
    M[5][5] = 0.75 * icg + m * e * e
    return k, M


breaks = sorted({HUB, R} | {x for t in (mass, ei_flap, ei_lag, gj, i_cg) for a, b, _ in t for x in (a, b)} |
                {rr / 1000.0 for rr, _ in cg if HUB * 1000 < rr < R * 1000})
breaks = [b for b in breaks if HUB <= b <= R]
EPS = 1e-4  # [m] the two stations of a step
points = []
for i, b in enumerate(breaks):
    if i > 0:
        points.append(b - EPS)  # the value just inboard of the break
    if i < len(breaks) - 1:
        points.append(b + (EPS if i > 0 else 0.0))  # and just outboard
points = sorted(set([min(max(p, HUB), R) for p in points] + [R]))


def fmt_matrix(a):
    return "[" + ", ".join("[" + ", ".join(f"{v:.6g}" for v in row) + "]" for row in a) + "]"


def fmt_matrix(a):
    return "[" + ", ".join("[" + ", ".join(f"{v:.6g}" for v in row) + "]" for row in a) + "]"


if "--inboard" in sys.argv:
    # Up to just inboard of the first layup section at 0.25R (r/R; the rotor places them on the axis).
    first = 0.25 * 8.18
    print("  inboard_stations:   # generated by scripts/uh60a_published_blade.py --inboard (NASA CR-166155, r = r/R)")
    for p in [q for q in points if q < first - 1e-3]:
        k, M = matrices(p + 1e-9)
        print(f"    - {{r: {p / 8.18:.6f}, stiffness: {fmt_matrix(k)},\n       mass: {fmt_matrix(M)}}}")
    sys.exit(0)

print("""# The UH-60A blade from its published property tables (NASA CR-166155, as transcribed by SONATA; EI from
# the DYMORE deck's conversion): generated by scripts/uh60a_published_blade.py, whose header gives the
# sources and every assumption. The reference of the composite UH-60A-like blade of uh60a_rotor.yaml
# (same hub, hinges, pitch link and speed). Stations: r = normalised arc length from the hinge.
name: uh60a_published
blades: 4
radius: 8.1786
hub_radius: 0.381
root:
  type: articulated
  articulated: {flap_hinge: 0.381, lag_hinge: 0.381, pitch_link_stiffness: 84676.0}   # as uh60a_rotor.yaml
speed: {rpm: 258.0}
fanplot: {from: 0.2, to: 1.2, steps: 21, modes: 6}
nonstructural_mass:
  - {r: 0.04670, kg: 0.210}   # root hardware at the hinge (mass table 0.3810..0.3829 m)
  - {r: 0.04698, kg: 3.480}   # root hardware at the hinge (mass table 0.3829..0.3855 m)
blade:
  stations:""")
for p in points:
    probe = p + 1e-9 if p < R else p - 1e-9
    k, M = matrices(probe if abs(p - R) > 1e-12 else R - 1e-9)
    s = (p - HUB) / (R - HUB)
    print(f"    - {{r: {s:.8f}, stiffness: {fmt_matrix(k)},\n       mass: {fmt_matrix(M)}}}")
