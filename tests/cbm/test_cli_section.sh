#!/usr/bin/env bash
# `cbm section` and `cbm blade` end to end: outputs written (JSON keys of FORMATS.md section 4, SVG,
# VABS file, blade exports), byte-identical reruns, and bad input (non-zero exit, one line naming the
# file and the item, no crash).
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/../cli/lib.sh"
expect_error() {  # expect_error NAME FILE REGEX [extra args]: `cbm section FILE` fails in one line
  local name=$1 file=$2 pattern=$3
  shift 3
  run_failing "$name" strict "$cbm" section "$file" -o "$tmp/err" "$@"
  says_re "$name" "$pattern"
}

"$cbm" section "$src/layups/uh60a_r040.yaml" -o "$tmp/a" --export-vabs > "$tmp/stdout" 2> "$tmp/stderr"
check "section exits 0" test $? -eq 0
for key in name area mass_per_length mass_matrix mass_center classical_stiffness timoshenko_stiffness \
           tension_center shear_center principal_inertia_angle_deg mesh; do
  check "json has $key" grep -q "\"$key\"" "$tmp/a/uh60a_r040.json"
done
check "svg written" grep -q "<svg" "$tmp/a/uh60a_r040.svg"
check "svg names materials" grep -q "rohacell_51_igf" "$tmp/a/uh60a_r040.svg"
check "vabs file written" test -s "$tmp/a/uh60a_r040.sg"
check "quality summary printed" grep -q "min angle" "$tmp/stdout"
"$cbm" section "$src/layups/uh60a_r040.yaml" -o "$tmp/b" --export-vabs > /dev/null 2>&1
check "json byte-identical on rerun" cmp -s "$tmp/a/uh60a_r040.json" "$tmp/b/uh60a_r040.json"
check "svg byte-identical on rerun" cmp -s "$tmp/a/uh60a_r040.svg" "$tmp/b/uh60a_r040.svg"
"$cbm" section "$src/layups/box_cus.yaml" -o "$tmp/q" --order quadratic > /dev/null 2>&1
check "quadratic run exits 0" test $? -eq 0
check "quadratic json" grep -q "quadratic" "$tmp/q/box_cus_15.json"

"$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/blade1" --jobs 1 > /dev/null 2>&1
check "blade exits 0" test $? -eq 0
"$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/blade2" --jobs 2 > /dev/null 2>&1
check "blade --jobs 2 identical" cmp -s "$tmp/blade1/beam_properties.json" "$tmp/blade2/beam_properties.json"
for f in beam_properties.json uh60a_blade_beamdyn.dat uh60a_blade_dymore.dat spanwise_mass.svg \
         spanwise_centres.svg spanwise_stiffness.svg uh60a_blade_r250.svg; do
  check "blade wrote $f" test -s "$tmp/blade1/$f"
done
check "five stations" test "$(grep -c '"r":' "$tmp/blade1/beam_properties.json")" -eq 5
dym="$tmp/blade1/uh60a_blade_dymore.dat"
check "dymore block header" grep -q "^@BEAM_PROPERTY_DEFINITION {" "$dym"
check "dymore 6x6 type" grep -q "@PROPERTY_DEFINITION_TYPE {6X6_MATRICES}" "$dym"
check "dymore five stations" test "$(grep -c '@ETA_COORDINATE' "$dym")" -eq 5
check "dymore eta from 0" grep -q "@ETA_COORDINATE {0.0000000000e+00}" "$dym"
check "dymore eta to 1" grep -q "@ETA_COORDINATE {1.0000000000e+00}" "$dym"
"$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/blade3" > /dev/null 2> "$tmp/e"
check "shipped blade: no warnings" test ! -s "$tmp/e"

# Unknown keys: a warning naming file and key path, the run still succeeds.
sed 's/      filler: null/      filer: null/' "$src/layups/box_cus.yaml" > "$tmp/typo.yaml"
"$cbm" section "$tmp/typo.yaml" -o "$tmp/typo" > /dev/null 2> "$tmp/e"
check "unknown key: exit 0" test $? -eq 0
check "unknown key: one warning" test "$(wc -l < "$tmp/e")" -eq 1
check "unknown key: names file, path, line and nearest key" grep -q "warning: .*typo.yaml: unknown key 'section.segments\[0\].filer' (line [0-9]*) (ignored; did you mean 'filler'?)" "$tmp/e"
"$cbm" section "$src/layups/uh60a_r040.yaml" -o "$tmp/w" > /dev/null 2> "$tmp/e"
check "shipped section: no warnings" test ! -s "$tmp/e"

base="$src/layups/box_cus.yaml"
sed 's/1.27e-4, -15, 1, .ply3./-1.27e-4, -15, 1, '"'"'ply3'"'"'/' "$base" > "$tmp/neg.yaml"
expect_error "negative thickness" "$tmp/neg.yaml" "neg.yaml: section.segments\[0\].layup\[2\] 'ply3'.thickness"
sed 's/1.27e-4, -15, 1, .ply3./.nan, -15, 1, '"'"'ply3'"'"'/' "$base" > "$tmp/nan.yaml"
expect_error "NaN thickness" "$tmp/nan.yaml" "nan.yaml: section.segments\[0\].layup\[2\] 'ply3'.thickness"
sed 's/\[0.0, 1.0, 1.27e-4, -15, 1, .ply2.\]/[0.0, 1.2, 1.27e-4, -15, 1, '"'"'ply2'"'"']/' "$base" > "$tmp/s.yaml"
expect_error "s outside [0, 1]" "$tmp/s.yaml" "s.yaml: section.segments\[0\].layup\[1\] 'ply2'.end"
sed 's/, 1, .ply4./, 9, '"'"'ply4'"'"'/' "$base" > "$tmp/mat.yaml"
expect_error "unknown material" "$tmp/mat.yaml" "unknown material '9'"
sed 's/nu_23: 0.34}/nu_23: 0.34/' "$base" > "$tmp/yaml.yaml"
expect_error "malformed yaml" "$tmp/yaml.yaml" "yaml.yaml: line [0-9]*: "
sed '/mesh_resolution/d' "$base" | sed 's/^section:/section:\n  mesh_resolution: 4/' > "$tmp/res.yaml"
expect_error "mesh_resolution too small" "$tmp/res.yaml" "res.yaml: section.mesh_resolution"
sed 's/polygon: .*/polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]/' "$base" > "$tmp/bow.yaml"
expect_error "self-intersecting outer curve" "$tmp/bow.yaml" "bow.yaml: outer curve: crosses itself"
sed 's/E_2: 9.79055e9, E_3/E_2: -9.79055e9, E_3/' "$base" > "$tmp/pd.yaml"
expect_error "material not positive definite" "$tmp/pd.yaml" "pd.yaml: materials\[0\] 'as4_3501_6'"
sed 's/name: box_cus_15/name: thick/; s/1.27e-4, -15, 1, .ply6./8.0e-3, -15, 1, '"'"'ply6'"'"'/' "$base" > "$tmp/thick.yaml"
expect_error "layer thicker than the cavity" "$tmp/thick.yaml" "thick.yaml: segment 0, layer 5 'ply6'"
cat > "$tmp/web.yaml" <<'YAML'
name: web
outer: {box: {width: 0.1, height: 0.05}}
section:
  mesh_resolution: 100
  webs: [{id: 1, position: [0.2, 0.22]}]
  segments:
    - {id: 0, layup: [[0, 1, 0.001, 0, m, skin]]}
    - {id: 1, filler: m, layup: [[0, 1, 0.001, 0, m, web_ply]]}
    - {id: 2, filler: m}
materials: [{id: 1, name: m, orth: 0, rho: 1000, E: 1e9, nu: 0.3}]
YAML
expect_error "web outside the section" "$tmp/web.yaml" "web.yaml: web 1: misses the section"
expect_error "missing file" "$tmp/none.yaml" "none.yaml"

finish cli.section
