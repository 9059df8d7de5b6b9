//! The one-FMU loop's own cost: `StewartLoop_<CTRL>` over a 3 s heave run in a single
//! `do_step(0, 3)` (3000 inner steps of 1 ms), against the same three models stepped by
//! hand in the same Gauss–Seidel order with bare copies between them (the least any
//! composition does). The difference per inner step is the loop's overhead: its range
//! checks on every value passed, the time grid, and its outputs.
//!
//! ```sh
//! cargo bench --bench loop_overhead                    # criterion medians, then the overhead per step
//! cargo bench --bench loop_overhead -- once loop AFLC   # one run, for callgrind (also: once models TFL)
//! ```
//!
//! Both sides are checked to give the same heave bit for bit before anything is timed.

use std::hint::black_box;

use criterion::Criterion;
use stewart::fmi::logging::NoSink;
use stewart::fmi::{Logger, Model, RealArray, Values, Variable};
use stewart::fmi::Definition;
use stewart::models::{Aflc, Pdfc, StewartLoop, StewartPlatform, Tfl, Trajectory};

type LoopAflc = StewartLoop<stewart::control::Aflc>;
type LoopPdfc = StewartLoop<stewart::control::Pdfc>;
type LoopTfl = StewartLoop<stewart::control::Tfl>;

const STOP: f64 = 3.0;
const H_NS: i64 = 1_000_000;
const N: i64 = 3000;

fn array(variables: &[Variable], name: &str) -> RealArray {
    let first = variables.iter().find(|v| v.name == format!("{name}[1]")).unwrap_or_else(|| panic!("no {name}"));
    RealArray { first_slot: first.slot, first_value_reference: first.value_reference, len: 6 }
}

fn real(variables: &[Variable], values: &mut Values, name: &str, x: f64) {
    let v = variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}"));
    values.real[v.slot] = x;
}

fn log() -> Logger {
    Logger::new(Box::new(NoSink), false)
}

/// The loop model, initialized at t = 0 with its defaults (the paper's heave test).
fn loop_model<M: Model>() -> (Definition<M>, M, Values) {
    let def = Definition::<M>::table();
    let mut values = Values::from_start(&def.variables);
    let model = M::initialize(&def.io, &mut values, 0.0, &log()).unwrap();
    (def, model, values)
}

fn run_loop<M: Model>(def: &Definition<M>, mut model: M, mut values: Values) -> f64 {
    model.do_step(&def.io, &mut values, 0.0, STOP, &log()).unwrap();
    values.real[array(&def.variables, "pose").first_slot + 2]
}

/// The three models by hand: Trajectory → controller `C` → plant, as the loop steps them.
struct ByHand<C: Model> {
    trajectory: (Definition<Trajectory>, Trajectory, Values),
    controller: (Definition<C>, C, Values),
    plant: (Definition<StewartPlatform>, StewartPlatform, Values),
    wires: Vec<(usize, RealArray, usize, RealArray)>,
}

fn initialized<M: Model>(set: &[(&str, f64)]) -> (Definition<M>, M, Values) {
    let def = Definition::<M>::table();
    let mut values = Values::from_start(&def.variables);
    for &(name, x) in set {
        real(&def.variables, &mut values, name, x);
    }
    let model = M::initialize(&def.io, &mut values, 0.0, &log()).unwrap();
    (def, model, values)
}

impl<C: Model> ByHand<C> {
    fn new() -> Self {
        let trajectory = initialized::<Trajectory>(&[("amplitude[3]", 0.010), ("frequency[3]", 3.0), ("ramp_time", 0.5)]);
        let plant = initialized::<StewartPlatform>(&[]);
        let controller = initialized::<C>(&[]);
        // (from part, from, to part, to): 0 trajectory, 1 controller, 2 plant.
        let mut wires = Vec::new();
        for n in ["pose_ref", "pose_ref_dot", "pose_ref_ddot"] {
            wires.push((0, array(&trajectory.0.variables, n), 1, array(&controller.0.variables, n)));
        }
        for n in ["length", "pA", "pB"] {
            wires.push((2, array(&plant.0.variables, n), 1, array(&controller.0.variables, n)));
        }
        wires.push((1, array(&controller.0.variables, "u"), 2, array(&plant.0.variables, "u")));
        ByHand { trajectory, controller, plant, wires }
    }

    fn pass(&mut self, range: std::ops::Range<usize>) {
        for &(from, a, to, b) in &self.wires[range] {
            let src: [f64; 6] = [&self.trajectory.2, &self.controller.2, &self.plant.2][from].array(a);
            [&mut self.trajectory.2, &mut self.controller.2, &mut self.plant.2][to].set_array(b, &src);
        }
    }

    fn run(mut self) -> f64 {
        let log = log();
        for k in 0..N {
            let (t, next) = ((k * H_NS) as f64 / 1e9, ((k + 1) * H_NS) as f64 / 1e9);
            let h = next - t;
            self.pass(0..6);
            let (d, m, v) = &mut self.controller;
            m.do_step(&d.io, v, t, h, &log).unwrap();
            self.pass(6..7);
            let (d, m, v) = &mut self.plant;
            m.do_step(&d.io, v, t, h, &log).unwrap();
            let (d, m, v) = &mut self.trajectory;
            m.do_step(&d.io, v, t, h, &log).unwrap();
        }
        self.plant.2.real[array(&self.plant.0.variables, "pose").first_slot + 2]
    }
}

fn median_ns(c: &Criterion, id: &str) -> Option<f64> {
    let _ = c;
    let dir = std::env::var_os("CARGO_TARGET_DIR").map(std::path::PathBuf::from).unwrap_or_else(|| "target".into());
    let text = std::fs::read_to_string(dir.join("criterion").join(id).join("new/estimates.json")).ok()?;
    let at = text.find("\"median\"")?;
    let rest = &text[at..];
    let p = rest.find("\"point_estimate\":")? + "\"point_estimate\":".len();
    rest[p..].split([',', '}']).next()?.trim().parse().ok()
}

fn bench<L: Model, C: Model>(c: &mut Criterion, name: &str) -> (String, String) {
    let (def, model, values) = loop_model::<L>();
    assert_eq!(run_loop(&def, model.clone(), values.clone()).to_bits(), ByHand::<C>::new().run().to_bits(), "{name}: the loop is not the models' run");
    let mut group = c.benchmark_group(format!("loop_3s_{name}"));
    group.sample_size(10);
    group.bench_function("loop_one_do_step", |b| {
        b.iter_batched(|| (model.clone(), values.clone()), |(m, v)| black_box(run_loop(&def, m, v)), criterion::BatchSize::LargeInput)
    });
    group.bench_function("three_models_by_hand", |b| {
        b.iter_batched(ByHand::<C>::new, |r| black_box(r.run()), criterion::BatchSize::LargeInput)
    });
    group.finish();
    (format!("loop_3s_{name}/loop_one_do_step"), format!("loop_3s_{name}/three_models_by_hand"))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    if args.first().map(String::as_str) == Some("once") {
        let what = args.get(1).map(String::as_str).unwrap_or("loop");
        let ctrl = args.get(2).map(String::as_str).unwrap_or("AFLC");
        let z = match (what, ctrl) {
            ("loop", "AFLC") => { let (d, m, v) = loop_model::<LoopAflc>(); run_loop(&d, m, v) }
            ("loop", "PDFC") => { let (d, m, v) = loop_model::<LoopPdfc>(); run_loop(&d, m, v) }
            ("loop", "TFL") => { let (d, m, v) = loop_model::<LoopTfl>(); run_loop(&d, m, v) }
            ("models", "AFLC") => ByHand::<Aflc>::new().run(),
            ("models", "PDFC") => ByHand::<Pdfc>::new().run(),
            ("models", "TFL") => ByHand::<Tfl>::new().run(),
            _ => panic!("once loop|models AFLC|PDFC|TFL"),
        };
        println!("{what} {ctrl}: heave at 3 s {z:e}");
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    let ids = [bench::<LoopAflc, Aflc>(&mut c, "AFLC"), bench::<LoopPdfc, Pdfc>(&mut c, "PDFC"), bench::<LoopTfl, Tfl>(&mut c, "TFL")];
    c.final_summary();
    println!("\nthe loop's overhead per 1 ms inner step (criterion medians of a 3 s run in one do_step):");
    for (name, (with_loop, by_hand)) in ["AFLC", "PDFC", "TFL"].iter().zip(&ids) {
        if let (Some(a), Some(b)) = (median_ns(&c, with_loop), median_ns(&c, by_hand)) {
            println!("  {name}: loop {:.2} us, three models by hand {:.2} us, overhead {:+.3} us per step", a / 3e6, b / 3e6, (a - b) / 3e6);
        }
    }
}
