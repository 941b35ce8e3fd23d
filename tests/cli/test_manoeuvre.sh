#!/usr/bin/env bash
# `cbm manoeuvre` (FORMATS.md section 7): the JSON keys and pictures of a short pull-up of the model
# rotor (examples/rotors/model_rotor_wind_tunnel.yaml with a manoeuvre block appended), and bad input:
# a history whose times do not increase, a history of the wrong length, no manoeuvre block.
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rotor() {  # rotor FILE BLOCK: the model rotor with a manoeuvre block
  sed "s|naca0012.c81|$src/examples/rotors/naca0012.c81|" "$src/examples/rotors/model_rotor_wind_tunnel.yaml" > "$1"
  printf '%s\n' "$2" >> "$1"
}

rotor "$tmp/pullup.yaml" "manoeuvre:
  duration_s: 0.2
  t_s: [0.0, 0.1, 0.2]
  pitch_rate_deg_s: [0.0, 10.0, 0.0]
  load_factor: [1.0, 1.5, 1.0]"
"$cbm" manoeuvre "$tmp/pullup.yaml" --steps-per-rev 72 --lead-in 2 -o "$tmp/m" > "$tmp/stdout" 2> "$tmp/stderr"
check "manoeuvre exits 0" test $? -eq 0
for key in t_s psi_deg hub_loads Fx Fy Fz Mx My Mz section_loads flap_moment_Nm lag_moment_Nm torsion_Nm airloads m2cn m2cm tip_response units; do
  check "manoeuvre.json has $key" grep -q "\"$key\"" "$tmp/m/manoeuvre.json"
done
check "manoeuvre: series as long as the times" test "$(json "$tmp/m/manoeuvre.json" "int(len(d['hub_loads']['Fz']) == len(d['t_s']) == len(d['airloads'][0]['m2cn']) > 10)")" -eq 1
check "manoeuvre: ends at the duration" test "$(json "$tmp/m/manoeuvre.json" "int(abs(d['t_s'][-1] - 0.2) < 1e-3)")" -eq 1
for f in manoeuvre_hub_loads manoeuvre_blade manoeuvre_airloads; do check "manoeuvre wrote $f.svg" test -s "$tmp/m/$f.svg"; done

# Bad input: one line naming the file and the key, non-zero exit.
bad() {  # bad NAME BLOCK REGEX
  rotor "$tmp/bad.yaml" "$2"
  run_failing "$1" strict "$cbm" manoeuvre "$tmp/bad.yaml" -o "$tmp/b"
  says_re "$1" "$3"
}
bad "times not increasing" "manoeuvre: {duration_s: 1.0, t_s: [0.0, 1.0, 0.5]}" "manoeuvre.t_s\[2\]"
bad "history length" "manoeuvre: {duration_s: 1.0, t_s: [0.0, 1.0], load_factor: [1.0]}" "manoeuvre.load_factor"
# A misspelt history is warned (the rotor file's policy for unknown keys), not dropped silently.
rotor "$tmp/typo.yaml" "manoeuvre: {duration_s: 0.02, t_s: [0.0, 0.02], pitch_rate: [0.0, 1.0]}"
"$cbm" manoeuvre "$tmp/typo.yaml" --steps-per-rev 72 --lead-in 0 -o "$tmp/t" > /dev/null 2> "$tmp/err"
check "misspelt key: runs" test $? -eq 0
check "misspelt key: warned" grep -q "unknown key 'manoeuvre.pitch_rate'" "$tmp/err"
"$cbm" manoeuvre "$src/examples/rotors/model_rotor_wind_tunnel.yaml" -o "$tmp/n" > /dev/null 2> "$tmp/err"
check "no manoeuvre block: non-zero exit" test $? -ne 0
check "no manoeuvre block: said" grep -q "manoeuvre" "$tmp/err"

finish cli.manoeuvre
