//! Our 13-body machine and one force-mode run of it, as JSON on stdout: what
//! `benches/force_vs_mujoco.py` builds the same machine in MuJoCo from and compares
//! against (`bash scripts/bench_mujoco.sh`).
//!
//! ```sh
//! cargo bench --bench force_machine -- --json   # default parameters, the `force` scenario of benches/scenarios.rs
//! ```
//!
//! (Without `--json`, as in a plain `cargo bench`, it says only what it is for.)
//!
//! Printed: joint positions (upper `a_i` in U relative to the platform COM, lower `b_i`
//! in L), `l0`, stroke, mass properties, the end-stop cushion, the static holding forces
//! at home, and the run at the physics level (`advance` at 1 ms steps, what `doStep`
//! calls): every step's heave `c_z` and leg lengths, under the scenario's forces (the
//! static holding forces plus 50 N at 5 Hz, phase `i` rad on leg `i`) and under the
//! static forces alone.

use std::f64::consts::TAU;
use std::fmt::Write;

use nalgebra::Vector6;
use stewart::physics::mechanics::PoseState;
use stewart::physics::plant::integrator::{advance, Settings, Stepper};
use stewart::physics::plant::{Inputs, Plant, PlantParams};

const DT: f64 = 1e-3;
const STEPS: usize = 2000;

fn array(v: impl IntoIterator<Item = f64>) -> String {
    let items: Vec<String> = v.into_iter().map(|x| format!("{x:e}")).collect();
    format!("[{}]", items.join(","))
}

/// Heave and leg lengths after each of `STEPS` 1 ms steps under `force(t)`.
fn run(plant: &Plant, force: impl Fn(f64) -> [f64; 6]) -> (Vec<f64>, Vec<[f64; 6]>) {
    let settings = Settings::default();
    let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let mut stepper = Stepper::default();
    let (mut heave, mut lengths) = (vec![], vec![]);
    for k in 0..STEPS {
        let inputs = Inputs::force(force(k as f64 * DT));
        advance(plant, &mut y, &inputs, DT, &settings, &mut stepper).unwrap();
        heave.push(y[2]);
        lengths.push(plant.observe(&y, &inputs).unwrap().lengths);
    }
    (heave, lengths)
}

fn main() {
    if !std::env::args().any(|a| a == "--json") {
        println!("force_machine: our machine and force-mode run as JSON for benches/force_vs_mujoco.py; pass --json (scripts/bench_mujoco.sh does)");
        return;
    }
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let mech = &plant.mechanics;
    let (joints, m, cyl) = (&mech.joints, &mech.mass, &plant.leg.cylinder);
    let static_forces = mech.static_leg_forces(&PoseState::home()).unwrap();
    let scenario = |t: f64| -> [f64; 6] { std::array::from_fn(|i| static_forces[i] + 50.0 * (TAU * 5.0 * t + i as f64).cos()) };

    let mut out = String::from("{\n");
    let vectors = |v: &[nalgebra::Vector3<f64>; 6]| format!("[{}]", v.iter().map(|p| array(p.iter().copied())).collect::<Vec<_>>().join(","));
    writeln!(out, "\"upper\": {},", vectors(&joints.upper)).unwrap();
    writeln!(out, "\"lower\": {},", vectors(&joints.lower)).unwrap();
    writeln!(out, "\"l0\": {:e}, \"stroke\": {:e},", joints.l0, joints.stroke).unwrap();
    writeln!(
        out,
        "\"m_p\": {:e}, \"i_p\": {}, \"m_a\": {:e}, \"e_a\": {:e}, \"i_a\": {}, \"m_b\": {:e}, \"e_b\": {:e}, \"i_b\": {},",
        m.m_p,
        array(m.i_p),
        m.m_a,
        m.e_a,
        array(m.i_a),
        m.m_b,
        m.e_b,
        array(m.i_b)
    )
    .unwrap();
    writeln!(out, "\"gravity\": {},", array(m.gravity.iter().copied())).unwrap();
    writeln!(out, "\"k_stop\": {:e}, \"c_stop\": {:e}, \"stop_damping_depth\": {:e},", cyl.k_stop, cyl.c_stop, cyl.stop_damping_depth).unwrap();
    writeln!(out, "\"static_forces\": {},", array(static_forces)).unwrap();
    writeln!(out, "\"dt\": {DT:e}, \"steps\": {STEPS},").unwrap();
    for (name, (heave, lengths)) in [("scenario", run(&plant, scenario)), ("static", run(&plant, |_| static_forces))] {
        let lengths: Vec<String> = lengths.iter().map(|l| array(*l)).collect();
        writeln!(out, "\"{name}\": {{\"heave\": {}, \"lengths\": [{}]}},", array(heave), lengths.join(",")).unwrap();
    }
    writeln!(out, "\"settings\": \"{:?}\"", Settings::default()).unwrap();
    out.push('}');
    println!("{out}");
}
