#!/usr/bin/env bash
# `cbm solve`: success path (JSON keys of FORMATS.md section 4) and bad input (one line, file and item
# named, non-zero exit, no crash).
cbm=$1
src=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
expect_error() {  # expect_error NAME FILE PATTERN: `cbm solve FILE` fails in one line naming it
  local name=$1 file=$2 pattern=$3
  run_failing "$name" strict "$cbm" solve "$file"
  says "$name" "$file"
  says "$name" "$pattern"
}


# Success: the shipped example.
"$cbm" solve "$src/examples/cus_box_m15.sg" -o "$tmp/out.json" > "$tmp/stdout" 2> "$tmp/stderr"
check "solve exits 0" test $? -eq 0
for key in name area mass_per_length mass_matrix mass_center classical_stiffness timoshenko_stiffness \
           tension_center shear_center principal_inertia_angle_deg mesh units; do
  check "json has $key" grep -q "\"$key\"" "$tmp/out.json"
done
check "prints the Timoshenko matrix" grep -q "Timoshenko stiffness" "$tmp/stdout"
"$cbm" solve "$src/examples/cus_box_m15.sg" --loads 1000 0 0 0 0 0 --stresses "$tmp/s.csv" > /dev/null
check "recovery CSV written" test "$(wc -l < "$tmp/s.csv")" -gt 100
check "recovery CSV header" grep -q "^element,x2,x3,strain11_beam" "$tmp/s.csv"
"$cbm" solve --help > /dev/null
check "solve --help exits 0" test $? -eq 0

# Bad input: each must exit non-zero with exactly one line naming the file and the item.

good="$src/examples/cus_box_m15.sg"
head -c 20000 "$good" > "$tmp/truncated.sg"
expect_error truncated "$tmp/truncated.sg" "unexpected end of file"

# Element 1 refers to node 99999.
awk 'BEGIN{n=0} /^1 [0-9]+ [0-9]+ [0-9]+ [0-9]+ / && !done {sub(/^1 [0-9]+/, "1 99999"); done=1} {print}' "$good" > "$tmp/range.sg"
expect_error "node out of range" "$tmp/range.sg" "element 1: node id 99999 out of range"

expect_error missing "$tmp/nothere.sg" "cannot be opened"

printf '1 1\n1 0 0\n0 0 0 0\n3 1 1\n1 0 0\n2 1 0\n3 0 1\n1 1 3 2 0 0 0 0 0 0\n1 1 0\n1 1 0\n1 0\n1e9 0.3\n1\n' > "$tmp/cw.sg"
expect_error "negative area" "$tmp/cw.sg" "element 1: zero or negative area"

printf '1 1\n1 0 0\n0 0 0 0\n3 1 1\n1 0 0\n2 1 0\n3 0 1\n1 1 2 3 0 0 0 0 0 0\n1 1 0\n1 2 0\n1 0\n1e9 0.3\n1\n' > "$tmp/mat.sg"
expect_error "unknown material" "$tmp/mat.sg" "layer 1: unknown material id 2"

printf '1 1\n1 0 0\n0 0 0 0\n3 1 1\n1 0 0\n2 1 0\n3 0 1\n1 1 2 3 0 0 0 0 0 0\n1 1 0\n1 1 0\n1 0\n1e9 0.7\n1\n' > "$tmp/nu.sg"
expect_error "bad poisson" "$tmp/nu.sg" "not positive definite"

# Two triangles sharing one vertex: connected, but a hinge, so the warping operator is singular and
# CHOLMOD's factorisation fails inside the solver's constructor (the error path that leaked the factor).
printf '1 1\n1 0 0\n0 0 0 0\n5 2 1\n1 0 0\n2 1 0\n3 0 1\n4 -1 0\n5 0 -1\n1 1 2 3 0 0 0 0 0 0\n2 1 4 5 0 0 0 0 0 0\n1 1 0\n2 1 0\n1 1 0\n1 0\n1e9 0.3\n1\n' > "$tmp/bowtie.sg"
expect_error "singular warping operator" "$tmp/bowtie.sg" "warping operator is not positive definite"
# Where valgrind is at hand (and the binary is not a sanitizer build), that path frees everything.
if command -v valgrind > /dev/null && ! ldd "$cbm" 2> /dev/null | grep -q libasan; then
  valgrind --leak-check=full --errors-for-leak-kinds=definite --error-exitcode=99 "$cbm" solve "$tmp/bowtie.sg" > /dev/null 2>&1
  check "singular warping operator: no leak (valgrind)" test $? -ne 99
fi

finish cli.solve
