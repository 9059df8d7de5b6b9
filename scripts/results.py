#!/usr/bin/env python3
"""Renders the results tables of README.md and docs/RESULTS.md from the checked-in
reference results, tests/reference/results.json (which tests/closed_loop.rs compares
with the experiment). Each table sits between `<!-- begin results:NAME -->` and
`<!-- end results:NAME -->`; the rest of each file is left alone.

    python3 scripts/results.py          # rewrite the tables
    python3 scripts/results.py --check  # exit 1, naming the file, when a table is stale

Standard library only, so it runs before the virtual environment exists.
"""
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
REFERENCE = ROOT / "tests" / "reference" / "results.json"
LINEAR, ANGULAR = range(0, 3), range(3, 6)  # surge, sway, heave; roll, pitch, yaw


def number(x, decimals):
    """Fixed decimals, a true minus sign, no "-0.00"."""
    text = f"{x:.{decimals}f}"
    if float(text) == 0:
        text = text.lstrip("-")
    return text.replace("-", "−")


def maxima(ref, name):
    e = ref["experiment"]
    lag, gain = e["lag_deg"][name], e["gain_db"][name]
    return {
        "lag_linear": max(lag[i] for i in LINEAR),
        "lag_angular": max(lag[i] for i in ANGULAR),
        "fading_linear": max(-gain[i] for i in LINEAR),
        "fading_angular": max(-gain[i] for i in ANGULAR),
    }


def controllers(ref):
    """The order of the file's `order`, then any other controller of the experiment."""
    found = list(ref["experiment"]["lag_deg"])
    return [n for n in ref["order"] if n in found] + sorted(n for n in found if n not in ref["order"])


def maxima_table(ref):
    """Per controller, the worst lag and fading over the linear and the angular tests."""
    rows = [
        "| controller | lag linear [deg] | lag angular [deg] | fading linear [dB] | fading angular [dB] | healthy (six tests) |",
        "|---|---|---|---|---|---|",
    ]
    for name in controllers(ref):
        m, paper = maxima(ref, name), ref["paper"].get(name, {})
        cells = []
        for key in ["lag_linear", "lag_angular", "fading_linear", "fading_angular"]:
            # Lags of a degree or more to 0.1°, smaller ones (TFL's) to 0.01°; fading to 0.01 dB.
            decimals = 1 if key.startswith("lag") and abs(m[key]) >= 1 else 2
            cell = number(m[key], decimals)
            if key in paper:
                cell += f" (paper {paper[key]})"
            cells.append(cell)
        rows.append(f"| {name} | " + " | ".join(cells) + f" | {ref['healthy'].get(name, 'not judged yet')} |")
    return "\n".join(rows)


def per_test_table(ref):
    """Every test and controller: lag [deg] / gain [dB]."""
    e = ref["experiment"]
    names = controllers(ref)
    rows = ["| test | " + " | ".join(f"{n}: lag [deg] / gain [dB]" for n in names) + " |", "|---|" + "---|" * len(names)]
    for i, test in enumerate(e["tests"]):
        cells = [f"{number(e['lag_deg'][n][i], 2)} / {number(e['gain_db'][n][i], 2)}" for n in names]
        rows.append(f"| {test} | " + " | ".join(cells) + " |")
    return "\n".join(rows)


TABLES = {
    "README.md": {"experiment": maxima_table},
    "docs/RESULTS.md": {"experiment": maxima_table, "experiment-per-test": per_test_table},
}


def render(text, tables, ref, path):
    for name, make in tables.items():
        pattern = re.compile(rf"(<!-- begin results:{re.escape(name)} -->\n)(?:.*?\n)?(<!-- end results:{re.escape(name)} -->)", re.S)
        if not pattern.search(text):
            raise SystemExit(f"{path}: no <!-- begin results:{name} --> … <!-- end results:{name} --> block")
        table = make(ref)
        text = pattern.sub(lambda m: m.group(1) + table + "\n" + m.group(2), text)
    return text


def main(argv):
    check = "--check" in argv
    ref = json.loads(REFERENCE.read_text(encoding="utf-8"))
    stale = []
    for rel, tables in TABLES.items():
        path = ROOT / rel
        old = path.read_text(encoding="utf-8")
        new = render(old, tables, ref, rel)
        if new != old:
            stale.append(rel)
            if not check:
                path.write_text(new, encoding="utf-8")
    if check and stale:
        print(f"results: stale against {REFERENCE.relative_to(ROOT)}: {', '.join(stale)}; run python3 scripts/results.py", file=sys.stderr)
        return 1
    print(("results: current: " if check else "results: rendered: ") + ", ".join(TABLES))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
