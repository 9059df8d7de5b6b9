//! The three control laws term by term, away from rest (issue 10, item 1).
//!
//! Every expected number here is worked out in this file from MODEL.md section 4 and the
//! default parameters of its section 5, not through the control module's own helpers:
//! the desired legs from `L_i = c + R a_i − b_i` with nalgebra's rotation and the angular
//! velocity of the Euler rates written out, the valve slopes from the orifice law, `C_v`,
//! `c_lc`, `c_lic` from their formulas, the filters from their difference equations.
//! (The joint positions `a_i`, `b_i` and, for TFL, the plant's forward dynamics are taken
//! from the mechanics, which have their own tests.)
//!
//! The controllers start from a hand-made memory: a previous sample with a non-zero
//! command on both valve branches, non-zero filtered rates and pressures, so that every
//! term (`k_c p_L`, `c_lc p_L`, `c_lic p_s`, `C_v ṗ_L`, `l̇_d`, `K_p1 e`, the switch factor
//! with both `|e|` and `|ė|`, the friction flow with its build-up, TFL's `M a`, `C q̄̇`,
//! `G`, the gains and `A1 l̇`) moves an asserted number by far more than its tolerance.

use nalgebra::{Rotation3, Vector3, Vector6};
use stewart::control::aflc::AflcMemory;
use stewart::control::pdfc::PdfcMemory;
use stewart::control::{
    Aflc, AflcParams, HForm, Measurement, Pdfc, PdfcParams, RateFilter, Reference, SensorMemory, Switch, Tfl, TflMemory,
    TflParams,
};
use stewart::physics::hydraulics::{Friction, HydraulicParams, NominalHydraulics};
use stewart::physics::mechanics::{Geometry, Joints, MassProperties, Mechanics, PoseState};
use stewart::models::CONTROLLERS;
use stewart::physics::plant::{Plant, PlantParams};

// ---- MODEL.md section 5 defaults, written out -------------------------------------------
const A1: f64 = 0.0031;
const A2: f64 = 0.0015;
const P_S: f64 = 7.3e6;
const BULK: f64 = 7.0e8;
const RHO: f64 = 870.0;
const C_D: f64 = 0.61;
const W: f64 = 0.0305;
const K_0: f64 = 1e-4;
const V_0: f64 = 1e-4;
const STROKE: f64 = 0.74;
const L0: f64 = 1.830;
const C_IP: f64 = 2e-13;
const U_MAX: f64 = 10.0;
const DT: f64 = 1e-3;

fn n() -> f64 {
    A2 / A1
}

/// Land drop of the branch the command is on: `p_s − p_L` extending, `n p_s + p_L` retracting.
fn land_drop(u: f64, p_l: f64) -> f64 {
    if u >= 0.0 {
        P_S - p_l
    } else {
        n() * P_S + p_l
    }
}

/// `k_q = k_0 C_d w √(2Δ/(ρ(1+n³)))` (MODEL.md section 4's orifice law).
fn k_q(u: f64, p_l: f64) -> f64 {
    K_0 * C_D * W * (2.0 * land_drop(u, p_l) / (RHO * (1.0 + n().powi(3)))).sqrt()
}

/// `k_c = −∂q_L/∂p_L = |q_L|/(2Δ)` at the (saturated) command `u`.
fn k_c(u: f64, p_l: f64) -> f64 {
    let u = u.clamp(-U_MAX, U_MAX);
    k_q(u, p_l) * u.abs() / (2.0 * land_drop(u, p_l))
}

/// `c_lc = (1+n) C_ip/(1+n³)` (`C_ep = 0`).
fn c_lc() -> f64 {
    (1.0 + n()) * C_IP / (1.0 + n().powi(3))
}

/// `c_lic`: `−n²(1−n²) C_ip/((1+n²)(1+n³))` extending, that over `n²` retracting.
fn c_lic(extending: bool) -> f64 {
    let n = n();
    let ext = -n * n * (1.0 - n * n) * C_IP / ((1.0 + n * n) * (1.0 + n.powi(3)));
    if extending {
        ext
    } else {
        ext / (n * n)
    }
}

/// `C_v = (V_A + n³ V_B)/((1+n²)(1+n³)E)` at leg length `l`.
fn c_v(l: f64) -> f64 {
    let x = l - (L0 - 0.5 * STROKE);
    let (v_a, v_b) = (V_0 + A1 * x, V_0 + A2 * (STROKE - x));
    let n = n();
    (v_a + n.powi(3) * v_b) / ((1.0 + n * n) * (1.0 + n.powi(3)) * BULK)
}

/// Eq (25): `H = [(k_c + c_lc) p_L + c_lic p_s + C_v ṗ_L]/A1` with `k_c` and the `c_lic`
/// branch at the command the valve was given.
fn eq25(u_prev: f64, p_l: f64, p_l_rate: f64, l: f64) -> f64 {
    ((k_c(u_prev, p_l) + c_lc()) * p_l + c_lic(u_prev >= 0.0) * P_S + c_v(l) * p_l_rate) / A1
}

/// Stribeck friction with the defaults `F_c 150, F_s 250, v_s 0.01, v_ε 1e-3, b 800`.
fn stribeck(v: f64) -> f64 {
    (150.0 + 100.0 * (-(v / 0.01).powi(2)).exp()) * (v / 1e-3).tanh() + 800.0 * v
}

/// Pole of a first-order low-pass at `f` Hz over one sample.
fn pole(f: f64) -> f64 {
    (-2.0 * std::f64::consts::PI * f * DT).exp()
}

fn rotation(pose: &[f64; 6]) -> Rotation3<f64> {
    // R = Rz(ψ) Ry(θ) Rx(φ), written as the product.
    Rotation3::from_axis_angle(&Vector3::z_axis(), pose[5])
        * Rotation3::from_axis_angle(&Vector3::y_axis(), pose[4])
        * Rotation3::from_axis_angle(&Vector3::x_axis(), pose[3])
}

/// `ω` (in L) of the Euler rates: `ψ̇ ẑ + Rz(ψ) θ̇ ŷ + Rz(ψ) Ry(θ) φ̇ x̂`.
fn omega(pose: &[f64; 6], rate: &[f64; 6]) -> Vector3<f64> {
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), pose[5]);
    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), pose[4]);
    Vector3::z() * rate[5] + rz * Vector3::y() * rate[4] + rz * ry * Vector3::x() * rate[3]
}

fn twist(pose: &[f64; 6], rate: &[f64; 6]) -> Vector6<f64> {
    let w = omega(pose, rate);
    Vector6::new(rate[0], rate[1], rate[2], w.x, w.y, w.z)
}

/// `l_i = |c + R a_i − b_i|` and `l̇_i = n_iᵀ (ċ + ω × R a_i)`.
fn legs(joints: &Joints, pose: &[f64; 6], rate: &[f64; 6]) -> ([f64; 6], [f64; 6]) {
    let r = rotation(pose);
    let c = Vector3::new(pose[0], pose[1], pose[2]);
    let t = twist(pose, rate);
    let (v, w) = (Vector3::new(t[0], t[1], t[2]), Vector3::new(t[3], t[4], t[5]));
    let mut length = [0.0; 6];
    let mut length_rate = [0.0; 6];
    for i in 0..6 {
        let ra = r * joints.upper[i];
        let leg = c + ra - joints.lower[i];
        length[i] = leg.norm();
        length_rate[i] = leg.dot(&(v + w.cross(&ra))) / length[i];
    }
    (length, length_rate)
}

fn joints() -> Joints {
    Geometry::default().joints().unwrap()
}

fn nominal() -> NominalHydraulics {
    NominalHydraulics::new(&HydraulicParams::default()).unwrap()
}

fn reference(pose: [f64; 6], rate: [f64; 6]) -> Reference {
    Reference { pose: Vector6::from(pose), pose_dot: Vector6::from(rate), pose_ddot: Vector6::zeros() }
}

/// A moving reference away from home (every DOF non-zero).
const REF_POSE: [f64; 6] = [0.004, -0.003, 0.006, 0.02, -0.015, 0.03];
const REF_RATE: [f64; 6] = [0.03, 0.02, -0.04, 0.1, 0.08, -0.12];

/// The previous sample (t = 0.5 s) as a hand-made memory: every leg a different command,
/// both branches, non-zero filtered rates.
const T_PREV: f64 = 0.5;
const U_PREV: [f64; 6] = [1.5, -2.0, 0.7, -0.4, 3.0, -1.2];
const L_RATE_PREV: [f64; 6] = [0.02, -0.015, 0.03, 0.01, -0.025, 0.005];
const P_A: [f64; 6] = [3.1e6, 2.6e6, 3.4e6, 2.9e6, 3.6e6, 2.8e6];
const P_B: [f64; 6] = [4.0e6, 3.7e6, 4.4e6, 3.9e6, 4.1e6, 3.5e6];
const P_L_RATE_PREV: [f64; 6] = [2.0e8, -1.5e8, 0.8e8, -3.0e8, 1.2e8, -0.6e8];

/// Measured lengths at the previous sample: near the reference's, each leg off by a
/// different error of both signs.
fn lengths_prev() -> [f64; 6] {
    let (l_d, _) = legs(&joints(), &REF_POSE, &REF_RATE);
    let offset = [1.2e-3, -0.8e-3, 2.0e-3, -1.5e-3, 0.5e-3, -2.2e-3];
    std::array::from_fn(|i| l_d[i] - offset[i])
}

fn sensors_prev() -> SensorMemory {
    let p_l = std::array::from_fn(|i| P_A[i] - n() * P_B[i]);
    SensorMemory {
        time: Some(T_PREV),
        length: lengths_prev(),
        length_rate: L_RATE_PREV,
        p_l,
        p_l_rate: P_L_RATE_PREV,
        u: U_PREV,
    }
}

/// The measurement one sample later: lengths moved by different amounts, pressures too.
fn measurement_now() -> Measurement {
    let l_prev = lengths_prev();
    let moved = [25e-6, -18e-6, 33e-6, 12e-6, -27e-6, 4e-6];
    let dp_a = [0.15e6, -0.1e6, 0.05e6, -0.2e6, 0.12e6, -0.04e6];
    let dp_b = [-0.05e6, 0.08e6, 0.02e6, 0.1e6, -0.03e6, 0.06e6];
    Measurement {
        length: std::array::from_fn(|i| l_prev[i] + moved[i]),
        p_a: std::array::from_fn(|i| P_A[i] + dp_a[i]),
        p_b: std::array::from_fn(|i| P_B[i] + dp_b[i]),
    }
}

fn close(what: &str, got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol, "{what}: got {got:.12e}, expected {want:.12e} (diff {:.3e})", got - want);
}

// ---- AFLC ---------------------------------------------------------------------------------

/// The AFLC law worked out by hand: one sample from `memory` with measurement `m`, at the
/// reference above, `dt` after the memory's sample. Returns the commands and the memory
/// a correct controller must leave (`H` of eq (25) at this sample, filter states).
struct AflcHand {
    u: [f64; 6],
    k: [f64; 6],
    h: [f64; 6],
    l_rate: [f64; 6],
    p_l_rate: [f64; 6],
    h_pressure: [f64; 6],
    h_filtered: [f64; 6],
    p_l_slow: [f64; 6],
}

#[derive(Clone, Copy)]
struct AflcSetup {
    h_form: HForm,
    /// `h_filter` corner (Hz; ∞ = the paper's bare `H`).
    h_corner: f64,
    /// `K_pf` ((m/s)/Pa; 0 = the paper's law).
    k_pf: f64,
    switch: Switch,
}

const PAPER: AflcSetup = AflcSetup {
    h_form: HForm::Pressure,
    h_corner: f64::INFINITY,
    k_pf: 0.0,
    switch: Switch::Continuous { e_max: 0.02, e_dot_max: 0.2 },
};
const DEFAULTS: AflcSetup =
    AflcSetup { h_form: HForm::Pressure, h_corner: 20.0, k_pf: 1e-7, switch: Switch::Continuous { e_max: 0.02, e_dot_max: 0.2 } };

fn aflc(s: AflcSetup) -> Aflc {
    let base = AflcParams::new(joints(), nominal());
    Aflc::new(AflcParams {
        h_form: s.h_form,
        h_filter: RateFilter { corner: s.h_corner },
        pressure_damping: s.k_pf,
        switch: s.switch,
        ..base
    })
}

fn aflc_by_hand(s: AflcSetup, mem: &AflcMemory, m: &Measurement) -> AflcHand {
    let (l_d, l_d_rate) = legs(&joints(), &REF_POSE, &REF_RATE);
    let to_volts = A1 / k_q(1.0, 0.0); // the nominal k_q: extending at p_L = 0
    let (a_l, a_h, a_d) = (pole(100.0), if s.h_corner.is_finite() { pole(s.h_corner) } else { 0.0 }, pole(5.0));
    let mut out = AflcHand {
        u: [0.0; 6],
        k: [0.0; 6],
        h: [0.0; 6],
        l_rate: [0.0; 6],
        p_l_rate: [0.0; 6],
        h_pressure: [0.0; 6],
        h_filtered: [0.0; 6],
        p_l_slow: [0.0; 6],
    };
    let prev = &mem.sensors;
    for i in 0..6 {
        let p_l = m.p_a[i] - n() * m.p_b[i];
        let l_rate = a_l * prev.length_rate[i] + (1.0 - a_l) * (m.length[i] - prev.length[i]) / DT;
        let p_l_rate = a_l * prev.p_l_rate[i] + (1.0 - a_l) * (p_l - prev.p_l[i]) / DT;
        let e = l_d[i] - m.length[i];
        let e_dot = l_d_rate[i] - l_rate;
        let k = match s.switch {
            Switch::Continuous { e_max, e_dot_max } => (-(e.abs() / e_max + e_dot.abs() / e_dot_max)).exp(),
            Switch::Hard { eps, eps_dot } => f64::from(u8::from(e.abs() < eps && e_dot.abs() < eps_dot)),
        };
        // H(t − Δt): eq (25) as remembered from the previous sample, or the time-delay estimate.
        let h_raw = match s.h_form {
            HForm::Pressure => mem.h_pressure[i],
            HForm::TimeDelay => prev.u[i] / to_volts - l_rate,
        };
        let h_filtered = a_h * mem.h_filtered[i] + (1.0 - a_h) * h_raw;
        let p_l_slow = a_d * mem.p_l_slow[i] + (1.0 - a_d) * p_l;
        let damping = s.k_pf * (p_l - p_l_slow);
        let u = (to_volts * (l_d_rate[i] + 20.0 * e + k * h_filtered - damping)).clamp(-U_MAX, U_MAX);
        out.u[i] = u;
        out.k[i] = k;
        out.h[i] = k * h_filtered;
        out.l_rate[i] = l_rate;
        out.p_l_rate[i] = p_l_rate;
        // This sample's H for the next one: k_c at the command the valve was given over the
        // last interval (the previous one), C_v at this length.
        out.h_pressure[i] = eq25(prev.u[i], p_l, p_l_rate, m.length[i]);
        out.h_filtered[i] = h_filtered;
        out.p_l_slow[i] = p_l_slow;
    }
    out
}

fn aflc_memory_prev() -> AflcMemory {
    AflcMemory {
        sensors: sensors_prev(),
        // H(t − Δt) as eq (25) gave it at the previous sample (values of the size it has).
        h_pressure: [4.0e-3, -3.0e-3, 6.5e-3, -5.0e-3, 2.5e-3, -1.5e-3],
        h_filtered: [3.0e-3, -2.0e-3, 5.0e-3, -4.0e-3, 2.0e-3, -1.0e-3],
        p_l_slow: std::array::from_fn(|i| P_A[i] - n() * P_B[i] - 2.0e4 * (i as f64 - 2.5)),
    }
}

/// Two samples away from rest: the command of the first uses the hand-made `H(t − Δt)`,
/// the second uses the `H` of eq (25) the first computed, so all four terms of eq (25)
/// (`k_c p_L`, `c_lc p_L`, `c_lic p_s` on both branches, `C_v ṗ_L`) reach a command.
fn check_aflc(s: AflcSetup) {
    let c = aflc(s);
    let mem0 = aflc_memory_prev();
    let m1 = measurement_now();
    let r = reference(REF_POSE, REF_RATE);
    let (out1, mem1) = c.compute(&mem0, T_PREV + DT, &r, &m1).unwrap();
    let hand1 = aflc_by_hand(s, &mem0, &m1);
    for i in 0..6 {
        assert!(hand1.u[i].abs() < 0.9 * U_MAX, "leg {i}: the test must not saturate ({})", hand1.u[i]);
        close(&format!("sample 1 leg {i} u"), out1.command.u[i], hand1.u[i], 1e-9);
        close(&format!("sample 1 leg {i} k"), out1.k[i], hand1.k[i], 1e-12);
        close(&format!("sample 1 leg {i} h"), out1.h[i], hand1.h[i], 1e-12);
        close(&format!("leg {i} filtered l̇"), mem1.sensors.length_rate[i], hand1.l_rate[i], 1e-12);
        close(&format!("leg {i} filtered ṗ_L"), mem1.sensors.p_l_rate[i], hand1.p_l_rate[i], 1e-3);
        close(&format!("leg {i} H of eq (25)"), mem1.h_pressure[i], hand1.h_pressure[i], 1e-12);
        close(&format!("leg {i} H filter state"), mem1.h_filtered[i], hand1.h_filtered[i], 1e-12);
        close(&format!("leg {i} p̄_L"), mem1.p_l_slow[i], hand1.p_l_slow[i], 1e-6);
        assert_eq!(mem1.sensors.u[i], out1.command.u[i], "the memory keeps the command sent");
        let l_d = legs(&joints(), &REF_POSE, &REF_RATE).0[i];
        close(&format!("leg {i} length_ref"), out1.command.length_ref[i], l_d, 1e-12);
        close(&format!("leg {i} e"), out1.command.e[i], l_d - m1.length[i], 1e-12);
        if let Switch::Continuous { .. } = s.switch {
            assert!(hand1.k[i] < 0.99 && hand1.k[i] > 0.3, "both |e| and |ė| shape k: {}", hand1.k[i]);
        }
    }
    assert_eq!(mem1.sensors.time, Some(T_PREV + DT));
    // The size of each eq (25) term on this data, so a dropped term shows in the command:
    // with k ≈ 0.6 and A1/k_q ≈ 13.6 V/(m/s), 1e-4 m/s of H is ≈ 1 mV (the tolerance is 1 nV).
    for i in 0..6 {
        let p_l = m1.p_a[i] - n() * m1.p_b[i];
        let terms = [
            k_c(U_PREV[i], p_l) * p_l / A1,
            c_v(m1.length[i]) * hand1.p_l_rate[i] / A1,
            c_lc() * p_l / A1,
            c_lic(U_PREV[i] >= 0.0) * P_S / A1,
        ];
        for (name, t) in ["k_c p_L", "C_v ṗ_L", "c_lc p_L", "c_lic p_s"].iter().zip(terms) {
            assert!(t.abs() > 1e-7, "leg {i}: {name} is only {t:e} m/s here");
        }
    }

    // Second sample: pressures and lengths move on; H(t − Δt) is now the first sample's.
    let mut m2 = m1;
    for i in 0..6 {
        m2.length[i] += 1e-5 * (i as f64 - 2.0);
        m2.p_a[i] += 3e4 * (3.0 - i as f64);
        m2.p_b[i] -= 1e4 * (i as f64 - 1.0);
    }
    let (out2, _) = c.compute(&mem1, T_PREV + 2.0 * DT, &r, &m2).unwrap();
    let hand_mem1 = AflcMemory {
        sensors: SensorMemory {
            time: Some(T_PREV + DT),
            length: m1.length,
            length_rate: hand1.l_rate,
            p_l: std::array::from_fn(|i| m1.p_a[i] - n() * m1.p_b[i]),
            p_l_rate: hand1.p_l_rate,
            u: hand1.u,
        },
        h_pressure: hand1.h_pressure,
        h_filtered: hand1.h_filtered,
        p_l_slow: hand1.p_l_slow,
    };
    let hand2 = aflc_by_hand(s, &hand_mem1, &m2);
    for i in 0..6 {
        close(&format!("sample 2 leg {i} u"), out2.command.u[i], hand2.u[i], 1e-9);
        close(&format!("sample 2 leg {i} h"), out2.h[i], hand2.h[i], 1e-12);
    }
}

#[test]
fn aflc_paper_form_term_by_term_away_from_rest() {
    check_aflc(PAPER);
}

#[test]
fn aflc_defaults_with_h_filter_and_pressure_damping_away_from_rest() {
    check_aflc(DEFAULTS);
}

#[test]
fn aflc_time_delay_form_away_from_rest() {
    check_aflc(AflcSetup { h_form: HForm::TimeDelay, ..DEFAULTS });
    check_aflc(AflcSetup { h_form: HForm::TimeDelay, ..PAPER });
}

/// Eq (28) with "and": on these errors (|e| ≤ 2.2 mm, |ė| up to ≈ 0.1 m/s) the thresholds
/// are placed so that some legs pass both and some fail one of them.
#[test]
fn aflc_hard_switch_away_from_rest() {
    let s = AflcSetup { switch: Switch::Hard { eps: 1.6e-3, eps_dot: 0.05 }, ..PAPER };
    let hand = aflc_by_hand(s, &aflc_memory_prev(), &measurement_now());
    assert!(hand.k.contains(&1.0) && hand.k.contains(&0.0), "the data must exercise both outcomes: {:?}", hand.k);
    check_aflc(s);
}

/// Eq (25) in numbers, once, against MODEL.md's figures (k_q ≈ 2.28e-4, the
/// retracting gain √n of it), so the hand formulas above are themselves anchored.
#[test]
fn hand_valve_law_matches_model_md_figures() {
    assert!((k_q(1.0, 0.0) / 2.28e-4 - 1.0).abs() < 0.005);
    assert!((k_q(-1.0, 0.0) / 1.59e-4 - 1.0).abs() < 0.005);
    // k_c is the slope: −∂q_L/∂p_L of q_L = k_q(p_L) u, by a central difference.
    for (u, p_l) in [(1.5, 1.0e6), (-2.0, 0.8e6), (3.0, -0.5e6)] {
        let q = |p: f64| k_q(u, p) * u;
        let fd = -(q(p_l + 1.0) - q(p_l - 1.0)) / 2.0;
        assert!((k_c(u, p_l) / fd - 1.0).abs() < 1e-6, "{u} {p_l}");
    }
}

// ---- PDFC ---------------------------------------------------------------------------------

fn pdfc(k_d: f64, feedforward: f64) -> Pdfc {
    let hp = HydraulicParams::default();
    let base = PdfcParams::new(joints(), nominal(), Friction::new(&hp));
    Pdfc::new(PdfcParams { k_d, velocity_feedforward: feedforward, ..base })
}

/// PDFC by hand: `u = (A1/k_q)[K_p e + K_d ė + κ l̇_d + q_f/A1]`,
/// `q_f = (k_c + c_lc) Δp_f + C_v (Δp_f − Δp_f,prev)/Δt`, `Δp_f = F̂_f(l̇_d)/A1`.
fn pdfc_by_hand(k_d: f64, feedforward: f64, prev: &SensorMemory, friction_prev: &[f64; 6], m: &Measurement) -> [f64; 6] {
    let (l_d, l_d_rate) = legs(&joints(), &REF_POSE, &REF_RATE);
    let to_volts = A1 / k_q(1.0, 0.0);
    let a = pole(100.0);
    std::array::from_fn(|i| {
        let p_l = m.p_a[i] - n() * m.p_b[i];
        let l_rate = a * prev.length_rate[i] + (1.0 - a) * (m.length[i] - prev.length[i]) / DT;
        let e = l_d[i] - m.length[i];
        let e_dot = l_d_rate[i] - l_rate;
        let dp_f = stribeck(l_d_rate[i]) / A1;
        let q_f = (k_c(prev.u[i], p_l) + c_lc()) * dp_f + c_v(m.length[i]) * (dp_f - friction_prev[i]) / DT;
        (to_volts * (20.0 * e + k_d * e_dot + feedforward * l_d_rate[i] + q_f / A1)).clamp(-U_MAX, U_MAX)
    })
}

#[test]
fn pdfc_term_by_term_away_from_rest() {
    // Friction pressure the previous sample asked for (Pa), both signs.
    let friction_prev = [5.5e4, -6.0e4, 4.0e4, -3.0e4, 6.2e4, -5.0e4];
    let mem = PdfcMemory { sensors: sensors_prev(), friction_pressure: friction_prev };
    let m = measurement_now();
    let r = reference(REF_POSE, REF_RATE);
    for (k_d, ff) in [(0.0, 0.0), (0.3, 0.5)] {
        let c = pdfc(k_d, ff);
        let (out, next) = c.compute(&mem, T_PREV + DT, &r, &m).unwrap();
        let hand = pdfc_by_hand(k_d, ff, &mem.sensors, &friction_prev, &m);
        let (_, l_d_rate) = legs(&joints(), &REF_POSE, &REF_RATE);
        for i in 0..6 {
            assert!(hand[i].abs() < 0.9 * U_MAX, "leg {i}: the test must not saturate ({})", hand[i]);
            close(&format!("K_d {k_d} κ {ff} leg {i} u"), out.u[i], hand[i], 1e-9);
            let l_d = legs(&joints(), &REF_POSE, &REF_RATE).0[i];
            close(&format!("leg {i} length_ref"), out.length_ref[i], l_d, 1e-12);
            close(&format!("leg {i} e"), out.e[i], l_d - m.length[i], 1e-12);
            close(&format!("leg {i} friction pressure"), next.friction_pressure[i], stribeck(l_d_rate[i]) / A1, 1e-9);
            // The friction flow's valve-droop part on its own is well above the tolerance.
            let p_l = m.p_a[i] - n() * m.p_b[i];
            let droop_volts = A1 / k_q(1.0, 0.0) * k_c(U_PREV[i], p_l) * stribeck(l_d_rate[i]) / A1 / A1;
            assert!(droop_volts.abs() > 1e-4, "leg {i}: k_c Δp_f is only {droop_volts:e} V");
        }
        assert_eq!(next.sensors.u, out.u);
    }
}

// ---- TFL ----------------------------------------------------------------------------------

fn mechanics() -> Mechanics {
    Mechanics::new(Geometry::default(), MassProperties::default()).unwrap()
}

fn tfl() -> Tfl {
    let hp = HydraulicParams::default();
    Tfl::new(TflParams::new(mechanics(), nominal(), Friction::new(&hp)))
}

/// TFL's force, fed back through the plant's forward dynamics with its friction, gives
/// the computed-torque closed loop `q̄̈ = q̄̈_d + K_d ė_q + K_p e_q` (eq 19 with eq 12),
/// here with a moving platform off its reference in all six DOFs; and its command is the
/// pressure loop of eq (22) inverted by hand, with `A1 l̇` and `C_v ṗ_L,cmd` non-zero.
#[test]
fn tfl_force_through_the_forward_dynamics_gives_the_computed_acceleration() {
    let c = tfl();
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let joints = c.params.mechanics.joints;
    // The true platform state: off home and moving in every DOF (large enough rates that
    // the velocity-product term C q̄̇ is several N·m).
    let pose = [0.003, -0.002, 0.005, 0.02, -0.015, 0.03];
    let true_twist = Vector6::new(0.15, -0.1, 0.2, 0.8, -0.6, 1.0);
    let state = PoseState::from_pose(&Vector6::from(pose)).unwrap();
    let kin = plant.mechanics.leg_kinematics(&state).unwrap();
    let l = kin.lengths();
    let l_rate = kin.length_rates(&true_twist);
    // A memory whose filtered rate equals the true l̇ exactly: the previous rate was l̇ and
    // the difference over the sample is l̇ too.
    let p_l_prev: [f64; 6] = std::array::from_fn(|i| P_A[i] - n() * P_B[i]);
    let mem = TflMemory {
        sensors: SensorMemory {
            time: Some(T_PREV),
            length: std::array::from_fn(|i| l[i] - l_rate[i] * DT),
            length_rate: l_rate,
            p_l: p_l_prev,
            p_l_rate: [0.0; 6],
            u: U_PREV,
        },
        pose: PoseState::home().coordinates(), // forward kinematics really has to converge
    };
    // The reference: a different pose, twist and acceleration in every DOF.
    let ref_pose = [0.004, -0.001, 0.0035, 0.025, -0.01, 0.02];
    let ref_rate = [0.1, -0.05, 0.15, 0.5, -0.4, 0.7];
    let ref_acc = [1.0, -0.8, 1.5, 3.0, -2.0, 4.0];
    let r = Reference { pose: Vector6::from(ref_pose), pose_dot: Vector6::from(ref_rate), pose_ddot: Vector6::from(ref_acc) };
    let m = Measurement { length: l, p_a: P_A, p_b: P_B };
    let (out, _) = c.compute(&mem, T_PREV + DT, &r, &m).unwrap();

    // Expected acceleration, by hand: the desired twist and its rate (a central difference
    // of the Euler-rate formula along q_d(t) = q_d + q̇_d t + ½ q̈_d t²), the pose error as
    // (c_d − c, rotation vector of R_d Rᵀ).
    let twist_d = twist(&ref_pose, &ref_rate);
    let along = |t: f64| {
        let p: [f64; 6] = std::array::from_fn(|k| ref_pose[k] + ref_rate[k] * t + 0.5 * ref_acc[k] * t * t);
        let v: [f64; 6] = std::array::from_fn(|k| ref_rate[k] + ref_acc[k] * t);
        twist(&p, &v)
    };
    let h = 1e-5;
    let twist_rate_d = (along(h) - along(-h)) / (2.0 * h);
    let rot_err = (rotation(&ref_pose) * rotation(&pose).transpose()).scaled_axis();
    let e_q = Vector6::new(ref_pose[0] - pose[0], ref_pose[1] - pose[1], ref_pose[2] - pose[2], rot_err.x, rot_err.y, rot_err.z);
    let (k_p, k_d) = (stewart::control::tfl::DEFAULT_K_P, stewart::control::tfl::DEFAULT_K_D);
    let wanted = twist_rate_d + (twist_d - true_twist) * k_d + e_q * k_p;

    // What the plant does with that force: its actuator force is F_Ld minus the friction
    // TFL compensated, through M q̄̈ = J_lᵀ F + G − C q̄̇.
    let actuator: [f64; 6] = std::array::from_fn(|i| out.force_ref[i] - stribeck(l_rate[i]));
    let terms = plant.mechanics_terms(&kin, &true_twist).unwrap();
    let got = terms.acceleration(&kin.wrench_from_leg_forces(&actuator));
    let scale = wanted.amax();
    assert!(scale > 10.0, "the gains must matter: {wanted}");
    for k in 0..6 {
        close(&format!("q̄̈[{k}]"), got[k], wanted[k], 1e-6 * scale);
    }
    // The velocity product is far above that tolerance here, so its sign is tested.
    let dyn_terms = c.params.mechanics.dynamics_terms(&kin, &true_twist);
    let c_effect = terms.mass_factors.solve(&(dyn_terms.velocity_product * 2.0));
    assert!(c_effect.amax() > 1e3 * 1e-6 * scale, "C q̄̇ too small to matter: {c_effect}");
    // And the estimated pose is the true one.
    for k in 0..6 {
        close(&format!("pose[{k}]"), out.pose[k], pose[k], 1e-9);
    }

    // The pressure loop by hand: ṗ_L,cmd = K_f (F_Ld/A1 − p_L), q_L = A1 l̇ + c_lc p_L +
    // c_lic p_s + C_v ṗ_L,cmd, u = q_L / k_q(p_L) on the branch of q_L's sign.
    for i in 0..6 {
        let p_l = P_A[i] - n() * P_B[i];
        let p_dot = stewart::control::tfl::DEFAULT_K_F * (out.force_ref[i] / A1 - p_l);
        let extending = A1 * l_rate[i] + c_v(l[i]) * p_dot >= 0.0;
        let q_l = A1 * l_rate[i] + c_lc() * p_l + c_lic(extending) * P_S + c_v(l[i]) * p_dot;
        let u = q_l / k_q(q_l.signum(), p_l);
        assert!(u.abs() < 0.9 * U_MAX, "leg {i}: the test must not saturate ({u})");
        assert!((A1 * l_rate[i] / k_q(q_l.signum(), p_l)).abs() > 0.1, "leg {i}: A1 l̇ must matter");
        close(&format!("leg {i} u"), out.command.u[i], u, 1e-9);
        let l_d = legs(&joints, &ref_pose, &ref_rate).0[i];
        close(&format!("leg {i} length_ref"), out.command.length_ref[i], l_d, 1e-12);
        close(&format!("leg {i} e"), out.command.e[i], l_d - l[i], 1e-12);
    }
}

// ---- Errors -------------------------------------------------------------------------------

/// A controller that cannot command says why, in words a user can act on (the FMUs log
/// these messages): the reference, the forward kinematics, the dynamics.
#[test]
fn aflc_pdfc_tfl_errors_name_their_cause() {
    use stewart::control::ControlError;
    use stewart::physics::mechanics::MechanicsError;
    let m = Measurement { length: [L0; 6], p_a: P_A, p_b: P_B };
    let mut bad = reference(REF_POSE, REF_RATE);
    bad.pose[2] = f64::NAN;
    // Every registered law, as its FMU builds it.
    for c in CONTROLLERS {
        let err = (c.law)(&[]).unwrap().sample(0.0, &bad, &m).unwrap_err();
        assert!(matches!(err, ControlError::Reference(_)), "{}: {err:?}", c.name);
        assert!(err.to_string().starts_with("reference pose: "), "{}: {err}", c.name);
    }

    let t = tfl();
    let mut unreachable = m;
    unreachable.length = [0.2, 5.0, 0.2, 5.0, 0.2, 5.0];
    let err = t.compute(&t.memory_at_rest(&m).unwrap(), 1e-3, &Reference::home(), &unreachable).unwrap_err();
    assert!(matches!(err, ControlError::ForwardKinematics(_)), "{err:?}");
    let text = err.to_string();
    assert!(text.starts_with("forward kinematics of the measured lengths: ") && text.len() > 48, "{text}");

    let singular = ControlError::Dynamics(MechanicsError::SingularJacobian);
    assert_eq!(singular.to_string(), format!("dynamics: {}", MechanicsError::SingularJacobian));
}

/// Saturation on both sides: a command beyond ±u_max is clipped to it, in every law (the
/// paper's AFLC here, and every registered law as its FMU builds it).
#[test]
fn aflc_pdfc_tfl_commands_saturate_at_plus_and_minus_u_max() {
    let r = Reference::home();
    for (offset, limit) in [(-0.2, U_MAX), (0.2, -U_MAX)] {
        let m = Measurement { length: [L0 + offset; 6], p_a: P_A, p_b: P_B };
        for c in CONTROLLERS {
            assert_eq!((c.law)(&[]).unwrap().sample(0.0, &r, &m).unwrap().u, [limit; 6], "{}", c.name);
        }
        let a = aflc(PAPER);
        let (out, _) = a.compute(&a.memory_at_rest(&m), 0.0, &r, &m).unwrap();
        assert_eq!(out.command.u, [limit; 6]);
        let p = pdfc(0.0, 0.0);
        let (out, _) = p.compute(&p.memory_at_rest(&m), 0.0, &r, &m).unwrap();
        assert_eq!(out.u, [limit; 6]);
        let t = tfl();
        let (out, _) = t.compute(&t.memory_at_rest(&m).unwrap(), 0.0, &r, &m).unwrap();
        assert_eq!(out.command.u, [limit; 6]);
    }
}

/// Eq (28)'s thresholds are strict: `|e| < ε` and `|ė| < ε̇`; an error exactly at a
/// threshold switches `H` off.
#[test]
fn aflc_hard_switch_thresholds_are_strict() {
    let s = Switch::Hard { eps: 0.5, eps_dot: 0.25 }; // exact binary fractions
    assert_eq!(s.factor(0.4999, 0.2499), 1.0);
    assert_eq!(s.factor(0.5, 0.0), 0.0);
    assert_eq!(s.factor(-0.5, 0.0), 0.0);
    assert_eq!(s.factor(0.0, 0.25), 0.0);
    assert_eq!(s.factor(0.0, -0.25), 0.0);
}

/// Asked again at (or, after a state restore, before) the time of the sample in its
/// memory, AFLC treats the sample as the same instant (as `SensorMemory::rates` does):
/// rates zero, the `H` estimate taken as steady (the raw estimate, unfiltered), the slow
/// load pressure of the damping held.
#[test]
fn aflc_at_the_same_instant_rates_are_zero_and_filters_hold() {
    let c = aflc(DEFAULTS);
    let mem = aflc_memory_prev();
    let m = measurement_now();
    let r = reference(REF_POSE, REF_RATE);
    let (l_d, l_d_rate) = legs(&joints(), &REF_POSE, &REF_RATE);
    let to_volts = A1 / k_q(1.0, 0.0);
    for time in [T_PREV, T_PREV - DT] {
        let (out, next) = c.compute(&mem, time, &r, &m).unwrap();
        for i in 0..6 {
            let e = l_d[i] - m.length[i];
            let k = (-(e.abs() / 0.02 + l_d_rate[i].abs() / 0.2)).exp(); // l̇ = 0
            let p_l = m.p_a[i] - n() * m.p_b[i];
            let damping = 1e-7 * (p_l - mem.p_l_slow[i]);
            let expected = to_volts * (l_d_rate[i] + 20.0 * e + k * mem.h_pressure[i] - damping);
            close(&format!("t = {time}: leg {i} u"), out.command.u[i], expected, 1e-9);
            assert_eq!(next.sensors.length_rate[i], 0.0);
            assert_eq!(next.sensors.p_l_rate[i], 0.0);
            assert_eq!(next.p_l_slow[i], mem.p_l_slow[i]);
            assert_eq!(next.h_filtered[i], mem.h_pressure[i]);
        }
    }
}

/// PDFC asked again at the time of its memory's sample: the friction pressure's build-up
/// term has no interval, so it is left out (no division by a zero Δt).
#[test]
fn pdfc_at_the_same_instant_has_no_build_up_term() {
    let friction_prev = [5.5e4, -6.0e4, 4.0e4, -3.0e4, 6.2e4, -5.0e4];
    let mem = PdfcMemory { sensors: sensors_prev(), friction_pressure: friction_prev };
    let m = measurement_now();
    let (l_d, l_d_rate) = legs(&joints(), &REF_POSE, &REF_RATE);
    let c = pdfc(0.0, 0.0);
    let (out, _) = c.compute(&mem, T_PREV, &reference(REF_POSE, REF_RATE), &m).unwrap();
    for i in 0..6 {
        let p_l = m.p_a[i] - n() * m.p_b[i];
        let dp_f = stribeck(l_d_rate[i]) / A1;
        let q_f = (k_c(U_PREV[i], p_l) + c_lc()) * dp_f;
        let expected = A1 / k_q(1.0, 0.0) * (20.0 * (l_d[i] - m.length[i]) + q_f / A1);
        close(&format!("leg {i} u"), out.u[i], expected, 1e-9);
    }
}

/// TFL's `c_lic` branch follows the sign of `A1 l̇ + C_v ṗ_L,cmd` with `C_v` at the
/// measured piston position: here the load pressure of every leg is set so that the
/// compression flow cancels 80 % of the displacement flow, so `C_v` at a wrong position
/// (it grows by ≈ 80 % to full stroke) would flip the branch.
#[test]
fn tfl_branch_uses_c_v_at_the_measured_position() {
    let c = tfl();
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let pose = [0.003, -0.002, 0.005, 0.02, -0.015, 0.03];
    let true_twist = Vector6::new(0.15, -0.1, 0.2, 0.8, -0.6, 1.0) * 0.2; // pressures stay in [0, p_s]
    let kin = plant.mechanics.leg_kinematics(&PoseState::from_pose(&Vector6::from(pose)).unwrap()).unwrap();
    let (l, l_rate) = (kin.lengths(), kin.length_rates(&true_twist));
    let mem = TflMemory {
        sensors: SensorMemory {
            time: Some(T_PREV),
            length: std::array::from_fn(|i| l[i] - l_rate[i] * DT),
            length_rate: l_rate,
            p_l: [1e6; 6],
            p_l_rate: [0.0; 6],
            u: U_PREV,
        },
        pose: PoseState::from_pose(&Vector6::from(pose)).unwrap().coordinates(),
    };
    // The reference is the true motion (small errors keep the forces, and so the
    // pressures that realize them, within [0, p_s]).
    let rates = stewart::physics::mechanics::euler_rates_from_angular_velocity(
        &Vector3::new(pose[3], pose[4], pose[5]),
        &Vector3::new(true_twist[3], true_twist[4], true_twist[5]),
    )
    .unwrap();
    let r = reference(pose, [true_twist[0], true_twist[1], true_twist[2], rates.x, rates.y, rates.z]);
    let probe = Measurement { length: l, p_a: P_A, p_b: P_B };
    let force = c.compute(&mem, T_PREV + DT, &r, &probe).unwrap().0.force_ref; // independent of p_L
    let mut m = probe;
    for i in 0..6 {
        let p_dot = -0.8 * A1 * l_rate[i] / c_v(l[i]);
        let p_l = force[i] / A1 - p_dot / stewart::control::tfl::DEFAULT_K_F;
        m.p_b[i] = 0.5 * P_S;
        m.p_a[i] = p_l + n() * m.p_b[i];
        assert!(m.p_a[i] > 0.0 && m.p_a[i] < P_S, "leg {i}: p_A {}", m.p_a[i]);
    }
    let (out, _) = c.compute(&mem, T_PREV + DT, &r, &m).unwrap();
    for i in 0..6 {
        let p_l = m.p_a[i] - n() * m.p_b[i];
        let p_dot = stewart::control::tfl::DEFAULT_K_F * (out.force_ref[i] / A1 - p_l);
        let extending = A1 * l_rate[i] + c_v(l[i]) * p_dot >= 0.0;
        assert_eq!(extending, l_rate[i] >= 0.0, "leg {i}");
        let q_l = A1 * l_rate[i] + c_lc() * p_l + c_lic(extending) * P_S + c_v(l[i]) * p_dot;
        close(&format!("leg {i} u"), out.command.u[i], q_l / k_q(q_l.signum(), p_l), 1e-9);
    }
}
