//! The packaged StewartPlatform FMU, loaded by a Rust master (the `fmi` crate), follows the
//! same trajectory as the plant's physics run directly (issue 10, item 2): from the same
//! holding state at home, under the same constant and sinusoidal valve commands held over
//! each communication step, every output equals the direct run's. Both use the same
//! integrator, so they agree to rounding; a difference would be the FMU layer's (a
//! wrong state copy, a missed input, an output mapped to the wrong quantity).
//! Needs `target/fmu/StewartPlatform.fmu` (`bash scripts/setup.sh`).

mod common;
#[path = "common/packaged.rs"]
mod packaged;

use common::{assert_same, constant, direct, sinusoidal, Sample, OUTPUTS};
use packaged::{packaged, value_reference};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};

fn vrs(import: &Fmi2Import, base: &str) -> Vec<u32> {
    (1..=6).map(|k| value_reference(import, &format!("{base}[{k}]"))).collect()
}

/// `None` (the test skips, saying why) before the FMU is packaged.
fn through_the_fmu(command: &dyn Fn(f64) -> [f64; 6], steps: usize, h: f64) -> Option<Vec<Sample>> {
    let import: Fmi2Import = fmi::import::from_path(packaged("StewartPlatform")?).expect("the FMU loads");
    let mut fmu = import.instantiate_cs("platform", false, true).expect("instantiates");
    let u_vrs = vrs(&import, "u");
    let out_vrs: Vec<Vec<u32>> = OUTPUTS.iter().map(|n| vrs(&import, n)).collect();
    fmu.setup_experiment(None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut fmu).expect("enter init");
    Common::exit_initialization_mode(&mut fmu).expect("exit init");
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        fmu.set_real(&u_vrs, &command(t)).expect("u is accepted");
        fmu.do_step(t, h, true).expect("step");
        let mut s: Sample = [[0.0; 6]; 8];
        for (row, v) in s.iter_mut().zip(&out_vrs) {
            fmu.get_real(v, row).expect("outputs");
        }
        out.push(s);
    }
    Some(out)
}

#[test]
fn the_packaged_fmu_follows_the_physics_under_a_constant_command() {
    let Some(fmu) = through_the_fmu(&constant, 300, 1e-3) else { return };
    assert_same(&direct(&constant, 300, 1e-3), &fmu);
}

#[test]
fn the_packaged_fmu_follows_the_physics_under_a_sinusoidal_command_and_a_coarse_step() {
    let Some(fmu) = through_the_fmu(&sinusoidal, 300, 1e-3) else { return };
    assert_same(&direct(&sinusoidal, 300, 1e-3), &fmu);
    // A 5 ms communication step: the FMU splits it into 1 ms macro steps as the direct run does.
    assert_same(&direct(&sinusoidal, 60, 5e-3), &through_the_fmu(&sinusoidal, 60, 5e-3).expect("packaged"));
}
