#!/usr/bin/env bash
# `cbm section --loads / --loads-file` and `cbm blade --loads` (issue 11, FORMATS.md section 10):
# outputs and keys, a closed-form check (a box of one unidirectional material under axial load has
# the uniform stress F1 / A, so the max-stress ratio is Xt A / F1 in tension and Xc A / |F1| in
# compression), ratios scaling as 1 / load across the rows of a loads file, and bad input (one line
# naming the file and the item, non-zero exit). The layup below is written for this test.
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
expect_error() {  # expect_error NAME PATTERN1 PATTERN2 -- COMMAND...
  local name=$1 p1=$2 p2=$3
  shift 4
  run_failing "$name" strict "$@"
  says "$name" "$p1"
  says "$name" "$p2"
}

# pycheck NAME PYTHON: runs the Python statements (json, math imported) in one interpreter (its start-up
# is the slow part on a busy machine); each line it prints, "ok WHAT" or "FAILED WHAT", is one check.
pycheck() {
  local name=$1 out
  out=$(python3 -c "import json, math
def near(a, b, t): return abs(a - b) <= t * abs(b)
def ok(what, cond): print(('ok ' if cond else 'FAILED ') + what)
$2" 2>&1) || { echo "FAILED: $name: python: $out"; fail=$((fail + 1)); return; }
  while IFS= read -r l; do
    case $l in
      ok\ *) pass=$((pass + 1)) ;;
      *) echo "FAILED: $name: $l"; fail=$((fail + 1)) ;;
    esac
  done <<< "$out"
}

cat > "$tmp/ud_box.yaml" <<'EOF'
name: ud_box
outer:
  box: {width: 0.05, height: 0.02}
section:
  mesh_resolution: 80
  segments:
    - id: 0
      filler: null
      layup:
        - [0.0, 1.0, 1.0e-3, 0, 1, 'wall_a']
        - [0.0, 1.0, 1.0e-3, 0, 1, 'wall_b']
materials:
  - {id: 1, name: as4, orth: 1, rho: 1580.0, E_1: 147.0e9, E_2: 10.3e9, E_3: 10.3e9,
     G_12: 7.0e9, G_13: 7.0e9, G_23: 3.34e9, nu_12: 0.27, nu_13: 0.27, nu_23: 0.54,
     Xt: 2280.0e6, Xc: 1725.0e6, Yt: 57.0e6, Yc: 228.0e6, S21: 76.0e6}
EOF

# One load case.
"$cbm" section "$tmp/ud_box.yaml" -o "$tmp/one" --loads 1000 0 0 0 0 0 > "$tmp/stdout" 2> "$tmp/stderr"
check "section --loads exits 0" test $? -eq 0
for f in ud_box_strength.json ud_box_strength.csv ud_box_strength.svg; do check "writes $f" test -s "$tmp/one/$f"; done
check "no warnings (all materials have strengths)" test ! -s "$tmp/stderr"
pycheck "one load case" "
d = json.load(open('$tmp/one/ud_box_strength.json')); p = json.load(open('$tmp/one/ud_box.json'))
c = d['load_cases'][0]
for key in ['max_stress', 'max_strain', 'tsai_hill', 'tsai_wu', 'hashin']:
    ok('min_strength_ratio.' + key, isinstance(c['min_strength_ratio'][key], float))
    for k in ['element', 'layer', 'material', 'x2', 'x3']: ok('critical.' + key + '.' + k, k in c['critical'][key])
ok('max stress ratio = Xt A / F1 (tension)', near(c['min_strength_ratio']['max_stress'], 2280e6 * p['area'] / 1000, 1e-6))
ok('hashin mode is fibre', c['critical']['hashin']['mode'] == 'fibre')
ok('layer names', c['critical']['tsai_wu']['layer'] in ('wall_a', 'wall_b'))
ok('per-layer entries', sorted(l['layer'] for l in c['layers']) == ['wall_a', 'wall_b'])
"
elements=$(python3 -c "import json; print(json.load(open('$tmp/one/ud_box.json'))['mesh']['elements'])")
area=$(python3 -c "import json; print(json.load(open('$tmp/one/ud_box.json'))['area'])")
check "CSV: header + one row per element" test "$(wc -l < "$tmp/one/ud_box_strength.csv")" -eq $((elements + 1))
check "CSV header" grep -q "^load_case,element,region,layer,material,x2,x3,stress11_material" "$tmp/one/ud_box_strength.csv"
check "prints the minimum ratios" grep -q "max_stress  min strength ratio" "$tmp/stdout"

# Compression, negative values on the command line.
"$cbm" section "$tmp/ud_box.yaml" -o "$tmp/neg" --loads -1000 0 0 0 0 0 > /dev/null 2>&1
check "negative --loads exits 0" test $? -eq 0
pycheck "compression" "
d = json.load(open('$tmp/neg/ud_box_strength.json'))
ok('max stress ratio = Xc A / |F1| (compression)', near(d['load_cases'][0]['min_strength_ratio']['max_stress'], 1725e6 * $area / 1000, 1e-6))
"

# A loads file: comment, header, commas and blanks; the second row is twice the first.
cat > "$tmp/loads.csv" <<'EOF'
# F1 [N], F2, F3, M1 [N m], M2, M3
F1,F2,F3,M1,M2,M3
2000, 100, -50, 3, 20, -15
4000, 200, -100, 6, 40, -30

-500 0 0 10 0 0
EOF
"$cbm" section "$tmp/ud_box.yaml" -o "$tmp/file" --loads-file "$tmp/loads.csv" > "$tmp/stdout" 2>&1
check "section --loads-file exits 0" test $? -eq 0
pycheck "loads file" "
d = json.load(open('$tmp/file/ud_box_strength.json'))
ok('three load cases', len(d['load_cases']) == 3)
ok('loads of row 3', d['load_cases'][2]['loads'] == [-500, 0, 0, 10, 0, 0])
for key in ['max_stress', 'max_strain', 'tsai_hill', 'tsai_wu', 'hashin']:
    a, b = (d['load_cases'][k]['min_strength_ratio'][key] for k in (0, 1))
    ok(key + ' ratio halves when the load doubles', near(b, a / 2, 1e-9))
ok('overall critical names its load case', d['critical']['tsai_wu']['load_case'] == 1)
"
check "CSV: rows for every case" test "$(wc -l < "$tmp/file/ud_box_strength.csv")" -eq $((3 * elements + 1))

# The UH-60A section: materials without strengths are said once each.
"$cbm" section "$src/layups/uh60a_r040.yaml" -o "$tmp/uh" --mesh-resolution 200 --loads 5e4 -1e3 1.5e3 -250 -4e3 1e4 > /dev/null 2> "$tmp/stderr"
check "uh60a --loads exits 0" test $? -eq 0
check "uh60a: warning for nickel" test "$(grep -c "nickel.*no failure index" "$tmp/stderr")" -eq 1
check "uh60a: warning for honeycomb" test "$(grep -c "hexweb_5.2.*no failure index" "$tmp/stderr")" -eq 1
check "uh60a: box ply in the summary" grep -q '"layer": "box_' "$tmp/uh/uh60a_r040_strength.json"

# Bad input: non-zero exit, one line naming the file and the item.
expect_error "NaN load" "--loads" "not a finite number" -- "$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads 1000 nan 0 0 0 0
printf '1000,0,0,0,0\n' > "$tmp/five.csv"
expect_error "five columns" "five.csv: line 1" "expected 6 columns" -- "$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads-file "$tmp/five.csv"
printf '1000 0 0 0 0 0\n1000 0 0 0 0 0 7\n' > "$tmp/seven.csv"
expect_error "seven columns" "seven.csv: line 2" "found 7" -- "$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads-file "$tmp/seven.csv"
printf '1000,0,0,0,0,0\n1000,0,x,0,0,0\n' > "$tmp/text.csv"
expect_error "not a number" "text.csv: line 2, column 3" "not a number" -- "$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads-file "$tmp/text.csv"
printf '1000,0,0,inf,0,0\n' > "$tmp/inf.csv"
expect_error "infinite load" "inf.csv: line 1, column 4" "not a finite number" -- "$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads-file "$tmp/inf.csv"
printf '# nothing\n' > "$tmp/empty.csv"
expect_error "no load cases" "empty.csv" "no load cases" -- "$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads-file "$tmp/empty.csv"
expect_error "missing loads file" "nofile.csv" "cannot open" -- "$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads-file "$tmp/nofile.csv"
sed 's/Yc: 228.0e6/Yc: -228.0e6/' "$tmp/ud_box.yaml" > "$tmp/negative.yaml"
expect_error "negative strength" "negative.yaml" "materials[0] 'as4'.Yc" -- "$cbm" section "$tmp/negative.yaml" -o "$tmp/x" --loads 1 0 0 0 0 0
"$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads 1 0 0 0 0 0 --loads-file "$tmp/loads.csv" > /dev/null 2>&1
check "--loads and --loads-file exclude each other" test $? -ne 0
"$cbm" section "$tmp/ud_box.yaml" -o "$tmp/x" --loads 1 0 0 > /dev/null 2>&1
check "--loads needs six values" test $? -ne 0

# Along the blade: rows per station (r/R first), a summary and the spanwise picture.
cat > "$tmp/blade_loads.csv" <<'EOF'
r, F1, F2, F3, M1, M2, M3
0.25, 120000, -1500, 2500, -300, -6000, 15000
0.40, 100000, -2000, 3000, -500, -8000, 20000
0.40, -20000, 500, 300, 100, 2000, -5000
EOF
"$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/blade" --jobs 2 --mesh-resolution 150 --loads "$tmp/blade_loads.csv" > "$tmp/stdout" 2> "$tmp/stderr"
check "blade --loads exits 0" test $? -eq 0
check "blade_strength.json" test -s "$tmp/blade/blade_strength.json"
check "spanwise_strength.svg" test -s "$tmp/blade/spanwise_strength.svg"
check "station pictures" test -s "$tmp/blade/uh60a_blade_r400_strength.svg"
pycheck "blade" "
d = json.load(open('$tmp/blade/blade_strength.json'))
ok('two stations with loads', [s['r'] for s in d['stations']] == [0.25, 0.4])
ok('r = 0.4 has two cases', len(d['stations'][1]['load_cases']) == 2)
w = min(s['min_strength_ratio']['tsai_wu'] for s in d['stations'])
ok('blade minimum is the smallest station minimum', d['min_strength_ratio']['tsai_wu'] == w)
ok('blade critical names the station', d['critical']['tsai_wu']['r'] in (0.25, 0.4) and 'station' in d['critical']['tsai_wu'])
"
check "blade warnings once per material" test "$(grep -c "nickel.*no failure index" "$tmp/stderr")" -eq 1
printf '0.33, 1000, 0, 0, 0, 0, 0\n' > "$tmp/off_station.csv"
expect_error "blade: r not a station" "off_station.csv: line 1" "not a station" -- "$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/b2" --jobs 2 --mesh-resolution 150 --loads "$tmp/off_station.csv"
printf '0.4, 1000, 0, 0, 0, 0\n' > "$tmp/six.csv"
expect_error "blade: six columns" "six.csv: line 1" "expected 7 or 8 columns" -- "$cbm" blade "$src/layups/uh60a_blade.yaml" -o "$tmp/b2" --loads "$tmp/six.csv"

# Over a revolution: the UH-60A flight's section loads at the analysed stations, one load case per
# output azimuth. The tip section carries nothing and is left out; the station at r/R 0.40 is also a
# section-load output of flight.json, and its 72 load cases must be those loads.
"$cbm" flight "$src/layups/uh60a_rotor.yaml" -o "$tmp/flight" --jobs 2 --strength > "$tmp/stdout" 2> "$tmp/stderr"
check "flight --strength exits 0" test $? -eq 0
check "flight --strength prints the minimum" grep -q "^minimum strength ratio .* at r/R .*psi .* deg, layer" "$tmp/stdout"
for f in blade_strength.json spanwise_strength.svg uh60a_blade_r400_strength.json uh60a_blade_r400_strength.csv \
         uh60a_blade_r400_strength.svg flight.json; do check "flight --strength writes $f" test -s "$tmp/flight/$f"; done
pycheck "flight --strength" "
d = json.load(open('$tmp/flight/blade_strength.json')); f = json.load(open('$tmp/flight/flight.json'))
rs = [s['r'] for s in d['stations']]
ok('the stations but the tip', rs == [0.25, 0.4, 0.82, 0.93])
st = d['stations'][rs.index(0.4)]
psi = [c['psi_deg'] for c in st['load_cases']]
ok('one load case per azimuth', psi == f['section_loads'][0]['psi_deg'])
sl = [s for s in f['section_loads'] if abs(s['r'] - 0.4) < 1e-9][0]
keys = ['axial_force_N', 'lag_shear_N', 'flap_shear_N', 'torsion_Nm', 'flap_moment_Nm', 'lag_moment_Nm']
cols = [0, 1, 2, 3, 4, 5]
worst = 0.0
for k, c in enumerate(st['load_cases']):
    for key, col in zip(keys, cols):
        scale = max(abs(v) for v in sl[key]) + 1.0
        worst = max(worst, abs(c['loads'][col] - sl[key][k]) / scale)
ok('r/R 0.40 load cases are the flight section loads (%.2g)' % worst, worst < 1e-9)
m = min(v for s in d['stations'] for v in s['min_strength_ratio'].values() if v is not None)
ok('blade minimum over the revolution', min(v for v in d['min_strength_ratio'].values() if v is not None) == m)
c = d['critical']['tsai_wu']
ok('critical point names station, azimuth, layer', all(k in c for k in ['r', 'station', 'psi_deg', 'layer', 'material']))
ok('the rotor is not failed in trimmed flight', m > 1.0)
"
check "flight --strength CSV: the critical azimuth only" test "$(wc -l < "$tmp/flight/uh60a_blade_r400_strength.csv")" -gt 1000 -a "$(cut -d, -f1 "$tmp/flight/uh60a_blade_r400_strength.csv" | sort -u | wc -l)" -eq 2
expect_error "flight --strength without sections" "--strength" "SONATA blade file" -- "$cbm" flight "$src/examples/rotors/model_rotor_wind_tunnel.yaml" -o "$tmp/f2" --strength

finish cli.strength
