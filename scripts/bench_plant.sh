#!/usr/bin/env bash
# The plant's cost per scenario, before and after: builds benches/scenarios.rs at a base
# revision (default 0382702, where the benchmark was added and the plant was as issue 14
# found it) in a temporary worktree, and at the working tree; runs the two binaries
# alternately, ROUNDS times each, so both see the same machine load; prints, per
# scenario, the median over the rounds of each binary's own median of 9 runs.
# Usage: bash scripts/bench_plant.sh [BASE_REV]    (ROUNDS=3 by default)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
base=${1:-0382702}
rounds=${ROUNDS:-3}
build() { # dir target-dir -> path of the scenarios bench binary
  (cd "$1" && CARGO_TARGET_DIR="$2" cargo bench --bench scenarios --no-run --message-format=json 2>/dev/null) \
    | sed -n 's/.*"executable":"\([^"]*scenarios[^"]*\)".*/\1/p' | tail -1
}
work=target/bench-base
rm -rf "$work/src" && git worktree prune
git worktree add -q --detach "$work/src" "$base"
trap 'git worktree remove --force "$work/src" 2>/dev/null || true' EXIT
echo "bench_plant: building $base (before) and the working tree (after)" >&2
before=$(build "$work/src" "$PWD/$work/target")
after=$(build . "$PWD/target")
[ -x "$before" ] && [ -x "$after" ] || { echo "bench_plant: a build failed" >&2; exit 1; }
out=$(mktemp -d)
for r in $(seq "$rounds"); do
  "$before" >"$out/before.$r"
  "$after" >"$out/after.$r"
done
python3 - "$out" "$rounds" "$base" "$(git rev-parse --short HEAD)$(git diff --quiet || echo +changes)" <<'EOF'
import pathlib, statistics, sys
out, rounds, base, head = pathlib.Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4]
def table(name):
    runs = []
    for r in range(1, rounds + 1):
        rows = {}
        for line in (out / f"{name}.{r}").read_text().splitlines():
            cells = [c.strip() for c in line.strip("|").split("|")]
            if line.startswith("| ") and not line.startswith("| scenario") and len(cells) >= 6:
                rows[cells[0]] = [float(c.rstrip("×")) for c in cells[1:]]
        runs.append(rows)
    return {k: [statistics.median(run[k][i] for run in runs) for i in range(len(runs[0][k]))] for k in runs[0]}
b, a = table("before"), table("after")
print(f"plant, 1 ms doStep through the FMI instance: before = {base}, after = {head}; "
      f"median over {rounds} alternating rounds of each binary's median of 9 runs")
print("| scenario | µs per simulated ms | real-time factor | RHS per ms | rejected per s | speed-up |")
print("|---|---|---|---|---|---|")
for k in a:
    if k not in b:
        continue
    (tb, fb, rb, jb), (ta, fa, ra, ja) = b[k][:4], a[k][:4]
    print(f"| {k} | {tb:.2f} → {ta:.2f} | {fb:.0f}× → {fa:.0f}× | {rb:.2f} → {ra:.2f} | {jb:.0f} → {ja:.0f} | {tb / ta:.2f}× |")
EOF
rm -rf "$out"
