//! Plant benchmarks (not timed tests): one 13-body forward-dynamics evaluation, one plant
//! right-hand side (cheap: 13-body terms frozen; full), and one 1 ms `doStep` through the
//! FMI `Instance` in hydraulic mode (the paper's roll test under a proportional loop, in
//! steady state, so friction reversals are included in the average) and in force mode.

use std::hint::black_box;
use std::sync::LazyLock;

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector6;
use stewart::fmi2::instance::Instance;
use stewart::fmi::logging::NoSink;
use stewart::fmi::{Logger, Status};
use stewart::fmi2::Definition;
use stewart::models::StewartPlatform;
use stewart::physics::mechanics::PoseState;
use stewart::physics::plant::{Inputs, Plant, PlantParams};
use stewart::signals::FadedSinusoid;

static DEFINITION: LazyLock<std::sync::Arc<Definition<StewartPlatform>>> = LazyLock::new(Default::default);

fn vr(name: &str) -> u32 {
    DEFINITION.variables.iter().find(|v| v.name == name).expect(name).value_reference
}

fn instance(actuation: i32) -> Instance<StewartPlatform> {
    let mut inst = Instance::new(&DEFINITION, Logger::new(Box::new(NoSink), false));
    inst.setup_experiment(None, 0.0, None);
    inst.set_integer(&[vr("actuation")], &[actuation]);
    inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    inst
}

fn mechanics(c: &mut Criterion) {
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let pose = PoseState::from_pose(&Vector6::new(0.01, -0.02, 0.03, 0.05, -0.03, 0.04)).unwrap();
    let twist = Vector6::new(0.1, -0.05, 0.08, 0.3, -0.2, 0.25);
    let forces = [900.0, 1100.0, 950.0, 1000.0, 1050.0, 980.0];
    c.bench_function("mechanics forward_dynamics (IK + 13-body M, C, G + Cholesky)", |b| {
        b.iter(|| plant.mechanics.forward_dynamics(black_box(&pose), black_box(&twist), &forces, &Vector6::zeros()).unwrap())
    });
    let mut state = plant.holding_state(&pose, &Vector6::zeros()).unwrap();
    state.twist = twist;
    let y = state.to_flat();
    let inputs = Inputs::hydraulic([1.0, -2.0, 0.5, 3.0, -1.0, 2.0]);
    let terms = plant.mechanics_terms_at(&y).unwrap();
    c.bench_function("plant RHS, cheap (IK + 6 legs, 13-body terms frozen)", |b| {
        b.iter(|| plant.derivative(black_box(&y), &inputs, Some(&terms)).unwrap())
    });
    c.bench_function("plant RHS, full (IK + 6 legs + 13-body terms)", |b| {
        b.iter(|| plant.derivative(black_box(&y), &inputs, None).unwrap())
    });
    c.bench_function("13-body terms (M^-1, G - C qdot)", |b| b.iter(|| plant.mechanics_terms_at(black_box(&y)).unwrap()));
}

fn do_step(c: &mut Criterion) {
    let plant = Plant::new(&PlantParams::default()).unwrap();
    // Roll 5°, 1.5 Hz: 2 s = 3 periods after the 0.5 s fade-in, tabulated per 1 ms.
    let roll = FadedSinusoid { amplitude: 5f64.to_radians(), frequency: 1.5, phase: 0.0, offset: 0.0, ramp_time: 0.5 };
    let lengths: Vec<[f64; 6]> = (0..2500)
        .map(|k| {
            let pose = PoseState::from_pose(&Vector6::new(0.0, 0.0, 0.0, roll.sample(k as f64 * 1e-3).value, 0.0, 0.0)).unwrap();
            plant.mechanics.leg_kinematics(&pose).unwrap().lengths()
        })
        .collect();
    let u_refs: Vec<u32> = (1..=6).map(|k| vr(&format!("u[{k}]"))).collect();
    let l_refs: Vec<u32> = (1..=6).map(|k| vr(&format!("length[{k}]"))).collect();
    let mut inst = instance(0);
    let mut k = 0usize;
    let mut step = |inst: &mut Instance<StewartPlatform>| {
        let index = if k < 2500 { k } else { 500 + (k - 500) % 2000 };
        let mut l = [0.0; 6];
        inst.get_real(&l_refs, &mut l);
        let u: Vec<f64> = (0..6).map(|i| 100.0 * (lengths[index][i] - l[i])).collect();
        inst.set_real(&u_refs, &u);
        let status = inst.do_step(k as f64 * 1e-3, 1e-3);
        assert!(matches!(status, Status::Ok | Status::Warning));
        k += 1;
    };
    for _ in 0..600 {
        step(&mut inst); // past the fade-in
    }
    c.bench_function("doStep 1 ms, hydraulic, roll test under P control", |b| b.iter(|| step(&mut inst)));

    let forces = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
    let f_refs: Vec<u32> = (1..=6).map(|k| vr(&format!("force_cmd[{k}]"))).collect();
    let mut inst = instance(1);
    let mut k = 0usize;
    c.bench_function("doStep 1 ms, force mode, static forces + 50 N at 5 Hz", |b| {
        b.iter(|| {
            // The scenario of benches/scenarios.rs: 2 s from home, the platform sinking into
            // its end stops at 1.4 s; then a fresh instance (without the restart the
            // average would be that of a platform pressed into its stops for minutes).
            if k == 2000 {
                inst = instance(1);
                k = 0;
            }
            let t = k as f64 * 1e-3;
            let f: [f64; 6] = std::array::from_fn(|i| forces[i] + 50.0 * (std::f64::consts::TAU * 5.0 * t + i as f64).cos());
            inst.set_real(&f_refs, &f);
            let status = inst.do_step(t, 1e-3);
            assert!(matches!(status, Status::Ok | Status::Warning), "{status:?}");
            k += 1;
        })
    });
}

criterion_group!(benches, mechanics, do_step);
criterion_main!(benches);
