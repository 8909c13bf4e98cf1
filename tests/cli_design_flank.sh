#!/usr/bin/env bash
# End-to-end: `bevelrig design` and `bevelrig flank` on the embedded scenes; exit statuses and
# messages for bad input; settings pasted back into a scene reproduce the same flanks.
. "$(dirname "$0")/lib_cli.sh" "$@"

# every scene designs, JSON carries the contract keys
for s in hypoid-8x39 takeda-19x24 spiral-bevel; do
  expect_status 0 "$BIN" design "$SRC/scenes/$s.ini" --json
  for k in bevelrig_version u delta1 delta2 Rm1 Rm2 Re1 Re2 Ri1 Ri2 beta_m1 beta_m2 m_mn alpha_lim \
           alpha_nD alpha_nC c_be2 de1 de2 dae1 dae2 ham1 hfm1 ham2 hfm2 delta_a1 delta_f1 delta_a2 \
           delta_f2 b1 b2 txo1 txo2 '"gear.drive"' '"gear.coast"' '"pinion.drive"' '"pinion.coast"'; do
    grep -q "\"${k//\"/}\":" "$T/out" || bad "$s: JSON key $k missing"
  done
  grep -qi nan "$T/out" && bad "$s: NaN in design output"
done

# bad input: exit 2, FILE:LINE message
printf '[pair]\nmethod = 1\noffset_mm = -3\n' > "$T/neg.ini"
expect_status 2 "$BIN" design "$T/neg.ini"
grep -q "^$T/neg.ini:3: offset_mm = -3: expected" "$T/err" || bad "negative offset message: $(cat "$T/err")"
expect_status 2 "$BIN" design "$SRC/scenes/hypoid-8x39.ini" --set gear.bogus=1
grep -q -- "--set gear.bogus=1" "$T/err" || bad "--set message: $(cat "$T/err")"
expect_status 2 "$BIN" design "$T/missing.ini"
expect_status 2 "$BIN" design
expect_status 2 "$BIN" nonsense
expect_status 2 "$BIN" flank "$SRC/scenes/hypoid-8x39.ini"
expect_status 2 "$BIN" flank "$SRC/scenes/hypoid-8x39.ini" --member gear --grid 3
expect_status 2 "$BIN" flank "$SRC/scenes/hypoid-8x39.ini" --member wheel
expect_status 2 "$BIN" flank "$SRC/scenes/hypoid-8x39.ini" --member gear --tooth 40

# flank CSV: header, 29 x 9 rows s1-major, unit normals, all finite
expect_status 0 "$BIN" flank "$SRC/scenes/hypoid-8x39.ini" --member gear --grid 29x9
[ "$(head -1 "$T/out")" = "s1,s2,x_mm,y_mm,z_mm,nx,ny,nz" ] || bad "flank header: $(head -1 "$T/out")"
[ "$(wc -l < "$T/out")" = 262 ] || bad "flank rows: $(wc -l < "$T/out")"
awk -F, 'NR>1 { n = sqrt($6*$6+$7*$7+$8*$8); if (n < 1-1e-9 || n > 1+1e-9) bad++;
                if (NR==3 && !($1==0 && $2==0.125)) order++ }
         END { exit (bad || order) }' "$T/out" || bad "flank normals not unit or rows not s1-major"
grep -qi nan "$T/out" && bad "NaN in flank output"

# --out is written whole or not at all: a failed run leaves the old file untouched
echo keep > "$T/f.csv"
expect_status 2 "$BIN" flank "$SRC/scenes/hypoid-8x39.ini" --member gear --grid 1x1 --out "$T/f.csv"
[ "$(cat "$T/f.csv")" = keep ] || bad "--out clobbered on error"
expect_status 0 "$BIN" flank "$SRC/scenes/hypoid-8x39.ini" --member pinion --side coast --format json --out "$T/f.json"
grep -q '"bevelrig_version"' "$T/f.json" || bad "flank JSON lacks bevelrig_version"
ls "$T" | grep -q tmp && bad "temporary file left behind"

# paste-back: the printed gear settings, put into the scene, give the same gear flank
"$BIN" design "$SRC/scenes/hypoid-8x39.ini" > "$T/design.txt"
{ cat "$SRC/scenes/hypoid-8x39.ini"; sed -n '/^\[gear\.drive\]/,/^formate/p' "$T/design.txt"; } > "$T/pasted.ini"
"$BIN" flank "$SRC/scenes/hypoid-8x39.ini" --member gear --grid 9x5 > "$T/a.csv"
expect_status 0 "$BIN" flank "$T/pasted.ini" --member gear --grid 9x5
awk -F, 'NR==FNR { a[FNR]=$0; next } FNR>1 { split(a[FNR], x, ","); for (i=3;i<=5;i++) { d=$i-x[i]; if (d<0) d=-d; if (d>1e-7) bad++ } }
         END { exit bad }' "$T/a.csv" "$T/out" || bad "pasted settings give another flank"

finish
