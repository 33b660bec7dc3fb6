#!/usr/bin/env bash
# `orehold sweep` as a user meets it: a 2 x 2 sweep of a tiny scenario, a rerun that skips the
# finished runs, an interrupted sweep continued, --emit and --collect, a bad --vary refused, and a
# failing [[expect]] (exit 5 from run, a row in the sweep table).
set -u
bin="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
rows() { tail -n +2 "$1" | wc -l; }

cat > "$work/tiny.toml" <<'TOML'
title = "Tiny box"
[particles]
count = 40
[container]
width = "60 mm"
height = "100 mm"
[procedure]
settle_max = "0.1 s"
run_after = "0.01 s"
[sensors]
bins = 4
window = "0.01 s"
[output]
vtk = false
pictures = false
[[expect]]
key = "particles"
value = 40.0
tolerance = 0.0
TOML
vary=(--vary 'contact.rolling_limit=0.5,2.5')

"$bin" sweep "$work/tiny.toml" "${vary[@]}" --seeds 2 --jobs 2 --out "$work/sw" 2> "$work/sw1.txt"; rc=$?
[ $rc -eq 0 ] || fail "sweep exited $rc: $(cat "$work/sw1.txt")"
grep -Eq "4 to run, 2 at once; forecast [0-9]+:[0-9]{2} \(longest [0-9]+:[0-9]{2}\)$" "$work/sw1.txt" || fail "no sweep forecast: $(cat "$work/sw1.txt")"
[ "$(rows "$work/sw/sweep.csv")" -eq 4 ] || fail "sweep.csv: $(cat "$work/sw/sweep.csv")"
[ "$(grep -c ',ok,0,' "$work/sw/sweep.csv")" -eq 4 ] || fail "not 4 ok rows: $(cat "$work/sw/sweep.csv")"
head -1 "$work/sw/sweep.csv" | grep -q '^contact.rolling_limit,seed,status,exit_code,wall_s,loop_s,forecast_s,unsettled,message,.*surface_fit.angle_deg.*,expect:particles$' \
  || fail "sweep.csv header: $(head -1 "$work/sw/sweep.csv")"
grep -q '^2.5,2,ok,' "$work/sw/sweep.csv" || fail "no row for 2.5, seed 2"
# Each run's time loop and its own forecast of it, both numbers of seconds.
[ "$(grep -Ec ',ok,0,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,' "$work/sw/sweep.csv")" -eq 4 ] || fail "no loop_s and forecast_s: $(cat "$work/sw/sweep.csv")"
# settle_max 0.1 s ends each run's one settle before the criterion: named in the column.
[ "$(grep -Ec ',ok,0,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,settle,' "$work/sw/sweep.csv")" -eq 4 ] || fail "no unsettled settle: $(cat "$work/sw/sweep.csv")"
grep -q '"runs"' "$work/sw/sweep.json" || fail "no sweep.json"

# A rerun skips what is finished: only the run whose summary was taken away runs again.
ls "$work"/sw/*/summary.json | sort > "$work/summaries.txt"
first=$(head -1 "$work/summaries.txt")
inodes_before=$(tail -n +2 "$work/summaries.txt" | xargs stat -c %i)
rm "$first"
"$bin" sweep "$work/tiny.toml" "${vary[@]}" --seeds 2 --jobs 2 --out "$work/sw" 2> "$work/sw2.txt" || fail "rerun exited $?"
grep -q "4 runs in .*, 3 finished already, 1 to run" "$work/sw2.txt" || fail "rerun: $(cat "$work/sw2.txt")"
[ -f "$first" ] || fail "the missing run was not run again"
[ "$(tail -n +2 "$work/summaries.txt" | xargs stat -c %i)" = "$inodes_before" ] || fail "finished runs were run again"

# Interrupted (SIGINT) in the middle of a run, then continued: the run resumes from its checkpoint.
long=(--vary 'procedure.settle_max="6 s"' --vary 'procedure.settle_energy="0 J/m"')
"$bin" sweep "$work/tiny.toml" "${long[@]}" --jobs 1 --out "$work/int" --quiet &
pid=$!
# Interrupt once the run has started (its folder has the scenario as run), whatever the load.
for _ in $(seq 100); do ls "$work"/int/*/scenario.toml > /dev/null 2>&1 && break; sleep 0.1; done
sleep 0.5
kill -INT $pid
wait $pid; rc=$?
[ $rc -eq 130 ] || fail "interrupted sweep exited $rc, expected 130"
grep -q ',interrupted,130,' "$work/int/sweep.csv" || fail "interrupted run not in the table: $(cat "$work/int/sweep.csv")"
ls "$work"/int/*/checkpoint.bin > /dev/null || fail "no checkpoint in the interrupted run"
# `orehold resume` reads the folder's scenario.toml, a fresh run would write it anew (atomically:
# another inode). The checkpoint holds the scenario's hash, so the file itself may not be marked.
inode_before=$(stat -c %i "$work"/int/*/scenario.toml)
"$bin" sweep "$work/tiny.toml" "${long[@]}" --jobs 1 --out "$work/int" 2> "$work/int.txt" || fail "continued sweep exited $?"
grep -q "0 finished already, 1 to run" "$work/int.txt" || fail "continued sweep: $(cat "$work/int.txt")"
grep -q '^6 s,0 J/m,1,ok,0,' "$work/int/sweep.csv" || fail "continued run: $(cat "$work/int/sweep.csv")"
[ "$(stat -c %i "$work"/int/*/scenario.toml)" = "$inode_before" ] || fail "the interrupted run was not resumed from its checkpoint"

# The runs are the sweep's own build even when the binary is replaced mid-sweep (a rebuild).
cp "$bin" "$work/orehold_copy"
"$work/orehold_copy" sweep "$work/tiny.toml" --vary 'procedure.settle_max="0.6 s"' --vary 'procedure.settle_energy="0 J/m"' \
  --seeds 2 --jobs 1 --out "$work/rb" --quiet &
pid=$!
sleep 0.3
rm "$work/orehold_copy"; printf '#!/bin/sh\nexit 42\n' > "$work/orehold_copy"; chmod +x "$work/orehold_copy"
wait $pid; rc=$?
[ $rc -eq 0 ] || fail "sweep whose binary was replaced exited $rc: $(cat "$work/rb/sweep.csv")"

# --emit writes the commands; run them as a batch system would, then --collect.
"$bin" sweep "${vary[@]}" "$work/tiny.toml" --seeds 2 --out "$work/em" --emit "$work/jobs.txt" > /dev/null || fail "--emit exited $?"
[ "$(wc -l < "$work/jobs.txt")" -eq 4 ] || fail "jobs.txt: $(cat "$work/jobs.txt")"
bash "$work/jobs.txt" || fail "the emitted commands failed"
"$bin" sweep "$work/tiny.toml" "${vary[@]}" --seeds 2 --out "$work/em" --collect --quiet || fail "--collect exited $?"
[ "$(grep -c ',ok,0,' "$work/em/sweep.csv")" -eq 4 ] || fail "collected table: $(cat "$work/em/sweep.csv")"

# A bad --vary value is refused before anything runs, naming the key.
"$bin" sweep "$work/tiny.toml" --vary 'contact.friction_particle="20 deg","95 deg"' --out "$work/bad" 2> "$work/bad.txt"; rc=$?
[ $rc -eq 2 ] || fail "bad --vary exited $rc, expected 2"
grep -q 'contact.friction_particle: value "95 deg" refused' "$work/bad.txt" || fail "bad --vary message: $(cat "$work/bad.txt")"
[ -z "$(ls -A "$work/bad" 2> /dev/null)" ] || fail "a refused sweep left files"

# A run that fails (a blow-up, exit 3) is recorded with its message; the other still runs. Its
# calibration blows up too: it is left out of the forecast, not the end of the sweep.
"$bin" sweep "$work/tiny.toml" --vary 'time_step.max_overlap=0.001,0.5' --out "$work/bu" > /dev/null 2> "$work/bu.txt"; rc=$?
[ $rc -eq 3 ] || fail "sweep with a blow-up exited $rc, expected 3: $(cat "$work/bu.txt")"
grep -q "; 1 not forecast: their check fails$" "$work/bu.txt" || fail "the blow-up's forecast: $(cat "$work/bu.txt")"
grep -q '^0.001,1,failed,3,[0-9.e-]*,,,,"run failed: blow-up at step' "$work/bu/sweep.csv" || fail "blow-up row: $(cat "$work/bu/sweep.csv")"
grep -q '^0.5,1,ok,0,' "$work/bu/sweep.csv" || fail "the run beside the blow-up: $(cat "$work/bu/sweep.csv")"

# A failing expectation: exit 5 from run, with the value printed; the sweep records it.
printf 'base = "tiny.toml"\n[[expect]]\nkey = "particles"\nmin = 41.0\n' > "$work/fail.toml"
"$bin" run "$work/fail.toml" --out "$work/f" --quiet > "$work/f.txt"; rc=$?
[ $rc -eq 5 ] || fail "failing expectation exited $rc, expected 5"
grep -q "expect particles = 40 in \[41, inf\]: FAIL" "$work/f.txt" || fail "expectation line: $(cat "$work/f.txt")"
"$bin" sweep "$work/fail.toml" --out "$work/fs" --quiet; rc=$?
[ $rc -eq 5 ] || fail "sweep with a failing expectation exited $rc, expected 5"
grep -q ',expectation_failed,5,.*,fail$' "$work/fs/sweep.csv" || fail "sweep row: $(cat "$work/fs/sweep.csv")"
echo "sweep cli ok"
