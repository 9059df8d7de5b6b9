//! The run-time choice of the vector unit: the sub-step loop compiled a second time for
//! AVX2 and taken where the CPU has it, the same numbers bit for bit.

use super::super::{Flat, Inputs, Plant, PlantError};
use super::{advance_baseline, Settings, Stepper};
use multiversion::multiversion;

/// Advances `y` by `duration` with inputs held constant: equal macro steps of at most
/// `settings.macro_step`, each sub-stepped with error control.
///
/// Run-time dispatch (the `multiversion` crate, which keeps the `unsafe` of calling a
/// `#[target_feature]` function): [`advance_baseline`]'s sub-step loop, with the
/// right-hand side and the stage arithmetic inlined into it, is compiled a second time
/// for AVX2, taken where the CPU has it (chosen at the first call). The lanes are
/// `[f64; 6]` (one per leg): a 256-bit and a 128-bit operation instead of three 128-bit
/// ones. Not AVX-512: its copy packs the six lanes (and the 37 states) into 512-bit
/// registers with shuffles and masks and measured no faster than the baseline (`cargo
/// bench --bench vector_paths`). The same numbers on every path, bit for bit: only IEEE
/// operations that round alike at any width (+ − × ÷ √, compare, select) in the same
/// order, and no `fma` target feature, so nothing can fuse a product into a sum (test
/// `integrator::tests::every_vector_unit_integrates_bit_for_bit_alike`).
///
/// `STEWART_VECTOR_PATH=baseline` in the environment (read at the first call) keeps
/// to the baseline path: for tools that emulate the CPU, where valgrind stops at
/// an AVX encoding LLVM emits in the AVX2 copy (`tests/memory/run.sh` sets it; the
/// results are the same).
pub fn advance(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    settings: &Settings,
    stepper: &mut Stepper,
) -> Result<(), PlantError> {
    if baseline_forced() {
        // Inlined here: this function's own copy is the baseline one.
        advance_baseline(plant, y, inputs, duration, settings, stepper)
    } else {
        advance_dispatched(plant, y, inputs, duration, settings, stepper)
    }
}

#[multiversion(targets("x86_64+avx2"))]
pub(super) fn advance_dispatched(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    settings: &Settings,
    stepper: &mut Stepper,
) -> Result<(), PlantError> {
    advance_baseline(plant, y, inputs, duration, settings, stepper)
}

/// Whether `STEWART_VECTOR_PATH=baseline` asks for the baseline path.
pub(super) fn baseline_forced() -> bool {
    static FORCED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *FORCED.get_or_init(|| std::env::var_os("STEWART_VECTOR_PATH").is_some_and(|v| v == "baseline"))
}

/// Which of [`advance`]'s paths runs here: `"avx2"` or `"baseline"` (SSE2 on x86-64,
/// the compile target's own elsewhere, or forced by `STEWART_VECTOR_PATH`).
pub fn vector_path() -> &'static str {
    if baseline_forced() {
        "baseline"
    } else {
        cpu_vector_path()
    }
}

#[multiversion(targets("x86_64+avx2"))]
pub(super) fn cpu_vector_path() -> &'static str {
    multiversion::target::match_target! {
        "x86_64+avx2" => "avx2",
        _ => "baseline",
    }
}
