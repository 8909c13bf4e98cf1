# Shared by the cli_*.sh tests (sourced: `. "$(dirname "$0")/lib_cli.sh" "$@"`): the arguments
# BIN (the bevelrig program) and SRC (the source tree), the default scene S, a temporary folder T
# removed on exit, the pass/fail counters, and `finish`, the summary line and exit status.
set -u
BIN=$1; SRC=$2
S=$SRC/scenes/hypoid-8x39.ini
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
fail=0; pass=0
ok()  { pass=$((pass+1)); }
bad() { echo "FAIL: $*"; fail=$((fail+1)); }
# run CMD...: its output to $T/stdout and $T/stderr, its exit status on stdout
run() { "$@" >"$T/stdout" 2>"$T/stderr"; echo $?; }
# expect_status WANT CMD...: CMD's output to $T/out and $T/err, and its exit status must be WANT
expect_status() {
  local want=$1; shift
  "$@" >"$T/out" 2>"$T/err"; local got=$?
  if [ "$got" = "$want" ]; then ok; else bad "exit $got (want $want): $* : $(head -c 300 "$T/err")"; fi
}
finish() { echo "$pass passed, $fail failed"; [ "$fail" = 0 ]; }
