#!/usr/bin/env bash
# `cbm hover` and `cbm flight` (FORMATS.md section 7): success paths with the JSON keys of FORMATS.md,
# the command-line overrides, and bad input (one line naming the file and the item, non-zero exit):
# an unknown inflow model, a C81 table with a missing Mach column, a trim that cannot converge.
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# Hover: a collective sweep from the command line.
"$cbm" hover "$src/examples/rotors/caradonna_tung_hover.yaml" --collective 4:8:2 -o "$tmp/h" > "$tmp/stdout" 2> "$tmp/stderr"
check "hover exits 0" test $? -eq 0
for key in collective_deg CT CQ CP thrust_N torque_Nm power_W figure_of_merit inflow_ratio tip_deflection flap_m lag_m torsion_deg; do
  check "hover.json has $key" grep -q "\"$key\"" "$tmp/h/hover.json"
done
check "hover: two points" test "$(json "$tmp/h/hover.json" "len(d['points'])")" -eq 2
check "hover: thrust grows with collective" test "$(json "$tmp/h/hover.json" "int(d['points'][1]['CT'] > d['points'][0]['CT'] > 0)")" -eq 1
for f in hover_ct_cp hover_figure_of_merit hover_spanwise; do check "hover wrote $f.svg" test -s "$tmp/h/$f.svg"; done
# Thrust target: the collective is trimmed to it.
"$cbm" hover "$src/examples/rotors/caradonna_tung_hover.yaml" --ct 0.004 -o "$tmp/hc" > /dev/null 2>&1
check "hover --ct exits 0" test $? -eq 0
check "hover --ct meets the target" test "$(json "$tmp/hc/hover.json" "int(abs(d['points'][0]['CT'] - 0.004) < 1e-8)")" -eq 1

# Flight: a wind-tunnel trim, then the overrides.
"$cbm" flight "$src/examples/rotors/model_rotor_wind_tunnel.yaml" -o "$tmp/f" > "$tmp/stdout" 2> "$tmp/stderr"
check "flight exits 0" test $? -eq 0
check "flight: no warnings" test ! -s "$tmp/stderr"
for key in converged trim_residual mu shaft_deg trim theta0_deg theta1c_deg theta1s_deg CT CQ thrust_N torque_Nm power_W \
           tip_path_plane beta0_deg beta1c_deg beta1s_deg tip_response psi_deg flap_m lag_m torsion_deg section_loads \
           flap_moment_Nm lag_moment_Nm torsion_Nm hub_loads frame harmonics Fx Fy Fz Mx My Mz cos sin hub_loads_rotating vibratory 4P Fx/T Mz/Q; do
  check "flight.json has $key" grep -q "\"$key\"" "$tmp/f/flight.json"
done
check "flight: converged" test "$(json "$tmp/f/flight.json" "int(d['converged'])")" -eq 1
check "flight: tip-path plane at the shaft" test "$(json "$tmp/f/flight.json" "int(abs(d['tip_path_plane']['beta1c_deg']) < 1e-4 and abs(d['tip_path_plane']['beta1s_deg']) < 1e-4)")" -eq 1
check "flight: hub harmonics 0..2N" test "$(json "$tmp/f/flight.json" "len(d['hub_loads']['harmonics'])")" -eq 9
for f in flight_tip_response flight_section_loads flight_hub_loads flight_disk_alpha flight_disk_m2cn; do check "flight wrote $f.svg" test -s "$tmp/f/$f.svg"; done
"$cbm" flight "$src/examples/rotors/model_rotor_wind_tunnel.yaml" --mu 0.2 --shaft -2 --ct 0.005 -o "$tmp/f2" > /dev/null 2>&1
check "flight overrides exit 0" test $? -eq 0
check "flight --mu --shaft --ct" test "$(json "$tmp/f2/flight.json" "int(abs(d['mu'] - 0.2) < 1e-9 and abs(d['shaft_deg'] + 2) < 1e-9 and abs(d['CT'] - 0.005) < 1e-8)")" -eq 1
"$cbm" hover --help > /dev/null && "$cbm" flight --help > /dev/null
check "--help exits 0" test $? -eq 0

# Bad input: one line naming the file and the item, non-zero exit.
sed 's/{model: linear}/{model: vortex_lattice}/' "$src/examples/rotors/model_rotor_wind_tunnel.yaml" > "$tmp/inflow.yaml"
cp "$src/examples/rotors/naca0012.c81" "$tmp/"
expect_file_error "unknown inflow model" "$tmp/inflow.yaml" "inflow.model: unknown inflow model 'vortex_lattice'" "$cbm" flight "$tmp/inflow.yaml" -o "$tmp/x"
# A C81 table whose cd Mach line lost a column: the table is read when the rotor file is.
/usr/bin/python3 - "$tmp/naca0012.c81" "$tmp/bad.c81" <<'PY'
import sys
lines = open(sys.argv[1]).read().split('\n')
n_cl = int(lines[0][32:34])           # alpha rows of the cl table
i = 1 + 2 + n_cl * 2                  # cd Mach line (12 Mach numbers: a line and a continuation per row)
lines[i] = lines[i][:7 + 7 * 8]       # drop its 9th value
open(sys.argv[2], 'w').write('\n'.join(lines))
PY
sed 's/table: naca0012.c81/table: bad.c81/' "$src/examples/rotors/model_rotor_wind_tunnel.yaml" > "$tmp/table.yaml"
expect_file_error "table missing a Mach column" "bad.c81" "line" "$cbm" flight "$tmp/table.yaml" -o "$tmp/x"
# A thrust a stalled blade cannot give: the trim does not converge; flight.json says so.
expect_file_error "trim does not converge" "model_rotor_wind_tunnel.yaml" "did not converge" "$cbm" flight "$src/examples/rotors/model_rotor_wind_tunnel.yaml" --ct 0.03 -o "$tmp/nc"
check "unconverged flight.json says converged: false" test "$(json "$tmp/nc/flight.json" "int(not d['converged'])")" -eq 1

finish cli.aero
