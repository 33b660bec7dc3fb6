#!/usr/bin/env bash
# The command line as a user meets it: check, a bad file (exit 2), Ctrl-C during a run (exit 130,
# a checkpoint), a corrupt checkpoint refused (exit 2) and resume to completion.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$bin" check "$src/scenarios/tutorial/small_box.toml" > "$work/check.txt" || fail "check exited $?"
grep -q "critical_time_step_s" "$work/check.txt" || fail "check printed no critical time step"

printf '[contact]\nfriction_particle = "95 deg"\n' > "$work/bad.toml"
"$bin" check "$work/bad.toml" 2> "$work/bad.txt"; rc=$?
[ $rc -eq 2 ] || fail "bad file exited $rc, expected 2"
grep -q "bad.toml:2: contact.friction_particle" "$work/bad.txt" || fail "bad-file message: $(cat "$work/bad.txt")"

"$bin" run "$src/scenarios/paper/static_box.toml" --set particles.count=1200 --out "$work/run" --quiet &
pid=$!
sleep 2
kill -INT $pid
wait $pid; rc=$?
[ $rc -eq 130 ] || fail "interrupted run exited $rc, expected 130"
[ -f "$work/run/checkpoint.bin" ] || fail "no checkpoint after SIGINT"
cp "$work/run/checkpoint.bin" "$work/good.bin"
printf 'X' | dd of="$work/run/checkpoint.bin" bs=1 seek=100 conv=notrunc status=none
"$bin" resume "$work/run" --quiet 2> "$work/corrupt.txt"; rc=$?
[ $rc -eq 2 ] || fail "corrupt checkpoint: resume exited $rc, expected 2"
grep -q "checkpoint.bin: corrupt checkpoint (checksum mismatch); not loaded" "$work/corrupt.txt" || fail "corrupt-checkpoint message: $(cat "$work/corrupt.txt")"
cp "$work/good.bin" "$work/run/checkpoint.bin"
"$bin" resume "$work/run" --quiet || fail "resume exited $?"
[ -f "$work/run/summary.json" ] || fail "no summary after resume"
echo "cli ok"
