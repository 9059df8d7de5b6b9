//! Controller compute time per 1 ms sample, for each law (issue 4: the paper claims AFLC is
//! cheaper than model-based control; target AFLC ≤ 1 µs per step).
//!
//! Each iteration is one full sample as the FMU does it: inverse kinematics of the
//! reference, filtered differences, the law, the next memory (TFL adds forward kinematics
//! warm-started from the last pose, the 13-body dynamics and two 6×6 solves). The inputs
//! follow a roll sinusoid so forward kinematics has real work to do each sample. Run with
//! `cargo bench --bench controllers`; the AFLC/TFL ratio is printed at the end.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, Criterion};
use nalgebra::Vector6;
use stewart::control::{Aflc, AflcParams, Measurement, Pdfc, PdfcParams, Reference, Tfl, TflParams};
use stewart::physics::hydraulics::{Friction, HydraulicParams, NominalHydraulics};
use stewart::physics::mechanics::{Geometry, MassProperties, Mechanics, PoseState};

/// A second of 1 ms samples of a 5° / 1.5 Hz roll, the measured platform 0.5 mm and 0.1°
/// behind the reference, as the controllers would see them.
fn samples() -> Vec<(f64, Reference, Measurement)> {
    let joints = Geometry::default().joints().unwrap();
    let w = 2.0 * std::f64::consts::PI * 1.5;
    let a = 5f64.to_radians();
    (0..1000)
        .map(|k| {
            let t = k as f64 * 1e-3;
            let pose = Vector6::new(0.0, 0.0, 0.0, a * (w * t).sin(), 0.0, 0.0);
            let reference = Reference {
                pose,
                pose_dot: Vector6::new(0.0, 0.0, 0.0, a * w * (w * t).cos(), 0.0, 0.0),
                pose_ddot: Vector6::new(0.0, 0.0, 0.0, -a * w * w * (w * t).sin(), 0.0, 0.0),
            };
            let actual = Vector6::new(0.0, 0.0, -5e-4, pose[3] - 0.1f64.to_radians(), 0.0, 0.0);
            let length = joints.inverse_kinematics(&PoseState::from_pose(&actual).unwrap()).unwrap().lengths();
            let m = Measurement { length, p_a: [3.2e6 + 1e5 * (w * t).sin(); 6], p_b: [4.0e6; 6] };
            (t, reference, m)
        })
        .collect()
}

/// Mean time per sample over the whole trajectory, run as a closed sequence (memory
/// carried from sample to sample, as in a run).
macro_rules! bench_law {
    ($c:expr, $name:expr, $law:expr, $mem0:expr, $samples:expr) => {{
        let law = $law;
        let samples = $samples;
        $c.bench_function($name, |b| {
            b.iter_custom(|iters| {
                let mut memory = $mem0;
                let start = Instant::now();
                for k in 0..iters as usize {
                    let (t, r, m) = &samples[k % samples.len()];
                    // Restart the sequence at the wrap so the times stay increasing.
                    if k % samples.len() == 0 {
                        memory = $mem0;
                    }
                    let (out, next) = law.compute(&memory, *t, r, m).unwrap();
                    black_box(&out);
                    memory = next;
                }
                start.elapsed()
            })
        });
    }};
}

fn controllers(c: &mut Criterion) {
    let hp = HydraulicParams::default();
    let nominal = NominalHydraulics::new(&hp).unwrap();
    let mechanics = Mechanics::new(Geometry::default(), MassProperties::default()).unwrap();
    let joints = mechanics.joints;
    let samples = samples();
    let m0 = samples[0].2;

    let aflc = Aflc::new(AflcParams::new(joints, nominal));
    let pdfc = Pdfc::new(PdfcParams::new(joints, nominal, Friction::new(&hp)));
    let tfl = Tfl::new(TflParams::new(mechanics, nominal, Friction::new(&hp)));
    bench_law!(c, "AFLC sample", aflc, aflc.memory_at_rest(&m0), &samples);
    bench_law!(c, "PDFC sample", pdfc, pdfc.memory_at_rest(&m0), &samples);
    bench_law!(c, "TFL sample", tfl, tfl.memory_at_rest(&m0).unwrap(), &samples);
}

/// The ratio from a direct measurement (criterion reports each law on its own): median of
/// 15 runs of 1000 samples each, interleaved so the machine's load hits both alike.
fn ratio() {
    let hp = HydraulicParams::default();
    let nominal = NominalHydraulics::new(&hp).unwrap();
    let mechanics = Mechanics::new(Geometry::default(), MassProperties::default()).unwrap();
    let samples = samples();
    let m0 = samples[0].2;
    let aflc = Aflc::new(AflcParams::new(mechanics.joints, nominal));
    let tfl = Tfl::new(TflParams::new(mechanics, nominal, Friction::new(&hp)));
    let (mut ta, mut tt) = (Vec::new(), Vec::new());
    for _ in 0..15 {
        let mut mem = aflc.memory_at_rest(&m0);
        let start = Instant::now();
        for (t, r, m) in &samples {
            let (out, next) = aflc.compute(&mem, *t, r, m).unwrap();
            black_box(&out);
            mem = next;
        }
        ta.push(start.elapsed());
        let mut mem = tfl.memory_at_rest(&m0).unwrap();
        let start = Instant::now();
        for (t, r, m) in &samples {
            let (out, next) = tfl.compute(&mem, *t, r, m).unwrap();
            black_box(&out);
            mem = next;
        }
        tt.push(start.elapsed());
    }
    let median = |v: &mut Vec<Duration>| {
        v.sort();
        v[v.len() / 2].as_secs_f64() / samples.len() as f64
    };
    let (a, t) = (median(&mut ta), median(&mut tt));
    println!("per 1 ms sample (median of 15 x 1000): AFLC {:.3} us, TFL {:.3} us, AFLC/TFL = {:.3}", a * 1e6, t * 1e6, a / t);
}

criterion_group!(benches, controllers);

fn main() {
    benches();
    ratio();
    Criterion::default().configure_from_args().final_summary();
}
