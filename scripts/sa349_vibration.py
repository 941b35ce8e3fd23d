#!/usr/bin/env python3
"""The SA349/2 study of docs/vibration.md (NASA TM 102794): pilot-seat 3/rev vertical acceleration of
the six flights from the measured hub loads with both airframe models, its sensitivity to the damping
(1-10 %) and to the frequencies (+-5 %) for V3106, and the TM's Table 8 changes; prints the Markdown
tables, and with --pictures DIR writes the phasor pictures as PNG (cbm vibration + rsvg-convert).

Usage: PYTHONPATH=build/python python3 scripts/sa349_vibration.py [--pictures docs] [--cbm build/bin/cbm]
Nothing here is fitted: the airframe files and the measured hub loads are used as given; only the
sensitivity rows change a damping or a frequency (Airframe.changed), and say which.
"""
import argparse
import json
import pathlib
import subprocess
import tempfile

import cbm

ROOT = pathlib.Path(__file__).resolve().parents[1]
AIRFRAMES = ROOT / "examples" / "airframes"
CSV = str(AIRFRAMES / "sa349_hub_loads_3p.csv")
RPM = 387.0  # SA349/2 rotor speed (TM 102794 Table 1) [rev/min]
FLIGHTS = {  # counter: (true air speed [m/s], mu, load factor) of TM Table 2
    "V3101": (30.2, 0.14, 1.0), "V3103": (56.4, 0.26, 1.0), "V3105": (74.4, 0.35, 1.0),
    "V3106": (79.0, 0.37, 1.0), "V3109": (51.4, 0.24, 1.5), "V3111": (55.4, 0.26, 1.9)}
MODELS = {"SAMCEF": "sa349_samcef.yaml", "S02": "sa349_s02.yaml"}


def seat(doc, axis="z"):
    """Pilot-seat 3/rev acceleration amplitude [g]."""
    return doc["points"]["pilot_seat"]["3"]["accel_g"][axis]["amplitude"]


def z(airframe, flight="V3106"):
    return seat(airframe.response(CSV, rpm=RPM, flight=flight))


def largest_modes(doc, n=3):
    parts = doc["modal_contributions"]["pilot_seat"]["3"]["z"]
    parts = sorted(parts, key=lambda p: -(p["cos"] ** 2 + p["sin"] ** 2))[:n]
    return ", ".join(f"{p['mode']} ({(p['cos'] ** 2 + p['sin'] ** 2) ** 0.5:.2f})" for p in parts)


# TM Table 8 (SAMCEF): mode 15 frequency +25 %, mode 19 -5 %, both 9 % damping, all others 3 % (the baseline).
TABLE8 = {"freq_scale": {15: 1.25, 19: 0.95}, "damping": {15: 0.09, 19: 0.09}}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pictures", type=pathlib.Path)
    ap.add_argument("--cbm", default=str(ROOT / "build" / "bin" / "cbm"))
    args = ap.parse_args()
    base = {name: cbm.read_airframe(str(AIRFRAMES / f)) for name, f in MODELS.items()}
    t8_file = base["SAMCEF"].changed(**TABLE8)
    t8_free = base["SAMCEF"].changed(**TABLE8, without_rotor=True)

    print("### Six flights, measured 3/rev hub loads: pilot-seat vertical [g]\n")
    print("| flight | V [m/s] | mu | n | SAMCEF | S02 | SAMCEF + Table 8 on the file modes | SAMCEF + Table 8 on the modes without rotor | SAMCEF largest modes [g] | S02 largest modes [g] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for f, (v, mu, nz) in FLIGHTS.items():
        s = base["SAMCEF"].response(CSV, rpm=RPM, flight=f)
        t = base["S02"].response(CSV, rpm=RPM, flight=f)
        print(f"| {f} | {v} | {mu} | {nz} | {seat(s):.3f} | {seat(t):.3f} | {z(t8_file, f):.3f} | {z(t8_free, f):.3f} | "
              f"{largest_modes(s)} | {largest_modes(t)} |")

    print("\n### V3106: damping of every mode (without the rotor)\n")
    print("| damping | SAMCEF [g] | S02 [g] |")
    print("|---|---|---|")
    for zeta in (0.01, 0.02, 0.03, 0.05, 0.07, 0.10):
        row = [z(a.changed(damping={i + 1: zeta for i in range(a.modes)})) for a in base.values()]
        print(f"| {100 * zeta:.0f} % | {row[0]:.3f} | {row[1]:.3f} |")

    print("\n### V3106: all frequencies scaled together (the file's, with the rotor)\n")
    print("| scale | SAMCEF [g] | S02 [g] |")
    print("|---|---|---|")
    for scale in (0.95, 0.975, 1.0, 1.025, 1.05):
        row = [z(a.changed(freq_scale={i + 1: scale for i in range(a.modes)})) for a in base.values()]
        print(f"| {scale:.3f} | {row[0]:.3f} | {row[1]:.3f} |")

    for name, a in base.items():
        d = a.to_dict()
        free = a.freq_hz_without_rotor
        print(f"\n### V3106, {name}: one elastic mode's frequency -5 % / +5 % (baseline {z(a):.3f} g)\n")
        print("| mode | f with rotor [Hz] | f without [Hz] | file mode -5 % | file mode +5 % | mode without rotor -5 % | mode without rotor +5 % |")
        print("|---|---|---|---|---|---|---|")
        for i, m in enumerate(d["modes"]):
            if m["freq_hz"] == 0:
                continue
            row = [z(a.changed(freq_scale={i + 1: s}, without_rotor=w)) for w in (False, True) for s in (0.95, 1.05)]
            print(f"| {i + 1} | {m['freq_hz']:.2f} | {free[i]:.2f} | " + " | ".join(f"{v:.3f}" for v in row) + " |")

    if args.pictures:
        with tempfile.TemporaryDirectory() as tmp:
            tmp = pathlib.Path(tmp)
            changed = t8_file.to_dict()
            changed["name"] = "sa349_samcef + Table 8 changes"
            (tmp / "samcef_table8.yaml").write_text(json.dumps(changed))  # JSON is YAML
            cases = {"samcef": AIRFRAMES / "sa349_samcef.yaml", "s02": AIRFRAMES / "sa349_s02.yaml", "samcef_table8": tmp / "samcef_table8.yaml"}
            for tag, airframe in cases.items():
                out = tmp / tag
                subprocess.run([args.cbm, "vibration", str(airframe), "--hub-loads", CSV, "--rpm", str(RPM), "--flight", "V3106",
                                "-o", str(out)], check=True, capture_output=True)
                for svg, png in (("vibration_phasors_pilot_seat.svg", f"vibration_{tag}_v3106_phasors.png"),
                                 ("vibration_accel.svg", f"vibration_{tag}_v3106_accel.png")):
                    subprocess.run(["rsvg-convert", "-o", str(args.pictures / png), str(out / svg)], check=True)
                    print(f"wrote {args.pictures / png}")


if __name__ == "__main__":
    main()
