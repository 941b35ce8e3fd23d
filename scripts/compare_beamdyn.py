#!/usr/bin/env python3
"""Frame-free comparison of `cbm blade` results with a published BeamDyn blade file (docs/windio.md).

Both 6x6 stiffness matrices are reduced to quantities that do not depend on the section frame (origin,
rotation of x2-x3) nor on the shear model, so that a BeamDyn file written about another reference
axis and in BeamDyn's order compares with ours (VABS order, about the windIO reference axis):
  - the shear forces are relieved: the 4x4 (axial, torsion, bending, bending) block of the compliance
    S = K^-1 is the classical compliance with free shear strains;
  - EA  = (S4^-1)[axial, axial]   (the integral of E over the area: invariant under translation);
  - GJ  = 1 / S4[torsion, torsion]   (twist under a pure torque, everything else free);
  - EI max / EI min = eigenvalues of S4[bend, bend]^-1 (curvature under pure moments: the principal
    bending stiffnesses about the tension centre);
  - m   = M11 (mass per length).
Stations are matched by position (BeamDyn eta = r/R along the axis); ours must contain them.

Run: python3 scripts/compare_beamdyn.py OUT/beam_properties.json PUBLISHED_BeamDyn_blade.dat [--csv]
Needs numpy. Prints one line per station: ours / published - 1 in %.
"""
import json
import sys

import numpy as np

# Index sets of the two orders: (axial, torsion, bend a, bend b).
VABS = (0, 3, 4, 5)  # F1, F2, F3, M1, M2, M3
BEAMDYN = (2, 5, 3, 4)  # shear x, shear y, axial, bending x, bending y, torsion


def read_beamdyn(path):
    """Stations of a BeamDyn blade file: list of (eta, K 6x6, M 6x6)."""
    with open(path) as f:
        lines = f.read().splitlines()
    n = None
    for ln in lines:
        if "station_total" in ln:
            n = int(ln.split()[0])
            break
    start = next(i for i, ln in enumerate(lines) if "DISTRIBUTED PROPERTIES" in ln) + 1
    nums = []
    for ln in lines[start:]:
        for tok in ln.split():
            try:
                nums.append(float(tok))
            except ValueError:
                pass
    out = []
    k = 0
    for _ in range(n):
        eta = nums[k]
        K = np.array(nums[k + 1:k + 37]).reshape(6, 6)
        M = np.array(nums[k + 37:k + 73]).reshape(6, 6)
        out.append((eta, K, M))
        k += 73
    return out


def frame_free(K, M, order):
    """(m, EA, GJ, EI max, EI min) of a 6x6 stiffness K and mass M with the index order given."""
    a, t, b1, b2 = order
    S = np.linalg.inv(K)
    idx = [a, t, b1, b2]
    S4 = S[np.ix_(idx, idx)]
    K4 = np.linalg.inv(S4)
    ea = K4[0, 0]
    gj = 1.0 / S4[1, 1]
    eib = np.linalg.eigvalsh(np.linalg.inv(S4[2:, 2:]))
    mass = M[a, a]
    return np.array([mass, ea, gj, eib.max(), eib.min()])


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    ours = json.load(open(sys.argv[1]))["stations"]
    pub = read_beamdyn(sys.argv[2])
    csv = "--csv" in sys.argv
    names = ("m", "EA", "GJ", "EImax", "EImin")
    print(("r,elements," if csv else "| r/R | elements | ") + (",".join(names) if csv else " | ".join(names) + " |"))
    if not csv:
        print("|---|---|" + "---|" * len(names))
    for st in ours:
        r = st["r"]
        match = [p for p in pub if abs(p[0] - r) < 1e-6]
        if not match:
            continue
        sec = st["section"]
        K = np.array(sec["timoshenko_stiffness"])
        M = np.array(sec["mass_matrix"])
        q = frame_free(K, M, VABS)
        p = frame_free(match[0][1], match[0][2], BEAMDYN)
        d = 100.0 * (q / p - 1.0)
        el = sec.get("mesh", {}).get("elements", 0)
        if csv:
            print(f"{r:.4f},{el}," + ",".join(f"{x:+.2f}" for x in d))
        else:
            print(f"| {r:.3f} | {el} | " + " | ".join(f"{x:+.1f}" for x in d) + " |")


if __name__ == "__main__":
    main()
