#!/usr/bin/env bash
# `cbm vibration` (FORMATS.md section 12): the SA349/2 examples with the measured 3/rev hub loads (CSV),
# a flight.json of `cbm flight`, the JSON keys of FORMATS.md with amplitudes and modal contributions
# that add up, the pictures, and bad input (one line naming the file and the item, non-zero exit):
# --rpm missing or <= 0 for a CSV, a CSV of several flights without --flight, a bad row, harmonic 0,
# missing columns, unphysical airframe files. `cbm flight --coupled` (the rotor file's `airframe:`):
# vibration.json beside flight.json, consistent with `cbm vibration` of its hub loads; its bad input.
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
expect_error() {  # expect_error NAME REGEX COMMAND...: one line matching REGEX
  local name=$1 pattern=$2
  shift 2
  run_failing "$name" strict "$@"
  says_re "$name" "$pattern"
}
af="$src/examples/airframes"

# The SAMCEF model and the measured 3/rev hub loads of flight V3106.
"$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$af/sa349_hub_loads_3p.csv" --flight V3106 --rpm 387 -o "$tmp/v" > "$tmp/stdout" 2> "$tmp/stderr"
check "vibration exits 0" test $? -eq 0
check "vibration: no warnings" test ! -s "$tmp/stderr"
for key in rpm harmonics points pilot_seat accel_g cos sin amplitude phase_deg modal_contributions mode freq_hz; do
  check "vibration.json has $key" grep -q "\"$key\"" "$tmp/v/vibration.json"
done
check "vibration.json has units" test "$(json "$tmp/v/vibration.json" "int(d['units']['accel_g'].startswith('g') and d['units']['rpm'] == 'rev/min')")" -eq 1
check "rpm and harmonics" test "$(json "$tmp/v/vibration.json" "int(d['rpm'] == 387 and d['harmonics'] == [3])")" -eq 1
check "amplitude is |cos, sin|" test "$(json "$tmp/v/vibration.json" \
  "int(all(abs(math.hypot(c['cos'], c['sin']) - c['amplitude']) < 1e-15 for c in d['points']['pilot_seat']['3']['accel_g'].values()))")" -eq 1
check "modal contributions sum to the total" test "$(json "$tmp/v/vibration.json" \
  "int(all(abs(sum(m[k] for m in d['modal_contributions']['pilot_seat']['3'][x]) - d['points']['pilot_seat']['3']['accel_g'][x][k]) < 1e-12 for x in 'xyz' for k in ('cos', 'sin')))")" -eq 1
check "20 modes, numbered as in the file" test "$(json "$tmp/v/vibration.json" "[m['mode'] for m in d['modal_contributions']['pilot_seat']['3']['z']] == list(range(1, 21))")" = True
check "modes: 6 rigid, mode 15 at 18.61 Hz with the rotor" test "$(json "$tmp/v/vibration.json" \
  "int(sum(m['rigid'] for m in d['modes']) == 6 and d['modes'][14]['freq_hz_with_rotor'] == 18.61 and d['flight'] == 'V3106')")" -eq 1
for f in vibration_accel vibration_phasors_pilot_seat; do check "wrote $f.svg" test -s "$tmp/v/$f.svg"; done
check "stdout names the pilot seat" grep -q "pilot_seat" "$tmp/stdout"

# A flight.json of `cbm flight`: rpm and the N/rev harmonics from the file.
"$cbm" flight "$src/examples/rotors/model_rotor_wind_tunnel.yaml" -o "$tmp/f" > /dev/null 2>&1
check "flight for the hub loads exits 0" test $? -eq 0
"$cbm" vibration "$af/sa349_s02.yaml" --hub-loads "$tmp/f/flight.json" -o "$tmp/vf" > /dev/null 2> "$tmp/stderr"
check "vibration from flight.json exits 0" test $? -eq 0
blades=$(json "$tmp/f/flight.json" "d['blades']")
check "flight.json: its rpm" test "$(json "$tmp/vf/vibration.json" "d['rpm']")" = "$(json "$tmp/f/flight.json" "d['rpm']")"
check "flight.json: the N/rev harmonics" test "$(json "$tmp/vf/vibration.json" "d['harmonics'] == [$blades, 2 * $blades]")" = True

# `cbm flight --coupled`: the SA349/2-like rotor on the SAMCEF airframe (its `airframe:`), vibration.json
# beside flight.json, the airframe named in flight.json's models, the blades' mass out of the modes, and
# the airframe's response that `cbm vibration` gives for the coupled hub loads with that mass removed.
rotor="$src/examples/rotors/sa349_like.yaml"
"$cbm" flight "$rotor" --coupled -o "$tmp/c" > "$tmp/stdout" 2> "$tmp/stderr"
check "flight --coupled exits 0" test $? -eq 0
check "flight --coupled: no warnings" test ! -s "$tmp/stderr"
check "coupled: vibration.json beside flight.json" test -s "$tmp/c/vibration.json"
for f in vibration_accel vibration_phasors_pilot_seat; do check "coupled: wrote $f.svg" test -s "$tmp/c/$f.svg"; done
check "coupled: flight.json names the airframe" test "$(json "$tmp/c/flight.json" \
  "int(d['models']['airframe']['name'] == 'sa349_samcef' and d['models']['airframe']['coupled'])")" -eq 1
check "coupled: 3 blades of 9 kg/m over 5.05 m out of the modes" test "$(json "$tmp/c/vibration.json" \
  "int(abs(d['rotor_mass_kg'] - 3 * 9.0 * 5.05) < 1e-6)")" -eq 1
check "coupled: harmonics 3 and 6" test "$(json "$tmp/c/vibration.json" "d['harmonics'] == [3, 6]")" = True
check "coupled: stdout prints the pilot seat" grep -q "pilot_seat" "$tmp/stdout"
sed "s/rotor_mass_kg: 235.0/rotor_mass_kg: $(json "$tmp/c/vibration.json" "d['rotor_mass_kg']")/" "$af/sa349_samcef.yaml" > "$tmp/blades_out.yaml"
"$cbm" vibration "$tmp/blades_out.yaml" --hub-loads "$tmp/c/flight.json" -o "$tmp/cv" > /dev/null 2>&1
check "coupled: cbm vibration of the coupled hub loads gives the same response" test "$(json "$tmp/cv/vibration.json" \
  "int(abs(d['points']['pilot_seat']['3']['accel_g']['z']['amplitude'] - json.load(open('$tmp/c/vibration.json'))['points']['pilot_seat']['3']['accel_g']['z']['amplitude']) < 1e-9)")" -eq 1

# Bad input: one line naming the file and the item, non-zero exit.
csv="$af/sa349_hub_loads_3p.csv"
expect_error "--rpm missing for a CSV" "sa349_hub_loads_3p.csv: rpm: needed for a CSV" "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$csv" --flight V3106
expect_error "--rpm 0" "rpm: 0 is not a positive rotor speed" "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$csv" --flight V3106 --rpm 0
expect_error "--rpm negative" "rpm: -387 is not a positive rotor speed" "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$csv" --flight V3106 --rpm -387
expect_error "several flights" "6 flights (V3101, V3103, V3105, V3106, V3109, V3111): choose one (--flight)" \
  "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$csv" --rpm 387
expect_error "--rpm against a flight.json" "flight.json: rpm: the flight was solved at" \
  "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$tmp/f/flight.json" --rpm 1
head="harmonic,Fx_cos,Fx_sin,Fy_cos,Fy_sin,Fz_cos,Fz_sin,Mx_cos,Mx_sin,My_cos,My_sin,Mz_cos,Mz_sin"
printf '%s\n3,1,2,3,x,5,6,7,8,9,10,11,12\n' "$head" > "$tmp/bad_row.csv"
expect_error "bad CSV row" "bad_row.csv: line 2: Fy_sin: 'x' is not a number" "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$tmp/bad_row.csv" --rpm 387
printf '%s\n0,1,2,3,4,5,6,7,8,9,10,11,12\n' "$head" > "$tmp/h0.csv"
expect_error "harmonic 0" "h0.csv: line 2: harmonic: 0 is not a vibratory harmonic" "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$tmp/h0.csv" --rpm 387
printf 'harmonic,Fz_cos,Fz_sin\n3,1,2\n' > "$tmp/cols.csv"
expect_error "missing columns" "cols.csv: line 1: missing column(s) Fx_cos" "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads "$tmp/cols.csv" --rpm 387
sed 's/gen_mass_kg: 407.9/gen_mass_kg: -407.9/' "$af/sa349_samcef.yaml" > "$tmp/neg.yaml"
expect_error "negative mass" "neg.yaml: modes\[14\] (mode 15).gen_mass_kg: -407.9 kg is not positive" \
  "$cbm" vibration "$tmp/neg.yaml" --hub-loads "$csv" --flight V3106 --rpm 387
sed 's/rotor_mass_kg: 235.0/rotor_mass_kg: 2350/' "$af/sa349_samcef.yaml" > "$tmp/heavy.yaml"
expect_error "rotor mass too large" "heavy.yaml: rotor_mass_kg: 2350 kg leaves the generalised mass matrix" \
  "$cbm" vibration "$tmp/heavy.yaml" --hub-loads "$csv" --flight V3106 --rpm 387
expect_error "missing hub loads file" "/nonexistent.csv: cannot read the file" "$cbm" vibration "$af/sa349_samcef.yaml" --hub-loads /nonexistent.csv --rpm 387
expect_error "--hub-loads missing" "hub-loads is required" "$cbm" vibration "$af/sa349_samcef.yaml"
expect_error "--coupled without an airframe" "airframe: --coupled needs the rotor file's" \
  "$cbm" flight "$src/examples/rotors/model_rotor_wind_tunnel.yaml" --coupled -o "$tmp/x"
sed 's|airframe: ../airframes/sa349_samcef.yaml|airframe: '"$tmp"'/neg.yaml|' "$rotor" > "$tmp/bad_af.yaml"
expect_error "rotor file with a bad airframe" "neg.yaml: modes\[14\] (mode 15).gen_mass_kg" "$cbm" flight "$tmp/bad_af.yaml" --coupled -o "$tmp/x"
sed 's|airframe: ../airframes/sa349_samcef.yaml|airframe: /nonexistent_airframe.yaml|' "$rotor" > "$tmp/no_af.yaml"
expect_error "rotor file with a missing airframe" "nonexistent_airframe.yaml: cannot read" "$cbm" flight "$tmp/no_af.yaml" -o "$tmp/x"

finish cli.vibration
