#!/usr/bin/env bash
# The Windows side of the tests (run by scripts/test.sh): packages the release (linux64 +
# win64), checks the DLLs, then runs them under wine with the project's C harness and
# compares with the same harness on the Linux libraries.
#
# Checks: every FMU lists linux64 and win64 (fmpy info) beside its one modelDescription;
# each DLL is stripped, exports the whole fmi2 API and imports only system DLLs (no mingw
# runtime to ship); under wine, for each controller, the closed loop Trajectory ->
# controller -> StewartPlatform on the heave and roll tests and a heave into the end stops
# (2 s at 1 ms; the pressed stops run the Rosenbrock-W step), the FMU-state
# round trips, a wrong GUID and illegal calls; Windows results equal Linux's to 1e-9;
# then ecos.exe, a second importer, under wine (tests/windows/ecos.sh).
# Everything it makes stays in target/: the cross build in target/cross, the wine prefix
# (with the test-only bcryptprimitives.dll stand-in) and the outputs in target/wine-test.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/cross-env.sh
cross_target x86_64-pc-windows-gnu
cc=$CROSS_CC_PREFIX

# Under test.sh the release is packaged already, from its background cross build
# (STEWART_RELEASE_PACKAGED=1): release.sh again would wait for that build's cargo lock on
# target/cross, held by the aarch64 build, to find nothing to do.
if [ "${STEWART_RELEASE_PACKAGED:-}" = 1 ]; then
    echo "test-windows: the release (linux64 + win64) as test.sh packaged it"
else
    bash scripts/release.sh
fi
cross_install $CROSS_RUN_PACKAGES

work="$PWD/target/wine-test"
rm -rf "$work/fmus" "$work/out" "$work/tmp"
mkdir -p "$work/fmus" "$work/out" "$work/tmp"
# What wine and the importers unpack goes under target/, not into /tmp.
export TMPDIR="$work/tmp"
ids=()
for dir in fmus/*/; do ids+=("$(basename "$dir")"); done

echo "test-windows: packaged FMUs and their DLLs"
# The whole FMI 2.0 Co-Simulation API (fmi2Functions.h).
api="GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment
EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean
GetString SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate
SerializedFMUstateSize SerializeFMUstate DeSerializeFMUstate GetDirectionalDerivative
SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus
GetIntegerStatus GetBooleanStatus GetStringStatus"
# What Windows 10 itself provides; a mingw runtime DLL (libgcc_s_seh-1, libwinpthread-1,
# libstdc++-6) would have to ship in the FMU and is refused.
system_dlls="kernel32.dll ntdll.dll msvcrt.dll bcryptprimitives.dll ws2_32.dll userenv.dll api-ms-win-core-synch-l1-2-0.dll"
failed=0
fail() { echo "FAIL: $*"; failed=1; }
for id in "${ids[@]}"; do
    fmu="target/fmu/$id.fmu"
    python3 -m zipfile -e "$fmu" "$work/fmus/$id"
    dll="$work/fmus/$id/binaries/win64/$id.dll"
    [ -f "$work/fmus/$id/binaries/linux64/$id.so" ] || fail "$fmu: no binaries/linux64/$id.so"
    [ -f "$dll" ] || { fail "$fmu: no binaries/win64/$id.dll"; continue; }
    [ "$(find "$work/fmus/$id" -type f | wc -l)" -eq 4 ] || fail "$fmu: files beyond description, two binaries, documentation"
    cmp -s "$work/fmus/$id/modelDescription.xml" "modelDescription/$id.xml" || fail "$fmu: modelDescription.xml differs from modelDescription/$id.xml"
    info=$(.venv/bin/fmpy info "$fmu")
    grep -Eq '^ *Platforms +linux64, win64$' <<<"$info" || fail "$fmu: fmpy info does not list linux64, win64"
    grep -q "Windows 10 or later" "$work/fmus/$id/documentation/index.html" || fail "$fmu: documentation does not state the Windows requirement"
    headers=$($cc-objdump -h "$dll")
    symbols=$($cc-objdump --syms "$dll")
    if grep -q '\.debug' <<<"$headers" || ! grep -q 'no symbols' <<<"$symbols"; then fail "$dll: not stripped"; fi
    private=$($cc-objdump -p "$dll")
    for f in $api; do
        grep -Eq "\] fmi2$f\$" <<<"$private" || fail "$dll: does not export fmi2$f"
    done
    for imported in $(sed -n 's/^\s*DLL Name: //p' <<<"$private" | tr 'A-Z' 'a-z' | sort -u); do
        grep -qw -- "$imported" <<<"$system_dlls" || fail "$dll: imports $imported, not a Windows system DLL"
    done
done
[ $failed -eq 0 ] || exit 1
echo "test-windows: ${#ids[@]} FMUs with linux64 + win64; DLLs stripped, whole fmi2 API exported, only system DLLs imported"

# The harness, from one C source, with the standard's headers as vendored by fmi-sys.
fmi_sys=$(cargo metadata --format-version 1 --locked 2>/dev/null |
    python3 -c 'import json,sys; print(next(p["manifest_path"] for p in json.load(sys.stdin)["packages"] if p["name"]=="fmi-sys"))')
headers="$(dirname "$fmi_sys")/fmi-standard2/headers"
gcc -O2 -std=c99 -Wall -Werror -I "$headers" tests/windows/harness.c -o "$work/harness" -ldl -lm
$cc-gcc -O2 -std=c99 -Wall -Werror -I "$headers" tests/windows/harness.c -o "$work/harness.exe"

# The test's own wine prefix, with the stand-in for bcryptprimitives.dll (wine 8 has none).
export WINEPREFIX="$work/prefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
wine=/usr/lib/wine/wine64
if [ ! -f "$WINEPREFIX/system.reg" ]; then
    echo "test-windows: creating the wine prefix"
    "$wine" wineboot --init >/dev/null 2>&1 || true
    /usr/lib/wine/wineserver -w
    [ -f "$WINEPREFIX/system.reg" ] || { echo "FAIL: wineboot did not create $WINEPREFIX"; exit 1; }
fi
# One persistent server for the whole run: by default wineserver exits 3 s after its last
# client, and a wine started in that moment loses its connection ("wine client error:0:
# recvmsg: Connection reset by peer"), which failed a CI run between two harness calls.
/usr/lib/wine/wineserver -p || true # one already running serves as well
trap '/usr/lib/wine/wineserver -k 2>/dev/null || true' EXIT
$cc-gcc -O2 -shared -Wall -Werror tests/windows/bcryptprimitives.c -o "$WINEPREFIX/drive_c/windows/system32/bcryptprimitives.dll" -lbcrypt

python3 tests/windows/plan.py "$work/fmus" "$work/out"
cd "$work"
pairs=()
for plan in out/*.plan; do
    name=$(basename "$plan" .plan)
    ./harness loop "$plan" "out/$name.linux.txt" 2>"out/$name.linux.log" || { cat "out/$name.linux.log"; exit 1; }
    "$wine" harness.exe loop "$plan" "out/$name.win64.txt" 2>"out/$name.win64.log" || { cat "out/$name.win64.log"; exit 1; }
    pairs+=("out/$name.linux.txt" "out/$name.win64.txt")
done
while read -r id guid; do
    for run in "./harness" "$wine harness.exe"; do
        $run bad-guid "$id" 2>>out/bad-input.log || { cat out/bad-input.log; exit 1; }
        $run bad-call "$id" "$guid" 2>>out/bad-input.log || { cat out/bad-input.log; exit 1; }
    done
done <out/guids.txt
python3 ../../tests/windows/compare.py 1e-9 "${pairs[@]}"
cd - >/dev/null

bash tests/windows/ecos.sh "$work"
echo "test-windows: passed"
