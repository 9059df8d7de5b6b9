#!/usr/bin/env bash
# The FMI 3.0 FMUs' other platforms (run by scripts/test.sh, after test-windows.sh):
#   binaries/x86_64-windows: the win64 DLLs of the release, which export the fmi3* API too
#     (one library serves both versions), checked for it with objdump;
#   binaries/aarch64-linux: cross-built by scripts/cross-build.sh (apt: the aarch64 gcc and
#     libc, and qemu-user to run it; installed if missing).
# Then every FMU is packaged again with them (target/fmu3/*.fmu; target/fmu/*.fmu keep
# linux64 + win64). tests/python/interop/test_fmi3_platforms.py, in the pytest run, runs the FMI 3.0
# C harness on x86_64, under qemu-aarch64 (bit for bit) and under wine (to 1e-9; the wine
# prefix is test-windows.sh's).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/cross-env.sh

[ -d target/cross/binaries/win64 ] || bash scripts/cross-build.sh x86_64-pc-windows-gnu win64
mkdir -p target/cross/binaries/x86_64-windows
cp target/cross/binaries/win64/*.dll target/cross/binaries/x86_64-windows/

cross_target x86_64-pc-windows-gnu
# The FMI 3.0 functions a Co-Simulation or Model Exchange host resolves (fmi3Functions.h).
api="GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation
InstantiateScheduledExecution FreeInstance EnterInitializationMode ExitInitializationMode
EnterEventMode Terminate Reset GetFloat32 GetFloat64 GetInt8 GetUInt8 GetInt16 GetUInt16
GetInt32 GetUInt32 GetInt64 GetUInt64 GetBoolean GetString GetBinary GetClock SetFloat32
SetFloat64 SetInt8 SetUInt8 SetInt16 SetUInt16 SetInt32 SetUInt32 SetInt64 SetUInt64
SetBoolean SetString SetBinary SetClock GetNumberOfVariableDependencies GetVariableDependencies
GetFMUState SetFMUState FreeFMUState SerializedFMUStateSize SerializeFMUState
DeserializeFMUState GetDirectionalDerivative GetAdjointDerivative EnterConfigurationMode
ExitConfigurationMode GetIntervalDecimal GetIntervalFraction GetShiftDecimal GetShiftFraction
SetIntervalDecimal SetIntervalFraction SetShiftDecimal SetShiftFraction EvaluateDiscreteStates
UpdateDiscreteStates EnterContinuousTimeMode CompletedIntegratorStep SetTime
SetContinuousStates GetContinuousStateDerivatives GetEventIndicators GetContinuousStates
GetNominalsOfContinuousStates GetNumberOfEventIndicators GetNumberOfContinuousStates
EnterStepMode GetOutputDerivatives DoStep ActivateModelPartition"
for dll in target/cross/binaries/x86_64-windows/*.dll; do
    exports=$("$CROSS_CC_PREFIX-objdump" -p "$dll")
    for f in $api; do
        grep -Eq "\] fmi3$f\$" <<<"$exports" || { echo "test-fmi3-platforms: $dll does not export fmi3$f" >&2; exit 1; }
    done
done
echo "test-fmi3-platforms: the x86_64-windows DLLs export the whole fmi3 API"

bash scripts/cross-build.sh aarch64-unknown-linux-gnu aarch64-linux
cross_target aarch64-unknown-linux-gnu
cross_install $CROSS_RUN_PACKAGES

echo "test-fmi3-platforms: packaging x86_64-windows and aarch64-linux into target/fmu3"
bash scripts/fmu-package.sh --binaries target/cross/binaries/win64 \
    --binaries target/cross/binaries/x86_64-windows --binaries target/cross/binaries/aarch64-linux
