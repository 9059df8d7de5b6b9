//! Leg-level tests: one cylinder driving a mass, integrated with a plain RK4 here.

use super::*;

/// One leg pushing a lumped mass `m` (no gravity): state `[x, ẋ, x_v, ẋ_v, p_A, p_B]`.
struct OneLeg {
    leg: LegModel,
    mass: f64,
}

impl OneLeg {
    fn new(p: &HydraulicParams, mass: f64) -> Self {
        Self { leg: LegModel::new(p).unwrap(), mass }
    }

    fn rhs(&self, y: &[f64; 6], u: f64, f_ext: f64) -> [f64; 6] {
        let s = LegState { x_v: y[2], v_v: y[3], p_a: y[4], p_b: y[5] };
        let r = self.leg.evaluate(&s, u, y[0], y[1]);
        let d = r.d_state;
        [y[1], (r.force + f_ext) / self.mass, d.x_v, d.v_v, d.p_a, d.p_b]
    }

    fn step(&self, y: &mut [f64; 6], u: f64, f_ext: f64, dt: f64) {
        let add = |a: &[f64; 6], k: &[f64; 6], h: f64| std::array::from_fn::<f64, 6, _>(|i| a[i] + h * k[i]);
        let k1 = self.rhs(y, u, f_ext);
        let k2 = self.rhs(&add(y, &k1, 0.5 * dt), u, f_ext);
        let k3 = self.rhs(&add(y, &k2, 0.5 * dt), u, f_ext);
        let k4 = self.rhs(&add(y, &k3, dt), u, f_ext);
        for i in 0..6 {
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }

    fn start(&self, x: f64, v: f64, s: LegState) -> [f64; 6] {
        [x, v, s.x_v, s.v_v, s.p_a, s.p_b]
    }
}

fn frictionless() -> HydraulicParams {
    HydraulicParams { f_c: 0.0, f_s: 0.0, b: 0.0, ..HydraulicParams::default() }
}

#[test]
fn defaults_validate_and_bad_values_are_named() {
    HydraulicParams::default().validate().unwrap();
    let bad = |f: fn(&mut HydraulicParams), name: &str| {
        let mut p = HydraulicParams::default();
        f(&mut p);
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, name, "{e}");
        assert!(LegModel::new(&p).is_err() && NominalHydraulics::new(&p).is_err());
        assert!(e.to_string().contains(name));
    };
    bad(|p| p.bulk_modulus = -1.0, "bulk_modulus");
    bad(|p| p.rho = f64::NAN, "rho");
    bad(|p| p.a2 = 0.004, "a2");
    bad(|p| p.v_0b = 0.0, "v_0b");
    bad(|p| p.p_t = -2e5, "p_t");
    bad(|p| p.p_s = -1.0, "p_s");
    bad(|p| p.c_ip = -1e-13, "c_ip");
    bad(|p| p.p_cav = -2e5, "p_cav");
    bad(|p| p.p_transition = 1e6, "p_transition");
}

#[test]
fn hydraulic_stiffness_at_mid_stroke_is_7_8e6() {
    let p = frictionless();
    let leg = LegModel::new(&p).unwrap();
    let x = 0.5 * p.stroke;
    // MODEL.md: K_h = E (A1²/V_A + A2²/V_B) with V_A = V_0A + A1 S/2, V_B = V_0B + A2 S/2.
    let (v_a, v_b) = (1e-4 + 0.0031 * 0.37, 1e-4 + 0.0015 * 0.37);
    let k_h = 7e8 * (0.0031f64.powi(2) / v_a + 0.0015f64.powi(2) / v_b);
    assert!((k_h / 7.8e6 - 1.0).abs() < 0.01, "{k_h}");
    // Linearized chamber model: valve closed, pressures well above the cavitation band.
    let s = LegState { x_v: 0.0, v_v: 0.0, p_a: 2e6, p_b: 3e6 };
    let v = 1e-3;
    let d1 = leg.derivative(&s, 0.0, x, v);
    let d0 = leg.derivative(&s, 0.0, x, 0.0);
    let k_lin = -(p.a1 * (d1.p_a - d0.p_a) - p.a2 * (d1.p_b - d0.p_b)) / v;
    assert!((k_lin / k_h - 1.0).abs() < 1e-9, "{k_lin} vs {k_h}");
    // Finite displacement: push the piston 10 µm in 1 ms with the valve closed, integrate
    // the pressures, and read the force change. Equal chamber pressures, so the internal
    // leakage (2e-13 m³/(s·Pa)) does not blur the 3e-8 m³ displaced.
    let one = OneLeg::new(&p, 1.0);
    let v = 1e-2;
    let mut st = LegState { p_a: 2.5e6, p_b: 2.5e6, ..s };
    let f0 = leg.actuator_force(&st, x, 0.0);
    let dt = 1e-5;
    for i in 0..100 {
        let xi = x + v * (i as f64 * dt);
        // midpoint-accurate RK4 with a prescribed piston motion
        let f = |s: &LegState, t_off: f64| one.leg.derivative(s, 0.0, xi + v * t_off, v);
        let lin = |a: &LegState, k: &LegState, h: f64| LegState::from_array(std::array::from_fn(|j| a.to_array()[j] + h * k.to_array()[j]));
        let k1 = f(&st, 0.0);
        let k2 = f(&lin(&st, &k1, 0.5 * dt), 0.5 * dt);
        let k3 = f(&lin(&st, &k2, 0.5 * dt), 0.5 * dt);
        let k4 = f(&lin(&st, &k3, dt), dt);
        st = LegState::from_array(std::array::from_fn(|j| {
            st.to_array()[j] + dt / 6.0 * (k1.to_array()[j] + 2.0 * k2.to_array()[j] + 2.0 * k3.to_array()[j] + k4.to_array()[j])
        }));
    }
    let dx = v * 100.0 * dt;
    let k_disp = -(leg.actuator_force(&st, x + dx, 0.0) - f0) / dx;
    eprintln!("K_h: formula {k_h}, linearized {k_lin}, displaced {k_disp}");
    assert!((k_disp / k_h - 1.0).abs() < 0.01, "{k_disp} vs {k_h}");
}

#[test]
fn closed_valve_natural_frequency_matches_sqrt_kh_over_m() {
    let p = frictionless();
    let m = 50.0;
    let one = OneLeg::new(&p, m);
    let x0 = 0.5 * p.stroke;
    let (v_a, v_b) = (p.v_0a + p.a1 * x0, p.v_0b + p.a2 * x0);
    let k_h = p.bulk_modulus * (p.a1 * p.a1 / v_a + p.a2 * p.a2 / v_b);
    let f_expected = (k_h / m).sqrt() / (2.0 * std::f64::consts::PI);
    // Start balanced (zero net force), kick the mass, count velocity zero crossings.
    let mut y = one.start(x0, 0.01, one.leg.holding_state(0.0));
    let dt = 1e-5;
    let mut crossings = Vec::new();
    let mut prev_v = y[1];
    for i in 1..=20_000 {
        one.step(&mut y, 0.0, 0.0, dt);
        if prev_v > 0.0 && y[1] <= 0.0 {
            // linear interpolation of the crossing time
            crossings.push((i as f64 - y[1] / (y[1] - prev_v)) * dt);
        }
        prev_v = y[1];
    }
    assert!(crossings.len() > 10);
    let periods = (crossings.len() - 1) as f64;
    let f_sim = periods / (crossings.last().unwrap() - crossings[0]);
    eprintln!("closed-valve frequency: simulated {f_sim} Hz, sqrt(K_h/m)/2pi = {f_expected} Hz");
    assert!((f_sim / f_expected - 1.0).abs() < 0.02, "simulated {f_sim} Hz, expected {f_expected} Hz");
    assert!((f_expected - 62.9).abs() < 0.5);
}

/// Closed-form steady state of the orifice bridge for a given opening and speed:
/// leak-free, `Q_A = A1 v`, `Q_B,out = A2 v`, per MODEL.md section 3's law.
fn steady_pressures(p: &HydraulicParams, x_v: f64, v: f64) -> (f64, f64) {
    let k = p.c_d * p.w * x_v.abs() * (2.0 / p.rho).sqrt();
    let drop_a = (p.a1 * v / k).powi(2);
    let drop_b = (p.a2 * v / k).powi(2);
    if x_v >= 0.0 {
        (p.p_s - drop_a, p.p_t + drop_b) // A from supply, B to tank
    } else {
        (p.p_t + drop_a, p.p_s - drop_b) // A to tank, B from supply
    }
}

#[test]
fn steady_extension_and_retraction_balance_flows_and_match_the_orifice_law() {
    let p0 = HydraulicParams { c_ip: 0.0, c_ep: 0.0, ..frictionless() };
    let n = p0.a2 / p0.a1;
    let n3 = n * n * n;
    for (x_v, v) in [(6e-4, 0.30), (1e-3, 0.55), (-6e-4, -0.22), (-1e-3, -0.40)] {
        let leg = LegModel::new(&p0).unwrap();
        let u = x_v / p0.k_0;
        let (p_a, p_b) = steady_pressures(&p0, x_v, v);
        let s = LegState { x_v, v_v: 0.0, p_a, p_b };
        let r = leg.evaluate(&s, u, 0.3, v);
        // Rates vanish relative to what one chamber's flow alone would cause.
        let scale = p0.bulk_modulus / (p0.v_0a + p0.a1 * 0.3) * p0.a1 * v.abs();
        assert!(r.d_state.p_a.abs() < 1e-9 * scale && r.d_state.p_b.abs() < 1e-9 * scale, "{:?}", r.d_state);
        assert!(r.d_state.v_v.abs() < 1e-9 && r.d_state.x_v == 0.0);
        assert!((r.q_a - p0.a1 * v).abs() < 1e-12 && (r.q_b + p0.a2 * v).abs() < 1e-12);
        // The load pressure is the section-4 law solved for p_L at q_L = A1 v.
        let q_l = p0.a1 * v;
        let root2 = (q_l / (p0.c_d * p0.w * x_v)).powi(2) * p0.rho * (1.0 + n3) / 2.0;
        let p_l_law = if x_v >= 0.0 { p0.p_s - root2 } else { root2 - n * p0.p_s };
        assert!((p_a - n * p_b - p_l_law).abs() < 1e-6 * p0.p_s, "{} vs {p_l_law}", p_a - n * p_b);
        let nh = NominalHydraulics::new(&p0).unwrap();
        assert!((nh.valve_load_flow(u, p_l_law) - q_l).abs() < 1e-9 * q_l.abs());

        // Time domain, with leakage: start the pressures far off, hold the opening and
        // the speed, and let the chambers settle; at rest the flows must balance
        // Q_A = A1 ẋ + C_ip (p_A − p_B) + C_ep p_A and −Q_B = A2 ẋ + C_ip (p_A − p_B) − C_ep p_B.
        let p1 = HydraulicParams { c_ip: 2e-12, c_ep: 1e-13, ..frictionless() };
        let leg = LegModel::new(&p1).unwrap();
        let mut st = LegState { x_v, v_v: 0.0, p_a: 0.5 * p1.p_s, p_b: 0.5 * p1.p_s };
        let (dt, steps) = (1e-5, 40_000);
        let x_start = if v > 0.0 { 0.1 } else { 0.6 };
        for i in 0..steps {
            let x = x_start + v * i as f64 * dt;
            let f = |s: &LegState, h: f64| leg.derivative(s, u, x + v * h, v).to_array();
            let a = st.to_array();
            let k1 = f(&st, 0.0);
            let k2 = f(&LegState::from_array(std::array::from_fn(|j| a[j] + 0.5 * dt * k1[j])), 0.5 * dt);
            let k3 = f(&LegState::from_array(std::array::from_fn(|j| a[j] + 0.5 * dt * k2[j])), 0.5 * dt);
            let k4 = f(&LegState::from_array(std::array::from_fn(|j| a[j] + dt * k3[j])), dt);
            st = LegState::from_array(std::array::from_fn(|j| a[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])));
        }
        let x_end = x_start + v * steps as f64 * dt;
        let r = leg.evaluate(&st, u, x_end, v);
        let leak_i = p1.c_ip * (st.p_a - st.p_b);
        let bal_a = r.q_a - (p1.a1 * v + leak_i + p1.c_ep * st.p_a);
        let bal_b = -r.q_b - (p1.a2 * v + leak_i - p1.c_ep * st.p_b);
        assert!(bal_a.abs() < 1e-6 * (p1.a1 * v).abs() && bal_b.abs() < 1e-6 * (p1.a2 * v).abs(), "{bal_a} {bal_b}");
        // Leakage (~1e-5 m³/s here) shifts p_L only slightly from the leak-free law.
        let p_l = st.p_a - n * st.p_b;
        assert!((p_l - p_l_law).abs() < 0.02 * p1.p_s, "{p_l} vs {p_l_law}");
    }
}

/// Extremes of a time-domain run.
#[derive(Debug)]
struct Extremes {
    p_min: f64,
    p_max: f64,
    x_min: f64,
    x_max: f64,
    xv_abs_max: f64,
    /// State `[x, ẋ, x_v, ẋ_v, p_A, p_B]` when the highest pressure occurred.
    at_p_max: [f64; 6],
}

fn run(one: &OneLeg, y: &mut [f64; 6], u: f64, f_ext: f64, t: f64, dt: f64, ex: &mut Extremes) {
    let steps = (t / dt).round() as usize;
    for _ in 0..steps {
        one.step(y, u, f_ext, dt);
        assert!(y.iter().all(|v| v.is_finite()), "non-finite state {y:?}");
        ex.p_min = ex.p_min.min(y[4]).min(y[5]);
        if y[4].max(y[5]) > ex.p_max {
            ex.p_max = y[4].max(y[5]);
            ex.at_p_max = *y;
        }
        ex.x_min = ex.x_min.min(y[0]);
        ex.x_max = ex.x_max.max(y[0]);
        ex.xv_abs_max = ex.xv_abs_max.max(y[2].abs());
    }
}

#[test]
fn pressures_stay_in_bounds_with_the_valve_slammed_open_into_the_end_stops() {
    let p = HydraulicParams::default();
    for mass in [50.0, 400.0] {
        let one = OneLeg::new(&p, mass);
        let dt = 1e-5;
        assert!(dt * one.leg.stiffest_mode().0 < 1.0);
        let mut y = one.start(0.5 * p.stroke, 0.0, one.leg.holding_state(0.0));
        let mut ex = Extremes { p_min: f64::MAX, p_max: f64::MIN, x_min: f64::MAX, x_max: f64::MIN, xv_abs_max: 0.0, at_p_max: [0.0; 6] };
        // Full command outwards, plus 5 kN pushing the piston into the stop at S …
        run(&one, &mut y, 1e3, 5e3, 1.2, dt, &mut ex);
        assert!(ex.x_max > p.stroke, "never reached the outer stop: {ex:?}");
        // … then slam the valve fully the other way, pushing into the stop at 0.
        run(&one, &mut y, -1e3, -5e3, 1.8, dt, &mut ex);
        assert!(ex.x_min < 0.0, "never reached the inner stop: {ex:?}");
        // Bounds: never below the cavitation barrier; above p_s only by the reverse flow
        // through the open supply land while the cushion throws the piston back (tiny at
        // this well-damped cushion: 1 % of p_s allows a rebound of ~0.1 m/s).
        assert!(ex.p_min >= p.p_cav, "{ex:?}");
        assert!(ex.p_max <= 1.01 * p.p_s, "{ex:?}");
        // The spool limit holds within the limit spring's overshoot.
        assert!(ex.xv_abs_max < 1.02 * p.xv_max, "{ex:?}");
        // The cushion stops the piston within the undamped estimate v_max √(m/k) plus the
        // static squeeze of full pressure and the push, (p_s A1 + 5 kN)/k.
        let depth = 0.75 * (mass / p.k_stop).sqrt() + (p.p_s * p.a1 + 5e3) / p.k_stop;
        assert!(ex.x_min > -depth && ex.x_max < p.stroke + depth, "{ex:?}");
        eprintln!("slam, m = {mass} kg: {ex:?}");
    }
}

#[test]
fn closing_the_valve_at_full_speed_cavitates_one_side_and_relieves_the_other() {
    let p = HydraulicParams::default();
    let mass = 400.0;
    let one = OneLeg::new(&p, mass);
    let dt = 1e-5;
    let mut y = one.start(0.05, 0.0, one.leg.holding_state(0.0));
    let mut ex = Extremes { p_min: f64::MAX, p_max: f64::MIN, x_min: f64::MAX, x_max: f64::MIN, xv_abs_max: 0.0, at_p_max: [0.0; 6] };
    run(&one, &mut y, 10.0, 0.0, 0.3, dt, &mut ex);
    let v_full = y[1];
    assert!(v_full > 0.5, "full-speed extension {v_full}");
    // Valve closes: the moving mass compresses B against the closed valve (only the
    // relief can let oil out) and expands A (cavitates).
    run(&one, &mut y, 0.0, 0.0, 0.2, dt, &mut ex);
    let p_cap = p.p_s + p.relief_margin + p.a2 * v_full / p.relief_gain + p.p_transition;
    assert!(ex.p_max <= p_cap, "{} > {p_cap}", ex.p_max);
    assert!(ex.p_max > p.p_s, "the overrun should have opened the relief valve");
    assert!(ex.p_min >= p.p_cav && ex.p_min < 0.0, "{ex:?}");
    eprintln!("overrun from {v_full} m/s: {ex:?}");
}

#[test]
fn holding_state_holds_its_force_at_rest() {
    let leg = LegModel::new(&HydraulicParams::default()).unwrap();
    for f in [-4e3, 0.0, 2.5e3, 1.5e4] {
        let s = leg.holding_state(f);
        assert!((leg.actuator_force(&s, 0.37, 0.0) - f).abs() < 1e-6 * f.abs().max(1.0));
        let d = leg.derivative(&s, 0.0, 0.37, 0.0);
        // Only the internal leakage moves the pressures: ṗ_A = −E C_ip Δp / V_A, ṗ_B = +E C_ip Δp / V_B.
        let leak = 2e-13 * (s.p_a - s.p_b) * 7e8;
        let (v_a, v_b) = (1e-4 + 0.0031 * 0.37, 1e-4 + 0.0015 * 0.37);
        assert!((d.p_a + leak / v_a).abs() <= 1e-9 * (leak / v_a).abs() + 1e-9, "{d:?}");
        assert!((d.p_b - leak / v_b).abs() <= 1e-9 * (leak / v_b).abs() + 1e-9, "{d:?}");
        assert!(d.v_v == 0.0 && d.x_v == 0.0);
        assert!(s.p_a > 1e5 && s.p_b > 1e5 && s.p_a < 7.3e6 && s.p_b < 7.3e6);
    }
}

#[test]
fn evaluation_is_finite_for_any_finite_input() {
    let leg = LegModel::new(&HydraulicParams::default()).unwrap();
    let big = [0.0, 1e-300, -1.0, 1e3, -1e6, 1e12, -1e12, 1e300];
    for &a in &big {
        for &b in &big {
            let s = LegState { x_v: a * 1e-3, v_v: b, p_a: a, p_b: b };
            for (x, xd) in [(a, b), (b, a), (-10.0, 1e6), (1e3, -1e6)] {
                let r = leg.evaluate(&s, a, x, xd);
                let all = [r.force, r.q_a, r.q_b, r.d_state.x_v, r.d_state.v_v, r.d_state.p_a, r.d_state.p_b];
                // Products of huge finite inputs may overflow to ±inf, but never NaN.
                assert!(all.iter().all(|v| !v.is_nan()), "NaN for {s:?} u={a} x={x} xd={xd}: {r:?}");
            }
        }
    }
    // Normal magnitudes give finite values.
    let s = LegState { x_v: 2e-3, v_v: 5.0, p_a: -5e5, p_b: 1e8 };
    let r = leg.evaluate(&s, 1e4, -0.05, 3.0);
    assert!([r.force, r.q_a, r.q_b, r.d_state.v_v, r.d_state.p_a, r.d_state.p_b].iter().all(|v| v.is_finite()));
}

/// The table is the struct: each spec reads and writes its own field and no other, its
/// default is `Default`'s, the default lies in the accepted range, and the range within
/// the rule the equations need (so an interface never accepts what `validate` refuses).
#[test]
fn every_parameter_spec_is_its_field_with_a_range_inside_its_rule() {
    let defaults = HydraulicParams::default();
    let table = HydraulicParams::TABLE;
    for (k, spec) in table.iter().enumerate() {
        assert_eq!((spec.get)(&defaults), spec.default, "{}", spec.field);
        assert!(spec.min <= spec.default && spec.default <= spec.max, "{}: default outside [{}, {}]", spec.field, spec.min, spec.max);
        for bound in [spec.min, spec.max] {
            assert_eq!(spec.rule.violated_by(bound), None, "{}: bound {bound} breaks {:?}", spec.field, spec.rule);
        }
        let mut p = defaults;
        (spec.set)(&mut p, 1234.5);
        assert_eq!((spec.get)(&p), 1234.5, "{}", spec.field);
        for (j, other) in table.iter().enumerate() {
            if j != k {
                assert_eq!((other.get)(&p), (other.get)(&defaults), "setting {} changed {}", spec.field, other.field);
            }
        }
    }
    let mut names: Vec<&str> = table.iter().flat_map(|s| [s.field, s.symbol]).collect();
    names.sort();
    names.dedup();
    // A symbol may equal its own field's name (p_s), never another's.
    let distinct = table.iter().filter(|s| s.symbol != s.field).count();
    assert_eq!(names.len(), table.len() + distinct, "a field or symbol is named twice");
}
