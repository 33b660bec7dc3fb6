#!/usr/bin/env python3
"""Writes DIR/index.html: one row per run folder below DIR (any folder with a summary.json),
linking its index.html, with its headline numbers from summary.json. A plain page, no scripts:
it works from file://. tools/reproduce-paper calls it for report/runs/.

usage: tools/runs_index.py DIR [TITLE]"""
import html
import json
import os
import sys

COLUMNS = [  # heading, unit, value from summary.json
    ("particles", "", lambda s: s["results"]["particles"]),
    ("force balance", "", lambda s: s["results"]["force_balance"]),
    ("surface height", "m", lambda s: s["results"]["surface_height_m"]),
    ("surface angle", "deg", lambda s: s["results"]["surface_fit"]["angle_deg"]),
    ("bottom mean pressure", "kPa", lambda s: wall(s, "bottom") / 1e3),
    ("DEM / Janssen, bottom", "", lambda s: wall(s, "bottom") / s["results"]["janssen"]["bottom_pa"]),
    ("wall time", "s", lambda s: s["timings"]["wall_seconds"]),
]


def wall(s, name):
    return next(w["mean_normal_pressure_pa"] for w in s["results"]["walls"] if w["name"] == name)


def cell(get, s):
    """The value to 4 significant digits, or empty where the run has none (no bottom, no box)."""
    try:
        v = get(s)
    except (KeyError, StopIteration, TypeError, ZeroDivisionError):
        return ""
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def runs(top):
    for dirpath, dirnames, filenames in os.walk(top):
        dirnames.sort()
        if "summary.json" in filenames and dirpath != top:
            with open(os.path.join(dirpath, "summary.json")) as f:
                yield os.path.relpath(dirpath, top), json.load(f)


def page(top, title):
    rows = []
    for rel, s in runs(top):
        link = rel.replace(os.sep, "/") + "/index.html"
        name = html.escape(rel)
        first = f'<a href="{html.escape(link)}">{name}</a>' if os.path.exists(os.path.join(top, rel, "index.html")) else name
        cells = "".join(f"<td>{html.escape(cell(get, s))}</td>" for _, _, get in COLUMNS)
        rows.append(f"<tr><td>{first}</td><td>{html.escape(s['scenario'].get('title', ''))}</td>{cells}</tr>")
    head = "".join(f"<th>{html.escape(h)}{' (' + u + ')' if u else ''}</th>" for h, u, _ in COLUMNS)
    return f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>body {{ font: 14px sans-serif; margin: 1em 2em; }} td, th {{ padding: 2px 0.8em; text-align: right; }}
td:nth-child(-n+2), th:nth-child(-n+2) {{ text-align: left; }} tr:nth-child(even) {{ background: #f3f3f3; }}</style>
</head><body><h1>{html.escape(title)}</h1>
<p>{len(rows)} runs; each name opens the run's page.</p>
<table><tr><th>run</th><th>scenario</th>{head}</tr>
{chr(10).join(rows)}
</table></body></html>
"""


def write(top, title):
    """Writes top/index.html (whole or not at all) and returns its path."""
    out = os.path.join(top, "index.html")
    with open(out + ".tmp", "w") as f:
        f.write(page(top, title))
    os.replace(out + ".tmp", out)
    return out


def main():
    if len(sys.argv) < 2 or not os.path.isdir(sys.argv[1]):
        sys.exit(__doc__)
    top = sys.argv[1]
    print(write(top, sys.argv[2] if len(sys.argv) > 2 else "orehold runs in " + os.path.abspath(top)))


if __name__ == "__main__":
    main()
