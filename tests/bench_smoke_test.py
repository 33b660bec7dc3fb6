#!/usr/bin/env python3
"""orehold_bench on small cases: exit codes, the repeat lines against their own numbers, the
summary rows against the repeats, and the wide case's tiling.

usage: bench_smoke_test.py OREHOLD_BENCH WORK_DIR
"""
import csv
import math
import os
import re
import subprocess
import sys

BENCH, WORK = sys.argv[1], sys.argv[2]
os.makedirs(WORK, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def bench(*args):
    return subprocess.run([BENCH, *args], capture_output=True, text=True)


def median(v):
    v = sorted(v)
    return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])


def rel(a, b):
    return abs(a / b - 1)


# Two thread counts side by side, above World::kParallelWork (2500 discs) so that both run.
r = bench("--particles", "2600", "--settle", "0.01", "--steps", "20", "--repeats", "3", "--threads", "1,2",
          "--markdown")
check(r.returncode == 0, f"orehold_bench exits 0 ({r.returncode}: {r.stderr.strip()[-300:]})")
check("all thread counts ended in the same state, bit for bit" in r.stdout, "threads 1 and 2 end in the same state")
reps = {}
for m in re.finditer(r"repeat (\d+), threads (\d+): (\d+) particles x (\d+) steps in (\S+) s wall, (\S+) s CPU: "
                     r"(\S+) particle-steps/s, (\S+) per CPU second", r.stdout):
    n, steps, wall, cpu, rate, rate_cpu = int(m[3]), int(m[4]), float(m[5]), float(m[6]), float(m[7]), float(m[8])
    reps.setdefault(int(m[2]), []).append((rate, rate_cpu))
    # The times are printed to 6 decimals, the rates to 5 digits: the rates they give agree to that.
    check(n == 2600 and steps == 20, f"repeat {m[1]}/{m[2]}: 2600 particles x 20 steps")
    check(rel(rate, n * steps / wall) < 1e-6 / wall + 1e-4, f"repeat {m[1]}/{m[2]}: rate {rate:.4e} = N steps / wall")
    check(rel(rate_cpu, n * steps / cpu) < 1e-6 / cpu + 1e-4, f"repeat {m[1]}/{m[2]}: {rate_cpu:.4e} = N steps / CPU")
check(sorted(reps) == [1, 2] and all(len(v) == 3 for v in reps.values()), "3 repeats of each thread count")
rows = [l for l in r.stdout.splitlines() if l.startswith("| ")]
check(len(rows) == 2, f"two table rows ({len(rows)})")
for row in rows:
    f = [c.strip() for c in row.strip("|").split("|")]
    check(len(f) == 14, f"row of 14 columns: {row}")
    if len(f) != 14:
        continue
    t = int(f[4])
    check(f[:4] == ["box", "disc", "paper", "2600"], f"row names the case: {f[:4]}")
    wall, cpu = [x[0] for x in reps.get(t, [])], [x[1] for x in reps.get(t, [])]
    for col, want in ((6, median(wall)), (7, min(wall)), (8, max(wall)), (9, median(cpu)), (10, min(cpu)), (11, max(cpu))):
        check(rel(float(f[col]), want) < 6e-3, f"threads {t}: column {col} {f[col]} = {want:.4g} from the repeats")
    if t == 1:
        peak, per = float(f[12]), float(f[13])
        check(0 < per < peak * 1048576 / 2600, f"threads {t}: {per} bytes per particle, below peak RSS / particles")
    else:  # made after the first thread count's world: the process's peak is not its own
        check(f[12:14] == ["-", "-"], f"threads {t}: memory not measured ({f[12:14]})")
    check(float(f[5]) >= 0, "contacts per particle")

# The wide case: 3 settled boxes side by side, in bands bottom up, each band left to right.
csv_path = os.path.join(WORK, "wide.csv")
r = bench("--case", "wide", "--copies", "3", "--particles", "300", "--settle", "0.2", "--steps", "5", "--repeats", "1",
          "--markdown", "--write-particles", csv_path)
check(r.returncode == 0, f"wide case exits 0 ({r.returncode}: {r.stderr.strip()[-300:]})")
check("| wide | disc | paper | 900 | 1 |" in r.stdout, "wide case row: 900 particles")
# Each tile is the settled box in its own cell, springs and all: one step later the wide bed
# touches where the box did, contact for contact (a settled bed: none made or broken in a step).
m = re.search(r"tiles: (\d+) x (\d+) touching contacts carried over", r.stdout)
after = re.search(r"wide bed: (\d+) touching contacts after its first step", r.stdout)
check(m is not None and after is not None, "wide case reports the contacts it carried over")
if m and after:
    check(int(m[1]) == 3 and int(m[2]) > 0 and int(after[1]) == 3 * int(m[2]),
          f"wide bed: {after[1]} touching contacts after a step = 3 x the box's {m[2]}")
with open(csv_path) as f:
    p = [(float(q["x_m"]), float(q["y_m"]), float(q["radius_m"])) for q in csv.DictReader(f)]
check(len(p) == 900, f"wide state holds 900 particles ({len(p)})")
band = 2 * max(q[2] for q in p)
keys = [(math.floor(y / band), x) for x, y, _ in p]
check(keys == sorted(keys), "wide state ordered in bands bottom up, left to right")
# Every box is the first one shifted by 0.4 m (one step taken since: within 10 um).
first = [q for q in p if q[0] < 0.4]
check(len(first) == 300, f"300 particles in the first box ({len(first)})")
for k in (1, 2):
    moved = [q for q in p if 0.4 * k <= q[0] < 0.4 * (k + 1)]
    unmatched = [q for q in first if not any(abs(m[0] - q[0] - 0.4 * k) < 1e-5 and abs(m[1] - q[1]) < 1e-5
                                             and m[2] == q[2] for m in moved)]
    check(len(moved) == 300 and not unmatched, f"box {k + 1} is the first shifted by {0.4 * k:.1f} m ({len(unmatched)} unmatched)")

r = bench("--shape", "square")
check(r.returncode == 2 and "--shape" in r.stderr, f"an unknown shape exits 2 naming --shape ({r.returncode}, {r.stderr.strip()})")
r = bench("--copies", "2")
check(r.returncode == 2 and "--copies" in r.stderr, f"--copies without --case wide exits 2 ({r.returncode}, {r.stderr.strip()})")
r = bench("--particles", "0")
check(r.returncode == 2 and "--particles" in r.stderr, f"--particles 0 exits 2 naming the range ({r.stderr.strip()})")
sys.exit(1 if failures else 0)
