# Shared by the CLI test scripts, sourced after `cbm=$1 src=$2`: a scratch directory removed at exit,
# the pass/fail counters, `check`, `json`, and the parts of a bad-input check (`run_failing`, `says`,
# `says_re`); `finish NAME` prints the counts and sets the exit status.
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
pass=0

check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then pass=$((pass + 1)); else echo "FAILED: $name"; fail=$((fail + 1)); fi
}

json() {  # json FILE EXPRESSION: prints the value of a Python expression over the document d
  /usr/bin/python3 -c "import json,sys,math; d=json.load(open(sys.argv[1])); print($2)" "$1"
}

# run_failing NAME strict|warnings_ok COMMAND...: runs COMMAND (stdout to $tmp/o, stderr to $tmp/e) and
# checks a non-zero exit below 128 (a signal is a crash, not an error message) and one line on stderr
# (warnings_ok: not counting warning lines).
run_failing() {
  local name=$1 mode=$2
  shift 2
  "$@" > "$tmp/o" 2> "$tmp/e"
  local rc=$? lines
  check "$name: non-zero exit" test $rc -ne 0 -a $rc -lt 128
  if [ "$mode" = warnings_ok ]; then lines=$(grep -vc 'warning' "$tmp/e"); else lines=$(wc -l < "$tmp/e"); fi
  check "$name: one line" test "$lines" -eq 1
}

# says NAME TEXT / says_re NAME REGEX: the last run_failing's message contains it (printed when not).
says() {
  if grep -qF -- "$2" "$tmp/e"; then pass=$((pass + 1)); else echo "FAILED: $1: says '$2'; got: $(cat "$tmp/e")"; fail=$((fail + 1)); fi
}
says_re() {
  if grep -q -- "$2" "$tmp/e"; then pass=$((pass + 1)); else echo "FAILED: $1: matches '$2'; got: $(cat "$tmp/e")"; fail=$((fail + 1)); fi
}

# expect_file_error NAME FILE PATTERN COMMAND...: COMMAND fails in one line (warnings aside) naming FILE
# and saying PATTERN.
expect_file_error() {
  local name=$1 file=$2 pattern=$3
  shift 3
  run_failing "$name" warnings_ok "$@"
  says "$name" "$file"
  says "$name" "$pattern"
}

finish() {  # finish NAME
  echo "$1: $pass passed, $fail failed"
  test $fail -eq 0
}
