"""Where a scenario's steady millisecond goes: the instructions per simulated ms spent in
each function's own code (inlined code counted where it was inlined from, under its own
name), as the difference of two callgrind profiles of runs that differ only in length,
so start-up cancels (scripts/callgrind_plant.sh makes them, PROFILE=1 prints this).

Usage: python3 scripts/callgrind_split.py SHORT.profile LONG.profile MS_APART [TITLE]
"""

import re
import subprocess
import sys

# A line of `callgrind_annotate`: exclusive cost, then "file:function [binary]".
LINE = re.compile(r"\s*([\d,]+) \([^)]*\)\s+(\S+?):(\S.*?)(?: \[.*\])?$")


def short(function: str) -> str:
    function = re.sub(r"<impl [^>]*>::|<[^>]* as [^>]*>::", "", function)
    return function.replace("stewart::", "")


def exclusive(profile: str) -> dict:
    text = subprocess.run(["callgrind_annotate", "--threshold=100", profile],
                          capture_output=True, text=True, check=True).stdout
    cost: dict = {}
    for line in text.splitlines():
        m = LINE.match(line)
        if m and m.group(2) != "???":
            name = short(m.group(3))
            cost[name] = cost.get(name, 0) + int(m.group(1).replace(",", ""))
    return cost


def main() -> None:
    a, b, ms = exclusive(sys.argv[1]), exclusive(sys.argv[2]), float(sys.argv[3])
    title = sys.argv[4] if len(sys.argv) > 4 else "scenario"
    rows = sorted(((k, (v - a.get(k, 0)) / ms) for k, v in b.items()), key=lambda kv: -kv[1])
    total = sum(v for _, v in rows)
    print(f"\n{title}: {total / 1000:.1f} k instructions per simulated ms; own code of each function (≥ 0.3 k)\n")
    for name, v in rows:
        if v >= 300:
            print(f"- {v / 1000:5.2f} k  {name}")


if __name__ == "__main__":
    main()
