"""Test-only `unzip -o ARCHIVE -d DIR` for ecos.exe under wine (see tests/windows/ecos.sh).

ecos on Windows extracts FMUs and SSPs by running `unzip`, which neither wine nor a
stock Windows has. unzip.bat (written by ecos.sh into the test's wine prefix) starts
this script as a Unix process with a marker file that it creates when done, and waits
for it: `start /unix` itself does not wait. Standard library only.
"""

import os
import sys
import zipfile


def unix_path(windows_path):
    path = windows_path.strip('"').replace("\\", "/")
    drive, rest = path[0].lower(), path[2:]
    return rest if drive == "z" else os.path.join(os.environ["WINEPREFIX"], f"drive_{drive}") + rest


def main():
    marker, args = sys.argv[1], sys.argv[2:]
    try:
        archive, folder = args[args.index("-o") + 1], args[args.index("-d") + 1]
        zipfile.ZipFile(unix_path(archive)).extractall(unix_path(folder))
    finally:
        open(unix_path(marker), "w").close()


if __name__ == "__main__":
    main()
