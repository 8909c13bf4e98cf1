#!/usr/bin/env bash
# End-to-end limits (issue 6): sizes are refused with their numbers before anything big is
# allocated, and an allocation that fails anyway is reported (exit 2, "out of memory: cannot
# allocate N for WHAT"), never a crash. The out-of-memory case runs under `ulimit -v`, which
# AddressSanitizer's shadow memory (and a valgrind wrapper) does not allow: it is skipped there.
. "$(dirname "$0")/lib_cli.sh" "$@"
status() { [ "$2" = "$1" ] && ok || bad "$CASE: exit $2 (want $1): $(head -c 300 "$T/stderr")"; }
says() { grep -qF -- "$1" "$T/stderr" && ok || bad "$CASE: message lacks '$1': $(head -c 400 "$T/stderr")"; }
BIG=(--set pinion.teeth=199 --set gear.teeth=400)

CASE="hunting cycle over the sample memory limit"
status 2 "$(run "$BIN" tca "$S" "${BIG[@]}" --hunting --positions 4001)"
says "the hunting cycle of 199/400 teeth: 79600 meshes (at most 100000) x 4002 positions = 318559200 samples need 51 GB, more than 1.07 GB: use fewer --positions"
[ -s "$T/stdout" ] && bad "$CASE: output written" || ok

CASE="module x teeth over the diameter range"
status 2 "$(run "$BIN" design "$S" --set gear.teeth=400 --set gear.module_mm=20)"
says "--set gear.module_mm=20: expected module_mm x teeth (the outer pitch diameter, here 20 x 400 = 8000 mm) in (0, 5000] mm"

CASE="flank grid over 2001"
status 2 "$(run "$BIN" flank "$S" --member gear --grid 2002x3)"
says "--grid 2002x3: expected NxM with N (lengthwise) and M (profile) in [2, 2001]"

if ! ldd "$BIN" >/dev/null 2>&1 || ldd "$BIN" | grep -q 'libasan'; then
  # a sanitizer build reserves terabytes of shadow memory; a wrapper (valgrind) needs its own
  echo "skip: out-of-memory case (sanitizer build or wrapped binary: ulimit -v does not apply)"
else
  CASE="allocation failure under ulimit -v"
  # 79600 meshes x 62 positions of 160 bytes: 790 MB, within the limit but not within 600 MB
  status 2 "$( (ulimit -v 600000; run "$BIN" tca "$S" "${BIG[@]}" --hunting --positions 61) )"
  says "bevelrig: out of memory: cannot allocate "
  says "for the revolution samples"
  [ -s "$T/stdout" ] && bad "$CASE: output written" || ok
fi
finish
