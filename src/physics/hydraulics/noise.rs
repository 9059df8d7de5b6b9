//! Seeded Gaussian sensor noise (MODEL.md section 3, "Sensors").
//!
//! Written here rather than taken from `rand`: a SplitMix64 generator and the Box–Muller
//! transform are a dozen lines, add no dependency to a crate built into every FMU, and
//! give the same sequence for the same seed on every platform and for every future build
//! (`rand` documents that `StdRng`'s algorithm may change between versions).

/// Zero-mean Gaussian noise of standard deviation `sigma`, reproducible from its seed.
/// Serializable, so a generator's position is part of an FMU state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GaussianNoise {
    state: u64,
    sigma: f64,
    /// Box–Muller makes samples in pairs; the second waits here.
    spare: Option<f64>,
}

impl GaussianNoise {
    /// `sigma` is used as `|sigma|`; 0 (or non-finite) makes an ideal sensor.
    pub fn new(seed: u64, sigma: f64) -> Self {
        let sigma = if sigma.is_finite() { sigma.abs() } else { 0.0 };
        Self { state: seed, sigma, spare: None }
    }

    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// SplitMix64 (Steele, Lea & Flood 2014): passes BigCrush, any seed (even 0) is fine.
    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1]: never 0, so `ln` in Box–Muller stays finite.
    fn uniform_open0(&mut self) -> f64 {
        ((self.next_u64() >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal sample.
    pub fn standard_normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let r = (-2.0 * self.uniform_open0().ln()).sqrt();
        let theta = 2.0 * std::f64::consts::PI * self.uniform_open0();
        self.spare = Some(r * theta.sin());
        r * theta.cos()
    }

    /// A noise sample `N(0, σ²)`.
    pub fn sample(&mut self) -> f64 {
        self.sigma * self.standard_normal()
    }

    /// `value` as a noisy sensor reads it. The generator advances even for σ = 0, so
    /// switching noise on does not shift the sequences of other channels.
    pub fn measure(&mut self, value: f64) -> f64 {
        value + self.sample()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_sequence_other_seed_other_sequence() {
        let mut a = GaussianNoise::new(42, 1e4);
        let mut b = GaussianNoise::new(42, 1e4);
        let mut c = GaussianNoise::new(43, 1e4);
        let sa: Vec<f64> = (0..1000).map(|_| a.sample()).collect();
        let sb: Vec<f64> = (0..1000).map(|_| b.sample()).collect();
        let sc: Vec<f64> = (0..1000).map(|_| c.sample()).collect();
        assert_eq!(sa, sb);
        assert!(sa.iter().zip(&sc).filter(|(x, y)| x == y).count() == 0);
        // A clone continues the same sequence (an FMU state copy must).
        let mut d = a.clone();
        assert_eq!(a.sample(), d.sample());
    }

    #[test]
    fn samples_have_mean_zero_and_std_sigma() {
        let sigma = 2.5e-5; // e.g. an LVDT, m
        let mut g = GaussianNoise::new(7, sigma);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| g.sample()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1) as f64;
        // Standard error of the mean σ/√n ≈ 0.0022 σ, of the std ≈ σ/√(2n) ≈ 0.0016 σ.
        assert!(mean.abs() < 0.01 * sigma, "mean {mean}");
        assert!((var.sqrt() / sigma - 1.0).abs() < 0.01, "std {}", var.sqrt());
        // Gaussian tails: about 4.55 % beyond 2σ, 0.27 % beyond 3σ.
        let beyond2 = xs.iter().filter(|x| x.abs() > 2.0 * sigma).count() as f64 / n as f64;
        let beyond3 = xs.iter().filter(|x| x.abs() > 3.0 * sigma).count() as f64 / n as f64;
        assert!((beyond2 - 0.0455).abs() < 0.003 && (beyond3 - 0.0027).abs() < 0.0006);
    }

    #[test]
    fn zero_sigma_is_an_ideal_sensor() {
        let mut g = GaussianNoise::new(1, 0.0);
        assert_eq!(g.measure(1.234), 1.234);
        assert_eq!(GaussianNoise::new(1, f64::NAN).sigma(), 0.0);
    }
}
