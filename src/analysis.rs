//! Frequency-response measurement of a tracking run: the first harmonic of a signal by a
//! DFT over whole periods, and the gain and phase lag of an output against its reference.

use std::f64::consts::TAU;

/// The first harmonic of `x` at `frequency` as `(A, φ)` of `A sin(ωt + φ)`. `x[k]` is sampled at `t0 + k dt`;
/// only the first whole number of periods is used (at least one is required), so the
/// harmonic is exact for a pure sinusoid and leak-free for anything periodic in that window.
pub fn harmonic(x: &[f64], t0: f64, dt: f64, frequency: f64) -> Option<(f64, f64)> {
    let samples_per_period = 1.0 / (frequency * dt);
    let periods = (x.len() as f64 / samples_per_period).floor();
    if periods < 1.0 {
        return None;
    }
    let n = (periods * samples_per_period).round() as usize;
    let n = n.min(x.len());
    let (mut s, mut c) = (0.0, 0.0);
    for (k, &v) in x[..n].iter().enumerate() {
        let (sin, cos) = (TAU * frequency * (t0 + k as f64 * dt)).sin_cos();
        s += v * sin;
        c += v * cos;
    }
    let (s, c) = (2.0 * s / n as f64, 2.0 * c / n as f64);
    // A sin(ωt + φ) = A cos φ sin ωt + A sin φ cos ωt
    Some((s.hypot(c), c.atan2(s)))
}

/// Amplitude ratio (dB) and phase lag (deg, positive = output behind) of `output` against
/// `reference` at `frequency`, both sampled at `t0 + k dt`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Response {
    pub gain_db: f64,
    pub lag_deg: f64,
}

pub fn response(reference: &[f64], output: &[f64], t0: f64, dt: f64, frequency: f64) -> Option<Response> {
    let (a_r, p_r) = harmonic(reference, t0, dt, frequency)?;
    let (a_y, p_y) = harmonic(output, t0, dt, frequency)?;
    if a_r == 0.0 {
        return None;
    }
    let mut lag = (p_r - p_y).to_degrees();
    while lag > 180.0 {
        lag -= 360.0;
    }
    while lag <= -180.0 {
        lag += 360.0;
    }
    Some(Response { gain_db: 20.0 * (a_y / a_r).log10(), lag_deg: lag })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_synthetic_sinusoid_of_known_lag_and_gain() {
        // Reference 10 mm at 2.5 Hz; output 0.8 times it, 27° behind, plus an offset and a
        // 3rd harmonic that whole periods must reject; window starts at an odd time.
        let (f, dt, t0) = (2.5, 1e-3, 1.2345);
        let t: Vec<f64> = (0..2000).map(|k| t0 + k as f64 * dt).collect();
        let w = TAU * f;
        let r: Vec<f64> = t.iter().map(|t| 0.01 * (w * t).sin()).collect();
        let lag = 27f64.to_radians();
        let y: Vec<f64> =
            t.iter().map(|t| 0.003 + 0.008 * (w * t - lag).sin() + 0.002 * (3.0 * w * t + 0.4).sin()).collect();
        let resp = response(&r, &y, t0, dt, f).unwrap();
        assert!((resp.lag_deg - 27.0).abs() < 1e-9, "{resp:?}");
        assert!((resp.gain_db - 20.0 * 0.8f64.log10()).abs() < 1e-9, "{resp:?}");
        // A lead comes out negative; too short a window gives None.
        let lead: Vec<f64> = t.iter().map(|t| 0.01 * (w * t + 0.1).sin()).collect();
        assert!((response(&r, &lead, t0, dt, f).unwrap().lag_deg + 0.1f64.to_degrees()).abs() < 1e-9);
        assert!(response(&r[..100], &y[..100], t0, dt, f).is_none());
    }
}
