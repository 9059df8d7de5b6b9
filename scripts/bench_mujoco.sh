#!/usr/bin/env bash
# Force mode against MuJoCo (issue 14): the same 13-body machine and forces, MuJoCo's
# RK4 at 1 ms against our force-mode FMU instance, in one run; prints both costs per
# simulated ms (medians), their ratio, and the check that both are the same machine.
# Installs the pinned mujoco (benches/requirements-mujoco.txt) into .venv; not part of
# the test command. Usage: bash scripts/bench_mujoco.sh [--repeats N]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
[ -x .venv/bin/python ] || bash scripts/setup.sh
pins=$(grep -v '^#' benches/requirements-mujoco.txt)
installed=$(.venv/bin/pip freeze --disable-pip-version-check 2>/dev/null)
for pin in $pins; do
    if ! grep -qixF "$pin" <<<"$installed"; then
        echo "bench_mujoco: installing benches/requirements-mujoco.txt into .venv"
        # requirements.txt as constraints: the test environment's pins stay as they are.
        .venv/bin/pip install -q --disable-pip-version-check -r benches/requirements-mujoco.txt -c requirements.txt
        break
    fi
done
exe() { # bench name -> its executable
  cargo bench --bench "$1" --no-run --message-format=json 2>/dev/null \
    | sed -n "s/.*\"executable\":\"\([^\"]*$1[^\"]*\)\".*/\1/p" | tail -1
}
scenarios=$(exe scenarios); machine_bin=$(exe force_machine)
[ -x "$scenarios" ] && [ -x "$machine_bin" ] || { echo "bench_mujoco: could not build the benches"; exit 1; }
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
"$machine_bin" --json > "$out/machine.json"
.venv/bin/python benches/force_vs_mujoco.py --machine "$out/machine.json" --scenarios-bin "$scenarios" "$@"
