//! Frequency-response measurement of a tracking run: the first harmonic of a signal by a
//! DFT over whole periods, and the gain and phase lag of an output against its reference.
//!
//! The window is the *last* whole periods of the samples given (docs/MODEL.md §6): the
//! largest number of periods that fits and is a whole number of samples, ending at the
//! last sample, so a start transient is left out rather than the settled end. The
//! Python master's report uses the same window (`stewart_cosim/metrics.py`,
//! `whole_period_window`); both test suites check it on the same signal with a transient.

use std::f64::consts::TAU;

/// The number of samples in the last whole periods of `frequency` among `len` samples
/// `dt` apart: `p` periods, the largest `p` whose `p / (frequency dt)` is a whole number
/// of samples (to 1e-6 of a sample). `None` when not even one period fits.
pub fn whole_period_samples(len: usize, dt: f64, frequency: f64) -> Option<usize> {
    let samples_per_period = 1.0 / (frequency * dt);
    let mut periods = (len as f64 / samples_per_period + 1e-9).floor();
    while periods >= 1.0 {
        let n = periods * samples_per_period;
        if (n - n.round()).abs() < 1e-6 {
            return Some((n.round() as usize).min(len));
        }
        periods -= 1.0;
    }
    None
}

/// The first harmonic of `x` at `frequency` as `(A, φ)` of `A sin(ωt + φ)`. `x[k]` is
/// sampled at `t0 + k dt`; only the last whole periods are used (`whole_period_samples`;
/// at least one is required), so the harmonic is exact for a pure sinusoid and leak-free
/// for anything periodic in that window.
pub fn harmonic(x: &[f64], t0: f64, dt: f64, frequency: f64) -> Option<(f64, f64)> {
    let n = whole_period_samples(x.len(), dt, frequency)?;
    let first = x.len() - n;
    let (mut s, mut c) = (0.0, 0.0);
    for (k, &v) in x.iter().enumerate().skip(first) {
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

    /// The window is the last whole periods: a start transient before them changes
    /// nothing. The same signal is checked in tests/python/package/test_cosim_metrics.py
    /// (`test_the_window_is_the_last_whole_periods_as_in_rust`), so the two sides cannot
    /// drift apart: 2 Hz at 1 ms, 2300 samples from t0 = 0.5 s (4.6 periods: the last 4
    /// are the last 2000 samples); the output is 0.8 times the reference, 27° behind, with
    /// an offset and a bump over the first 0.25 s that the first 4 periods would see.
    #[test]
    fn the_window_is_the_last_whole_periods() {
        let (f, dt, t0, len) = (2.0, 1e-3, 0.5, 2300);
        assert_eq!(whole_period_samples(len, dt, f), Some(2000));
        let t: Vec<f64> = (0..len).map(|k| t0 + k as f64 * dt).collect();
        let w = TAU * f;
        let r: Vec<f64> = t.iter().map(|t| 0.01 * (w * t).sin()).collect();
        let bump = |t: f64| if t - t0 < 0.25 { 0.002 * (1.0 - (TAU * (t - t0) / 0.25).cos()) } else { 0.0 };
        let y: Vec<f64> = t.iter().map(|&t| 0.008 * (w * t - 27f64.to_radians()).sin() + 0.003 + bump(t)).collect();
        let resp = response(&r, &y, t0, dt, f).unwrap();
        assert!((resp.lag_deg - 27.0).abs() < 1e-9, "{resp:?}");
        assert!((resp.gain_db - 20.0 * 0.8f64.log10()).abs() < 1e-9, "{resp:?}");
        // The first 4 periods would not have given it: the bump is in them.
        let first = response(&r[..2000], &y[..2000], t0, dt, f).unwrap();
        assert!((first.lag_deg - 27.0).abs() > 0.1 || (first.gain_db - 20.0 * 0.8f64.log10()).abs() > 0.01, "{first:?}");
        // Periods that are not a whole number of samples are not used: 1.5 Hz at 1 ms
        // fits 666.7 samples a period, so 3 periods (2000 samples) out of 2300.
        assert_eq!(whole_period_samples(len, dt, 1.5), Some(2000));
        assert_eq!(whole_period_samples(600, dt, 1.5), None);
    }
}
