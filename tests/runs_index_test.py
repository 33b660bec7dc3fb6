"""tools/runs_index.py on two made-up run folders: a box with Janssen's numbers and its page, and
a hold without a bottom wall or a page. Checks the links, the numbers and the empty cells."""
import json
import os
import shutil
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
import runs_index  # noqa: E402

work = sys.argv[2]
shutil.rmtree(work, ignore_errors=True)


def fake(rel, walls, janssen=None, page=True):
    d = os.path.join(work, rel)
    os.makedirs(d)
    results = {"particles": 10, "force_balance": 0.99995, "surface_height_m": 0.25,
               "surface_fit": {"angle_deg": 31.25},
               "walls": [{"name": n, "mean_normal_pressure_pa": p} for n, p in walls]}
    if janssen:
        results["janssen"] = {"bottom_pa": janssen}
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"scenario": {"title": "T <" + rel + ">"}, "results": results, "timings": {"wall_seconds": 12.5}}, f)
    if page:
        open(os.path.join(d, "index.html"), "w").close()


fake("box", [("bottom", 3000.0), ("left", 700.0)], janssen=2000.0)
fake("sweep/hold_1", [("hopper_left", 1500.0)], page=False)
out = runs_index.write(work, "Runs & more")
text = open(out).read()
assert "<title>Runs &amp; more</title>" in text, text
assert '<a href="box/index.html">box</a>' in text, text
assert '<td>sweep/hold_1</td>' in text and 'href="sweep/hold_1' not in text, text  # no page, no link
assert "<td>T &lt;box&gt;</td>" in text, text
box = text[text.index('box/index.html'):].split("</tr>")[0]
assert "<td>3</td>" in box and "<td>1.5</td>" in box, box  # 3000 Pa in kPa; DEM / Janssen = 3000 / 2000
assert "<td>31.25</td>" in box and "<td>12.5</td>" in box and "<td>0.9999</td>" not in box, box
hold = text[text.index('sweep/hold_1'):].split("</tr>")[0]
assert hold.count("<td></td>") == 2, hold  # no bottom: no bottom pressure, no Janssen ratio
assert "<p>2 runs;" in text
print("ok: runs index")
