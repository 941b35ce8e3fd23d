#!/usr/bin/env bash
# `cbm airfoil` (FORMATS.md section 11): the pitching airfoil through each unsteady model; airfoil.json
# with exactly the keys of FORMATS.md and the loops' sizes; the picture; a C81 table with its constants
# (--constants); and bad input: one line naming the option or key, non-zero exit (k <= 0, Mach outside
# (0, 1) or the table's range, alpha beyond the table's range, a table without constants, bad constants,
# an unknown model or airfoil).
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
expect_error() {  # expect_error NAME PATTERN COMMAND...: says PATTERN (warnings aside)
  local name=$1 pattern=$2
  shift 2
  run_failing "$name" warnings_ok "$@"
  says "$name" "$pattern"
}

# The VALIDATION.md F case through the built-in NACA 0012 and its cited constants.
"$cbm" airfoil naca0012 --mach 0.3 --alpha 10:10 --k 0.1 -o "$tmp/lb" > "$tmp/stdout" 2> "$tmp/stderr"
check "leishman_beddoes exits 0" test $? -eq 0
check "no warnings" test ! -s "$tmp/stderr"
check "airfoil.json: the keys of FORMATS.md and units" test "$(json "$tmp/lb/airfoil.json" \
  "int(sorted(d) == sorted(['mach','k','alpha_deg','cl','cd','cm','cn','cc','static','units']) and sorted(d['static']) == sorted(['alpha_deg','cl','cd','cm']))")" -eq 1
check "loops of one cycle, equal lengths" test "$(json "$tmp/lb/airfoil.json" \
  "int(len(set(len(d[k]) for k in ['alpha_deg','cl','cd','cm','cn','cc'])) == 1 and len(d['alpha_deg']) == 720)")" -eq 1
check "static curves of equal lengths" test "$(json "$tmp/lb/airfoil.json" "int(len(set(len(v) for v in d['static'].values())) == 1)")" -eq 1
check "mach and k as given" test "$(json "$tmp/lb/airfoil.json" "int(d['mach'] == 0.3 and d['k'] == 0.1)")" -eq 1
check "alpha = 10 + 10 sin" test "$(json "$tmp/lb/airfoil.json" "int(abs(min(d['alpha_deg']) - 0) < 1e-9 and abs(max(d['alpha_deg']) - 20) < 1e-9)")" -eq 1
check "dynamic cn above the static maximum" test "$(json "$tmp/lb/airfoil.json" \
  "int(max(d['cn']) > 1.1 * max(c * __import__('math').cos(a * 0.0174533) + e * __import__('math').sin(a * 0.0174533) for a, c, e in zip(d['static']['alpha_deg'], d['static']['cl'], d['static']['cd'])))")" -eq 1
check "nose-down moment peak" test "$(json "$tmp/lb/airfoil.json" "int(min(d['cm']) < -0.15)")" -eq 1
check "wrote airfoil_loops.svg" grep -q "<svg" "$tmp/lb/airfoil_loops.svg"
check "prints the cycles" grep -q "cycles of 720 steps (periodic)" "$tmp/stdout"

# The other models; --cycles.
"$cbm" airfoil naca0012 --mach 0.3 --alpha 10:10 --k 0.1 --unsteady quasi_steady -o "$tmp/qs" > /dev/null 2>&1
check "quasi_steady exits 0" test $? -eq 0
check "quasi_steady: no dynamic overshoot of the static cn" test "$(json "$tmp/qs/airfoil.json" \
  "int(max(d['cn']) <= max(c * __import__('math').cos(a * 0.0174533) + e * __import__('math').sin(a * 0.0174533) for a, c, e in zip(d['static']['alpha_deg'], d['static']['cl'], d['static']['cd'])) + 1e-3)")" -eq 1
"$cbm" airfoil linear:6.2832 --mach 0.2 --alpha 0:2 --k 0.2 --unsteady theodorsen --cycles 3 -o "$tmp/th" > "$tmp/stdout" 2> "$tmp/stderr"
check "theodorsen on a linear airfoil exits 0" test $? -eq 0
check "--cycles 3 marches three" grep -q "^  3 cycles" "$tmp/stdout"
check "theodorsen: lift lags or leads, it is a loop" test "$(json "$tmp/th/airfoil.json" "int(abs(d['cl'][0] - d['cl'][360]) > 1e-3)")" -eq 1

# A C81 table with its constants, and the same table without them.
cat > "$tmp/constants.yaml" <<'YAML'
dynamic_stall:
  - {mach: 0.3, Tp: 1.7, Tf: 3.0, Tv: 6.0, Tvl: 7.0, alpha1_deg: 15.25, CN1: 1.45, K0: 0.0, K1: -0.135, K2: 0.0}
  - {mach: 0.4, Tp: 1.8, Tf: 2.5, Tv: 6.0, Tvl: 9.0, alpha1_deg: 12.5, CN1: 1.2, K0: 0.0, K1: -0.135, K2: 0.0}
YAML
table="$src/tests/aero/data/naca0012.c81"
"$cbm" airfoil "$table" --constants "$tmp/constants.yaml" --mach 0.35 --alpha 10:10 --k 0.1 -o "$tmp/c81" > /dev/null 2> "$tmp/stderr"
check "C81 table with --constants exits 0" test $? -eq 0
check "C81 table: no warnings" test ! -s "$tmp/stderr"
"$cbm" airfoil "$table" --mach 0.35 --alpha 10:10 --k 0.1 --unsteady theodorsen -o "$tmp/c81t" > /dev/null 2>&1
check "C81 table with theodorsen needs no constants" test $? -eq 0
"$cbm" airfoil --help > /dev/null
check "--help exits 0" test $? -eq 0

# A small clamped table (alpha -20 ... 20 deg, Mach 0 ... 0.6) for the range checks.
/usr/bin/python3 - "$tmp/small.c81" <<'PY'
import sys
f = lambda v: ('%7s' % v)
mach = ['0.', '.3', '.6']
alpha = [-20, -10, 0, 10, 20]
out = ['SMALL CLAMPED TABLE'.ljust(30) + ''.join('%2d' % n for n in (3, 5, 3, 5, 3, 5))]
for coefficient in ('cl', 'cd', 'cm'):
    out.append(' ' * 7 + ''.join(f(m) for m in mach))
    for a in alpha:
        v = {'cl': '%.3f' % (0.1 * a), 'cd': '.01', 'cm': '0.'}[coefficient]
        out.append(f('%d.' % a) + ''.join(f(v) for _ in mach))
open(sys.argv[1], 'w').write('\n'.join(out) + '\n')
PY
"$cbm" airfoil "$tmp/small.c81" --mach 0.3 --alpha 5:5 --k 0.1 --unsteady theodorsen -o "$tmp/small" > /dev/null 2>&1
check "small table inside its ranges exits 0" test $? -eq 0

expect_error "k = 0" "naca0012: k: 0: the reduced frequency" "$cbm" airfoil naca0012 --mach 0.3 --alpha 10:10 --k 0 -o "$tmp/x"
expect_error "k < 0" "k: -0.1" "$cbm" airfoil naca0012 --mach 0.3 --alpha 10:10 --k -0.1 -o "$tmp/x"
expect_error "Mach 1.2" "mach: 1.2 must lie in (0, 1)" "$cbm" airfoil naca0012 --mach 1.2 --alpha 10:10 --k 0.1 -o "$tmp/x"
expect_error "Mach beyond the table" "mach: 0.7 is beyond the table's Mach range 0 ... 0.6" \
  "$cbm" airfoil "$tmp/small.c81" --mach 0.7 --alpha 5:5 --k 0.1 --unsteady theodorsen -o "$tmp/x"
expect_error "alpha beyond the table" "alpha: 5 ... 25 deg is beyond the table's alpha range -20 ... 20 deg" \
  "$cbm" airfoil "$tmp/small.c81" --mach 0.3 --alpha 15:10 --k 0.1 --unsteady theodorsen -o "$tmp/x"
expect_error "alpha not MEAN:AMPLITUDE" "--alpha: '10' is not MEAN:AMPLITUDE" "$cbm" airfoil naca0012 --mach 0.3 --alpha 10 --k 0.1 -o "$tmp/x"
expect_error "unknown model" "--unsteady: unknown unsteady model 'beddoes'" \
  "$cbm" airfoil naca0012 --mach 0.3 --alpha 10:10 --k 0.1 --unsteady beddoes -o "$tmp/x"
expect_error "unknown airfoil" "naca0021: airfoil: neither naca0012" "$cbm" airfoil naca0021 --mach 0.3 --alpha 10:10 --k 0.1 -o "$tmp/x"
expect_error "table without constants" "dynamic_stall: no dynamic-stall constants for this table airfoil" \
  "$cbm" airfoil "$table" --mach 0.3 --alpha 10:10 --k 0.1 -o "$tmp/x"
printf 'Tp: 1.7\nTf: -3.0\nTv: 6.0\nTvl: 7.0\nCN1: 1.45\nK0: 0\nK1: -0.135\nK2: 0\n' > "$tmp/negative.yaml"
expect_error "negative Tf" "negative.yaml: Tf: -3 must be positive" \
  "$cbm" airfoil naca0012 --constants "$tmp/negative.yaml" --mach 0.3 --alpha 10:10 --k 0.1 -o "$tmp/x"
printf 'Tp: 1.7\nTf: 3.0\nTv: 6.0\nTvl: 7.0\nCN1: 1.45\nK0: 0\nK1: -0.135\nK2: 0\nalpha1_deg: 25\n' > "$tmp/alpha1.yaml"
expect_error "alpha1 past stall" "alpha1_deg: 25 deg is beyond the static stall angle" \
  "$cbm" airfoil naca0012 --constants "$tmp/alpha1.yaml" --mach 0.3 --alpha 10:10 --k 0.1 -o "$tmp/x"

finish cli.airfoil
