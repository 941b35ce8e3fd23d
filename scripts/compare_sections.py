#!/usr/bin/env python3
"""Before/after check of the layup engine (issue 16 part 2): every shipped section unchanged.

Runs `cbm section` on every shipped layup file (layups/*.yaml that are section files) at its own
mesh_resolution and at a few others, and `cbm blade` on every shipped blade file (layups/*.yaml
blades, examples/windio/*.yaml), and records the 6x6 Timoshenko stiffness and the 6x6 mass matrix of
every section that meshes (and the one-line error of every one that does not).

  python3 scripts/compare_sections.py record CBM_EXECUTABLE OUT.json   (about 2 min)
  python3 scripts/compare_sections.py compare BEFORE.json AFTER.json [--rtol 1e-9]

`compare` prints, for every case, the largest relative difference over the entries of both matrices
(|a - b| / max|a| of the matrix, so that the zero entries of a symmetric section do not divide by
zero) and exits non-zero when one is above rtol or a case that meshed before does not mesh now. A case
that failed before and meshes now is listed as "now meshes" (that is the point of the work), not as
a difference.
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXTRA_RESOLUTIONS = [150, 700, 1000]


def is_blade(path):
    with open(path) as f:
        text = f.read()
    return "components:" in text or "\nsections:" in text or "internal_structure_2d_fem" in text


def is_section(path):
    with open(path) as f:
        text = f.read()
    return "\nsection:" in text and "\nouter:" in text


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, (p.stderr.strip().splitlines() or [""])[-1]


def entry(section):
    return {"K": section["timoshenko_stiffness"], "M": section["mass_matrix"],
            "elements": section["mesh"]["elements"]}


def record(cbm, out):
    cases = {}
    files = sorted(glob.glob(os.path.join(ROOT, "layups", "*.yaml")))
    files += sorted(glob.glob(os.path.join(ROOT, "examples", "windio", "*.yaml")))
    with tempfile.TemporaryDirectory() as tmp:
        for path in files:
            rel = os.path.relpath(path, ROOT)
            if is_section(path):
                for res in [None] + EXTRA_RESOLUTIONS:
                    key = rel + ("" if res is None else f" @{res}")
                    d = os.path.join(tmp, str(len(cases)))
                    cmd = [cbm, "section", path, "-o", d] + ([] if res is None else ["--mesh-resolution", str(res)])
                    rc, last = run(cmd)
                    js = glob.glob(os.path.join(d, "*.json"))
                    if rc != 0 or not js:
                        cases[key] = {"error": last}
                        continue
                    with open(js[0]) as f:
                        cases[key] = entry(json.load(f))
            elif is_blade(path):
                d = os.path.join(tmp, str(len(cases)))
                rc, last = run([cbm, "blade", path, "-o", d, "--jobs", "2"])
                bp = os.path.join(d, "beam_properties.json")
                if rc != 0 or not os.path.exists(bp):
                    cases[rel] = {"error": last}
                else:
                    with open(bp) as f:
                        for st in json.load(f)["stations"]:
                            cases[f"{rel} r={st['r']:.4f}"] = entry(st["section"])
                # Stations of the windIO test blade one by one: a station that fails must not hide the rest.
                if "windio" in rel:
                    for r in [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]:
                        d2 = os.path.join(tmp, str(len(cases)) + "s")
                        rc, last = run([cbm, "blade", path, "-o", d2, "--jobs", "1", "--stations", str(r)])
                        bp = os.path.join(d2, "beam_properties.json")
                        key = f"{rel} station {r:.2f}"
                        if rc != 0 or not os.path.exists(bp):
                            cases[key] = {"error": last}
                            continue
                        with open(bp) as f:
                            cases[key] = entry(json.load(f)["stations"][0]["section"])
    with open(out, "w") as f:
        json.dump(cases, f, indent=1, sort_keys=True)
    ok = sum(1 for c in cases.values() if "error" not in c)
    print(f"{len(cases)} cases, {ok} meshed, written to {out}")


def rel_diff(a, b):
    scale = max(abs(x) for row in a for x in row)
    return max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb)) / scale


def compare(before, after, rtol):
    with open(before) as f:
        b = json.load(f)
    with open(after) as f:
        a = json.load(f)
    bad = 0
    worst = 0.0
    for key in sorted(set(b) | set(a)):
        cb, ca = b.get(key), a.get(key)
        if cb is None or ca is None:
            print(f"  {key}: only in {'after' if cb is None else 'before'}")
            continue
        if "error" in cb and "error" in ca:
            print(f"  {key}: fails before and after")
            continue
        if "error" in cb:
            print(f"  {key}: now meshes ({ca['elements']} elements; before: {cb['error']})")
            continue
        if "error" in ca:
            print(f"  {key}: FAILS NOW: {ca['error']}")
            bad += 1
            continue
        dk, dm = rel_diff(cb["K"], ca["K"]), rel_diff(cb["M"], ca["M"])
        worst = max(worst, dk, dm)
        flag = "" if max(dk, dm) <= rtol else "   ABOVE TOLERANCE"
        bad += 1 if flag else 0
        print(f"  {key}: elements {cb['elements']} -> {ca['elements']}, 6x6 stiffness {dk:.1e}, mass {dm:.1e}{flag}")
    print(f"largest relative difference {worst:.2e} (tolerance {rtol:g}); {bad} case(s) failing")
    return 1 if bad else 0


def main(argv):
    if len(argv) >= 4 and argv[1] == "record":
        record(argv[2], argv[3])
        return 0
    if len(argv) >= 4 and argv[1] == "compare":
        rtol = float(argv[argv.index("--rtol") + 1]) if "--rtol" in argv else 1e-9
        return compare(argv[2], argv[3], rtol)
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
