#!/usr/bin/env bash
# Hostile inputs (issue 20, item 5): inputs a new user tried that were accepted silently, answered
# wrongly or refused with a misleading message. Each row of the table below is one input: the command
# line, the exit status it must give, and the words its stderr must contain (an error names the file,
# the key and the problem in one line; a legal but suspicious input gives a warning and exit 0).
# The fixtures are the shipped examples with one thing changed each, written to a temporary directory.
# Python's twins of these inputs: python/tests/test_hostile_inputs.py.
set -u
cbm=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
pass=0
py=/usr/bin/python3

# --- fixtures --------------------------------------------------------------------------------------
edit_yaml() {  # edit_yaml IN OUT PYTHON-STATEMENTS (on the document d)
  "$py" - "$1" "$2" "$3" <<'PY'
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
exec(sys.argv[3])
yaml.safe_dump(d, open(sys.argv[2], "w"), sort_keys=False)
PY
}
rotor=$src/examples/rotors/uniform_tip_mass.yaml
edit_yaml "$rotor" "$tmp/no_root.yaml" "del d['root']"
edit_yaml "$rotor" "$tmp/no_blades.yaml" "del d['blades']"
edit_yaml "$rotor" "$tmp/blades_1000.yaml" "d['blades'] = 1000"
edit_yaml "$rotor" "$tmp/stiff_1e42.yaml" "
for s in d['blade']['stations']:
    s['stiffness'] = [[float(v) * 1e42 for v in row] for row in s['stiffness']]"
blade=$src/layups/uh60a_blade.yaml
edit_yaml "$blade" "$tmp/two_at_one.yaml" "
s = d['components']['blade']['internal_structure_2d_fem']['sections']
s[1]['position'] = s[0]['position']"
edit_yaml "$blade" "$tmp/twist_deg.yaml" "
t = d['components']['blade']['outer_shape_bem']['twist']
t['values'] = [v * 57.29578 for v in t['values']]"
# A C81 table (2 Mach x 3 alpha) whose drag at 0 deg, Mach 0 is -1.
cat > "$tmp/cd_negative.c81" <<'C81'
NEGATIVE DRAG                  2 3 2 3 2 3
         0.0     .5
  -180.   -1.0   -1.0
     0.    0.0    0.0
   180.    1.0    1.0
         0.0     .5
  -180.   .010   .010
     0.   -1.0   .008
   180.   .010   .010
         0.0     .5
  -180.    0.0    0.0
     0.    0.0    0.0
   180.    0.0    0.0
C81
mkdir -p "$tmp/a_directory"
cp "$src/examples/rotors/model_rotor_wind_tunnel.yaml" "$tmp/wt.yaml"
cp "$src/examples/rotors/naca0012.c81" "$tmp/naca0012.c81"
edit_yaml "$src/examples/rotors/model_rotor_wind_tunnel.yaml" "$tmp/wt_mu15.yaml" "d['flight']['mu'] = 1.5"

# --- the table: NAME | EXIT | WORDS (extended regex, all on one stderr line) | COMMAND --------------
# EXIT: 0, or "x" for any non-zero status.
rows=$(cat <<ROWS
rpm negative               | x | --rpm.*-10.*finite number >= 0      | modes $rotor -o $tmp/o --rpm -10
rpm nan                    | x | --rpm.*nan.*finite number >= 0      | modes $rotor -o $tmp/o --rpm nan
rotor without root         | 0 | no_root.yaml: root: missing.*clamped | modes $tmp/no_root.yaml -o $tmp/o
rotor without blades       | 0 | no_blades.yaml: blades: missing; taken as 1 | modes $tmp/no_blades.yaml -o $tmp/o
blades 1000                | x | blades_1000.yaml: blades: 1000 is outside \[1, 64\] | modes $tmp/blades_1000.yaml -o $tmp/o
stiffness x1e42            | x | stiff_1e42.yaml: station 0.*axial frequency.*wrong units | modes $tmp/stiff_1e42.yaml -o $tmp/o
two sections at one r      | x | two_at_one.yaml: .*sections\[1\].position: 0.25 is the position of sections\[0\] too | blade $tmp/two_at_one.yaml -o $tmp/o
SONATA twist in degrees    | 0 | twist_deg.yaml: components.blade.outer_shape_bem.twist: values up to .* rad .*look like degrees | blade $tmp/twist_deg.yaml -o $tmp/o --stations 0.25 --quiet
mesh resolution 0          | x | --mesh-resolution.*0 | section $src/layups/box_cus.yaml -o $tmp/o --mesh-resolution 0
unknown subcommand         | x | 'frobnicate' is not a command \(commands: solve, | frobnicate
directory as rotor         | x | a_directory: is a directory, not a file | modes $tmp/a_directory -o $tmp/o
directory as layup         | x | a_directory: .*directory | section $tmp/a_directory -o $tmp/o
directory as blade         | x | a_directory: .*directory | blade $tmp/a_directory -o $tmp/o
directory as VABS input    | x | a_directory: .*directory | solve $tmp/a_directory
C81 with cd -1             | x | cd_negative.c81: cd table: cd = -1 at alpha 0 deg, Mach 0: .*must not be negative | airfoil $tmp/cd_negative.c81 -o $tmp/o --mach 0.3 --alpha 0:2 --k 0.05 --unsteady quasi_steady
flight mu 1.5 in the file  | x | wt_mu15.yaml: flight.mu: advance ratio outside \[0, 1\] | flight $tmp/wt_mu15.yaml -o $tmp/o
flight --mu 1.5            | x | --mu.*1.5 | flight $tmp/wt.yaml -o $tmp/o --mu 1.5
flight --mu nan            | x | --mu.*'nan' is not a finite number | flight $tmp/wt.yaml -o $tmp/o --mu nan
flight --shaft inf         | x | --shaft.*'inf' is not a finite number | flight $tmp/wt.yaml -o $tmp/o --shaft inf
duplicate --stations       | x | --stations: r/R = 0.25 is given twice | blade $blade -o $tmp/o --stations 0.25,0.25
jobs 0                     | x | --jobs.*0 | blade $blade -o $tmp/o --jobs 0
ROWS
)

while IFS='|' read -r name want words cmd; do
  name=$(echo "$name" | sed 's/ *$//')
  want=$(echo "$want" | tr -d ' ')
  words=$(echo "$words" | sed 's/^ *//; s/ *$//')
  # shellcheck disable=SC2086
  "$cbm" $cmd > "$tmp/stdout" 2> "$tmp/stderr"
  got=$?
  ok=1
  if [ "$want" = x ]; then [ $got -ne 0 ] || ok=0; else [ $got -eq "$want" ] || ok=0; fi
  grep -Eq -- "$words" "$tmp/stderr" || ok=0
  if [ "$want" = x ] && [ "$(grep -c 'error' "$tmp/stderr")" -ne 1 ]; then ok=0; fi  # one error line
  if [ $ok -eq 1 ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAILED: $name: exit $got (want $want), stderr:"
    sed 's/^/    /' "$tmp/stderr" | head -5
  fi
done <<< "$rows"

echo "hostile inputs: $pass passed, $fail failed"
[ $fail -eq 0 ]
