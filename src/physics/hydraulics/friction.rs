//! Smooth Stribeck friction of the piston and rod seals (MODEL.md section 3).

use super::HydraulicParams;
use crate::physics::scalar::{c, Scalar};

/// `F_f(v) = [F_c + (F_s − F_c) exp(−(v/v_s)²)] tanh(v/v_ε) + b v`: Coulomb level `F_c`,
/// breakaway peak towards `F_s` at low speed, viscous `b v`; the `tanh` replaces the sign
/// so the force is smooth (and Lipschitz, slope `F_s/v_ε` at rest) through zero velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Friction {
    pub f_c: f64,
    pub f_s: f64,
    pub v_s: f64,
    pub v_eps: f64,
    pub b: f64,
    /// `1/v_s`, `1/v_ε`: the force multiplies by them (a division costs ≈ 10× more).
    pub inv_v_s: f64,
    pub inv_v_eps: f64,
}

impl Friction {
    pub fn new(p: &HydraulicParams) -> Self {
        Self { f_c: p.f_c, f_s: p.f_s, v_s: p.v_s, v_eps: p.v_eps, b: p.b, inv_v_s: 1.0 / p.v_s, inv_v_eps: 1.0 / p.v_eps }
    }

    /// Friction force (N) at piston velocity `v` (m/s); it opposes motion, so the
    /// actuator force is `… − F_f(ẋ)`. `exp` and `tanh` are [`super::lane_math`]'s (within 1
    /// and 3 ulp of libm), so this is bit for bit the six-lane legs' friction and the same
    /// on every platform (the plant and the controllers' friction compensation alike).
    #[inline]
    pub fn force<T: Scalar>(&self, v: T) -> T {
        let r = v * self.inv_v_s;
        (c::<T>(self.f_c) + (-r * r).exp_nonpositive() * (self.f_s - self.f_c)) * (v * self.inv_v_eps).lane_tanh() + v * self.b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn friction() -> Friction {
        Friction::new(&HydraulicParams::default())
    }

    #[test]
    fn friction_is_odd_and_zero_at_rest() {
        let f = friction();
        assert_eq!(f.force(0.0), 0.0);
        for v in [1e-5, 3e-4, 2e-3, 0.01, 0.05, 0.4, 3.0] {
            assert_eq!(f.force(-v), -f.force(v));
            assert!(f.force(v) > 0.0);
        }
    }

    #[test]
    fn stribeck_peak_lies_below_v_s_and_reaches_about_f_s() {
        let f = friction();
        // Scan the seal part (without viscous b v) for its maximum.
        let (mut v_peak, mut f_peak) = (0.0, 0.0);
        for i in 1..=100_000 {
            let v = i as f64 * 1e-6; // up to 0.1 m/s
            let seal = f.force(v) - f.b * v;
            if seal > f_peak {
                (v_peak, f_peak) = (v, seal);
            }
        }
        assert!(v_peak > f.v_eps && v_peak < f.v_s, "peak at {v_peak} m/s");
        assert!(f_peak > 0.9 * f.f_s && f_peak <= f.f_s, "peak {f_peak} N");
        // The drop from the peak towards F_c is the Stribeck effect: at 3 v_s it is gone.
        assert!((f.force(3.0 * f.v_s) - f.b * 3.0 * f.v_s - f.f_c).abs() < 0.05);
    }

    #[test]
    fn friction_tends_to_coulomb_plus_viscous_at_speed() {
        let f = friction();
        for v in [0.1, 0.5, 1.0] {
            let expected = 150.0 + 800.0 * v; // MODEL.md F_c + b v
            assert!((f.force(v) - expected).abs() < 1e-9 * expected, "{v}: {}", f.force(v));
        }
    }
}
