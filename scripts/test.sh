#!/usr/bin/env bash
# Every test of the project, by suite (tests/README.md says what each covers, needs and
# costs):
#
#   bash scripts/test.sh              # every suite
#   bash scripts/test.sh SUITE...     # only these (e.g. cargo pytest), in the order of --list
#   bash scripts/test.sh --list       # the suites, one a line
#
# setup.sh (sourced first) installs and builds what every suite needs; a suite installs its
# own extras (valgrind, chromium, wine, qemu) when missing. The cross builds of windows and
# fmi3-platforms start in the background before setup.sh (they need nothing it makes).
# After setup the suites run in two lanes side by side, one a core: cargo, package, pytest;
# and windows, fmi3-platforms, view, memory. Then each suite's output goes to
# target/test-logs/SUITE.log and is printed whole when the suite ends; with the suites of
# one lane only, or STEWART_TEST_JOBS=1 (all in one lane), it goes straight to the terminal.
# Every selected suite runs; the run fails at the end, naming the suites that failed. At
# the end it prints each suite's wall and CPU time, the background builds' and the run's.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# name|what it covers (the order is the default run's)
SUITES=(
    "cargo|Rust unit, physics and FMI-layer tests, and the packaged FMUs through a Rust master (cargo test --release --workspace)"
    "package|generated files are current: modelDescription/, docs/INTERFACE.md's variable lists (fmu-package --check), the results tables (scripts/results.py --check)"
    "view|the 3D view in headless chromium (node --test tests/viewer/)"
    "memory|memory across unloads: valgrind over dlopen/dlclose cycles, RSS over 1000 fmpy cycles (tests/memory/run.sh)"
    "windows|the win64 DLLs: cross build, exports and imports, the C harness and ecos under wine (scripts/test-windows.sh)"
    "fmi3-platforms|FMI 3.0 binaries for x86_64-windows and aarch64-linux, packaged into target/fmu3 (scripts/test-fmi3-platforms.sh)"
    "pytest|the FMUs through fmpy and the other masters, the Python package, the study (pytest tests/python)"
)

names() { local s; for s in "${SUITES[@]}"; do echo "${s%%|*}"; done; }

if [ "${1:-}" = "--list" ]; then
    for s in "${SUITES[@]}"; do printf '%-15s %s\n' "${s%%|*}" "${s#*|}"; done
    exit 0
fi
if [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
    sed -n '2,17p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
fi
for s in "$@"; do
    names | grep -qx -- "$s" || { echo "test: no suite '$s'; the suites: $(names | tr '\n' ' ')" >&2; exit 2; }
done
# The selection in the order of SUITES: a suite waits only for suites before it.
if [ $# -gt 0 ]; then
    mapfile -t selected < <(names | grep -Fx "${@/#/-e}")
else
    mapfile -t selected < <(names)
fi

# cpu_seconds: the CPU time (user + system) of the finished child processes so far of the
# shell $cpu_pid (this script's, a lane's: $$ is the script's in every subshell):
# cutime + cstime of /proc/PID/stat, in clock ticks.
cpu_pid=$$
cpu_seconds() {
    awk -v hz="$(getconf CLK_TCK)" '{ sub(/^.*\) /, ""); printf "%d", ($14 + $15) / hz }' "/proc/${cpu_pid:-$$}/stat"
}
# cross_job LOGDIR "TRIPLE PLATFORM"...: the background job, one build after the other; for
# each PLATFORM it writes its log, wall and CPU seconds, then its exit status; at its end its
# whole CPU time (job.cpu), for the summary.
cross_job() {
    local logs=$1 b platform start cpu rc
    shift
    for b in "$@"; do
        platform=${b#* } start=$SECONDS cpu=$(cpu_seconds) rc=0
        bash scripts/cross-build.sh $b >"$logs/$platform.log" 2>&1 </dev/null || rc=$?
        echo "$((SECONDS - start)) s (CPU $(($(cpu_seconds) - cpu)) s)" >"$logs/$platform.time"
        echo "$rc" >"$logs/$platform.status"
    done
    cpu_seconds >"$logs/job.cpu"
}
selected_has() { printf '%s\n' "${selected[@]}" | grep -qx -- "$1"; }

# The cross builds, in the background from here on: windows needs the win64 DLLs, fmi3-platforms
# those and aarch64-linux. One job builds them one after the other (both share the cargo lock of
# target/cross); each writes its log and, when done, its exit status to target/cross/logs/. Their
# Debian packages, and libclang for bindgen, are installed first, in the foreground: apt takes
# one process at a time, and the suites' own installs do not wait for its lock.
source scripts/cross-env.sh
cross_builds=()
if selected_has windows || selected_has fmi3-platforms; then cross_builds+=("x86_64-pc-windows-gnu win64"); fi
if selected_has fmi3-platforms; then cross_builds+=("aarch64-unknown-linux-gnu aarch64-linux"); fi
cross_logs="$PWD/target/cross/logs"
cross_pid=""
if [ ${#cross_builds[@]} -gt 0 ]; then
    cross_packages="libclang-dev $CROSS_RUST_PACKAGES"
    for b in "${cross_builds[@]}"; do cross_target "${b% *}"; cross_packages+=" $CROSS_BUILD_PACKAGES"; done
    cross_install $cross_packages
    rm -rf "$cross_logs" && mkdir -p "$cross_logs"
    # Its own process group (setsid), so that a failing run stops the whole build with it.
    setsid bash -c "$(declare -f cpu_seconds cross_job); cross_job \"\$@\"" cross-builds "$cross_logs" "${cross_builds[@]}" &
    cross_pid=$!
fi
# A run that stops early stops what it started: the cross builds and the lanes, each its
# own process group.
lane_pids=()
stop_background() {
    local pid
    for pid in $cross_pid "${lane_pids[@]}"; do kill -- -"$pid" 2>/dev/null || true; done
}
trap stop_background EXIT
# cross_wait PLATFORM: waits for its background build, prints its log, fails as it failed.
cross_wait() {
    local platform=$1
    [ -n "$cross_pid" ] || { echo "test: no background cross build for $platform" >&2; return 1; }
    while [ ! -f "$cross_logs/$platform.status" ]; do sleep 2; done
    cat "$cross_logs/$platform.log"
    [ "$(cat "$cross_logs/$platform.status")" = 0 ] || { echo "test: the cross build for $platform failed" >&2; return 1; }
}

# Every setup.sh of this run (release.sh's too) builds the test binaries with the FMUs: one
# build of the library for the FMUs and `cargo test` (scripts/build-args.sh says why).
export STEWART_BUILD_TESTS=1
# own_cpu START ENDED: sets $cpu, the CPU seconds of this shell's children since START
# (a cpu_seconds), without the background cross builds': their CPU joins this shell's
# children's when their job ends, in whichever interval that is (ENDED: 1 if it had
# ended before START).
cross_ended() { [ -n "$cross_pid" ] && [ -f "$cross_logs/job.cpu" ] && echo 1 || echo 0; }
own_cpu() {
    cpu=$(($(cpu_seconds) - $1))
    if [ -n "$cross_pid" ] && [ "$2" = 0 ] && [ -f "$cross_logs/job.cpu" ]; then
        wait "$cross_pid" || true
        cpu=$(($(cpu_seconds) - $1 - $(cat "$cross_logs/job.cpu")))
    fi
}
setup_start=$SECONDS setup_cpu=$(cpu_seconds) setup_ended=$(cross_ended)
source scripts/setup.sh
# The release's FMUs (linux64 + win64) are packaged here, before the suites, not by the
# windows suite beside pytest: that packaging changes target/fmu/*.fmu, whose modification
# times a user-controller test requires unchanged over a run. From here on every packaging
# of this run (release.sh's setup.sh, test-fmi3-platforms.sh) writes the same FMUs, so
# fmu-package leaves target/fmu as it is; target/fmu3 gains the other platforms then, each
# file replaced whole (a rename).
if [ -n "$cross_pid" ]; then
    while [ ! -f "$cross_logs/win64.status" ]; do sleep 2; done
    if [ "$(cat "$cross_logs/win64.status")" = 0 ]; then
        echo "test: packaging linux64 + win64 into target/fmu"
        export STEWART_PACKAGE_BINARIES=target/cross/binaries/win64
        bash scripts/fmu-package.sh --binaries "$STEWART_PACKAGE_BINARIES" >/dev/null
        # What release.sh makes: test-windows.sh tests it as it is.
        export STEWART_RELEASE_PACKAGED=1
    fi
fi
own_cpu "$setup_cpu" "$setup_ended"
times=("setup $((SECONDS - setup_start)) s (CPU $cpu s)")

logs="$PWD/target/test-logs"
rm -rf "$logs" && mkdir -p "$logs"
# The two lanes, a core each, each about 3 min on a quiet machine: pytest's, and the suites
# that need the cross builds or a tool of their own, those first (pytest's interop/ waits
# for them; the aarch64 build may still be running as the lane starts).
LANES=("cargo package pytest" "windows fmi3-platforms view memory")
describe() { local line; line=$(printf '%s\n' "${SUITES[@]}" | grep "^$1|"); echo "${line#*|}"; }
# run_suite SUITE LOGGED: runs it in a subshell of its own (set -e holds in it), to the
# terminal or (LOGGED=1) to its log, printed whole when it ends; writes its wall and CPU
# seconds and its exit status to $logs/SUITE.time and .status.
run_suite() {
    local s=$1 logged=$2 start=$SECONDS cpu_start rc
    cpu_start=$(cpu_seconds)
    if [ "$logged" = 1 ]; then
        echo "test: $s: started: $(describe "$s") (target/test-logs/$s.log)"
        set +e
        ( "suite_$s" ) >"$logs/$s.log" 2>&1 </dev/null
        rc=$?
        set -e
        {
            flock 9
            echo "test: $s: its output:"
            cat "$logs/$s.log"
            echo "test: $s: $([ "$rc" = 0 ] && echo passed || echo "FAILED (exit $rc)") in $((SECONDS - start)) s"
        } 9>>"$logs/.print.lock"
    else
        echo "test: $s: $(describe "$s")"
        set +e
        ( "suite_$s" ) </dev/null
        rc=$?
        set -e
    fi
    echo "$s $((SECONDS - start)) s (CPU $(($(cpu_seconds) - cpu_start)) s)" >"$logs/$s.time"
    echo "$rc" >"$logs/$s.status"
}
# wait_for SUITE...: until each selected one has ended (pytest's platform tests need the
# products of windows and fmi3-platforms).
wait_for() {
    local s
    for s in "$@"; do
        selected_has "$s" || continue
        while [ ! -f "$logs/$s.status" ]; do sleep 2; done
    done
}

suite_cargo() {
    # The packaged-FMU tests skip on a fresh clone; here (FMUs packaged by setup.sh) they must run.
    # Release: the physics tests integrate seconds of motion.
    STEWART_REQUIRE_FMUS=1 cargo test --release --workspace
}
suite_package() {
    bash scripts/fmu-package.sh --check
    python3 scripts/results.py --check
}
suite_view() {
    source scripts/setup-view.sh browser
    node --test --test-reporter=spec tests/viewer/
}
suite_memory() {
    source scripts/install_valgrind.sh
    bash tests/memory/run.sh
}
# The scripts run cross-build.sh themselves: after the background build it only strips and stages again.
suite_windows() { cross_wait win64 && bash scripts/test-windows.sh; }
suite_fmi3-platforms() { cross_wait aarch64-linux && bash scripts/test-fmi3-platforms.sh; }
suite_pytest() {
    # -rs: say why a test skipped (e.g. ../shared/tools absent, or a platform not built).
    local pytest=(.venv/bin/python -m pytest -q -rs) rc=0
    # Beside windows and fmi3-platforms, interop/ (their products' tests) runs once they ended.
    if [ "$parallel" = 1 ] && { selected_has windows || selected_has fmi3-platforms; }; then
        "${pytest[@]}" tests/python/fmu tests/python/package || rc=$?
        wait_for windows fmi3-platforms
        "${pytest[@]}" tests/python/interop || rc=$?
        return $rc
    fi
    "${pytest[@]}" tests/python
}

lanes=()
if [ "${STEWART_TEST_JOBS:-2}" = 1 ]; then
    lanes=("${selected[*]}")
else
    for l in "${LANES[@]}"; do
        picked=""
        for s in $l; do selected_has "$s" && picked+=" $s"; done
        [ -z "$picked" ] || lanes+=("$picked")
    done
fi
parallel=0
[ ${#lanes[@]} -lt 2 ] || parallel=1
for l in "${!lanes[@]}"; do
    # Each lane its own process group (job control on while it forks), which stop_background ends.
    set -m
    (
        cpu_pid=$BASHPID
        for s in ${lanes[l]}; do run_suite "$s" "$parallel"; done
    ) &
    lane_pids+=($!)
    set +m
done
for pid in "${lane_pids[@]}"; do wait "$pid"; done
lane_pids=()

failed=()
for s in "${selected[@]}"; do
    times+=("$(cat "$logs/$s.time")")
    [ "$(cat "$logs/$s.status")" = 0 ] || failed+=("$s")
done
# The background builds' CPU joins this shell's children's when their job is waited for.
[ -z "$cross_pid" ] || wait "$cross_pid" || true
for b in "${cross_builds[@]}"; do
    platform=${b#* }
    times+=("cross build $platform (background) $(cat "$cross_logs/$platform.time")")
done
cross_pid=""
times+=("whole run $SECONDS s (CPU $(cpu_seconds) s)")
summary=$(IFS=,; echo "${times[*]}" | sed 's/,/, /g')
if [ ${#failed[@]} -gt 0 ]; then
    echo "test: FAILED: ${failed[*]} (their output above, and in target/test-logs/); $summary"
    exit 1
fi
echo "test: passed: $summary"
