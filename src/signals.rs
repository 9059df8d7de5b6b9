//! Reference signals: a sinusoid per degree of freedom with a smooth fade-in.

use std::f64::consts::TAU;

/// One faded sinusoid `offset + r(t)·A·sin(2π f t + φ)`, where the fade-in `r`
/// rises from 0 to 1 over `ramp_time` as the quintic smoothstep
/// `r(τ) = 10τ³ − 15τ⁴ + 6τ⁵`, τ = t / ramp_time. Its first and second derivatives
/// vanish at both ends, so the reference starts at rest with no acceleration step.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FadedSinusoid {
    pub amplitude: f64,
    pub frequency: f64,
    pub phase: f64,
    pub offset: f64,
    pub ramp_time: f64,
}

/// A signal value and its exact first and second time derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub value: f64,
    pub rate: f64,
    pub acceleration: f64,
}

/// The fade-in `r(t)` and its first two derivatives.
fn fade_in(t: f64, ramp_time: f64) -> (f64, f64, f64) {
    if ramp_time <= 0.0 || t >= ramp_time {
        return (1.0, 0.0, 0.0);
    }
    if t <= 0.0 {
        return (0.0, 0.0, 0.0);
    }
    let tau = t / ramp_time;
    let r = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    let dr = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / ramp_time;
    let ddr = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (ramp_time * ramp_time);
    (r, dr, ddr)
}

impl FadedSinusoid {
    /// The signal at time `t` since the start of the experiment.
    pub fn sample(&self, t: f64) -> Sample {
        let omega = TAU * self.frequency;
        let (sin, cos) = (omega * t + self.phase).sin_cos();
        let (r, dr, ddr) = fade_in(t, self.ramp_time);
        let a = self.amplitude;
        Sample {
            value: self.offset + a * r * sin,
            rate: a * (dr * sin + r * omega * cos),
            acceleration: a * (ddr * sin + 2.0 * dr * omega * cos - r * omega * omega * sin),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIGNAL: FadedSinusoid =
        FadedSinusoid { amplitude: 0.01, frequency: 3.0, phase: 0.4, offset: 0.02, ramp_time: 0.5 };

    #[test]
    fn derivatives_match_central_differences() {
        // Central differences are second order: halving h must cut the error by ~4.
        for &t in &[0.05, 0.2, 0.37, 0.49, 0.8, 1.7] {
            let err = |h: f64| {
                let (m, p) = (SIGNAL.sample(t - h), SIGNAL.sample(t + h));
                let s = SIGNAL.sample(t);
                let rate = (p.value - m.value) / (2.0 * h);
                let acc = (p.value - 2.0 * s.value + m.value) / (h * h);
                ((rate - s.rate).abs(), (acc - s.acceleration).abs())
            };
            let (r1, a1) = err(1e-3);
            let (r2, a2) = err(5e-4);
            // Truncation error h²/6 · y‴ with y‴ ≈ A ω³ ≈ 67 m/s³ here: about 1.1e-5.
            assert!(r1 < 3e-5 && a1 < 1e-2, "t = {t}: rate error {r1}, acceleration error {a1}");
            assert!(r2 < r1 / 3.0 || r1 < 1e-12, "rate error not second order at t = {t}");
            assert!(a2 < a1 / 3.0 || a1 < 1e-9, "acceleration error not second order at t = {t}");
        }
    }

    #[test]
    fn starts_at_rest_and_is_c2_across_the_ramp_end() {
        let s0 = SIGNAL.sample(0.0);
        assert_eq!((s0.value, s0.rate, s0.acceleration), (SIGNAL.offset, 0.0, 0.0));
        let (before, after) = (SIGNAL.sample(0.5 - 1e-9), SIGNAL.sample(0.5 + 1e-9));
        assert!((before.value - after.value).abs() < 1e-9);
        assert!((before.rate - after.rate).abs() < 1e-7);
        assert!((before.acceleration - after.acceleration).abs() < 1e-5);
    }

    #[test]
    fn after_the_ramp_it_is_the_plain_sinusoid() {
        for k in 0..50 {
            let t = 0.5 + 0.037 * k as f64;
            let s = SIGNAL.sample(t);
            let theta = TAU * 3.0 * t + 0.4;
            assert!((s.value - (0.02 + 0.01 * theta.sin())).abs() < 1e-15);
            assert!((s.rate - 0.01 * TAU * 3.0 * theta.cos()).abs() < 1e-13);
        }
    }

    #[test]
    fn no_ramp_means_full_amplitude_at_once() {
        let s = FadedSinusoid { ramp_time: 0.0, ..SIGNAL }.sample(0.0);
        assert!((s.value - (0.02 + 0.01 * 0.4f64.sin())).abs() < 1e-15);
    }
}
