#!/usr/bin/env bash
# End-to-end: `bevelrig tca` and `bevelrig plan`: JSON keys of the contract, CSV columns, exit statuses.
. "$(dirname "$0")/lib_cli.sh" "$@"
has_keys() { for k in "$@"; do grep -q "\"$k\":" "$T/out" || bad "JSON key $k missing"; done; }

expect_status 0 "$BIN" tca "$S" --json
has_keys bevelrig_version te_pp_arcsec mean_contact transfer_points_deg line_contact path phi1_deg te_arcsec \
         pair s1 s2 pinion_s1 pinion_s2 a_mm b_mm edge
grep -qi nan "$T/out" && bad "NaN in tca JSON"
expect_status 0 "$BIN" tca "$S" --set easeoff.profile_crowning_um=0 --set easeoff.lengthwise_crowning_um=0 --json
grep -q '"line_contact":	true' "$T/out" || bad "exact conjugate not reported as line contact"
grep -q '"transfer_points_deg":	null' "$T/out" || bad "line contact transfer points not null"
expect_status 0 "$BIN" tca "$S" --dH 0.1 --side coast --out "$T/p.csv"
[ "$(head -1 "$T/p.csv")" = "phi1_deg,te_arcsec,pair,s1,s2,pinion_s1,pinion_s2,a_mm,b_mm,edge" ] || bad "tca CSV header"
expect_status 0 "$BIN" tca "$S" --revolution --bump member=gear,tooth=6,s1=0.5,s2=0.5,height_um=5,radius_mm=2 --json
has_keys per_tooth tooth harmonics h1_arcsec h2_arcsec h3_arcsec gear_tooth pinion_tooth
expect_status 0 "$BIN" tca "$S" --revolution --out "$T/r.csv"
head -1 "$T/r.csv" | grep -q ",gear_tooth,pinion_tooth$" || bad "revolution CSV lacks tooth columns"
[ "$(wc -l < "$T/r.csv")" = $((39 * 62 + 1)) ] || bad "revolution CSV rows: $(wc -l < "$T/r.csv")"
expect_status 2 "$BIN" tca "$S" --dV abc
expect_status 2 "$BIN" tca "$S" --dV 9
expect_status 2 "$BIN" tca "$S" --bump member=gear,tooth=40
grep -q "tooth = 40" "$T/err" || bad "bump tooth message: $(cat "$T/err")"
expect_status 2 "$BIN" tca "$S" --deviations gear.drive="$T/none.csv"
expect_status 2 "$BIN" tca "$S" --revolution --hunting

expect_status 0 "$BIN" plan "$S" --json
has_keys positions id name target_moved reached_s1 reached_s2 dV_mm dH_mm dJ_mm backlash_mm te_pp_arcsec \
         coverage uncovered reachable
[ "$(grep -c '"id":' "$T/out")" = 7 ] || bad "seven positions expected"
expect_status 0 "$BIN" plan "$S" --path grid:2x2 --margin 0.1
expect_status 0 "$BIN" plan "$S" --target 0.5,0.55
expect_status 3 "$BIN" plan "$S" --target 0.01,0.99
grep -q "not reached" "$T/err" || bad "unreachable target message: $(cat "$T/err")"
expect_status 2 "$BIN" plan "$S" --target 1.5,0.5
expect_status 2 "$BIN" plan "$S" --path grid:0x3

finish
