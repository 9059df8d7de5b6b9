//! Closed loop, Rust side, no FMI: the plant (`physics::plant`, its own integrator) and
//! each controller sampled at 1 ms, on the paper's six single-DOF tests (MODEL.md
//! section 6). The master is Gauss–Seidel: at each sample the controller reads the plant's
//! sensors at t, its command is held over [t, t + 1 ms).
//!
//! Measured: phase lag and amplitude ratio of the driven DOF of the true pose at the drive
//! frequency, by a DFT over the 2 s window [1 s, 3 s) (whole periods of all six tests),
//! after a 0.5 s fade-in and 0.5 s of settling. Run with `--nocapture` for the table.

use std::f64::consts::PI;
use std::sync::OnceLock;

use nalgebra::Vector6;
use stewart::analysis::{response, Response};
use stewart::control::{Measurement, Reference, Sampled};
use stewart::models::{controller, ControllerEntry, CONTROLLERS};
use stewart::physics::mechanics::PoseState;
use stewart::physics::plant::integrator::{advance, Settings, Stepper, DEFAULT_FIXED_STEP};
use stewart::physics::plant::{leg_state, Flat, Inputs, Plant, PlantParams, PlantState};
use stewart::signals::FadedSinusoid;

const DT: f64 = 1e-3;
const RAMP: f64 = 0.5;
const WINDOW_START: f64 = 1.0;
const WINDOW: f64 = 2.0;

/// The paper's six tests: (name, DOF index, amplitude in m or rad, frequency in Hz).
const CASES: [(&str, usize, f64, f64); 6] = [
    ("surge 10 mm/2.5 Hz", 0, 0.010, 2.5),
    ("sway 10 mm/1 Hz", 1, 0.010, 1.0),
    ("heave 10 mm/3 Hz", 2, 0.010, 3.0),
    ("roll 5°/1.5 Hz", 3, 5.0 * PI / 180.0, 1.5),
    ("pitch 2°/1 Hz", 4, 2.0 * PI / 180.0, 1.0),
    ("yaw 5°/2 Hz", 5, 5.0 * PI / 180.0, 2.0),
];

/// A controller of the registry (`stewart::models::CONTROLLERS`) as its FMU builds it,
/// with some of its FMU parameters changed.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Variant {
    label: &'static str,
    controller: &'static str,
    set: &'static [(&'static str, Setting)],
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Setting {
    To(f64),
    /// The FMU's start value times this.
    Times(f64),
}
use Setting::{Times, To};

impl Variant {
    /// Every registered controller at its defaults.
    const fn defaults(c: &'static ControllerEntry) -> Self {
        Variant { label: c.name, controller: c.name, set: &[] }
    }

    fn entry(&self) -> &'static ControllerEntry {
        controller(self.controller).unwrap_or_else(|| panic!("no controller {} registered", self.controller))
    }

    /// The law, its memory to be taken at the first sample (as the FMU does).
    fn law(&self) -> Box<dyn Sampled> {
        let entry = self.entry();
        let set: Vec<(&str, f64)> = self
            .set
            .iter()
            .map(|&(name, s)| match s {
                To(v) => (name, v),
                Times(f) => (name, entry.start(name).unwrap_or_else(|| panic!("{}: no {name}", entry.name)) * f),
            })
            .collect();
        (entry.law)(&set).unwrap_or_else(|e| panic!("{}: {}", self.label, e.message))
    }
}

fn measure(plant: &Plant, y: &Flat) -> Measurement {
    let obs = plant.observe(y, &Inputs::hydraulic([0.0; 6])).unwrap();
    Measurement {
        length: obs.lengths,
        p_a: std::array::from_fn(|i| leg_state(y, i).p_a),
        p_b: std::array::from_fn(|i| leg_state(y, i).p_b),
    }
}

/// One closed-loop run: the response of the driven DOF, the largest leg error in the
/// window, and the largest desired leg rate `|l̇_d|` in the window (for the derived bound).
fn run(case: usize, variant: Variant) -> (Response, f64, f64) {
    run_integrated(case, variant, Settings::default())
}

/// [`run`] with the plant integrated by `settings` (the real-time mode, say).
fn run_integrated(case: usize, variant: Variant, settings: Settings) -> (Response, f64, f64) {
    let (_, dof, amplitude, frequency) = CASES[case];
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let mut law = variant.law();
    let signal = FadedSinusoid { amplitude, frequency, phase: 0.0, offset: 0.0, ramp_time: RAMP };
    let mut stepper = Stepper::default();
    let n = ((WINDOW_START + WINDOW) / DT).round() as usize;
    let first = (WINDOW_START / DT).round() as usize;
    let (mut wanted, mut got) = (Vec::new(), Vec::new());
    let mut worst = 0.0f64;
    let mut fastest = 0.0f64;
    let mut l_d_prev: Option<[f64; 6]> = None;
    for k in 0..n {
        let t = k as f64 * DT;
        let s = signal.sample(t);
        let mut r = Reference::home();
        r.pose[dof] = s.value;
        r.pose_dot[dof] = s.rate;
        r.pose_ddot[dof] = s.acceleration;
        let m = measure(&plant, &y);
        if k >= first {
            let pose = PlantState::from_flat(&y).unwrap().pose.pose();
            wanted.push(s.value);
            got.push(pose[dof]);
            let l_d = plant.mechanics.joints.inverse_kinematics(&PoseState::from_pose(&r.pose).unwrap()).unwrap().lengths();
            for i in 0..6 {
                worst = worst.max((l_d[i] - m.length[i]).abs());
                if let Some(prev) = l_d_prev {
                    fastest = fastest.max((l_d[i] - prev[i]).abs() / DT);
                }
            }
            l_d_prev = Some(l_d);
        }
        let u = law.sample(t, &r, &m).unwrap_or_else(|e| panic!("{} {}: t = {t}: {e}", CASES[case].0, variant.label)).u;
        advance(&plant, &mut y, &Inputs::hydraulic(u), DT, &settings, &mut stepper)
            .unwrap_or_else(|e| panic!("{} {}: plant failed at t = {t}: {e}", CASES[case].0, variant.label));
    }
    let resp = response(&wanted, &got, WINDOW_START, DT, frequency).expect("whole periods");
    (resp, worst, fastest)
}

/// AFLC with the time-delay estimate of `H`, exact and with a ±20 % error of its `k_q`, and
/// the pressure form with +20 %.
const AFLC_TDE: Variant = Variant { label: "AFLC TDE", controller: "AFLC", set: &[("H_form", To(1.0))] };
const AFLC_TDE_KQ_UP: Variant = Variant { label: "AFLC TDE k_q x1.2", controller: "AFLC", set: &[("H_form", To(1.0)), ("k_q", Times(1.2))] };
const AFLC_TDE_KQ_DOWN: Variant = Variant { label: "AFLC TDE k_q x0.8", controller: "AFLC", set: &[("H_form", To(1.0)), ("k_q", Times(0.8))] };
const AFLC_KQ_UP: Variant = Variant { label: "AFLC k_q x1.2", controller: "AFLC", set: &[("k_q", Times(1.2))] };

/// Every registered controller at its defaults (AFLC in the paper's pressure form), then
/// the AFLC variants.
fn variants() -> Vec<Variant> {
    CONTROLLERS.iter().map(Variant::defaults).chain([AFLC_TDE, AFLC_TDE_KQ_UP, AFLC_TDE_KQ_DOWN, AFLC_KQ_UP]).collect()
}

/// Every (case, variant) once, in parallel over the cases; printed as a table.
fn table() -> &'static Vec<Vec<(Response, f64, f64)>> {
    static TABLE: OnceLock<Vec<Vec<(Response, f64, f64)>>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let rows: Vec<Vec<(Response, f64, f64)>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..CASES.len())
                .map(|c| s.spawn(move || variants().into_iter().map(|v| run(c, v)).collect::<Vec<_>>()))
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        println!("phase lag (deg) / amplitude ratio (dB) / max leg error (mm), 1 ms, Gauss-Seidel:");
        println!("{:<20} {}", "test", variants().iter().map(|v| format!("{:>24}", v.label)).collect::<String>());
        for (c, row) in rows.iter().enumerate() {
            let cells: String =
                row.iter().map(|(r, e, _)| format!("{:>24}", format!("{:.2}° {:+.2}dB {:.2}", r.lag_deg, r.gain_db, e * 1e3))).collect();
            println!("{:<20} {cells}", CASES[c].0);
        }
        rows
    })
}

fn col(label: &str) -> usize {
    variants().iter().position(|v| v.label == label).unwrap_or_else(|| panic!("no variant {label}"))
}

/// The real-time mode (fixed ROS34PW2 steps of `DEFAULT_FIXED_STEP`) on the paper's six
/// tests, every registered controller at its defaults: lag and fading of the driven DOF
/// within 0.1° and 0.02 dB of the adaptive integration's (the real-time mode's accuracy
/// target; the table is in docs/PERFORMANCE.md).
#[test]
fn the_real_time_mode_keeps_the_protocols_lag_and_fading() {
    let adaptive = table();
    let fixed = Settings { fixed_step: Some(DEFAULT_FIXED_STEP), ..Settings::default() };
    let rows: Vec<Vec<(Response, f64, f64)>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..CASES.len())
            .map(|c| s.spawn(move || CONTROLLERS.iter().map(|e| run_integrated(c, Variant::defaults(e), fixed)).collect::<Vec<_>>()))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    println!("real-time mode (h_fixed = {} ms) minus adaptive: lag (deg) / gain (dB) / max leg error (mm)", DEFAULT_FIXED_STEP * 1e3);
    let (mut worst_lag, mut worst_gain) = (0.0f64, 0.0f64);
    for (c, row) in rows.iter().enumerate() {
        let mut cells = String::new();
        for (e, (r, err, _)) in CONTROLLERS.iter().zip(row) {
            let (a, a_err, _) = &adaptive[c][col(e.name)];
            let (d_lag, d_gain) = (r.lag_deg - a.lag_deg, r.gain_db - a.gain_db);
            worst_lag = worst_lag.max(d_lag.abs());
            worst_gain = worst_gain.max(d_gain.abs());
            cells += &format!("  {}: {:+.4}° {:+.5}dB {:+.4}mm", e.name, d_lag, d_gain, (err - a_err) * 1e3);
        }
        println!("{:<20}{cells}", CASES[c].0);
    }
    println!("worst: {worst_lag:.4}° {worst_gain:.5} dB");
    assert!(worst_lag <= 0.1, "lag differs by {worst_lag}° (bound 0.1°)");
    assert!(worst_gain <= 0.02, "gain differs by {worst_gain} dB (bound 0.02 dB)");
}

#[test]
fn aflc_has_less_phase_lag_than_pdfc_on_all_six_tests() {
    let t = table();
    for (c, row) in t.iter().enumerate() {
        let (pd, af) = (row[col("PDFC")].0, row[col("AFLC")].0);
        println!("{}: PDFC {:.2}°, AFLC {:.2}° (margin {:.2}°)", CASES[c].0, pd.lag_deg, af.lag_deg, pd.lag_deg - af.lag_deg);
        assert!(af.lag_deg < pd.lag_deg, "{}: AFLC {af:?} vs PDFC {pd:?}", CASES[c].0);
    }
}

/// Issue 4's requirement, at the defaults (which include the H low-pass and the active
/// damping of `control::aflc`; without the damping, the 2 Hz low-pass stability needs makes
/// this fail by ≈ 6.5°). Both signs of the error.
#[test]
fn aflc_time_delay_form_keeps_its_lag_within_2_deg_under_a_20_percent_k_q_error() {
    let t = table();
    for (c, row) in t.iter().enumerate() {
        let exact = row[col(AFLC_TDE.label)].0.lag_deg;
        for (s, v) in [(1.2, AFLC_TDE_KQ_UP), (0.8, AFLC_TDE_KQ_DOWN)] {
            let off = row[col(v.label)].0.lag_deg;
            println!("{}: TDE lag {exact:.2}° exact, {off:.2}° with k_q x {s} (diff {:.2}°)", CASES[c].0, off - exact);
            assert!((off - exact).abs() < 2.0, "{}: k_q x {s}: {off:.2}° vs {exact:.2}°", CASES[c].0);
        }
    }
}

/// Gain scan used to tune the defaults, for any registered controller:
/// `CONTROLLER=PDFC GAIN=K_p GAINS="5 10 15 20 30 40" SET="K_d=0.05" cargo test --release
/// --test closed_loop -- --ignored --nocapture scan` (GAIN, SET: FMU parameter names; SET
/// holds the other changes, e.g. `H_form=1 K_pf=0` for AFLC, `K_p=900 K_d=60` for TFL).
#[test]
#[ignore]
fn scan() {
    let var = |k: &str, default: &str| std::env::var(k).unwrap_or(default.into());
    let controller: &'static str = var("CONTROLLER", "PDFC").leak();
    let gain: &'static str = var("GAIN", "K_p").leak();
    let gains: Vec<f64> = var("GAINS", "5 10 15 20 30 40").split_whitespace().map(|g| g.parse().unwrap()).collect();
    let fixed: Vec<(&'static str, Setting)> = var("SET", "")
        .split_whitespace()
        .map(|kv| {
            let (k, v) = kv.split_once('=').expect("SET is name=value ...");
            (&*k.to_string().leak(), To(v.parse().unwrap()))
        })
        .collect();
    let variant = |g: f64| {
        let set: Vec<(&'static str, Setting)> = fixed.iter().copied().chain([(gain, To(g))]).collect();
        Variant { label: controller, controller, set: set.leak() }
    };
    let variants: Vec<Variant> = gains.iter().map(|&g| variant(g)).collect();
    std::thread::scope(|s| {
        let hs: Vec<_> = (0..CASES.len()).map(|c| { let variants = variants.clone(); s.spawn(move || {
            variants.into_iter().map(|v| run(c, v)).collect::<Vec<_>>()
        })}).collect();
        for (c, h) in hs.into_iter().enumerate() {
            let row = h.join().unwrap();
            let cells: String = row.iter().zip(&gains).map(|((r, e, _), g)| format!("  {gain}={g}: {:.1}° {:+.2}dB {:.2}mm", r.lag_deg, r.gain_db, e * 1e3)).collect();
            println!("{:<20}{cells}", CASES[c].0);
        }
    });
}

/// Relative error of the first harmonic, `|1 − G e^{−jφ}|`: amplitude and phase in one number.
fn harmonic_error(r: &Response) -> f64 {
    let g = 10f64.powf(r.gain_db / 20.0);
    let phi = r.lag_deg.to_radians();
    (1.0 - g * phi.cos()).hypot(g * phi.sin())
}

/// TFL against the other two laws at their defaults (AFLC in the paper's pressure form), by
/// the first-harmonic error. (The time-delay AFLC with damping comes close: it is printed,
/// not asserted; it is ahead on heave, roll and pitch, e.g. heave 0.037 vs 0.049.)
#[test]
fn tfl_with_the_exact_model_tracks_best_of_the_three() {
    let t = table();
    for (c, row) in t.iter().enumerate() {
        let tfl = harmonic_error(&row[col("TFL")].0);
        for v in ["PDFC", "AFLC", AFLC_TDE.label] {
            let other = harmonic_error(&row[col(v)].0);
            println!("{}: harmonic error TFL {tfl:.4} vs {v} {other:.4}", CASES[c].0);
            if v != AFLC_TDE.label {
                assert!(tfl < other, "{}: TFL {tfl:.4} vs {v} {other:.4}", CASES[c].0);
            }
        }
    }
}

/// The slowest velocity loop any of the three laws closes: the P part `K_p e` (`K_p = K_p1
/// = 20 /s`) through the nominal `A1/k_q`, where the plant's retracting flow gain is only
/// `√n` of the nominal extending `k_q` (MODEL.md section 5), so the loop gain can be as low
/// as `K = K_p √n ≈ 13.9 /s`. A stable loop of that gain with no feed-forward (PDFC) follows
/// a leg rate `l̇_d` with a velocity error `e ≤ |l̇_d| / K` (a first-order loop's error at
/// `ω` is `|l̇_d| / √(ω² + K²)`, less); feed-forward (AFLC, TFL) only reduces it. The load
/// pressure changes the drop the gain depends on by `|p_L| / (n p_s)` at most; with the
/// holding and friction pressures (< 0.5 MPa, `n p_s` = 3.5 MPa) that is < 15 %, < 7 % on the
/// root: the bound allows 10 %.
fn stable_leg_error_bound(fastest_leg_rate: f64) -> f64 {
    let n: f64 = 0.0015 / 0.0031;
    let k = stewart::control::pdfc::DEFAULT_K_P * n.sqrt();
    1.10 * fastest_leg_rate / k
}

/// The paper's amplitude claim for AFLC (≤ 0.88 dB of fading) and every run stable: the
/// worst leg error in the window within the velocity-loop bound above (derived, per test,
/// from the fastest desired leg rate: 30 mm on roll, 2–13 mm on the linear tests).
#[test]
fn all_three_stay_stable_and_aflc_fades_less_than_the_papers_maximum() {
    let t = table();
    for (c, row) in t.iter().enumerate() {
        // Every registered controller at its defaults, and AFLC's time-delay form.
        for v in CONTROLLERS.iter().map(|c| c.name).chain([AFLC_TDE.label]) {
            let (r, err, fastest) = row[col(v)];
            let bound = stable_leg_error_bound(fastest);
            println!("{} {v}: worst leg error {:.2} mm, bound {:.2} mm", CASES[c].0, err * 1e3, bound * 1e3);
            assert!(err < bound, "{} {v}: worst leg error {:.2} mm, bound {:.2} mm", CASES[c].0, err * 1e3, bound * 1e3);
            if v == "AFLC" {
                assert!(r.gain_db > -0.88 && r.gain_db < 0.88, "{} {v}: {:.2} dB", CASES[c].0, r.gain_db);
            }
        }
    }
}

/// The checked-in reference results, `tests/reference/results.json`.
const RESULTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/results.json");
/// The reference keeps three decimals of each figure (degrees, dB).
const RESULTS_DECIMALS: i32 = 3;

fn rounded(x: f64) -> f64 {
    let scale = 10f64.powi(RESULTS_DECIMALS);
    (x * scale).round() / scale
}

/// The reference results are this experiment: lag and gain of the driven DOF per test and
/// registered controller (at its defaults; AFLC in the paper's pressure form), to the
/// file's three decimals, so a single changed digit fails. The README's and
/// docs/RESULTS.md's results tables are rendered from that file (`python3
/// scripts/results.py`; `--check` fails when they are stale), not parsed here. The main
/// job's fmpy master runs the same FMUs in the same order and agrees with these figures to
/// about 0.02° and 0.002 dB (its DFT window is whole periods after 1 s of its run). After
/// a change that moves a figure: `STEWART_WRITE_RESULTS=1 cargo test --release --test
/// closed_loop reference`, then `python3 scripts/results.py`.
#[test]
fn the_reference_results_are_this_experiment() {
    let text = std::fs::read_to_string(RESULTS).unwrap_or_else(|e| panic!("{RESULTS}: {e}"));
    let mut reference: serde_json::Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{RESULTS}: {e}"));
    let t = table();
    let figures = |name: &str, f: &dyn Fn(&Response) -> f64| -> Vec<f64> { t.iter().map(|row| rounded(f(&row[col(name)].0))).collect() };
    if std::env::var_os("STEWART_WRITE_RESULTS").is_some() {
        let experiment = &mut reference["experiment"];
        experiment["tests"] = serde_json::json!(CASES.iter().map(|c| c.0).collect::<Vec<_>>());
        for name in CONTROLLERS.iter().map(|c| c.name) {
            experiment["lag_deg"][name] = serde_json::json!(figures(name, &|r| r.lag_deg));
            experiment["gain_db"][name] = serde_json::json!(figures(name, &|r| r.gain_db));
        }
        std::fs::write(RESULTS, serde_json::to_string_pretty(&reference).unwrap() + "\n").unwrap();
        println!("wrote {RESULTS}: now run python3 scripts/results.py");
    }
    let experiment = &reference["experiment"];
    let tests: Vec<&str> = experiment["tests"].as_array().expect("experiment.tests").iter().map(|v| v.as_str().unwrap()).collect();
    assert_eq!(tests, CASES.iter().map(|c| c.0).collect::<Vec<_>>(), "{RESULTS}: the tests are not this file's");
    let half_unit = 0.5 * 10f64.powi(-RESULTS_DECIMALS) + 1e-12;
    for name in CONTROLLERS.iter().map(|c| c.name) {
        for (what, f) in [("lag_deg", &(|r: &Response| r.lag_deg) as &dyn Fn(&Response) -> f64), ("gain_db", &|r: &Response| r.gain_db)] {
            let shown = experiment[what][name].as_array().unwrap_or_else(|| panic!("{RESULTS}: no experiment.{what}.{name}"));
            assert_eq!(shown.len(), CASES.len(), "{RESULTS}: experiment.{what}.{name} needs one figure per test");
            for (c, row) in t.iter().enumerate() {
                let computed = f(&row[col(name)].0);
                let shown = shown[c].as_f64().unwrap();
                println!("{name} {} {what}: reference {shown}, computed {computed:.4}", CASES[c].0);
                assert!(
                    (shown - computed).abs() <= half_unit,
                    "{name} {} {what}: the reference says {shown}, this experiment gives {computed:.4}: \
                     STEWART_WRITE_RESULTS=1 cargo test --release --test closed_loop reference, then python3 scripts/results.py",
                    CASES[c].0
                );
            }
        }
    }
}

/// Records one closed-loop run's chamber pressures and commands for an outside analysis
/// (the health verdict of `python/stewart_cosim/health.py`, applied to the Rust loop):
/// `CONTROLLER=TFL SET="K_f=150" STEP=0.5e-3 PROBE=/tmp/probe cargo test --release --test
/// closed_loop -- --ignored --nocapture probe` writes `PROBE_<case>.csv` (time, reference and
/// pose of the driven DOF, pA[1..6], pB[1..6], u[1..6]) for each of the six tests;
/// `FREQ=4` drives each at that frequency instead, with the sweep's amplitude (the paper's
/// up to its frequency, then falling as 1/f).
#[test]
#[ignore]
fn probe() {
    let var = |k: &str, default: &str| std::env::var(k).unwrap_or(default.into());
    let controller: &'static str = var("CONTROLLER", "TFL").leak();
    let step: f64 = var("STEP", "1e-3").parse().unwrap();
    let prefix = var("PROBE", "/tmp/probe");
    let set: Vec<(&'static str, Setting)> = var("SET", "")
        .split_whitespace()
        .map(|kv| {
            let (k, v) = kv.split_once('=').expect("SET is name=value ...");
            (&*k.to_string().leak(), To(v.parse().unwrap()))
        })
        .collect();
    let variant = Variant { label: controller, controller, set: set.leak() };
    std::thread::scope(|s| {
        for case in 0..CASES.len() {
            let prefix = prefix.clone();
            s.spawn(move || {
                let (_, dof, a0, f0) = CASES[case];
                let (amplitude, frequency) = match std::env::var("FREQ") {
                    Ok(f) => {
                        let f: f64 = f.parse().unwrap();
                        (a0 * (f0 / f).min(1.0), f)
                    }
                    Err(_) => (a0, f0),
                };
                let plant = Plant::new(&PlantParams::default()).unwrap();
                let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
                let mut law = variant.law();
                let signal = FadedSinusoid { amplitude, frequency, phase: 0.0, offset: 0.0, ramp_time: RAMP };
                let settings = Settings::default();
                let mut stepper = Stepper::default();
                let n = ((WINDOW_START + WINDOW) / step).round() as usize;
                let mut out = String::from("time,ref,pose");
                for s in ["pA", "pB", "u"] {
                    for i in 1..=6 {
                        out += &format!(",{s}[{i}]");
                    }
                }
                out += "\n";
                for k in 0..n {
                    let t = k as f64 * step;
                    let sm = signal.sample(t);
                    let mut r = Reference::home();
                    r.pose[dof] = sm.value;
                    r.pose_dot[dof] = sm.rate;
                    r.pose_ddot[dof] = sm.acceleration;
                    let m = measure(&plant, &y);
                    let u = law.sample(t, &r, &m).unwrap().u;
                    let pose = PlantState::from_flat(&y).unwrap().pose.pose();
                    out += &format!("{t},{},{}", sm.value, pose[dof]);
                    for v in m.p_a.iter().chain(&m.p_b).chain(&u) {
                        out += &format!(",{v}");
                    }
                    out += "\n";
                    if advance(&plant, &mut y, &Inputs::hydraulic(u), step, &settings, &mut stepper).is_err() {
                        break;
                    }
                }
                std::fs::write(format!("{prefix}_{case}.csv"), out).unwrap();
            });
        }
    });
}
