//! The number type the plant's scalar reference right-hand side is written over: `f64`
//! for values, `num_dual`'s dual numbers for exact derivatives by forward-mode automatic
//! differentiation of the same arithmetic.
//!
//! Why forward-mode AD (dual numbers) and not hand-written derivatives: the derivative is
//! then of the very code that computes the values, branch for branch (saturation, the
//! orifice's laminar cubic, relief, cavitation band, end stops), so it cannot drift from
//! it when the model changes. Why `num-dual`: maintained, no unsafe in our use,
//! nalgebra 0.35 support, and both a one-seed [`num_dual::Dual64`] (a directional
//! derivative at ≈ 2–3 value evaluations) and a many-seed `DualSVec64<N>`.
//!
//! The `f64` instantiation is the plain arithmetic (each method below is the `f64`
//! operation itself), so the scalar reference computes bit for bit what it computed before
//! it was generic; the six-lane production path is separate code and tested bit for bit
//! equal to it.
//!
//! Non-smooth points: every branch is decided on the value ([`Scalar::value`]), and the
//! derivative is that of the branch in force there (e.g. a clamp at its bound passes no
//! derivative; `max(a, b)` at `a = b` takes `b`'s).

use num_dual::{Dual64, DualNum, DualSVec64};

/// A real number the plant's scalar path can be evaluated in: `f64`, or a dual number.
///
/// Constants enter as `T::from(c)` or on the right of an operator (`x * c`), which for
/// `f64` is the same IEEE operation as `c * x` (multiplication and addition commute
/// exactly), so rewriting `c * x` as `x * c` changes no bit.
pub trait Scalar: DualNum<Primitive = f64> + Copy {
    /// The value (the real part of a dual number).
    fn value(&self) -> f64;
    /// `f64::max(self, b)` on the value; a dual takes the derivative of the one chosen.
    fn max_c(self, b: f64) -> Self;
    /// `f64::min(self, b)` on the value, likewise.
    fn min_c(self, b: f64) -> Self;
    /// [`crate::physics::hydraulics::lane_math::exp_nonpositive`], derivative its value.
    fn exp_nonpositive(self) -> Self;
    /// [`crate::physics::hydraulics::lane_math::tanh`], derivative `1 − tanh²`.
    fn lane_tanh(self) -> Self;
}

use crate::physics::hydraulics::lane_math;

impl Scalar for f64 {
    #[inline(always)]
    fn value(&self) -> f64 {
        *self
    }
    #[inline(always)]
    fn max_c(self, b: f64) -> Self {
        self.max(b)
    }
    #[inline(always)]
    fn min_c(self, b: f64) -> Self {
        self.min(b)
    }
    #[inline(always)]
    fn exp_nonpositive(self) -> Self {
        lane_math::exp_nonpositive(self)
    }
    #[inline(always)]
    fn lane_tanh(self) -> Self {
        lane_math::tanh(self)
    }
}

/// The dual numbers' max/min: the value's choice, with its derivative (NaN as `f64`'s).
macro_rules! clamps_on_value {
    () => {
        #[inline(always)]
        fn max_c(self, b: f64) -> Self {
            if self.re.max(b) == self.re && !self.re.is_nan() {
                self
            } else {
                Self::from(b)
            }
        }
        #[inline(always)]
        fn min_c(self, b: f64) -> Self {
            if self.re.min(b) == self.re && !self.re.is_nan() {
                self
            } else {
                Self::from(b)
            }
        }
    };
}

/// A dual number's `Scalar`: branches on the value, `lane_math`'s functions with their
/// chain rule (`exp' = exp`, `tanh' = 1 − tanh²`).
macro_rules! dual_scalar {
    () => {
        #[inline(always)]
        fn value(&self) -> f64 {
            self.re
        }
        clamps_on_value!();
        #[inline(always)]
        fn exp_nonpositive(self) -> Self {
            let e = lane_math::exp_nonpositive(self.re);
            Self::new(e, self.eps * e)
        }
        #[inline(always)]
        fn lane_tanh(self) -> Self {
            let t = lane_math::tanh(self.re);
            Self::new(t, self.eps * (1.0 - t * t))
        }
    };
}

impl Scalar for Dual64 {
    dual_scalar!();
}

impl<const N: usize> Scalar for DualSVec64<N> {
    dual_scalar!();
}

/// `c` as a `T` (a constant: no derivative).
#[inline(always)]
pub fn c<T: Scalar>(c: f64) -> T {
    T::from(c)
}

/// Test helpers: the derivative by finite differences that the exact ones are checked
/// against.
#[cfg(test)]
pub(crate) mod finite_difference {
    /// Richardson-extrapolated central difference of `f` at `z` along `seed`, step `h`:
    /// `(4 D(h/2) − D(h))/3` with `D(h) = (f(z + h d) − f(z − h d))/(2h)`, error `O(h⁴)`.
    pub(crate) fn richardson<const N: usize, const M: usize>(f: impl Fn(&[f64; N]) -> [f64; M], z: &[f64; N], seed: &[f64; N], h: f64) -> [f64; M] {
        let central = |h: f64| {
            let plus = f(&std::array::from_fn(|k| z[k] + h * seed[k]));
            let minus = f(&std::array::from_fn(|k| z[k] - h * seed[k]));
            std::array::from_fn::<f64, M, _>(|i| (plus[i] - minus[i]) / (2.0 * h))
        };
        let (coarse, fine) = (central(h), central(0.5 * h));
        std::array::from_fn(|i| (4.0 * fine[i] - coarse[i]) / 3.0)
    }
}
