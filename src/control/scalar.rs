//! The scalar the laws compute in: `f64` for the values, [`Dual64`] for their exact
//! directional derivatives.
//!
//! AFLC and PDFC are written once, generic over [`LawScalar`]. At `f64` they are the
//! values the FMUs send (the same operations in the same order as before, so bit for bit
//! the old commands); at `Dual64`, seeded with a direction in the inputs, the dual part of
//! every output is its directional derivative: forward-mode automatic differentiation of
//! that same code, inverse kinematics of the reference included
//! ([`crate::physics::mechanics::Joints::legs`]). Why dual numbers (num-dual) rather than
//! derivatives by hand: the command's dependence on `pose_ref` runs through the rotation,
//! the legs' unit vectors and the Euler-rate matrix, where a hand-derived copy would be long
//! and could drift from the code it differentiates; one code, two scalars, cannot.
//!
//! Three functions of the controller's nominal hydraulics are computed in `f64` by the
//! hydraulics module (shared with the plant, bit for bit the six-lane friction):
//! the valve's flow-pressure slope `k_c(u, p_L)`, the compliance `C_v(x)` and the Stribeck
//! friction `F̂_f(v)`. They enter through [`LawScalar::chain`]: their value from that
//! code, their slopes analytic (written out below), the chain rule carried by the dual
//! part.
//!
//! Non-smooth points give the derivative of the branch in force: a saturated command has
//! slope 0 (`|u| > u_max`; at exactly `±u_max` the unsaturated branch), `|e|` at `e = 0`
//! the slope of `e ≥ 0` (+1), the hard switch is piecewise constant (slope 0), a clamped
//! piston position or a floored land drop slope 0.

use std::ops::{Add, Div, Mul, Sub};

use nalgebra::RealField;
use num_dual::Dual64;

use crate::physics::hydraulics::{lane_math, Friction, NominalHydraulics};

/// A scalar a law computes in: `f64` or [`Dual64`].
pub trait LawScalar:
    RealField + Copy + Add<f64, Output = Self> + Sub<f64, Output = Self> + Mul<f64, Output = Self> + Div<f64, Output = Self>
{
    /// A constant (a parameter, the memory of the previous sample).
    fn constant(value: f64) -> Self;
    /// The value (the real part).
    fn value(self) -> f64;
    /// `f(x₁, …)` given its value and its partial slopes `∂f/∂x_k` at the `x_k`' values:
    /// the chain rule through a function computed in `f64`.
    fn chain(value: f64, slopes: &[(Self, f64)]) -> Self;
    /// Limited to `±limit`.
    fn saturate(self, limit: f64) -> Self;
}

impl LawScalar for f64 {
    #[inline]
    fn constant(value: f64) -> Self {
        value
    }
    #[inline]
    fn value(self) -> f64 {
        self
    }
    #[inline]
    fn chain(value: f64, _: &[(Self, f64)]) -> Self {
        value
    }
    #[inline]
    fn saturate(self, limit: f64) -> Self {
        super::saturate(self, limit)
    }
}

impl LawScalar for Dual64 {
    fn constant(value: f64) -> Self {
        Dual64::from_re(value)
    }
    fn value(self) -> f64 {
        self.re
    }
    fn chain(value: f64, slopes: &[(Self, f64)]) -> Self {
        Dual64::new(value, slopes.iter().map(|(x, slope)| slope * x.eps).sum())
    }
    fn saturate(self, limit: f64) -> Self {
        if self.re > limit {
            Self::constant(limit)
        } else if self.re < -limit {
            Self::constant(-limit)
        } else {
            self
        }
    }
}

/// Six constants.
pub fn constants<S: LawScalar>(values: &[f64; 6]) -> [S; 6] {
    values.map(S::constant)
}

/// The values of six scalars.
pub fn values<S: LawScalar>(scalars: &[S; 6]) -> [f64; 6] {
    scalars.map(S::value)
}

/// `p_L = p_A − n p_B`, as [`NominalHydraulics::load_pressure`].
#[inline]
pub fn load_pressure<S: LawScalar>(nh: &NominalHydraulics, p_a: S, p_b: S) -> S {
    p_a - p_b * nh.n
}

/// `k_c(u, p_L)` of [`NominalHydraulics::linearize`], with its slopes:
/// `k_c = k_0 C_d w √(2/ρ) |u| / (2 √((1+n³) Δ))`, so `∂k_c/∂Δ = −k_c/(2Δ)` with
/// `∂Δ/∂p_L = −1` extending (`Δ = p_s − p_L`), `+1` retracting (`Δ = n p_s + p_L`), 0 where
/// the drop is floored; `∂k_c/∂u = k_q sign(u)/(2Δ)`, 0 where `u` is clamped.
pub fn k_c<S: LawScalar>(nh: &NominalHydraulics, u: S, p_l: S) -> S {
    let (u0, p0) = (u.value(), p_l.value());
    let gains = nh.linearize(u0, p0);
    let extending = u0.max(-nh.u_max).min(nh.u_max) >= 0.0;
    let raw_drop = if extending { nh.p_s - p0 } else { nh.n * nh.p_s + p0 };
    let (drop, floored) = if raw_drop < nh.min_drop { (nh.min_drop, true) } else { (raw_drop, false) };
    let slope_p = if floored { 0.0 } else { -gains.k_c / (2.0 * drop) * if extending { -1.0 } else { 1.0 } };
    let slope_u = if u0.abs() > nh.u_max { 0.0 } else { gains.k_q / (2.0 * drop) * if u0 >= 0.0 { 1.0 } else { -1.0 } };
    S::chain(gains.k_c, &[(u, slope_u), (p_l, slope_p)])
}

/// `C_v(x)` of [`NominalHydraulics::c_v`], with its slope `(A1 − n³ A2)/((1+n²)(1+n³)E)`
/// inside the stroke, 0 where `x` is clamped to it.
pub fn c_v<S: LawScalar>(nh: &NominalHydraulics, x: S) -> S {
    let x0 = x.value();
    let (n2, n3) = (nh.n * nh.n, nh.n * nh.n * nh.n);
    let inside = (0.0..=nh.stroke).contains(&x0);
    let slope = if inside { (nh.a1 - n3 * nh.a2) / ((1.0 + n2) * (1.0 + n3) * nh.bulk_modulus) } else { 0.0 };
    S::chain(nh.c_v(x0), &[(x, slope)])
}

/// The nominal Stribeck friction `F̂_f(v)` of [`Friction::force`], with its slope
/// `(F_s − F_c) e^{−r²} (−2r/v_s) tanh(v/v_ε) + [F_c + (F_s − F_c) e^{−r²}] (1 − tanh²(v/v_ε))/v_ε + b`,
/// `r = v/v_s`.
pub fn friction_force<S: LawScalar>(friction: &Friction, v: S) -> S {
    let v0 = v.value();
    let r = v0 * friction.inv_v_s;
    let stribeck = lane_math::exp_nonpositive(-r * r);
    let t = lane_math::tanh(v0 * friction.inv_v_eps);
    let slope = (friction.f_s - friction.f_c) * stribeck * (-2.0 * r * friction.inv_v_s) * t
        + (friction.f_c + (friction.f_s - friction.f_c) * stribeck) * (1.0 - t * t) * friction.inv_v_eps
        + friction.b;
    S::chain(friction.force(v0), &[(v, slope)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::hydraulics::HydraulicParams;

    /// A Richardson-extrapolated central difference of `f` at `x`.
    fn richardson(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
        let central = |h: f64| (f(x + h) - f(x - h)) / (2.0 * h);
        (4.0 * central(h / 2.0) - central(h)) / 3.0
    }

    fn slope(f: impl Fn(Dual64) -> Dual64, x: f64) -> f64 {
        f(Dual64::new(x, 1.0)).eps
    }

    #[test]
    fn the_nominal_functions_slopes_match_differences_on_every_branch() {
        let hp = HydraulicParams::default();
        let nh = NominalHydraulics::new(&hp).unwrap();
        let friction = Friction::new(&hp);
        let close = |exact: f64, fd: f64, what: &str| {
            assert!((exact - fd).abs() <= 1e-7 * exact.abs().max(fd.abs()).max(1e-30), "{what}: {exact:e} vs {fd:e}");
        };
        for v in [-0.3, -0.01, -2e-3, -3e-4, 1e-4, 5e-4, 4e-3, 0.02, 0.5] {
            let fd = richardson(|v| friction.force(v), v, 1e-3 * v.abs().min(1e-3));
            close(slope(|v| friction_force(&friction, v), v), fd, &format!("F_f' at {v}"));
        }
        for x in [0.01, 0.1, 0.2, 0.35] {
            close(slope(|x| c_v(&nh, x), x), richardson(|x| nh.c_v(x), x, 1e-4), &format!("C_v' at {x}"));
        }
        // Clamped beyond the stroke: constant.
        assert_eq!(slope(|x| c_v(&nh, x), nh.stroke + 0.01), 0.0);
        for u in [-8.0, -1.0, 0.5, 3.0] {
            for p_l in [-3e6, -1e5, 2e5, 4e6] {
                let fd_p = richardson(|p| nh.linearize(u, p).k_c, p_l, 1e3);
                close(k_c(&nh, Dual64::from_re(u), Dual64::new(p_l, 1.0)).eps, fd_p, &format!("dk_c/dp_L at {u}, {p_l}"));
                let fd_u = richardson(|u| nh.linearize(u, p_l).k_c, u, 1e-3);
                close(k_c(&nh, Dual64::new(u, 1.0), Dual64::from_re(p_l)).eps, fd_u, &format!("dk_c/du at {u}, {p_l}"));
                assert_eq!(k_c(&nh, u, p_l), nh.linearize(u, p_l).k_c);
            }
        }
        // Beyond stall the drop is floored: k_c no longer moves with p_L.
        let stalled = nh.p_s + 1e5;
        assert_eq!(k_c(&nh, Dual64::from_re(2.0), Dual64::new(stalled, 1.0)).eps, 0.0);
    }

    #[test]
    fn saturation_takes_the_branch_in_force() {
        let inside = Dual64::new(3.0, 2.0);
        assert_eq!(inside.saturate(10.0), inside);
        assert_eq!(Dual64::new(12.0, 2.0).saturate(10.0), Dual64::from_re(10.0));
        assert_eq!(Dual64::new(-12.0, 2.0).saturate(10.0), Dual64::from_re(-10.0));
        for u in [-12.0, -10.0, -3.0, 0.0, 7.5, 10.0, 11.0] {
            assert_eq!(u.saturate(10.0).to_bits(), super::super::saturate(u, 10.0).to_bits());
        }
    }
}
