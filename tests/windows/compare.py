"""Compares the Windows harness output with the Linux reference.

    python3 compare.py TOLERANCE LINUX_OUT WINDOWS_OUT [LINUX_OUT WINDOWS_OUT ...]

The DLL's sin/cos/exp/pow come from msvcrt, not glibc, so the last bits differ and
bitwise equality is not expected. Differences are relative to the size of the quantity:
for each vector quantity of an FMU (`pose[1..6]`, `pA[1..6]`, `u[1..6]`, ...) the largest
|windows - linux| over its elements and the whole run, divided by the largest |linux|
over the same. A pointwise relative error would be meaningless for elements that are
zero in exact arithmetic (yaw on the heave test: ~1e-17 of rounding noise on both sides).
A pair passes when every quantity is within TOLERANCE. Standard library only.
"""

import sys
from collections import defaultdict


def read(path):
    with open(path) as f:
        header = f.readline().split()
        rows = [[float(x) for x in line.split()] for line in f]
    return header, rows


def compare(tolerance, linux_path, windows_path):
    header, ref = read(linux_path)
    header_w, win = read(windows_path)
    if header != header_w or len(ref) != len(win) or not ref:
        print(f"FAIL {windows_path}: not the same columns or rows as {linux_path}")
        return False, 0.0
    # Columns are "<fmu index>:<name>"; the quantity is the name without its [index].
    groups = defaultdict(list)
    for j, column in enumerate(header[1:], start=1):
        groups[column.split("[")[0]].append(j)
    worst, worst_quantity, bitwise = 0.0, "", True
    for quantity, columns in groups.items():
        scale = max(abs(row[j]) for row in ref for j in columns)
        diff = max(abs(a[j] - b[j]) for a, b in zip(ref, win) for j in columns)
        bitwise = bitwise and diff == 0
        relative = diff / scale if scale > 0 else (0.0 if diff == 0 else float("inf"))
        if relative > worst:
            worst, worst_quantity = relative, quantity
    passed = worst <= tolerance
    print(f"{'ok  ' if passed else 'FAIL'} {windows_path}: "
          + ("bitwise equal" if bitwise else f"largest difference {worst:.1e} of the quantity's size ({worst_quantity})"))
    return passed, worst


def main():
    tolerance = float(sys.argv[1])
    pairs = sys.argv[2:]
    results = [compare(tolerance, pairs[i], pairs[i + 1]) for i in range(0, len(pairs), 2)]
    print(f"largest difference over all runs: {max(w for _, w in results):.1e} (tolerance {tolerance:g})")
    sys.exit(0 if results and all(p for p, _ in results) else 1)


if __name__ == "__main__":
    main()
