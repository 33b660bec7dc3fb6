#!/usr/bin/env bash
# The command line as a user meets it: check (a hold's plates too), a bad file (exit 2), Ctrl-C during a run (exit 130,
# a checkpoint), a corrupt checkpoint refused (exit 2) and resume to completion (with the run
# page), a bad --serve port (exit 2), the limits up front (exit 2).
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$bin" check "$src/scenarios/tutorial/small_box.toml" > "$work/check.txt" || fail "check exited $?"
grep -q "critical_time_step_s" "$work/check.txt" || fail "check printed no critical time step"
grep -Eq "^  forecast_wall_s +[0-9.e+-]+$" "$work/check.txt" || fail "check printed no forecast"
grep -Eq "^  forecast_wall_longest_s +[0-9.e+-]+$" "$work/check.txt" || fail "check printed no longest forecast"
# A run's last line puts the forecast beside the wall time.
"$bin" run "$src/scenarios/tutorial/small_box.toml" --out "$work/plain" --threads 1 > "$work/plain.txt" 2> /dev/null || fail "small box run exited $?"
grep -Eq "s wall \(forecast [0-9.e+-]+ s, longest [0-9.e+-]+ s\)," "$work/plain.txt" || fail "the run's line has no forecast: $(cat "$work/plain.txt")"
# Limits up front: a forecast over --max-time, frames over output.max_disk_mb: exit 2 with the
# estimate and the limit, before anything is written.
"$bin" run "$src/scenarios/tutorial/small_box.toml" --max-time 0.001 --out "$work/refused" --quiet 2> "$work/maxtime.txt"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--max-time 0.001 s: the forecast run time is" "$work/maxtime.txt" && [ ! -e "$work/refused" ] \
  || fail "--max-time: rc $rc, $(cat "$work/maxtime.txt")"
"$bin" check "$src/scenarios/tutorial/small_box.toml" --set output.max_disk_mb=0.01 2> "$work/disk.txt"; rc=$?
[ $rc -eq 2 ] && grep -Eq "small_box.toml: output.max_disk_mb = 0.01: the [0-9]+ frames of 200 particles would write about" "$work/disk.txt" \
  || fail "max_disk_mb: rc $rc, $(cat "$work/disk.txt")"
# A hold's plates: name, the rule's alpha, length, end points.
"$bin" check "$src/scenarios/hold/model_hold.toml" > "$work/hold_check.txt" || fail "hold check exited $?"
for plate in inner_bottom hopper_port side_stbd topside_port deck_stbd coaming_port; do
  grep -q "^  $plate " "$work/hold_check.txt" || fail "hold check printed no plate $plate"
done
grep -Eq "^  topside_stbd +150.00 +0.1097 " "$work/hold_check.txt" || fail "hold check: topside_stbd line: $(grep topside_stbd "$work/hold_check.txt")"
"$bin" check "$src/scenarios/hold/pour_through_hatch.toml" > "$work/check_pour.txt" || fail "check of a pour exited $?"
grep -q "pour_duration_s" "$work/check_pour.txt" || fail "check of a pour printed no pour duration"

printf '[contact]\nfriction_particle = "95 deg"\n' > "$work/bad.toml"
"$bin" check "$work/bad.toml" 2> "$work/bad.txt"; rc=$?
[ $rc -eq 2 ] || fail "bad file exited $rc, expected 2"
grep -q "bad.toml:2: contact.friction_particle" "$work/bad.txt" || fail "bad-file message: $(cat "$work/bad.txt")"
# A motion CSV with a time that goes back: exit 2, naming the scenario's key and the CSV's line.
printf 'time_s,roll_deg,heave_m,sway_m\n0,0,0,0\n2,5,0,0\n1,5,0,0\n' > "$work/motion.csv"
printf '[motion]\nfile = "motion.csv"\n' > "$work/motion.toml"
"$bin" check "$work/motion.toml" 2> "$work/motion.txt"; rc=$?
[ $rc -eq 2 ] && grep -q "motion.toml:2: motion.file: .*motion.csv:4: time_s = 1 is not after" "$work/motion.txt" \
  || fail "bad motion CSV: rc $rc, $(cat "$work/motion.txt")"

# export-lammps: the paper's rotation cap is refused (exit 2) unless mapped on request.
"$bin" export-lammps "$src/scenarios/paper/static_box.toml" --out "$work/lammps" 2> "$work/lammps.txt"; rc=$?
[ $rc -eq 2 ] || fail "export-lammps of the paper's cap exited $rc, expected 2"
grep -q -- "--rolling-as" "$work/lammps.txt" || fail "export-lammps message: $(cat "$work/lammps.txt")"
"$bin" export-lammps "$src/scenarios/paper/static_box.toml" --out "$work/lammps" --rolling-as none > "$work/lammps.txt" \
  || fail "export-lammps --rolling-as none exited $?"
[ -f "$work/lammps/in.orehold" ] && [ -f "$work/lammps/data.orehold" ] || fail "export-lammps wrote no deck"
grep -q "particles.fill = layers -> not exported" "$work/lammps.txt" || fail "export-lammps did not name the layered fill"
# --particles: a subnormal spin (as settled runs write) reads; a word where a number belongs is exit 2.
printf 'id,x_m,y_m,vx_m_s,vy_m_s,angle_rad,omega_rad_s,radius_m,mass_kg_m,contacts\n0,0.05,0.01,0,0,0,5.9e-323,0.005,0,0\n' > "$work/p.csv"
"$bin" export-lammps "$src/scenarios/tutorial/small_box.toml" --out "$work/lammps_p" --rolling-as none --particles "$work/p.csv" \
  > /dev/null || fail "export-lammps --particles with a subnormal exited $?"
grep -q "^1 atoms" "$work/lammps_p/data.orehold" || fail "export-lammps --particles: not one atom"
sed -i 's/5.9e-323/fast/' "$work/p.csv"
"$bin" export-lammps "$src/scenarios/tutorial/small_box.toml" --out "$work/lammps_p" --rolling-as none --particles "$work/p.csv" \
  2> "$work/p.txt"; rc=$?
[ $rc -eq 2 ] && grep -q "p.csv:2: 'fast' is not a number" "$work/p.txt" || fail "bad particles.csv: rc $rc, $(cat "$work/p.txt")"

"$bin" run "$src/scenarios/paper/static_box.toml" --set particles.count=1200 --set "expect=[]" --out "$work/run" --quiet &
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
# A folder the run made but was killed before it copied the scenario there (kill_test.sh's
# shortest kills): no checkpoint, said so.
mkdir "$work/bare"
"$bin" resume "$work/bare" --quiet 2> "$work/bare.txt"; rc=$?
[ $rc -eq 2 ] && grep -qF "$work/bare: no checkpoint to resume from (no scenario.toml" "$work/bare.txt" || fail "bare folder: resume exited $rc: $(cat "$work/bare.txt")"
# The folder moved, and named by a relative path where the run had an absolute one: it resumes.
mv "$work/run" "$work/moved" && mkdir "$work/run" && mv "$work/moved" "$work/run/moved"
(cd "$work/run" && "$bin" resume moved --quiet) || fail "resume of the moved folder by a relative path exited $?"
mv "$work/run/moved" "$work/moved" && rmdir "$work/run" && mv "$work/moved" "$work/run"
[ -f "$work/run/summary.json" ] || fail "no summary after resume"
for f in index.html run.js frames/index.js; do [ -f "$work/run/$f" ] || fail "no $f after resume"; done
# Traceable: --version names the commit, the compiler and Box2D; summary.json the same build and
# the command line of the process that wrote it.
"$bin" --version > "$work/version.txt" || fail "--version exited $?"
grep -Eq '^orehold [0-9]+\.[0-9]+\.[0-9]+ \((unknown|[0-9a-z.-]+)(, with uncommitted changes)?\)$' "$work/version.txt" \
  || fail "--version line 1: $(head -1 "$work/version.txt")"
grep -q "^compiler: GNU\|^compiler: Clang" "$work/version.txt" || fail "--version: no compiler: $(cat "$work/version.txt")"
grep -q "^Box2D: 2.4.1$" "$work/version.txt" || fail "--version: no Box2D version: $(cat "$work/version.txt")"
python3 - "$work/run/summary.json" "$work/version.txt" <<'PY' || fail "summary.json build block"
import json, sys
b = json.load(open(sys.argv[1]))["build"]
first = open(sys.argv[2]).readline()
assert f"({b['git_describe']}" in first, (b, first)
assert b["dirty"] == b["git_describe"].endswith("-dirty"), b
assert b["box2d"] == "2.4.1" and b["cores"] >= 1 and "-ffp-contract=off" in b["flags"], b
assert b["command_line"][1:] == ["resume", "moved", "--quiet"], b["command_line"]
r = json.load(open(sys.argv[1]))["run_time"]  # the fresh run's forecast, kept through the resume
assert r["forecast_s"] > 0 and r["actual_s"] > 0 and abs(r["ratio"] - r["actual_s"] / r["forecast_s"]) < 1e-12, r
assert r["forecast_longest_s"] > r["forecast_s"], r  # small_box: settle_max 1 s against the 0.25 s expected
PY

"$bin" run "$src/scenarios/tutorial/small_box.toml" --serve 70000 --out "$work/serve" --quiet 2> "$work/serve.txt"; rc=$?
[ $rc -eq 2 ] || fail "--serve 70000 exited $rc, expected 2"
grep -q "serve 70000: cannot listen on 127.0.0.1:70000 (allowed: 0 to 65535)" "$work/serve.txt" || fail "--serve message: $(cat "$work/serve.txt")"
echo "cli ok"
