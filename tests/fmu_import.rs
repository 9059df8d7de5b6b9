//! A Rust-side master (the `fmi` crate) loads each packaged FMU, as a tool would,
//! and steps it. Needs `target/fmu/*.fmu`: `scripts/setup.sh` (or the README's
//! test command) builds them first.

#[path = "common/packaged.rs"]
mod packaged;

use packaged::{packaged, value_reference};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use stewart::signals::FadedSinusoid;

#[test]
fn a_rust_master_steps_the_packaged_trajectory() {
    let Some(path) = packaged("Trajectory") else { return };
    let import: Fmi2Import = fmi::import::from_path(path).expect("the FMU loads");
    let guid = import.model_description().guid.clone();
    assert_eq!(guid, stewart::models::describe::<stewart::models::Trajectory>().guid);

    let mut fmu = import.instantiate_cs("trajectory", false, true).expect("instantiates");
    let amplitude = value_reference(&import, "amplitude[3]");
    let frequency = value_reference(&import, "frequency[3]");
    let heave = value_reference(&import, "pose_ref[3]");
    let heave_rate = value_reference(&import, "pose_ref_dot[3]");
    fmu.setup_experiment(None, 0.0, None).expect("setup");
    fmu.set_real(&[amplitude, frequency], &[0.01, 3.0]).expect("parameters are accepted");
    Common::enter_initialization_mode(&mut fmu).expect("enter init");
    Common::exit_initialization_mode(&mut fmu).expect("exit init");

    let reference = FadedSinusoid { amplitude: 0.01, frequency: 3.0, phase: 0.0, offset: 0.0, ramp_time: 0.5 };
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for k in 0..1000 {
        fmu.do_step(k as f64 * h, h, true).expect("step");
        let mut out = [0.0; 2];
        fmu.get_real(&[heave, heave_rate], &mut out).expect("outputs");
        let expected = reference.sample((k + 1) as f64 * h);
        worst = worst.max((out[0] - expected.value).abs()).max((out[1] - expected.rate).abs() * h);
    }
    assert!(worst < 1e-15, "FMU output differs from the signal by {worst}");

    // The FMU rejects a bad call and stays usable.
    assert!(fmu.set_real(&[amplitude], &[0.02]).is_err(), "a fixed parameter was accepted after init");
    assert!(fmu.do_step(0.5, h, true).is_err(), "a wrong communication point was accepted");
    fmu.do_step(1.0, h, true).expect("the instance goes on after rejected calls");
}
