#!/usr/bin/env bash
# End-to-end: --out files of `bevelrig flank` and `bevelrig tca` are replaced whole or not at all
# (util/afile.c: a temporary in the target's folder, renamed when complete). A failing run leaves
# an existing file byte-identical (the same inode: not even rewritten); a successful run replaces
# it; no temporary is left in the output folder either way; an output folder that does not exist
# is an input error (exit 2) whose message names the path, found before any work is done; a
# symlink's target is replaced and the link kept; an existing file keeps its mode, a new one
# follows the umask; SIGTERM during a write removes the temporary; a FIFO is written in place.
. "$(dirname "$0")/lib_cli.sh" "$@"

O=$T/out             # the output folder: holds only the files a case names
mkdir "$O"
# the folder holds exactly these names (no temporary beside them)
only() { # case names...
  local want got
  want=$(printf '%s\n' "$@" | sort)
  got=$(ls -A "$O" | sort)
  [ "$got" = "$want" ] && ok || bad "$CASE: folder holds [$(echo $got)], want [$(echo $want)]"
}
# an old file of arbitrary bytes (no trailing newline), its inode and checksum
plant() { # name
  head -c 3000 /dev/urandom > "$O/$1"
  printf 'old output, not a CSV' >> "$O/$1"
  cp "$O/$1" "$T/$1.orig"
  INODE=$(stat -c %i "$O/$1")
}
untouched() { # name
  cmp -s "$O/$1" "$T/$1.orig" && ok || bad "$CASE: $1 changed by a failing run"
  [ "$(stat -c %i "$O/$1")" = "$INODE" ] && ok || bad "$CASE: $1 was rewritten by a failing run"
}
status() { # want got
  [ "$2" = "$1" ] && ok || bad "$CASE: exit $2 (want $1): $(head -c 300 "$T/stderr")"
}

# ---- failing runs (input errors, exit 2) leave the old file as it was -----------------------
CASE="flank, bad --set"; plant f.csv
status 2 "$(run "$BIN" flank "$S" --member gear --grid 5x4 --set pinion.teeth=1 --out "$O/f.csv")"
untouched f.csv; only f.csv
CASE="flank, --tooth beyond the gear"; plant f.csv
status 2 "$(run "$BIN" flank "$S" --member gear --grid 5x4 --tooth 40 --out "$O/f.csv")"
untouched f.csv; only f.csv
CASE="flank, missing scene file"; plant f.csv
status 2 "$(run "$BIN" flank "$T/missing.ini" --member gear --out "$O/f.csv")"
untouched f.csv; only f.csv
CASE="tca, bump on a tooth the gear lacks"; plant t.csv
status 2 "$(run "$BIN" tca "$S" --bump member=gear,tooth=40 --out "$O/t.csv")"
untouched t.csv; only f.csv t.csv
CASE="tca, unreadable deviation file"; plant t.csv
printf 'tooth,s1,s2,dev_um\n1,0,0,nan\n' > "$T/bad-dev.csv"
status 2 "$(run "$BIN" tca "$S" --deviations gear.drive="$T/bad-dev.csv" --out "$O/t.csv")"
untouched t.csv; only f.csv t.csv
grep -q "bad-dev.csv:2: dev_um = nan" "$T/stderr" && ok || bad "$CASE: message: $(cat "$T/stderr")"
CASE="tca, bad option"; plant t.csv
status 2 "$(run "$BIN" tca "$S" --dV 99 --out "$O/t.csv")"
untouched t.csv; only f.csv t.csv

# ---- successful runs replace the old file whole ---------------------------------------------
CASE="flank, success"; plant f.csv
status 0 "$(run "$BIN" flank "$S" --member gear --grid 5x4 --out "$O/f.csv")"
[ "$(head -1 "$O/f.csv")" = "s1,s2,x_mm,y_mm,z_mm,nx,ny,nz" ] && ok || bad "$CASE: header $(head -c 80 "$O/f.csv")"
[ "$(wc -l < "$O/f.csv")" = 21 ] && ok || bad "$CASE: $(wc -l < "$O/f.csv") lines, want 21"
grep -q "old output" "$O/f.csv" && bad "$CASE: old bytes left in the file" || ok
[ -s "$T/stdout" ] && bad "$CASE: CSV also written to stdout" || ok
only f.csv t.csv
CASE="flank json, success"
status 0 "$(run "$BIN" flank "$S" --member pinion --grid 4x4 --format json --out "$O/f.json")"
grep -q '"bevelrig_version"' "$O/f.json" && ok || bad "$CASE: no JSON in the file"
only f.csv f.json t.csv
CASE="tca, success"; plant t.csv
status 0 "$(run "$BIN" tca "$S" --out "$O/t.csv")"
[ "$(head -1 "$O/t.csv")" = "phi1_deg,te_arcsec,pair,s1,s2,pinion_s1,pinion_s2,a_mm,b_mm,edge" ] && ok \
  || bad "$CASE: header $(head -c 80 "$O/t.csv")"
[ "$(wc -l < "$O/t.csv")" -gt 10 ] && ok || bad "$CASE: only $(wc -l < "$O/t.csv") lines"
grep -q "old output" "$O/t.csv" && bad "$CASE: old bytes left in the file" || ok
only f.csv f.json t.csv
CASE="tca, a second success gives the same bytes"
cp "$O/t.csv" "$T/t1.csv"
status 0 "$(run "$BIN" tca "$S" --out "$O/t.csv")"
cmp -s "$O/t.csv" "$T/t1.csv" && ok || bad "$CASE: output differs between two runs"
only f.csv f.json t.csv

# ---- an output folder that does not exist ---------------------------------------------------
for cmd in flank tca; do
  CASE="$cmd, --out into a missing folder"
  args=(--member gear --grid 5x4); [ $cmd = tca ] && args=()
  status 2 "$(run "$BIN" $cmd "$S" "${args[@]}" --out "$O/nowhere/x.csv")"
  grep -qF "$O/nowhere/x.csv" "$T/stderr" && ok || bad "$CASE: message does not name the path: $(cat "$T/stderr")"
  [ -e "$O/nowhere" ] && bad "$CASE: the folder was created" || ok
  only f.csv f.json t.csv
done

# ---- --out naming a folder: an error, nothing left beside it --------------------------------
mkdir "$O/dir"
for cmd in flank tca; do
  CASE="$cmd, --out naming a folder"
  args=(--member gear --grid 5x4); [ $cmd = tca ] && args=()
  got=$(run "$BIN" $cmd "$S" "${args[@]}" --out "$O/dir")
  [ "$got" != 0 ] && ok || bad "$CASE: exit 0"
  grep -qF "$O/dir" "$T/stderr" && ok || bad "$CASE: message does not name the path: $(cat "$T/stderr")"
  [ -z "$(ls -A "$O/dir")" ] && ok || bad "$CASE: files written into the folder"
  only dir f.csv f.json t.csv
done

# ---- --out checked before any work: nothing on stdout, exit 2 --------------------------------
CASE="tca --revolution, --out '' (empty)"
status 2 "$(run "$BIN" tca "$S" --revolution --out "")"
grep -q "expected a file path" "$T/stderr" && ok || bad "$CASE: message: $(cat "$T/stderr")"
[ -s "$T/stdout" ] && bad "$CASE: the analysis ran before the check" || ok
CASE="tca --revolution, --out into a missing folder"
status 2 "$(run "$BIN" tca "$S" --revolution --out "$O/nowhere/x.csv")"
[ -s "$T/stdout" ] && bad "$CASE: the analysis ran before the check" || ok
CASE="ltca --cells naming a folder"
status 2 "$(run "$BIN" ltca "$S" --torque 20 --cells "$O/dir")"
grep -qF -- "--cells $O/dir: cannot write: Is a directory" "$T/stderr" && ok || bad "$CASE: message: $(cat "$T/stderr")"
only dir f.csv f.json t.csv

# ---- as an unprivileged user: /dev/null is writable, a read-only folder is refused early ------
if [ "$(id -u)" = 0 ] && command -v runuser >/dev/null && ldd "$BIN" >/dev/null 2>&1 &&
   runuser -u nobody -- "$BIN" --version >/dev/null 2>&1 && runuser -u nobody -- test -r "$S"; then
  CASE="nobody, --out /dev/null"
  status 0 "$(run runuser -u nobody -- "$BIN" tca "$S" --out /dev/null)"
  CASE="nobody, --out into a read-only folder"
  mkdir "$T/ro"; chmod 555 "$T/ro"; chmod o+x "$T"
  status 2 "$(run runuser -u nobody -- "$BIN" tca "$S" --revolution --out "$T/ro/x.csv")"
  grep -qF -- "--out $T/ro/x.csv: cannot write: Permission denied" "$T/stderr" && ok || bad "$CASE: message: $(head -c 200 "$T/stderr")"
  [ -s "$T/stdout" ] && bad "$CASE: the analysis ran before the check" || ok
else
  echo "skip: unprivileged-user cases (not root, no runuser, or a wrapped binary)"
fi

# ---- a symlink: its target is replaced, the link stays -------------------------------------
CASE="--out through a symlink"
mkdir "$T/real"; printf 'old' > "$T/real/target.csv"; ln -s "$T/real/target.csv" "$O/link.csv"
status 0 "$(run "$BIN" tca "$S" --out "$O/link.csv")"
[ -L "$O/link.csv" ] && ok || bad "$CASE: the link was replaced by a file"
[ "$(head -c 9 "$T/real/target.csv")" = "phi1_deg," ] && ok || bad "$CASE: the target was not written"
[ -z "$(ls -A "$T/real" | grep -v '^target.csv$')" ] && ok || bad "$CASE: a temporary was left beside the target"
CASE="--out through a relative, dangling symlink"
ln -s sub/new.csv "$O/dangling.csv"; mkdir "$O/sub"
status 0 "$(run "$BIN" tca "$S" --out "$O/dangling.csv")"
[ -L "$O/dangling.csv" ] && [ -f "$O/sub/new.csv" ] && ok || bad "$CASE: link or target wrong: $(ls -l "$O" "$O/sub")"
rm -rf "$O/link.csv" "$O/dangling.csv" "$O/sub"

# ---- permissions: an existing file keeps its mode, a new one follows the umask ---------------
CASE="an existing 0600 file keeps its mode"
chmod 600 "$O/t.csv"
status 0 "$(run "$BIN" tca "$S" --out "$O/t.csv")"
[ "$(stat -c %a "$O/t.csv")" = 600 ] && ok || bad "$CASE: mode $(stat -c %a "$O/t.csv")"
CASE="a new file under umask 027"
status 0 "$( (umask 027; run "$BIN" tca "$S" --out "$O/new.csv") )"
[ "$(stat -c %a "$O/new.csv")" = 640 ] && ok || bad "$CASE: mode $(stat -c %a "$O/new.csv")"
rm -f "$O/new.csv"
only dir f.csv f.json t.csv

# ---- a run killed by SIGTERM while writing leaves the old file and no temporary -------------
CASE="SIGTERM during a long write"; plant big.csv
"$BIN" flank "$S" --member gear --grid 2001x2001 --out "$O/big.csv" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 3000); do ls "$O" | grep -q '^big.csv.tmp' && break; sleep 0.1; done # 300 s: valgrind is slow
ls "$O" | grep -q '^big.csv.tmp' && ok || bad "$CASE: no temporary appeared within 300 s"
kill -TERM $pid; wait $pid; got=$?
[ "$got" = 143 ] && ok || bad "$CASE: exit $got, want 143 (killed by SIGTERM)"
untouched big.csv; only big.csv dir f.csv f.json t.csv
rm -f "$O/big.csv"

# a FIFO (or a device) named by --out is written in place, never replaced by a regular file
FIFO_DIR=$(mktemp -d); mkfifo "$FIFO_DIR/fifo"
( cat "$FIFO_DIR/fifo" > "$FIFO_DIR/got" ) &
"$BIN" flank "$SRC/scenes/hypoid-8x39.ini" --member gear --grid 4x4 --out "$FIFO_DIR/fifo" >/dev/null 2>&1
wait
if [ -p "$FIFO_DIR/fifo" ] && [ "$(wc -l < "$FIFO_DIR/got")" = 17 ]; then pass=$((pass+1)); else echo "FAIL: --out FIFO replaced or not written"; fail=$((fail+1)); fi
rm -rf "$FIFO_DIR"
finish
