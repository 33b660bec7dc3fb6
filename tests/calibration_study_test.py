"""tools/calibration_study.py's analysis with known answers (the weighted slope is
paper_analysis's, tested in paper_analysis_test.py): the ranking by distance from the paper's angles, the 2-SE tie, and the rule's three ways
to decide (no tie; a tie decided by the Fig. 5 slope; a tie left undecided without it)."""
import math
import os
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
import calibration_study as cs  # noqa: E402

fails = []


def near(what, got, want, tol):
    if not abs(got - want) <= tol:
        fails.append(f"{what}: {got} (want {want} +- {tol})")


A, B, C = ("paper_reduced", "spring", 0.824), ("paper_literal", "spring", 0.385), ("paper_reduced", "spring_dashpot", 0.385)
stats = {A: {"0.5": (23.0, 1.0, 12), "2.5": (29.0, 1.0, 12)},   # D = 2 + 6 = 8, SE sqrt 2
         B: {"0.5": (25.5, 0.3, 12), "2.5": (34.5, 0.4, 12)},   # D = 1, SE 0.5
         C: {"0.5": (26.0, 0.6, 12), "2.5": (34.0, 0.8, 12)}}   # D = 2, SE 1
rows = cs.rank(stats)
if [r["combo"] for r in rows] != [B, C, A]:
    fails.append(f"ranking {[r['combo'] for r in rows]}")
near("D of B", rows[0]["distance_deg"], 1.0, 1e-12)
near("SE of D of C", rows[1]["distance_se_deg"], 1.0, 1e-12)
# C - B = 1 < 2 sqrt(0.25 + 1) = 2.24: a tie; A - B = 7 > 2 sqrt(0.25 + 2): not.
if [r["ties_best"] for r in rows] != [True, True, False]:
    fails.append(f"ties {[r['ties_best'] for r in rows]}")

d = cs.decide(rows, {})
if not d["how"].startswith("undecided") or d["winner"] != B:  # cs.DEFAULT is not in the tie: the smallest D
    fails.append(f"undecided tie: {d}")
d = cs.decide(rows, {B: 0.05, C: 0.27})
if d["winner"] != C:
    fails.append(f"tie decided by the slope closest to {cs.PAPER_SLOPE}: {d}")
stats[C] = {"0.5": (28.0, 0.1, 12), "2.5": (32.0, 0.1, 12)}  # D = 6: no tie any more
d = cs.decide(cs.rank(stats), {B: 0.05, C: 0.27})
if d["winner"] != B or d["how"] != "smallest distance, no tie":
    fails.append(f"no tie: {d}")
near("paper slope", cs.PAPER_SLOPE, 10.0 / 35.0, 1e-12)

# The heap phase's rule: the smaller SD summed over the sizes is steadier; a fall counts only
# beyond 2 SE of the difference of the smallest and largest heap's SDs.
m = lambda sd, se: {"sd_deg": sd, "sd_se_deg": se}
sizes = [{"measures": {"a": m(3.0, 0.3), "b": m(3.4, 0.3)}}, {"measures": {"a": m(2.5, 0.3), "b": m(2.0, 0.3)}},
         {"measures": {"a": m(2.0, 0.3), "b": m(2.9, 0.3)}}]
h = cs.heap_rule(sizes)
if h["steadier"] != "a" or abs(h["sd_sum_deg"]["b"] - 8.3) > 1e-12:
    fails.append(f"heap: steadier {h}")
if h["falls"] != {"a": True, "b": False}:  # a: 1.0 > 2 x 0.42; b: 0.5 < 0.85
    fails.append(f"heap: falls {h['falls']}")

if fails:
    print("\n".join("FAIL: " + f for f in fails))
    sys.exit(1)
print("calibration_study ok")
