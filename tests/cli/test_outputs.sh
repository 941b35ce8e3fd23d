#!/usr/bin/env bash
# Outputs that say what they are (issue 20, item 6): the units block of every JSON output, the models,
# air and airfoil sources used (defaults marked) in hover.json and flight.json, the per-azimuth
# airloads of flight.json and the CSV files beside them, progress lines on stderr (flushed when
# piped, as here) and none with --quiet. The keys of FORMATS.md sections 5 and 7 are all still there.
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
yes_() { [ "$1" = True ]; }

ex=$src/examples/rotors
"$cbm" hover "$ex/caradonna_tung_hover.yaml" --collective 8 -o "$tmp/h" > "$tmp/stdout" 2> "$tmp/stderr"
check "hover exits 0" test $? -eq 0
check "hover: a short run prints no progress" test ! -s "$tmp/stderr"
check "hover.json: units" yes_ "$(json "$tmp/h/hover.json" "d['units']['thrust_N'] == 'N' and d['units']['CT'] == '-'")"
check "hover.json: FORMATS keys kept" yes_ "$(json "$tmp/h/hover.json" "all(k in d['points'][0] for k in ['collective_deg', 'CT', 'CQ', 'CP', 'thrust_N', 'figure_of_merit', 'tip_deflection', 'tip_elastic'])")"
check "hover.json: inflow model" yes_ "$(json "$tmp/h/hover.json" "isinstance(d['models']['inflow']['default'], bool) and bool(d['models']['inflow']['model'])")"
check "hover.json: air and its source" yes_ "$(json "$tmp/h/hover.json" "d['models']['air']['density_kg_m3'] > 0 and 'density_default' in d['models']['air']")"
check "hover.json: airfoil sources" yes_ "$(json "$tmp/h/hover.json" "len(d['models']['airfoils']) > 0 and all('r' in a and ('table' in a or 'builtin' in a) for a in d['models']['airfoils'])")"
check "hover.csv beside hover.json" test "$(head -1 "$tmp/h/hover.csv" | cut -d, -f1-3)" = "collective_deg,theta75_deg,CT"
check "hover.csv: one row per point" test "$(wc -l < "$tmp/h/hover.csv")" -eq 2

"$cbm" flight "$ex/model_rotor_wind_tunnel.yaml" -o "$tmp/f" > /dev/null 2>&1
f=$tmp/f/flight.json
check "flight.json: units" yes_ "$(json "$f" "d['units']['flap_moment_Nm'] == 'N m' and 'hub_loads' in d['units']")"
check "flight.json: table airfoil named" yes_ "$(json "$f" "d['models']['airfoils'][0]['table'].endswith('naca0012.c81')")"
check "flight.json: airloads at the stations" yes_ "$(json "$f" "len(d['airloads']) > 3 and all(len(a['m2cn']) == len(a['psi_deg']) == len(d['tip_response']['psi_deg']) for a in d['airloads'])")"
check "flight.json: m2cm and m2cc" yes_ "$(json "$f" "all('m2cm' in a and 'm2cc' in a for a in d['airloads'])")"
check "flight.json: FORMATS keys kept" yes_ "$(json "$f" "all(k in d for k in ['converged', 'trim', 'tip_path_plane', 'tip_response', 'section_loads', 'hub_loads', 'hub_loads_rotating', 'vibratory', 'model'])")"
check "flight_airloads.csv header" test "$(head -1 "$tmp/f/flight_airloads.csv")" = "r,psi_deg,alpha_deg,mach,m2cn,m2cm,m2cc"
rows=$(json "$f" "len(d['airloads']) * len(d['tip_response']['psi_deg'])")
check "flight_airloads.csv: a row per station and azimuth" test "$(wc -l < "$tmp/f/flight_airloads.csv")" -eq $((rows + 1))

"$cbm" modes "$ex/uniform_tip_mass.yaml" -o "$tmp/m" --quiet > /dev/null 2> "$tmp/stderr"
check "modes --quiet: nothing on stderr" test ! -s "$tmp/stderr"
check "modes.json: units" yes_ "$(json "$tmp/m/modes.json" "d['units']['frequency_hz'] == 'Hz'")"
"$cbm" fanplot "$ex/uniform_tip_mass.yaml" -o "$tmp/fp" --rpm 0:60:3 > /dev/null 2> "$tmp/stderr"
check "fanplot.json: units" yes_ "$(json "$tmp/fp/fanplot.json" "d['units']['speeds_rpm'] == 'rev/min'")"

# A run longer than a few seconds says what it does, through a pipe as it happens (the quiet start
# shortened to 0 s: the five UH-60A sections take about 1.5 s); --quiet says nothing.
CBM_PROGRESS_AFTER_S=0 "$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/b" --jobs 1 2>&1 > /dev/null | cat > "$tmp/piped"
check "blade: progress lines through a pipe" grep -Eq "^cbm blade: (reading|sections: [0-9]/5 meshed and solved).* \([0-9]+ s\)$" "$tmp/piped"
CBM_PROGRESS_AFTER_S=0 "$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/b" --jobs 1 --quiet 2>&1 > /dev/null | cat > "$tmp/piped"
check "blade --quiet: nothing on stderr" test ! -s "$tmp/piped"

finish cli.outputs
