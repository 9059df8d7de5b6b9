"""Compares ecos's CSV output of the Windows run with the Linux run (tests/windows/ecos.sh).

    python3 compare_csv.py LINUX.csv WINDOWS.csv [LINUX.csv WINDOWS.csv ...]

ecos writes its columns in no fixed order and every value with six decimals, so columns
are matched by name and the values agree to the print resolution only: a value passes
when |windows - linux| <= 1e-9 * (largest |linux| of its column) + 1e-6 (one unit of the
last printed digit). Standard library only.
"""

import csv
import sys

RESOLUTION = 1e-6
TOLERANCE = 1e-9


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [name.strip() for name in rows[0]]
    columns = zip(*[[float(v) for v in row] for row in rows[1:]])
    return dict(zip(names, columns))


def main():
    args = sys.argv[1:]
    ok = True
    for linux_path, windows_path in zip(args[0::2], args[1::2]):
        linux, windows = read(linux_path), read(windows_path)
        if set(linux) != set(windows) or len(next(iter(linux.values()))) != len(next(iter(windows.values()))):
            print(f"FAIL {windows_path}: not the same columns or rows as {linux_path}")
            ok = False
            continue
        worst, worst_name, bad = 0.0, "", []
        for name, reference in linux.items():
            scale = max(abs(x) for x in reference)
            diff = max(abs(a - b) for a, b in zip(reference, windows[name]))
            if diff > TOLERANCE * scale + RESOLUTION:
                bad.append(name)
            if diff > worst:
                worst, worst_name = diff, name
        ok = ok and not bad
        print(f"{'FAIL' if bad else 'ok  '} ecos {windows_path}: {len(linux)} columns, {len(reference)} rows,"
              f" largest difference {worst:.1e} ({worst_name or 'bitwise equal'})" + (f"; beyond tolerance: {bad[:5]}" if bad else ""))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
