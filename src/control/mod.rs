//! The three joint-space controllers of MODEL.md section 4, as plain Rust (no FMI).
//!
//! - [`aflc`]: approximate feedback linearization, eqs (23), (25), (27)–(29), the paper's law.
//! - [`pdfc`]: PD with friction compensation, the paper's baseline.
//! - [`tfl`]: traditional feedback linearization (computed force, eq 19) with a pressure loop.
//!
//! Each is a [`ControlLaw`]; [`Loop`] runs one sample after sample. What they share lives
//! here: the inverse kinematics of the reference ([`DesiredLegs`]), the filtered
//! differences of the measurements ([`RateFilter`], [`SensorMemory`]) and the output
//! saturation.
//!
//! # Sampling and memory
//!
//! A controller runs once per sample (the FMU's communication step Δt). Every law is a
//! pure function `compute(&self, memory, time, reference, measurement) -> (command, next
//! memory)`: it never mutates its memory, so the same inputs at the same time give the same
//! command however often it is asked (the FMU's `update_outputs` asks without committing,
//! `do_step` commits). The memory holds the previous sample: its time, lengths, pressures,
//! filtered rates and command.
//!
//! # Rates from measurements (the filter)
//!
//! A real controller has lengths (LVDT) and pressures, not their rates. `l̇` and `ṗ_L` are
//! the raw backward difference `(y_k − y_{k−1})/Δt` passed through a first-order low-pass
//! `ẏ_f = ω_c (d − y_f)` with corner `f_c`, discretized exactly for a difference `d` held over
//! the sample (zero-order hold): `y_f,k = a y_f,k−1 + (1 − a) d_k`, `a = exp(−2π f_c Δt)`.
//! Why: the bare difference amplifies sensor noise by `√2/Δt` (a 10 µm LVDT noise becomes
//! 14 mm/s at 1 ms), and `ṗ_L` also carries the ≈ 60 Hz hydraulic resonance; the low-pass
//! cuts both, while at the test frequencies (≤ 3 Hz) a 100 Hz corner costs only
//! `atan(3/100) ≈ 1.7°` plus the difference's own half-sample delay (`0.5°` at 3 Hz, 1 ms).
//! Exact discretization keeps that corner for any Δt (a forward-Euler filter would go
//! unstable for `2π f_c Δt > 2`). Before the first sample the controller assumes it was at
//! rest at the first inputs it sees (all rates zero).

// One module per law, declared with its `pub use` by its row of the controllers'
// registry (`crate::controllers!`, in src/models/mod.rs).
macro_rules! law_modules {
    ($($module:ident: $Type:ident,)*) => { $( pub mod $module; pub use $module::$Type; )* };
}
crate::controllers!(law_modules);

pub mod scalar;
pub use scalar::LawScalar;

pub use aflc::{AflcParams, HForm, Switch};
pub use pdfc::PdfcParams;
pub use tfl::{TflMemory, TflParams};

use std::f64::consts::TAU;
use std::fmt;

use nalgebra::Vector6;
use serde::{de::DeserializeOwned, Deserialize, Serialize};

use crate::physics::mechanics::{twist_from_pose_dot, Joints, LegKinematics, MechanicsError, PoseState};
use scalar::constants;

/// What a controller is told about the desired motion: the reference pose
/// `(x, y, z, φ, θ, ψ)` and its first two time derivatives. In `f64`, or in dual numbers
/// for the derivatives ([`scalar`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference<S: LawScalar = f64> {
    pub pose: Vector6<S>,
    pub pose_dot: Vector6<S>,
    pub pose_ddot: Vector6<S>,
}

impl Reference {
    /// The home pose at rest.
    pub fn home() -> Self {
        Self { pose: Vector6::zeros(), pose_dot: Vector6::zeros(), pose_ddot: Vector6::zeros() }
    }
}

/// What a controller measures: leg lengths (m) and the two chamber pressures (Pa) per leg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement<S: LawScalar = f64> {
    pub length: [S; 6],
    pub p_a: [S; 6],
    pub p_b: [S; 6],
}

/// One sample's result: the saturated valve commands and the diagnostics every law has.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command<S: LawScalar = f64> {
    /// Valve commands (V), saturated at `±u_max`.
    pub u: [S; 6],
    /// Desired leg lengths `l_d` from the inverse kinematics of the reference (m).
    pub length_ref: [S; 6],
    /// Leg errors `e = l_d − l` (m).
    pub e: [S; 6],
}

impl<S: LawScalar> Command<S> {
    /// All zero (in any scalar; `Default` is `f64`'s).
    pub fn zeros() -> Self {
        Self { u: [S::zero(); 6], length_ref: [S::zero(); 6], e: [S::zero(); 6] }
    }
}

/// A joint-space control law: a pure function of its memory and one sample's inputs
/// (module docs, "Sampling and memory"). The FMUs (`models::controller`) and the
/// closed-loop tests run every law through this one interface.
pub trait ControlLaw {
    /// What the law remembers from the previous sample (part of the FMU state).
    type Memory: Clone + fmt::Debug + Send + Serialize + DeserializeOwned;
    /// One sample's result: the command and the law's own diagnostics.
    type Output: LawOutput;

    /// The memory before the first sample: at rest at the measurement `m`.
    fn memory_at_rest(&self, m: &Measurement) -> Result<Self::Memory, ControlError>;

    /// The command for the inputs at `time`, and the memory after this sample (the
    /// memory passed in is not changed, so asking twice gives the same command).
    fn compute(
        &self,
        memory: &Self::Memory,
        time: f64,
        reference: &Reference,
        m: &Measurement,
    ) -> Result<(Self::Output, Self::Memory), ControlError>;
}

/// What every law's output has: the [`Command`].
pub trait LawOutput {
    fn command(&self) -> &Command;
}

impl LawOutput for Command {
    fn command(&self) -> &Command {
        self
    }
}

/// A law and its memory in a master's loop: the memory is taken at rest at the first
/// sample's measurement and committed by every sample (as the controller FMUs do).
#[derive(Clone, Debug)]
pub struct Loop<L: ControlLaw> {
    pub law: L,
    memory: Option<L::Memory>,
}

impl<L: ControlLaw> Loop<L> {
    pub fn new(law: L) -> Self {
        Self { law, memory: None }
    }

    /// One sample, committed.
    pub fn sample(&mut self, time: f64, reference: &Reference, m: &Measurement) -> Result<L::Output, ControlError> {
        let memory = match self.memory.take() {
            Some(memory) => memory,
            None => self.law.memory_at_rest(m)?,
        };
        let (out, next) = self.law.compute(&memory, time, reference, m)?;
        self.memory = Some(next);
        Ok(out)
    }
}

/// Any [`Loop`], for a master that runs laws without knowing which (the controller
/// registry, `models::CONTROLLERS`).
pub trait Sampled: Send {
    /// One sample, committed: the command.
    fn sample(&mut self, time: f64, reference: &Reference, m: &Measurement) -> Result<Command, ControlError>;
}

impl<L: ControlLaw + Send> Sampled for Loop<L> {
    fn sample(&mut self, time: f64, reference: &Reference, m: &Measurement) -> Result<Command, ControlError> {
        Loop::sample(self, time, reference, m).map(|out| *out.command())
    }
}

/// Why a controller could not produce a command.
#[derive(Clone, Debug, PartialEq)]
pub enum ControlError {
    /// The reference pose has no inverse kinematics (degenerate leg, non-finite value).
    Reference(MechanicsError),
    /// TFL: the measured lengths have no forward kinematics near the last pose.
    ForwardKinematics(MechanicsError),
    /// TFL: the leg Jacobian or the mass matrix could not be inverted.
    Dynamics(MechanicsError),
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Reference(e) => write!(f, "reference pose: {e}"),
            Self::ForwardKinematics(e) => write!(f, "forward kinematics of the measured lengths: {e}"),
            Self::Dynamics(e) => write!(f, "dynamics: {e}"),
        }
    }
}

impl std::error::Error for ControlError {}

/// Desired leg lengths and rates from the reference: `l_d = |c + R a_i − b_i|`,
/// `l̇_d = J_l(q_d) q̄̇_d`, with `q̄̇_d = (ċ_d, ω_d)` from the Euler rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesiredLegs {
    pub length: [f64; 6],
    pub rate: [f64; 6],
    /// The reference pose as a state (TFL needs its rotation).
    pub pose: PoseState,
    /// Inverse kinematics at the reference pose (its `jacobian` is `J_l(q_d)`).
    pub kinematics: LegKinematics,
    /// `q̄̇_d = (ċ_d, ω_d)`.
    pub twist: Vector6<f64>,
}

impl DesiredLegs {
    pub fn new(joints: &Joints, reference: &Reference) -> Result<Self, ControlError> {
        let pose = PoseState::from_pose(&reference.pose).map_err(ControlError::Reference)?;
        let kinematics = joints.inverse_kinematics(&pose).map_err(ControlError::Reference)?;
        let twist = twist_from_pose_dot(&reference.pose, &reference.pose_dot);
        Ok(Self { length: kinematics.lengths(), rate: kinematics.length_rates(&twist), pose, kinematics, twist })
    }
}

/// `l_d` and `l̇_d` alone, in any [`LawScalar`]: the scalar-generic inverse kinematics
/// ([`Joints::legs_at_pose`]); at `f64` bit for bit [`DesiredLegs`]' (tested), in dual
/// numbers their exact derivatives along the reference's seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesiredLengths<S: LawScalar> {
    pub length: [S; 6],
    pub rate: [S; 6],
}

impl<S: LawScalar> DesiredLengths<S> {
    pub fn new(joints: &Joints, reference: &Reference<S>) -> Result<Self, ControlError> {
        let legs = joints.legs_at_pose(&reference.pose).map_err(ControlError::Reference)?;
        let twist = twist_from_pose_dot(&reference.pose, &reference.pose_dot);
        Ok(Self { length: legs.lengths, rate: legs.length_rates(&twist) })
    }
}

/// First-order low-pass of a backward difference, discretized exactly (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RateFilter {
    /// Corner frequency `f_c` (Hz); `f_c = ∞` gives the bare difference.
    pub corner: f64,
}

impl RateFilter {
    /// `a = exp(−2π f_c Δt)`, the pole for sample interval `dt`.
    #[inline]
    pub fn pole(&self, dt: f64) -> f64 {
        (-TAU * self.corner * dt).exp()
    }

    /// The filtered rate after a sample: `a r_prev + (1 − a)(y − y_prev)/Δt`.
    #[inline]
    pub fn next<S: LawScalar>(pole: f64, dt: f64, rate_prev: S, value_prev: S, value: S) -> S {
        rate_prev * pole + (value - value_prev) * (1.0 - pole) / dt
    }
}

/// The previous sample as every law remembers it: measured lengths and load pressures with
/// their filtered rates, and the command that was sent. In `f64` (the FMU state), or in
/// dual numbers while a derivative is taken ([`Self::constant`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(serialize = "S: Serialize", deserialize = "S: DeserializeOwned"))]
pub struct SensorMemory<S: LawScalar = f64> {
    /// Time of the previous sample; `None` before the first one.
    pub time: Option<f64>,
    pub length: [S; 6],
    /// Filtered `l̇` (m/s).
    pub length_rate: [S; 6],
    /// Load pressure `p_L = p_A − n p_B` (Pa).
    pub p_l: [S; 6],
    /// Filtered `ṗ_L` (Pa/s).
    pub p_l_rate: [S; 6],
    /// Saturated command sent at the previous sample (V).
    pub u: [S; 6],
}

impl SensorMemory {
    /// This memory in the scalar `S`, as constants: a derivative holds the previous sample
    /// fixed.
    pub fn constant<S: LawScalar>(&self) -> SensorMemory<S> {
        SensorMemory {
            time: self.time,
            length: constants(&self.length),
            length_rate: constants(&self.length_rate),
            p_l: constants(&self.p_l),
            p_l_rate: constants(&self.p_l_rate),
            u: constants(&self.u),
        }
    }
}

impl<S: LawScalar> SensorMemory<S> {
    /// At rest at the home pose (the state before any sample).
    pub fn at_rest(length: [S; 6], p_l: [S; 6]) -> Self {
        Self { time: None, length, length_rate: [S::zero(); 6], p_l, p_l_rate: [S::zero(); 6], u: [S::zero(); 6] }
    }

    /// The filtered rates at a new sample taken at `time` with lengths `length` and load
    /// pressures `p_l`; before the first sample (or at the same instant) the previous
    /// sample is taken to be this one at rest, so the rates are zero.
    pub fn rates(
        &self,
        time: f64,
        length: &[S; 6],
        p_l: &[S; 6],
        length_filter: RateFilter,
        pressure_filter: RateFilter,
    ) -> ([S; 6], [S; 6]) {
        let dt = match self.time {
            Some(t) if time > t => time - t,
            _ => return ([S::zero(); 6], [S::zero(); 6]),
        };
        let (a_l, a_p) = (length_filter.pole(dt), pressure_filter.pole(dt));
        let mut l_rate = [S::zero(); 6];
        let mut p_rate = [S::zero(); 6];
        for i in 0..6 {
            l_rate[i] = RateFilter::next(a_l, dt, self.length_rate[i], self.length[i], length[i]);
            p_rate[i] = RateFilter::next(a_p, dt, self.p_l_rate[i], self.p_l[i], p_l[i]);
        }
        (l_rate, p_rate)
    }

    /// The memory after a sample.
    pub fn after(time: f64, length: [S; 6], length_rate: [S; 6], p_l: [S; 6], p_l_rate: [S; 6], u: [S; 6]) -> Self {
        Self { time: Some(time), length, length_rate, p_l, p_l_rate, u }
    }
}

/// `u` limited to `±u_max`.
#[inline]
pub fn saturate(u: f64, u_max: f64) -> f64 {
    u.max(-u_max).min(u_max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::mechanics::Geometry;

    #[test]
    fn rate_filter_is_the_exact_discretization_and_passes_a_ramp() {
        let f = RateFilter { corner: 100.0 };
        let dt = 1e-3;
        let a = f.pole(dt);
        assert!((a - (-2.0 * std::f64::consts::PI * 0.1f64).exp()).abs() < 1e-15);
        // A ramp of slope 0.2 m/s: the filtered difference converges to 0.2 geometrically.
        let (mut rate, mut prev) = (0.0, 0.0);
        for k in 1..=200 {
            let y = 0.2 * k as f64 * dt;
            rate = RateFilter::next(a, dt, rate, prev, y);
            prev = y;
            let expected = 0.2 * (1.0 - a.powi(k));
            assert!((rate - expected).abs() < 1e-12, "{k}: {rate} vs {expected}");
        }
    }

    #[test]
    fn memory_before_the_first_sample_gives_zero_rates() {
        let m = SensorMemory::at_rest([1.8; 6], [1e5; 6]);
        let f = RateFilter { corner: 100.0 };
        let (lr, pr) = m.rates(0.3, &[1.9; 6], &[2e5; 6], f, f);
        assert_eq!((lr, pr), ([0.0; 6], [0.0; 6]));
        let m = SensorMemory { time: Some(0.3), ..m };
        assert_eq!(m.rates(0.3, &[1.9; 6], &[2e5; 6], f, f), ([0.0; 6], [0.0; 6]));
    }

    #[test]
    fn desired_lengths_are_desired_legs_bit_for_bit() {
        let joints = Geometry::default().joints().unwrap();
        let mut rng = crate::physics::mechanics::test_util::Prng::new(29);
        for _ in 0..200 {
            let r = Reference { pose: rng.pose_near_home().pose(), pose_dot: rng.vector6(0.5), pose_ddot: rng.vector6(5.0) };
            let (old, new) = (DesiredLegs::new(&joints, &r).unwrap(), DesiredLengths::new(&joints, &r).unwrap());
            assert_eq!(old.length.map(f64::to_bits), new.length.map(f64::to_bits));
            assert_eq!(old.rate.map(f64::to_bits), new.rate.map(f64::to_bits));
        }
        let bad = Reference { pose: Vector6::repeat(f64::NAN), ..Reference::home() };
        assert_eq!(DesiredLegs::new(&joints, &bad).unwrap_err(), DesiredLengths::new(&joints, &bad).unwrap_err());
    }

    #[test]
    fn desired_legs_at_home_and_their_rate_is_the_derivative() {
        let joints = Geometry::default().joints().unwrap();
        let home = DesiredLegs::new(&joints, &Reference::home()).unwrap();
        for l in home.length {
            assert!((l - 1.830).abs() < 1e-12);
        }
        // l̇_d against a central difference of l_d along the reference.
        let pose = Vector6::new(0.01, -0.02, 0.03, 0.05, -0.03, 0.08);
        let pose_dot = Vector6::new(0.1, 0.05, -0.2, 0.4, -0.3, 0.6);
        let r = Reference { pose, pose_dot, pose_ddot: Vector6::zeros() };
        let d = DesiredLegs::new(&joints, &r).unwrap();
        let h = 1e-6;
        let at = |s: f64| DesiredLegs::new(&joints, &Reference { pose: pose + pose_dot * s, ..r }).unwrap().length;
        let (plus, minus) = (at(h), at(-h));
        for i in 0..6 {
            let fd = (plus[i] - minus[i]) / (2.0 * h);
            assert!((d.rate[i] - fd).abs() < 1e-7, "leg {i}: {} vs {fd}", d.rate[i]);
        }
    }
}
