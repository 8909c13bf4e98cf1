#!/usr/bin/env bash
# End-to-end: `bevelrig ltca` JSON contract and `bevelrig align` round trip from its own output.
. "$(dirname "$0")/lib_cli.sh" "$@"

expect_status 0 "$BIN" ltca "$S" --torque 20 --dV 0.05 --dH -0.03 --positions 11 --json
cp "$T/out" "$T/lt.json"
for k in bevelrig_version te_pp_arcsec torque_gear_Nm torque_pinion_Nm pattern n_s1 n_s2 values max_load_N_per_mm \
         marking_pattern mesh_stiffness_N_per_mm_um harmonics h1_arcsec; do
  grep -q "\"$k\":" "$T/lt.json" || bad "ltca JSON key $k missing"
done
grep -q '"torque_gear_Nm":	20' "$T/lt.json" || bad "torque_gear_Nm not echoed"
grep -qi nan "$T/lt.json" && bad "NaN in ltca JSON"
expect_status 0 "$BIN" ltca "$S" --torque 20 --positions 3 --cells "$T/cells.csv"
[ "$(head -1 "$T/cells.csv")" = "position,phi1_deg,pair,gear_tooth,s1,s2,load_N,pressure_MPa" ] || bad "cells CSV header"
awk -F, 'NR>1 && $1==1 { s += $7 } END { if (s < 150 || s > 260) exit 1 }' "$T/cells.csv" || bad "cell loads do not sum to the pair load"
expect_status 2 "$BIN" ltca "$S"
expect_status 2 "$BIN" ltca "$S" --torque -1
expect_status 0 "$BIN" align "$S" --pattern "$T/lt.json" --json
awk -F'[:,]' '/"dV_mm"/ { v=$2+0; if (v < 0.04 || v > 0.06) exit 1 } /"dH_mm"/ { h=$2+0; if (h < -0.04 || h > -0.02) exit 1 }' "$T/out" \
  || bad "align did not recover (0.05, -0.03): $(cat "$T/out")"
printf 's1,s2,value\n0.1,0.1,1\n0.1,0.2,x\n' > "$T/bad.csv"
expect_status 2 "$BIN" align "$S" --pattern "$T/bad.csv"
grep -q "bad.csv:3:" "$T/err" || bad "CSV message lacks FILE:LINE: $(cat "$T/err")"
expect_status 2 "$BIN" align "$S" --pattern "$T/missing.json"
finish
