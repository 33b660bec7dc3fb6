#!/usr/bin/env bash
# The command line as a user meets it: check, a bad file (exit 2), Ctrl-C during a run (exit 130,
# a checkpoint) and resume to completion (with the run page), a bad --serve port (exit 2).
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
"$bin" resume "$work/run" --quiet || fail "resume exited $?"
[ -f "$work/run/summary.json" ] || fail "no summary after resume"
for f in index.html run.js frames/index.js; do [ -f "$work/run/$f" ] || fail "no $f after resume"; done

"$bin" run "$src/scenarios/tutorial/small_box.toml" --serve 70000 --out "$work/serve" --quiet 2> "$work/serve.txt"; rc=$?
[ $rc -eq 2 ] || fail "--serve 70000 exited $rc, expected 2"
grep -q "serve 70000: cannot listen on 127.0.0.1:70000 (allowed: 0 to 65535)" "$work/serve.txt" || fail "--serve message: $(cat "$work/serve.txt")"
echo "cli ok"
