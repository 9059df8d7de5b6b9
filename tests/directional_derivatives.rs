//! The directional and adjoint derivatives through the C boundary of both versions,
//! as a host calls them: `fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`
//! and `fmi3GetAdjointDerivative` on a probe model whose outputs are nonlinear functions
//! of its inputs with a known sparsity (so the engine's checks, the FMI 3.0 array
//! expansion and the adjoint are tested apart from any model's physics), checked against
//! a Richardson-extrapolated central difference of the outputs read through the same
//! boundary; then the shipped models: what each declares, and the misuse answers.
//!
//! `unsafe` here only calls the boundary's functions with the pointers a host would pass.

#[path = "common/log_recorder.rs"]
mod log_recorder;

use std::ffi::{c_void, CStr, CString};
use std::sync::{LazyLock, Mutex};

use fmi_sys::fmi2::*;
use fmi_sys::fmi3::*;
use serde::{Deserialize, Serialize};
use stewart::fmi::instance::Op;
use stewart::fmi::{Declarations, DefaultExperiment, Definition, Logger, Model, ModelError, ModelInfo, RealArray, Spec, TokenCache, Values};
use stewart::fmi2::boundary as b2;
use stewart::fmi3::boundary as b3;
use stewart::models::{Pdfc, Tfl, Trajectory};

/// `y1 = sin(x1)·x2`, `y2 = x3³ + exp(x1)`, `z = 2·x2` (an output that does not read
/// `x1` or `x3`), all with direct feedthrough; the Jacobian by hand.
#[derive(Clone, Serialize, Deserialize)]
struct Smooth;

struct SmoothIo {
    x: RealArray,
    y: RealArray,
    z: RealArray,
}

fn outputs(x: [f64; 3]) -> [f64; 3] {
    [x[0].sin() * x[1], x[2].powi(3) + x[0].exp(), 2.0 * x[1]]
}

impl Model for Smooth {
    type Io = SmoothIo;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Smooth",
        description: "test probe with a known Jacobian",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 1e-3 },
        equations_html: "",
    };
    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = true;

    fn declare(d: &mut Declarations) -> SmoothIo {
        let x = d.real_array("x", 3, |_| Spec::input(0.5));
        let y = d.real_array("y", 2, |_| Spec::output().depends_on(&[x]));
        let z = d.real_array("z", 1, |_| Spec::output().depends_on(&[x]));
        SmoothIo { x, y, z }
    }

    fn initialize(io: &SmoothIo, v: &mut Values, t: f64, log: &Logger) -> Result<Self, ModelError> {
        Smooth.update_outputs(io, v, t, log)?;
        Ok(Smooth)
    }

    fn do_step(&mut self, io: &SmoothIo, v: &mut Values, t: f64, h: f64, log: &Logger) -> Result<(), ModelError> {
        self.update_outputs(io, v, t + h, log)
    }

    fn update_outputs(&self, io: &SmoothIo, v: &mut Values, _: f64, _: &Logger) -> Result<(), ModelError> {
        let y = outputs(v.array::<3>(io.x));
        v.set_array(io.y, &y[..2]);
        v.set_array(io.z, &y[2..]);
        Ok(())
    }

    fn directional_derivative(&self, io: &SmoothIo, v: &Values, _: f64, seed: &[f64], out: &mut [f64], _: &Logger) -> Result<(), ModelError> {
        let x = v.array::<3>(io.x);
        let dx: [f64; 3] = std::array::from_fn(|k| seed[io.x.at(k).slot]);
        out[io.y.at(0).slot] = x[0].cos() * x[1] * dx[0] + x[0].sin() * dx[1];
        out[io.y.at(1).slot] = 3.0 * x[2] * x[2] * dx[2] + x[0].exp() * dx[0];
        out[io.z.at(0).slot] = 2.0 * dx[1];
        Ok(())
    }
}

// ---- FMI 2.0 ----

static DEFINITION2: LazyLock<Definition<Smooth>> = LazyLock::new(stewart::fmi2::definition);
static GUID2: TokenCache = TokenCache::new();

fn fmi2_ready(name: &str) -> fmi2Component {
    let functions = log_recorder::callbacks();
    let name = CString::new(name).unwrap();
    let guid = CString::new(DEFINITION2.token.as_str()).unwrap();
    // SAFETY: valid strings and callbacks, as a host passes them; then a live component.
    unsafe {
        let c = b2::instantiate::<Smooth>(
            name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &functions, 0, 1, &GUID2,
        );
        assert!(!c.is_null());
        assert_eq!(b2::simple_call::<Smooth>(c, Op::EnterInitializationMode), fmi2Status_fmi2OK);
        assert_eq!(b2::simple_call::<Smooth>(c, Op::ExitInitializationMode), fmi2Status_fmi2OK);
        c
    }
}

fn vrs(a: RealArray) -> Vec<u32> {
    a.value_references().collect()
}

/// A Richardson-extrapolated central difference of `f` at `x` along `d`: error O(h⁴).
fn richardson(f: &dyn Fn(&[f64]) -> Vec<f64>, x: &[f64], d: &[f64], h: f64) -> Vec<f64> {
    let central = |h: f64| {
        let at = |s: f64| f(&x.iter().zip(d).map(|(x, d)| x + s * d).collect::<Vec<_>>());
        let (p, m) = (at(h), at(-h));
        p.iter().zip(&m).map(|(p, m)| (p - m) / (2.0 * h)).collect::<Vec<_>>()
    };
    let (coarse, fine) = (central(h), central(h / 2.0));
    fine.iter().zip(&coarse).map(|(f, c)| (4.0 * f - c) / 3.0).collect()
}

fn relative_error(exact: &[f64], fd: &[f64]) -> f64 {
    let scale = exact.iter().chain(fd).fold(1e-8_f64, |m, v| m.max(v.abs()));
    exact.iter().zip(fd).map(|(e, f)| (e - f).abs()).fold(0.0, f64::max) / scale
}

/// Points of a small deterministic generator in [lo, hi].
fn points(n: usize, lo: f64, hi: f64) -> Vec<f64> {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            lo + (hi - lo) * (state >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

#[test]
fn fmi2_directional_derivatives_match_richardson_differences_for_every_seed() {
    let c = fmi2_ready("fmi2 jacobian");
    let io = &DEFINITION2.io;
    let (x, y) = (vrs(io.x), [vrs(io.y), vrs(io.z)].concat());
    let outputs_at = |v: &[f64]| {
        // SAFETY: three inputs set, three outputs read, on a live component.
        unsafe {
            assert_eq!(b2::set_real::<Smooth>(c, x.as_ptr(), 3, v.as_ptr()), fmi2Status_fmi2OK);
            let mut out = vec![0.0; 3];
            assert_eq!(b2::get_real::<Smooth>(c, y.as_ptr(), 3, out.as_mut_ptr()), fmi2Status_fmi2OK);
            out
        }
    };
    let coordinates = points(30, -1.5, 1.5);
    for point in coordinates.chunks(3) {
        for k in 0..3 {
            let mut seed = [0.0; 3];
            seed[k] = 1.0;
            outputs_at(point);
            let mut exact = vec![f64::NAN; 3];
            // SAFETY: three unknowns and three knowns with their seed and sensitivities.
            let status = unsafe {
                b2::directional_derivative::<Smooth>(c, y.as_ptr(), 3, x.as_ptr(), 3, seed.as_ptr(), exact.as_mut_ptr())
            };
            assert_eq!(status, fmi2Status_fmi2OK);
            let fd = richardson(&outputs_at, point, &seed, 1e-3);
            let error = relative_error(&exact, &fd);
            assert!(error <= 1e-6, "at {point:?} along x{}: {exact:?} vs {fd:?} ({error:e})", k + 1);
            // The structural zeros: z reads neither x1 nor x3.
            if k != 1 {
                assert_eq!(exact[2], 0.0);
            }
        }
    }
    // SAFETY: a live component, freed once.
    unsafe { b2::free_instance::<Smooth>(c) };
}

#[test]
fn fmi2_misuse_is_an_error_with_a_message_never_a_panic() {
    let c = fmi2_ready("fmi2 misuse");
    let io = &DEFINITION2.io;
    let (x, y) = (vrs(io.x), vrs(io.y));
    let mut out = [0.0; 2];
    let seed = [1.0; 3];
    // SAFETY: the arrays have the lengths passed, or are null where the test says so.
    unsafe {
        let bad = [999u32];
        let s = b2::directional_derivative::<Smooth>(c, bad.as_ptr(), 1, x.as_ptr(), 3, seed.as_ptr(), out.as_mut_ptr());
        assert_eq!(s, fmi2Status_fmi2Error);
        assert!(log_recorder::logged("fmi2GetDirectionalDerivative: unknown value reference 999"));
        // An output is no known; an input is no unknown.
        let s = b2::directional_derivative::<Smooth>(c, y.as_ptr(), 2, y.as_ptr(), 2, seed.as_ptr(), out.as_mut_ptr());
        assert_eq!(s, fmi2Status_fmi2Error);
        assert!(log_recorder::logged("is neither an input nor a continuous state"));
        let s = b2::directional_derivative::<Smooth>(c, x.as_ptr(), 2, x.as_ptr(), 3, seed.as_ptr(), out.as_mut_ptr());
        assert_eq!(s, fmi2Status_fmi2Error);
        assert!(log_recorder::logged("is neither an output nor a state derivative"));
        let twice = [x[0], x[0]];
        let s = b2::directional_derivative::<Smooth>(c, y.as_ptr(), 2, twice.as_ptr(), 2, seed.as_ptr(), out.as_mut_ptr());
        assert_eq!(s, fmi2Status_fmi2Error);
        assert!(log_recorder::logged("is named twice"));
        let s = b2::directional_derivative::<Smooth>(c, y.as_ptr(), 2, x.as_ptr(), 3, std::ptr::null(), out.as_mut_ptr());
        assert_eq!(s, fmi2Status_fmi2Error);
        let nan = [f64::NAN, 0.0, 0.0];
        let s = b2::directional_derivative::<Smooth>(c, y.as_ptr(), 2, x.as_ptr(), 3, nan.as_ptr(), out.as_mut_ptr());
        assert_eq!(s, fmi2Status_fmi2Error);
        assert!(log_recorder::logged("the seed must be finite"));
        // The instance goes on: a good call still answers.
        let s = b2::directional_derivative::<Smooth>(c, y.as_ptr(), 2, x.as_ptr(), 3, seed.as_ptr(), out.as_mut_ptr());
        assert_eq!(s, fmi2Status_fmi2OK);
        assert!(out.iter().all(|v| v.is_finite() && *v != 0.0));
        b2::free_instance::<Smooth>(c);
    }
}

// ---- FMI 3.0 ----

static MESSAGES3: Mutex<Vec<(usize, String)>> = Mutex::new(Vec::new());
static NEXT_ENV: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(1);

unsafe extern "C" fn log_message(env: fmi3InstanceEnvironment, _: fmi3Status, _: fmi3String, message: fmi3String) {
    // SAFETY: the FMU passes a NUL-terminated message.
    let text = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    MESSAGES3.lock().unwrap().push((env as usize, text));
}

struct Fmu3<M: Model> {
    c: fmi3Instance,
    env: usize,
    _m: std::marker::PhantomData<M>,
}

impl<M: Model> Fmu3<M> {
    /// A Co-Simulation instance, in Instantiated.
    fn new() -> Self {
        let env = NEXT_ENV.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let token = CString::new(stewart::fmi3::definition_now::<M>().0.token).unwrap();
        let name = CString::new("instance").unwrap();
        // SAFETY: valid strings and callback, as a host passes them.
        let c = unsafe {
            b3::instantiate_co_simulation::<M>(
                name.as_ptr(), token.as_ptr(), std::ptr::null(), false, true, false, false,
                std::ptr::null(), 0, env as *mut c_void, Some(log_message), None, &TokenCache::new(),
            )
        };
        assert!(!c.is_null());
        Fmu3 { c, env, _m: std::marker::PhantomData }
    }

    fn init(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(b3::enter_initialization_mode::<M>(self.c, false, 0.0, 0.0, false, 0.0), fmi3Status_fmi3OK);
            assert_eq!(b3::simple_call::<M>(self.c, Op::ExitInitializationMode), fmi3Status_fmi3OK);
        }
    }

    fn last(&self) -> String {
        MESSAGES3.lock().unwrap().iter().rev().find(|(e, _)| *e == self.env).map(|(_, m)| m.clone()).unwrap_or_default()
    }

    fn set(&self, vr: u32, values: &[f64]) -> fmi3Status {
        // SAFETY: one value reference, its values.
        unsafe { b3::set_float64::<M>(self.c, &vr, 1, values.as_ptr(), values.len()) }
    }

    fn get(&self, vrs: &[u32], n: usize) -> Vec<f64> {
        let mut out = vec![f64::NAN; n];
        // SAFETY: the value references and `n` writable values.
        let status = unsafe { b3::get_float64::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        assert_eq!(status, fmi3Status_fmi3OK, "{}", self.last());
        out
    }

    /// `(status, sensitivity)` of the directional (or adjoint) derivative.
    fn derivative(&self, adjoint: bool, unknowns: &[u32], knowns: &[u32], seed: &[f64], n_sensitivity: usize) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![f64::NAN; n_sensitivity];
        // SAFETY: every array with the length passed.
        let status = unsafe {
            b3::derivative::<M>(
                self.c, adjoint, unknowns.as_ptr(), unknowns.len(), knowns.as_ptr(), knowns.len(),
                seed.as_ptr(), seed.len(), out.as_mut_ptr(), out.len(),
            )
        };
        (status, out)
    }
}

impl<M: Model> Drop for Fmu3<M> {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { b3::free_instance::<M>(self.c) };
    }
}

/// The FMI 3.0 value references: an array is one variable, its first element's.
const X3: u32 = 0;
const Y3: u32 = 3;
const Z3: u32 = 5;

#[test]
fn fmi3_directional_derivatives_match_richardson_and_the_adjoint_is_their_transpose() {
    let fmu = Fmu3::<Smooth>::new();
    fmu.init();
    let outputs_at = |v: &[f64]| {
        assert_eq!(fmu.set(X3, v), fmi3Status_fmi3OK);
        fmu.get(&[Y3, Z3], 3)
    };
    for point in points(30, -1.5, 1.5).chunks(3) {
        outputs_at(point);
        // The Jacobian by columns (directional) and by rows (adjoint), arrays as wholes.
        let mut jacobian = [[0.0; 3]; 3];
        for k in 0..3 {
            let mut seed = [0.0; 3];
            seed[k] = 1.0;
            let (status, exact) = fmu.derivative(false, &[Y3, Z3], &[X3], &seed, 3);
            assert_eq!(status, fmi3Status_fmi3OK, "{}", fmu.last());
            let fd = richardson(&outputs_at, point, &seed, 1e-3);
            outputs_at(point);
            let error = relative_error(&exact, &fd);
            assert!(error <= 1e-6, "at {point:?} along x{}: {exact:?} vs {fd:?} ({error:e})", k + 1);
            for i in 0..3 {
                jacobian[i][k] = exact[i];
            }
        }
        for i in 0..3 {
            let mut seed = [0.0; 3];
            seed[i] = 1.0;
            let (status, row) = fmu.derivative(true, &[Y3, Z3], &[X3], &seed, 3);
            assert_eq!(status, fmi3Status_fmi3OK, "{}", fmu.last());
            for k in 0..3 {
                assert!((row[k] - jacobian[i][k]).abs() <= 1e-12 * jacobian[i][k].abs().max(1.0), "J[{i}][{k}]");
            }
        }
        // A general seed: vᵀ(J w) = (vᵀJ) w.
        let (w, v) = ([0.3, -1.2, 0.7], [1.1, -0.4, 2.0]);
        let jw = fmu.derivative(false, &[Y3, Z3], &[X3], &w, 3).1;
        let vj = fmu.derivative(true, &[Y3, Z3], &[X3], &v, 3).1;
        let (left, right): (f64, f64) = (v.iter().zip(&jw).map(|(a, b)| a * b).sum(), vj.iter().zip(&w).map(|(a, b)| a * b).sum());
        assert!((left - right).abs() <= 1e-12 * left.abs().max(1.0), "{left} vs {right}");
    }
}

#[test]
fn fmi3_misuse_is_an_error_with_a_message_never_a_panic() {
    let fmu = Fmu3::<Smooth>::new();
    // Not in Instantiated (no model yet, FMI 3.0's table).
    let (status, _) = fmu.derivative(false, &[Y3], &[X3], &[1.0; 3], 2);
    assert_eq!(status, fmi3Status_fmi3Error);
    assert!(fmu.last().contains("fmi3GetDirectionalDerivative"), "{}", fmu.last());
    let fmu = Fmu3::<Smooth>::new();
    fmu.init();
    // The seed must cover every element of the knowns' arrays, the sensitivity every unknown's.
    let (status, _) = fmu.derivative(false, &[Y3], &[X3], &[1.0; 2], 2);
    assert_eq!(status, fmi3Status_fmi3Error);
    assert!(fmu.last().contains("2 seed values for 3 knowns"), "{}", fmu.last());
    let fmu = Fmu3::<Smooth>::new();
    fmu.init();
    let (status, _) = fmu.derivative(true, &[Y3], &[X3], &[1.0; 2], 2);
    assert_eq!(status, fmi3Status_fmi3Error);
    assert!(fmu.last().contains("fmi3GetAdjointDerivative: 2 seed values for 2 unknowns and 2 sensitivities for 3 knowns"), "{}", fmu.last());
    let fmu = Fmu3::<Smooth>::new();
    fmu.init();
    let (status, _) = fmu.derivative(false, &[77], &[X3], &[1.0; 3], 1);
    assert_eq!(status, fmi3Status_fmi3Error);
    assert!(fmu.last().contains("unknown value reference 77"), "{}", fmu.last());
}

#[test]
fn a_shipped_model_that_declares_none_says_so_and_its_description_agrees() {
    let refused = Fmu3::<Tfl>::new();
    refused.init();
    // pose_ref mixes metres and radians, so its elements are FMI 3.0 scalars.
    let (status, _) = refused.derivative(false, &[36], &[0], &[1.0], 1);
    assert_eq!(status, fmi3Status_fmi3Error);
    assert!(refused.last().contains("not provided by this model"), "{}", refused.last());
    let trajectory = Fmu3::<Trajectory>::new();
    trajectory.init();
    let (status, _) = trajectory.derivative(true, &[0], &[], &[1.0], 0);
    assert_eq!(status, fmi3Status_fmi3Error);
    assert!(trajectory.last().contains("fmi3GetAdjointDerivative: not provided"), "{}", trajectory.last());
    for xml in [
        stewart::fmi2::description::model_description::<Trajectory>(&Definition::<Trajectory>::table().variables).1,
        stewart::fmi2::description::model_description::<Tfl>(&Definition::<Tfl>::table().variables).1,
    ] {
        assert!(xml.contains(r#"providesDirectionalDerivative="false""#));
    }
    // The controllers whose laws are differentiated declare them (tests/controller_derivatives.rs).
    let (_, pdfc) = stewart::fmi2::description::model_description::<Pdfc>(&Definition::<Pdfc>::table().variables);
    assert!(pdfc.contains(r#"providesDirectionalDerivative="true""#));
    assert!(pdfc.contains("dependenciesKind=\"dependent dependent"));
    // The probe declares them, so the flag follows the model.
    let (_, smooth) = stewart::fmi2::description::model_description::<Smooth>(&Definition::<Smooth>::table().variables);
    assert!(smooth.contains(r#"providesDirectionalDerivative="true""#));
}
