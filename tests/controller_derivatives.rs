//! The exact directional derivatives of the controller FMUs that declare them (AFLC, PDFC),
//! through the C boundary of both FMI versions as a host calls them: every column of the
//! outputs' Jacobian with respect to the 36 inputs against a Richardson-extrapolated central
//! difference of the outputs read through the same boundary (relative error ≤ 1e-6 per seed),
//! at random operating points before the first sample (the memory at rest at the inputs),
//! after steps, and near and beyond the valve command's saturation; the FMI 3.0 adjoint
//! against the transpose (1e-12); the sparsity pattern of the description against the
//! derivatives (every entry not declared is exactly zero at every point, every declared
//! entry nonzero somewhere).
//!
//! `unsafe` here only calls the boundary's functions with the pointers a host would pass.

// Only its recorder is needed here (the FMU's messages go to `log` in this binary too).
#[allow(dead_code)]
#[path = "common/log_recorder.rs"]
mod log_recorder;

use std::ffi::{c_void, CString};

use fmi_sys::fmi2::*;
use fmi_sys::fmi3::*;
use nalgebra::Vector6;
use stewart::fmi::instance::Op;
use stewart::fmi::variables::Causality;
use stewart::fmi::{Definition, Model, TokenCache};
use stewart::fmi2::boundary as b2;
use stewart::fmi3::boundary as b3;
use stewart::models::{Aflc, Pdfc};
use stewart::physics::mechanics::Geometry;

const INPUTS: usize = 36;
/// The largest relative error of a column against its Richardson difference.
const TOLERANCE: f64 = 1e-6;

/// One FMU instance as the test drives it, whichever version.
trait Host {
    fn set_inputs(&self, x: &[f64]);
    fn outputs(&self) -> Vec<f64>;
    /// `J · seed` over all outputs, `seed` over all inputs.
    fn jacobian_times(&self, seed: &[f64]) -> Vec<f64>;
    /// `seedᵀ · J` (FMI 3.0), or `None`.
    fn adjoint(&self, seed: &[f64]) -> Option<Vec<f64>>;
    fn step(&self, t: f64, h: f64);
}

struct Fmi2<M: Model> {
    c: fmi2Component,
    outputs: Vec<u32>,
    _m: std::marker::PhantomData<M>,
}

impl<M: Model> Fmi2<M> {
    fn new(cache: &'static TokenCache) -> Self {
        let definition = stewart::fmi2::definition::<M>();
        let functions = log_recorder::callbacks();
        let name = CString::new("derivatives").unwrap();
        let guid = CString::new(definition.token.as_str()).unwrap();
        // SAFETY: valid strings and callbacks, as a host passes them; then a live component.
        let c = unsafe {
            let c = b2::instantiate::<M>(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &functions, 0, 0, cache);
            assert!(!c.is_null());
            assert_eq!(b2::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
            assert_eq!(b2::simple_call::<M>(c, Op::EnterInitializationMode), fmi2Status_fmi2OK);
            assert_eq!(b2::simple_call::<M>(c, Op::ExitInitializationMode), fmi2Status_fmi2OK);
            c
        };
        let outputs = definition.variables.iter().filter(|v| v.causality == Causality::Output).map(|v| v.value_reference).collect();
        Fmi2 { c, outputs, _m: std::marker::PhantomData }
    }
}

impl<M: Model> Host for Fmi2<M> {
    fn set_inputs(&self, x: &[f64]) {
        let vrs: Vec<u32> = (0..INPUTS as u32).collect();
        // SAFETY: 36 inputs and their values, on a live component.
        assert_eq!(unsafe { b2::set_real::<M>(self.c, vrs.as_ptr(), INPUTS, x.as_ptr()) }, fmi2Status_fmi2OK);
    }
    fn outputs(&self) -> Vec<f64> {
        let mut out = vec![f64::NAN; self.outputs.len()];
        // SAFETY: the outputs' value references and room for their values.
        let status = unsafe { b2::get_real::<M>(self.c, self.outputs.as_ptr(), out.len(), out.as_mut_ptr()) };
        assert_eq!(status, fmi2Status_fmi2OK);
        out
    }
    fn jacobian_times(&self, seed: &[f64]) -> Vec<f64> {
        let knowns: Vec<u32> = (0..INPUTS as u32).collect();
        let mut out = vec![f64::NAN; self.outputs.len()];
        // SAFETY: unknowns and knowns with their seed and sensitivities.
        let status = unsafe {
            b2::directional_derivative::<M>(self.c, self.outputs.as_ptr(), out.len(), knowns.as_ptr(), INPUTS, seed.as_ptr(), out.as_mut_ptr())
        };
        assert_eq!(status, fmi2Status_fmi2OK);
        out
    }
    fn adjoint(&self, _: &[f64]) -> Option<Vec<f64>> {
        None
    }
    fn step(&self, t: f64, h: f64) {
        // SAFETY: a live component.
        assert_eq!(unsafe { b2::do_step::<M>(self.c, t, h, 1) }, fmi2Status_fmi2OK);
    }
}

impl<M: Model> Drop for Fmi2<M> {
    fn drop(&mut self) {
        // SAFETY: a live component, freed once.
        unsafe { b2::free_instance::<M>(self.c) };
    }
}

struct Fmi3<M: Model> {
    c: fmi3Instance,
    /// The FMI 3.0 variables of the inputs and the outputs, and the outputs' element count.
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    n_outputs: usize,
    _m: std::marker::PhantomData<M>,
}

unsafe extern "C" fn ignore(_: fmi3InstanceEnvironment, _: fmi3Status, _: fmi3String, _: fmi3String) {}

impl<M: Model> Fmi3<M> {
    fn new() -> Self {
        let (definition, layout) = stewart::fmi3::definition_now::<M>();
        let token = CString::new(definition.token.as_str()).unwrap();
        let name = CString::new("derivatives").unwrap();
        // SAFETY: valid strings and callback, as a host passes them; then a live instance.
        let c = unsafe {
            let c = b3::instantiate_co_simulation::<M>(
                name.as_ptr(), token.as_ptr(), std::ptr::null(), false, false, false, false,
                std::ptr::null(), 0, std::ptr::null_mut::<c_void>(), Some(ignore), None, &TokenCache::new(),
            );
            assert!(!c.is_null());
            assert_eq!(b3::enter_initialization_mode::<M>(c, false, 0.0, 0.0, false, 0.0), fmi3Status_fmi3OK);
            assert_eq!(b3::simple_call::<M>(c, Op::ExitInitializationMode), fmi3Status_fmi3OK);
            c
        };
        let of = |causality: Causality| -> Vec<u32> {
            layout.variables.iter().filter(|v| definition.variables[v.value_reference as usize].causality == causality).map(|v| v.value_reference).collect()
        };
        let n_outputs = definition.variables.iter().filter(|v| v.causality == Causality::Output).count();
        Fmi3 { c, inputs: of(Causality::Input), outputs: of(Causality::Output), n_outputs, _m: std::marker::PhantomData }
    }

    fn derivative(&self, adjoint: bool, seed: &[f64], n: usize) -> Vec<f64> {
        let mut out = vec![f64::NAN; n];
        // SAFETY: every array with the length passed.
        let status = unsafe {
            b3::derivative::<M>(
                self.c, adjoint, self.outputs.as_ptr(), self.outputs.len(), self.inputs.as_ptr(), self.inputs.len(),
                seed.as_ptr(), seed.len(), out.as_mut_ptr(), out.len(),
            )
        };
        assert_eq!(status, fmi3Status_fmi3OK);
        out
    }
}

impl<M: Model> Host for Fmi3<M> {
    fn set_inputs(&self, x: &[f64]) {
        // SAFETY: the input variables (elements in table order) and their values.
        let status = unsafe { b3::set_float64::<M>(self.c, self.inputs.as_ptr(), self.inputs.len(), x.as_ptr(), x.len()) };
        assert_eq!(status, fmi3Status_fmi3OK);
    }
    fn outputs(&self) -> Vec<f64> {
        let mut out = vec![f64::NAN; self.n_outputs];
        // SAFETY: the output variables and room for all their elements.
        let status = unsafe { b3::get_float64::<M>(self.c, self.outputs.as_ptr(), self.outputs.len(), out.as_mut_ptr(), out.len()) };
        assert_eq!(status, fmi3Status_fmi3OK);
        out
    }
    fn jacobian_times(&self, seed: &[f64]) -> Vec<f64> {
        self.derivative(false, seed, self.n_outputs)
    }
    fn adjoint(&self, seed: &[f64]) -> Option<Vec<f64>> {
        Some(self.derivative(true, seed, INPUTS))
    }
    fn step(&self, t: f64, h: f64) {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: a live instance and writable flags.
        let status = unsafe { b3::do_step::<M>(self.c, t, h, true, &mut event, &mut terminate, &mut early, &mut last) };
        assert_eq!(status, fmi3Status_fmi3OK);
    }
}

impl<M: Model> Drop for Fmi3<M> {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { b3::free_instance::<M>(self.c) };
    }
}

/// A small deterministic generator in [−1, 1].
struct Prng(u64);

impl Prng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        2.0 * (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 1.0
    }
}

/// An operating point: a reference near home, the legs `offset` (m, per leg, with a random
/// sign) off its inverse kinematics, chamber pressures of a loaded platform.
fn point(rng: &mut Prng, offset: [f64; 6]) -> Vec<f64> {
    let joints = Geometry::default().joints().unwrap();
    let pose = Vector6::from_fn(|k, _| if k < 3 { 0.05 } else { 0.08 } * rng.next());
    let lengths = joints.legs_at_pose(&pose).unwrap().lengths;
    let mut x = Vec::with_capacity(INPUTS);
    x.extend(pose.iter());
    x.extend((0..6).map(|_| 0.1 * rng.next()));
    x.extend((0..6).map(|_| 2.0 * rng.next()));
    x.extend((0..6).map(|i| lengths[i] + offset[i] * rng.next().signum()));
    x.extend((0..12).map(|_| 3.5e6 + 1.5e6 * rng.next()));
    x
}

/// The difference step per input: small enough that no step crosses a kink of |e| or |ė|
/// at the points' margins, large enough for rounding (the lengths' is the smallest: the
/// filtered rate multiplies them by (1 − a)/Δt ≈ 470 /s).
fn step_of(input: usize) -> f64 {
    match input / 6 {
        0 | 1 => 1e-5,
        2 => 1e-3,
        3 => 1e-7,
        _ => 10.0,
    }
}

/// Richardson extrapolation of two central differences along input `k`: error O(h⁴).
fn richardson(host: &dyn Host, x: &[f64], k: usize) -> Vec<f64> {
    let at = |s: f64| {
        let mut y = x.to_vec();
        y[k] += s;
        host.set_inputs(&y);
        host.outputs()
    };
    let central = |h: f64| {
        let (p, m) = (at(h), at(-h));
        p.iter().zip(&m).map(|(p, m)| (p - m) / (2.0 * h)).collect::<Vec<_>>()
    };
    let h = step_of(k);
    let (coarse, fine) = (central(h), central(h / 2.0));
    host.set_inputs(x);
    fine.iter().zip(&coarse).map(|(f, c)| (4.0 * f - c) / 3.0).collect()
}

fn relative_error(exact: &[f64], fd: &[f64]) -> f64 {
    let scale = exact.iter().chain(fd).fold(1e-8_f64, |m, v| m.max(v.abs()));
    exact.iter().zip(fd).map(|(e, f)| (e - f).abs()).fold(0.0, f64::max) / scale
}

/// `pattern[o][i]`: does output element `o` depend on input element `i` in the description
/// of this version (FMI 3.0's between whole variables)?
fn pattern<M: Model>(version: u8) -> Vec<Vec<bool>> {
    let definition = Definition::<M>::table();
    let outputs: Vec<_> = definition.variables.iter().filter(|v| v.causality == Causality::Output).collect();
    if version == 2 {
        return outputs.iter().map(|o| (0..INPUTS as u32).map(|i| o.depends_on.contains(&i)).collect()).collect();
    }
    let layout = stewart::fmi3::Layout::of(&definition.variables);
    outputs
        .iter()
        .map(|o| {
            let whole = layout.containing(o.value_reference);
            let known: Vec<u32> = whole
                .elements
                .iter()
                .flat_map(|&e| definition.variables[e as usize].depends_on.iter().map(|&d| layout.containing(d).value_reference))
                .collect();
            (0..INPUTS as u32).map(|i| known.contains(&layout.containing(i).value_reference)).collect()
        })
        .collect()
}

/// The variable each output and input element belongs to in this version.
fn variables_of<M: Model>(version: u8) -> (Vec<u32>, Vec<u32>) {
    let definition = Definition::<M>::table();
    let layout = stewart::fmi3::Layout::of(&definition.variables);
    let of = |vr: u32| if version == 2 { vr } else { layout.containing(vr).value_reference };
    let outputs = definition.variables.iter().filter(|v| v.causality == Causality::Output).map(|v| of(v.value_reference)).collect();
    (outputs, (0..INPUTS as u32).map(of).collect())
}

/// Every check at one point; returns the worst relative error and marks the nonzero entries.
fn check_point(host: &dyn Host, x: &[f64], pattern: &[Vec<bool>], seen: &mut [Vec<bool>], what: &str) -> f64 {
    host.set_inputs(x);
    let n_out = pattern.len();
    let mut jacobian = vec![vec![0.0; INPUTS]; n_out];
    let mut worst: f64 = 0.0;
    for k in 0..INPUTS {
        let mut seed = vec![0.0; INPUTS];
        seed[k] = 1.0;
        let exact = host.jacobian_times(&seed);
        let fd = richardson(host, x, k);
        let error = relative_error(&exact, &fd);
        assert!(error <= TOLERANCE, "{what}: input {k}: {exact:?} vs {fd:?} ({error:e})");
        worst = worst.max(error);
        for o in 0..n_out {
            jacobian[o][k] = exact[o];
            if !pattern[o][k] {
                assert_eq!(exact[o], 0.0, "{what}: output {o} on input {k} is not declared but {}", exact[o]);
            } else if exact[o] != 0.0 {
                seen[o][k] = true;
            }
        }
    }
    // A general seed is the combination of the columns.
    let seed: Vec<f64> = (0..INPUTS).map(|k| 0.3 + 0.01 * k as f64).collect();
    let combined = host.jacobian_times(&seed);
    for o in 0..n_out {
        let expected: f64 = (0..INPUTS).map(|k| jacobian[o][k] * seed[k]).sum();
        assert!((combined[o] - expected).abs() <= 1e-12 * expected.abs().max(1.0), "{what}: output {o}");
    }
    // The adjoint is the transpose, row by row and for a general seed.
    if host.adjoint(&vec![0.0; n_out]).is_some() {
        for o in 0..n_out {
            let mut seed = vec![0.0; n_out];
            seed[o] = 1.0;
            let row = host.adjoint(&seed).unwrap();
            for k in 0..INPUTS {
                assert!((row[k] - jacobian[o][k]).abs() <= 1e-12 * jacobian[o][k].abs().max(1.0), "{what}: J[{o}][{k}]");
            }
        }
        let v: Vec<f64> = (0..n_out).map(|o| 1.0 - 0.05 * o as f64).collect();
        let vj = host.adjoint(&v).unwrap();
        for k in 0..INPUTS {
            let expected: f64 = (0..n_out).map(|o| v[o] * jacobian[o][k]).sum();
            assert!((vj[k] - expected).abs() <= 1e-12 * expected.abs().max(1.0), "{what}: (vᵀJ)[{k}]");
        }
    }
    worst
}

/// The derivative checks on one model and version; the worst relative error.
fn check<M: Model>(host: &dyn Host, version: u8, name: &str) -> f64 {
    let pattern = pattern::<M>(version);
    let mut seen = vec![vec![false; INPUTS]; pattern.len()];
    let mut rng = Prng(0x9e37_79b9_7f4a_7c15 ^ version as u64);
    let mut worst: f64 = 0.0;
    // Before the first sample: the memory at rest at these inputs.
    let x = point(&mut rng, [2e-3, 3e-3, 1.5e-3, 2.5e-3, 4e-3, 3.5e-3]);
    worst = worst.max(check_point(host, &x, &pattern, &mut seen, &format!("{name} FMI {version}.0 at rest")));
    // After steps, at random points; the last ones near and beyond saturation (legs 20 and
    // 40 mm off: K_p1 e alone is about 5 and 11 V of the 10 V limit).
    let mut t = 0.0;
    for n in 0..6 {
        for _ in 0..3 {
            host.set_inputs(&point(&mut rng, [2e-3; 6]));
            host.step(t, 1e-3);
            t += 1e-3;
        }
        let offset = match n {
            4 => [0.034, 0.02, 0.036, 0.04, 0.035, 0.02],
            5 => [0.04, 0.045, 0.05, 0.036, 0.038, 0.06],
            _ => std::array::from_fn(|i| 1.5e-3 + 5e-4 * i as f64),
        };
        let x = point(&mut rng, offset);
        worst = worst.max(check_point(host, &x, &pattern, &mut seen, &format!("{name} FMI {version}.0 at t = {t}")));
    }
    // Declared entries are between variables: FMI 2.0's scalars, FMI 3.0's whole arrays
    // (one of whose elements' entries must be nonzero somewhere).
    let (outputs, inputs) = variables_of::<M>(version);
    for (o, row) in pattern.iter().enumerate() {
        for (k, &declared) in row.iter().enumerate() {
            let somewhere = (0..pattern.len())
                .any(|p| outputs[p] == outputs[o] && (0..INPUTS).any(|q| inputs[q] == inputs[k] && seen[p][q]));
            assert!(!declared || somewhere, "{name} FMI {version}.0: output {o} declared on input {k} but zero at every point");
        }
    }
    eprintln!("{name} FMI {version}.0: worst relative error against Richardson {worst:.2e}");
    worst
}

static GUID_AFLC: TokenCache = TokenCache::new();
static GUID_PDFC: TokenCache = TokenCache::new();

#[test]
fn aflc_derivatives_are_exact_in_both_versions() {
    check::<Aflc>(&Fmi2::<Aflc>::new(&GUID_AFLC), 2, "AFLC");
    check::<Aflc>(&Fmi3::<Aflc>::new(), 3, "AFLC");
}

#[test]
fn pdfc_derivatives_are_exact_in_both_versions() {
    check::<Pdfc>(&Fmi2::<Pdfc>::new(&GUID_PDFC), 2, "PDFC");
    check::<Pdfc>(&Fmi3::<Pdfc>::new(), 3, "PDFC");
}

#[test]
fn saturated_commands_have_zero_derivative_and_the_pattern_is_per_leg() {
    let host = Fmi2::<Aflc>::new(&GUID_AFLC);
    let mut rng = Prng(7);
    // Every leg 0.1 m short: u = +10 V everywhere after a step.
    host.set_inputs(&point(&mut rng, [2e-3; 6]));
    host.step(0.0, 1e-3);
    let mut x = point(&mut rng, [0.0; 6]);
    for i in 0..6 {
        x[18 + i] -= 0.1;
    }
    host.set_inputs(&x);
    let u = &host.outputs()[..6];
    assert!(u.iter().all(|&u| u == 10.0), "{u:?}");
    for k in 0..INPUTS {
        let mut seed = vec![0.0; INPUTS];
        seed[k] = 1.0;
        let du = host.jacobian_times(&seed);
        assert!(du[..6].iter().all(|&d| d == 0.0), "input {k}: {:?}", &du[..6]);
    }
    // The description: u[1] on the pose and its rate and leg 1's own inputs, not the
    // acceleration nor another leg's.
    let p = pattern::<Aflc>(2);
    let expected: Vec<bool> = (0..INPUTS).map(|k| k < 12 || k == 18 || k == 24 || k == 30).collect();
    assert_eq!(p[0], expected);
}
