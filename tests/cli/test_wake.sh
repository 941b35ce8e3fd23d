#!/usr/bin/env bash
# `cbm hover` and `cbm flight` with `inflow: {model: vortex_wake, ...}` (FORMATS.md section 7, issue 18):
# wake.json and wake_geometry.svg beside hover.json / flight.json, the wake's residuals in the JSON, the
# defaults of FORMATS.md, and bad wake keys (one line naming the file and the key, non-zero exit).
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# Hover with the defaults (free, 4 turns, 10 deg, core 0.1 chords).
sed 's/^inflow: .*/inflow: {model: vortex_wake}/' "$src/examples/rotors/caradonna_tung_hover.yaml" > "$tmp/ct.yaml"
"$cbm" hover "$tmp/ct.yaml" --collective 8 -o "$tmp/h" > "$tmp/stdout" 2> "$tmp/stderr"
check "wake hover exits 0" test $? -eq 0
check "wake hover: no warnings" test ! -s "$tmp/stderr"
for f in hover.json wake.json wake_geometry.svg; do check "wake hover wrote $f" test -s "$tmp/h/$f"; done
check "wake.json: one tip vortex per blade" test "$(json "$tmp/h/wake.json" "len(d['blades'])")" -eq 2
check "wake.json: FORMATS keys" test "$(json "$tmp/h/wake.json" "int('points' in d['blades'][0] and 'core_radius_m' in d)")" -eq 1
check "wake.json: defaults (free, 4 turns, 10 deg)" \
  test "$(json "$tmp/h/wake.json" "int(d['free'] and d['turns'] == 4 and d['azimuth_step_deg'] == 10)")" -eq 1
check "wake.json: core 0.1 chords" test "$(json "$tmp/h/wake.json" "int(abs(d['core_radius_m'] - 0.01905) < 1e-9)")" -eq 1
check "hover.json: wake converged" test "$(json "$tmp/h/hover.json" "int(d['points'][0]['wake']['converged'])")" -eq 1
check "hover.json: wake residual history" test "$(json "$tmp/h/hover.json" "len(d['points'][0]['wake']['inflow_change_history'])")" -ge 2
check "hover: thrust positive" test "$(json "$tmp/h/hover.json" "int(d['points'][0]['CT'] > 0)")" -eq 1

# Forward flight, prescribed wake with 2 turns and 15 deg steps.
sed 's/^inflow: .*/inflow: {model: vortex_wake, free: false, turns: 2, azimuth_step_deg: 15, core_radius_chords: 0.2}/' \
  "$src/examples/rotors/model_rotor_wind_tunnel.yaml" > "$tmp/mr.yaml"
cp "$src/examples/rotors/naca0012.c81" "$tmp/"
"$cbm" flight "$tmp/mr.yaml" -o "$tmp/f" > "$tmp/stdout" 2> "$tmp/stderr"
check "wake flight exits 0" test $? -eq 0
for f in flight.json wake.json wake_geometry.svg; do check "wake flight wrote $f" test -s "$tmp/f/$f"; done
check "flight.json: converged with the wake" test "$(json "$tmp/f/flight.json" "int(d['converged'] and d['wake']['converged'])")" -eq 1
check "wake.json: prescribed, 2 turns, 15 deg" \
  test "$(json "$tmp/f/wake.json" "int((not d['free']) and d['turns'] == 2 and d['azimuth_step_deg'] == 15)")" -eq 1

# The UH-60A's trimmed forward flight (mu 0.149, propulsive trim) with the prescribed wake: its inboard
# retreating side is past stall, where the frozen-wake Newton once stalled (inflow step 1.2e-3 after 120
# updates); it converges (docs/aeroelastic.md, docs/vortex_wake.md).
sed -e 's/^inflow: .*/inflow: {model: vortex_wake, free: false}/' -e "s|sonata: uh60a_blade.yaml|sonata: $src/layups/uh60a_blade.yaml|" \
  "$src/layups/uh60a_rotor.yaml" > "$tmp/uh60a.yaml"
"$cbm" flight "$tmp/uh60a.yaml" -o "$tmp/u" -q > "$tmp/stdout" 2> "$tmp/stderr"
check "UH-60A prescribed-wake flight exits 0" test $? -eq 0
check "UH-60A prescribed wake: trim and wake converged" \
  test "$(json "$tmp/u/flight.json" "int(d['converged'] and d['wake']['converged'] and d['wake']['inflow_step'] <= 1e-4)")" -eq 1
stalled=$(/usr/bin/python3 -c "import csv, sys
rows = csv.DictReader(open(sys.argv[1]))
print(sum(1 for r in rows if float(r['r']) < 0.35 and 180 <= float(r['psi_deg']) <= 300 and 14 < float(r['alpha_deg']) < 40))" \
  "$tmp/u/flight_airloads.csv")
check "UH-60A prescribed wake: inboard retreating side past stall ($stalled points)" test "$stalled" -gt 0

# Bad wake keys: one line naming the file and the key.
bad() {  # bad NAME INFLOW PATTERN
  sed "s/^inflow: .*/inflow: $2/" "$src/examples/rotors/caradonna_tung_hover.yaml" > "$tmp/bad.yaml"
  expect_file_error "$1" "$tmp/bad.yaml" "$3" "$cbm" hover "$tmp/bad.yaml" --collective 8 -o "$tmp/x"
}
bad "zero turns" "{model: vortex_wake, turns: 0}" "inflow.turns"
bad "fractional turns" "{model: vortex_wake, turns: 2.5}" "inflow.turns"
bad "negative step" "{model: vortex_wake, azimuth_step_deg: -5}" "inflow.azimuth_step_deg"
bad "step not dividing" "{model: vortex_wake, azimuth_step_deg: 7}" "inflow.azimuth_step_deg"
bad "core larger than the chord" "{model: vortex_wake, core_radius_chords: 1.5}" "inflow.core_radius_chords"
bad "zero core" "{model: vortex_wake, core_radius_chords: 0}" "inflow.core_radius_chords"
bad "free not a flag" "{model: vortex_wake, free: maybe}" "inflow.free"
# A wake key with another model: a warning, not an error.
sed 's/^inflow: .*/inflow: {model: uniform, turns: 3}/' "$src/examples/rotors/caradonna_tung_hover.yaml" > "$tmp/warn.yaml"
"$cbm" hover "$tmp/warn.yaml" --collective 8 -o "$tmp/w" > /dev/null 2> "$tmp/e"
check "wake key with uniform: exit 0" test $? -eq 0
check "wake key with uniform: warned" grep -qF "inflow.turns is used by model vortex_wake only" "$tmp/e"
check "no wake files without the wake" test ! -e "$tmp/w/wake.json"

finish cli.wake
