#!/usr/bin/env bash
# Instructions per simulated ms of the plant's 1 ms doStep in each scenario of
# benches/scenarios.rs, counted by valgrind's callgrind (independent of machine load).
# Each scenario runs twice, with measured windows of N/2 and N ms after the same
# warm-up; the difference over N/2 ms is the steady cost per ms, without start-up.
# With PROFILE=1, also where each scenario's steady millisecond goes, function by function
# (scripts/callgrind_split.py on the same two runs).
# Usage: [PROFILE=1] bash scripts/callgrind_plant.sh [scenario ...]   (needs valgrind)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v valgrind >/dev/null || { echo "callgrind_plant: valgrind not installed (apt-get install valgrind)"; exit 1; }
bin=$(cargo bench --bench scenarios --no-run --message-format=json 2>/dev/null \
  | sed -n 's/.*"executable":"\([^"]*scenarios[^"]*\)".*/\1/p' | tail -1)
[ -x "$bin" ] || { echo "callgrind_plant: could not build benches/scenarios.rs"; exit 1; }
out=$(mktemp -d)
count() { # scenario ms -> instructions (empty if valgrind stopped at an instruction it cannot decode)
  local log; log=$(valgrind --tool=callgrind --callgrind-out-file="$out/cg.$1.$2" "$bin" "$1" "$2" 2>&1)
  grep -q 'Unrecognised instruction' <<<"$log" && return
  sed -n 's/.*refs: *\([0-9,]*\).*/\1/p' <<<"$log" | tr -d ,
}
echo "| scenario | instructions per simulated ms | vector path |"
echo "|---|---|---|"
for s in "${@:-roll sines slam force}"; do
  for name in $s; do
    n=$([ "$name" = slam ] && echo 1500 || echo 2000)
    # The AVX2 path where valgrind (3.19) can run it, else the baseline path, said so.
    path=avx2
    a=$(count "$name" $((n / 2))); b=$(count "$name" "$n")
    if [ -z "$a" ] || [ -z "$b" ]; then
      path="baseline (valgrind cannot decode an AVX2 instruction here)"
      export STEWART_VECTOR_PATH=baseline
      a=$(count "$name" $((n / 2))); b=$(count "$name" "$n")
      unset STEWART_VECTOR_PATH
    fi
    echo "| $name | $(( (b - a) / (n / 2) )) | $path |"
    if [ "${PROFILE:-0}" = 1 ]; then
      python3 scripts/callgrind_split.py "$out/cg.$name.$((n / 2))" "$out/cg.$name.$n" $((n / 2)) "$name" >>"$out/split.md"
    fi
  done
done
[ -f "$out/split.md" ] && cat "$out/split.md"
echo "(profiles: $out/cg.<scenario>.<ms>; callgrind_annotate --inclusive=yes <file>)"
