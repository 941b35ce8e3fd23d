#!/usr/bin/env bash
# One command-line grammar (issue 9 items 11, 13, 14, 15): -o DIR for every command that writes
# several files, `solve -o FILE` creating its folder, one --jobs default, --rpm in rev/min,
# `cbm modes` writing modes.json (FORMATS.md section 5), --modes 0 and more modes than the beam model
# has refused, rotor-file warnings printed, and every failure one line (no CLI11 second line, no
# std::filesystem message).
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
expect_error() {  # expect_error NAME PATTERN COMMAND...: one line saying PATTERN
  local name=$1 pattern=$2
  shift 2
  run_failing "$name" strict "$@"
  says "$name" "$pattern"
}
rotor="$src/examples/rotors/articulated_uniform.yaml"

# cbm modes: modes.json with the keys of FORMATS.md section 5, at the nominal speed or --rpm.
"$cbm" modes "$rotor" -o "$tmp/m" > "$tmp/stdout" 2> "$tmp/stderr"
check "modes exits 0" test $? -eq 0
check "modes: no warnings for the shipped rotor" test ! -s "$tmp/stderr"
for f in modes.json modes.csv mode_shapes.csv mode_shapes.svg; do check "modes wrote $f" test -s "$tmp/m/$f"; done
for key in '"rpm": 258.0' '"kind"' '"order"' '"frequency_hz"' '"per_rev"' '"damping_ratio"' '"motion_shares"' \
           '"energy_shares"' '"flap"' '"lag"' '"torsion"' '"axial"'; do
  check "modes.json has $key" grep -qF "$key" "$tmp/m/modes.json"
done
check "modes.csv header" grep -q "^mode,kind,order,frequency_hz,per_rev,damping_ratio,flap_motion,lag_motion,torsion_motion,axial_motion,flap_energy" "$tmp/m/modes.csv"
"$cbm" modes "$rotor" -o "$tmp/m2" --rpm 200 --modes 3 > /dev/null 2>&1
check "modes --rpm: rpm in modes.json" grep -qF '"rpm": 200.0' "$tmp/m2/modes.json"
check "modes --modes 3: three modes" test "$(grep -c '"kind"' "$tmp/m2/modes.json")" -eq 3
"$cbm" modes "$rotor" --output-dir "$tmp/m3" --modes 2 > /dev/null 2>&1
check "modes --output-dir" test -s "$tmp/m3/modes.json"

# Counts: --modes 0 refused; more than the model has refused; more than it resolves warned.
expect_error "--modes 0" "--modes" "$cbm" modes "$rotor" -o "$tmp/z" --modes 0
expect_error "--modes beyond the model" "gives at most" "$cbm" modes "$rotor" -o "$tmp/z" --modes 500 --elements 5
"$cbm" modes "$rotor" -o "$tmp/w" --modes 8 --elements 10 > /dev/null 2> "$tmp/e"
check "--modes beyond the resolution: exit 0" test $? -eq 0
check "--modes beyond the resolution: warned" grep -q "warning: --modes: 8 modes with 10 beam elements: beyond the first 5" "$tmp/e"
expect_error "--elements 0" "--elements" "$cbm" fanplot "$rotor" -o "$tmp/z" --elements 0

# cbm fanplot: --rpm FROM:TO:STEPS in rev/min; the shares in fanplot.json.
"$cbm" fanplot "$rotor" -o "$tmp/f" --rpm 100:300:3 --modes 3 > /dev/null 2>&1
check "fanplot exits 0" test $? -eq 0
check "fanplot --rpm speeds" grep -qF '300.0' "$tmp/f/fanplot.json"
check "fanplot.json shares" grep -qF '"motion_shares"' "$tmp/f/fanplot.json"
expect_error "fanplot --rpm malformed" "--rpm" "$cbm" fanplot "$rotor" -o "$tmp/z" --rpm 100:300
expect_error "fanplot --rpm zero steps" "--rpm" "$cbm" fanplot "$rotor" -o "$tmp/z" --rpm 100:300:1

# Rotor-file warnings reach the user; a misspelt key is named with its path and the nearest key.
sed 's/lag_damper: 0}/lag_dampr: 0}/' "$rotor" > "$tmp/typo.yaml"
"$cbm" modes "$tmp/typo.yaml" -o "$tmp/t" --modes 2 > /dev/null 2> "$tmp/e"
check "typo: exit 0" test $? -eq 0
check "typo: warned once" test "$(wc -l < "$tmp/e")" -eq 1
check "typo: names path and nearest key" grep -qF "warning: $tmp/typo.yaml: unknown key 'root.articulated.lag_dampr' (line 17) (ignored; did you mean 'lag_damper'?)" "$tmp/e"

sed 's/^radius: 8.18 .*/radius: .nan/' "$rotor" > "$tmp/nan.yaml"
expect_error "NaN radius" "nan.yaml: radius: '.nan' is not a finite number" "$cbm" modes "$tmp/nan.yaml" -o "$tmp/z"

# Output directories: created with parents; failures are one line in the project's format.
touch "$tmp/a_file"
expect_error "modes -o under a file" "a_file/x: -o: cannot create the output directory" "$cbm" modes "$rotor" -o "$tmp/a_file/x"
expect_error "fanplot -o a file" "a_file: -o: cannot create the output directory" "$cbm" fanplot "$rotor" -o "$tmp/a_file"
expect_error "section -o under a file" "cannot create the output directory" "$cbm" section "$src/layups/box_cus.yaml" -o "$tmp/a_file/s"
expect_error "blade -o under a file" "cannot create the output directory" "$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/a_file/b"
"$cbm" solve "$src/examples/cus_box_m15.sg" -o "$tmp/new/sub/box.json" > /dev/null 2>&1
check "solve -o creates its folder" test -s "$tmp/new/sub/box.json"
expect_error "solve -o under a file" "a_file/box.json: -o: cannot create the directory" "$cbm" solve "$src/examples/cus_box_m15.sg" -o "$tmp/a_file/box.json"

# One grammar: -o,--output-dir on every multi-file command, one --jobs default.
for c in section blade fanplot modes; do
  "$cbm" $c --help > "$tmp/h" 2>&1
  check "$c --help exits 0" test $? -eq 0
  check "$c has -o,--output-dir" grep -q -- "-o,--output-dir" "$tmp/h"
done
for c in blade fanplot modes; do
  "$cbm" $c --help > "$tmp/h" 2>&1
  check "$c --jobs default" grep -q "default: the hardware threads" "$tmp/h"
done
"$cbm" fanplot --help > "$tmp/h" 2>&1
check "fanplot --help: fractions documented" grep -q "fractions of speed.rpm" "$tmp/h"
expect_error "unknown option" "--frobnicate" "$cbm" modes "$rotor" --frobnicate

# A BeamDyn blade file with damping: the unmodelled damping is said.
printf 'radius: 10\nblade: {beamdyn: %s}\nspeed: {rpm: 100}\n' "$src/tests/rotor/data/uniform_blade_v5.inp" > "$tmp/bd.yaml"
"$cbm" modes "$tmp/bd.yaml" -o "$tmp/bd" --modes 2 > /dev/null 2> "$tmp/e"
check "beamdyn rotor: exit 0" test $? -eq 0
check "beamdyn rotor: damping warned" grep -q "warning: .*uniform_blade_v5.inp: stiffness-proportional damping (damp_type 1" "$tmp/e"

# cbm blade: one section is analysed, but has no span for the beam files (warned, not an error).
awk '/- position: 0.8/{skip=1} /^airfoils:/{skip=0} !skip' "$src/tests/chain/data/straight_blade.yaml" > "$tmp/one.yaml"
"$cbm" blade "$tmp/one.yaml" -o "$tmp/one" > "$tmp/o" 2> "$tmp/e"
check "one-section blade: exit 0" test $? -eq 0
check "one-section blade: properties written" test -s "$tmp/one/beam_properties.json"
check "one-section blade: no BeamDyn file, said" grep -q "one section: no BeamDyn or Dymore file" "$tmp/e"
check "one-section blade: no BeamDyn file" test ! -e "$tmp/one/straight_blade_beamdyn.dat"
# cbm blade says how to read its BeamDyn file back (the rotor-file keys; the axis of a swept blade).
"$cbm" blade "$src/tests/chain/data/swept_blade.yaml" -o "$tmp/sw" > "$tmp/o" 2>&1
check "swept blade: rotor keys printed" grep -qF "give hub_radius: 0.5, radius: 4.95908" "$tmp/o"
check "swept blade: axis printed" grep -qF "reference_axis: {x: [0.5, 4, 4.95], y: [0, 0, -0.3], z: [0, 0, -0.1]}" "$tmp/o"
check "swept blade: span in the BeamDyn title" grep -qF "cbm span: positions 0.1 .. 1, r 0.5 .. 4.95908258 m" "$tmp/sw/swept_blade_beamdyn.dat"

# The rotor name is user text: escaped in the SVG.
sed 's/^name: articulated_uniform/name: "rotor <A\&B>"/' "$rotor" > "$tmp/amp.yaml"
"$cbm" modes "$tmp/amp.yaml" -o "$tmp/amp" --modes 2 > /dev/null 2>&1
check "svg escapes user text" grep -qF "rotor &lt;A&amp;B&gt;" "$tmp/amp/mode_shapes.svg"
check "svg has no raw user markup" bash -c "! grep -qF '<A&B>' '$tmp/amp/mode_shapes.svg'"

finish cli.grammar
