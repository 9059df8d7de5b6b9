//! `exp` and `tanh` in a form that vectorizes, for the friction ([`super::Friction`],
//! the six-lane legs).
//!
//! Why our own: the platform's libm is a call per value that no compiler vectorizes
//! (and differs between glibc, mingw and others in the last bit); the six legs' two
//! friction transcendentals through libm were ≈ 600 instructions per right-hand side,
//! more than the rest of the legs together. No well-kept crate offers a vectorizable
//! `f64` `exp`/`tanh` on stable Rust without `unsafe` in our code (`packed_simd`'s
//! `tanh` is a per-lane libm call, `sleef` needs nightly's portable SIMD), and the job
//! is small: the textbook reduction `e^x = 2^k e^r`, `k = round(x/ln 2)`,
//! `|r| ≤ ln 2 / 2` (Cody–Waite split of `ln 2`, so `r` is exact to an ulp), a degree-13
//! Taylor polynomial for `e^r − 1` (its truncation error `r^13/14!` ≈ 1e-17 of `r`;
//! evaluated by Estrin's scheme for a short dependency chain),
//! and `2^k` built from the exponent bits. Only operations of the x86-64 baseline
//! (SSE2: packed multiply, add, 64-bit integer add and shift) and no branch, so LLVM
//! vectorizes a loop of them; the results are the same on every target (no FMA
//! contraction, no libm). Accuracy against libm: test
//! `lane_exp_and_tanh_are_within_a_few_ulps_of_libm` (≤ 2 ulp for `exp`, `e^x − 1`,
//! ≤ 4 ulp for `tanh`).

/// `ln 2` split so that `k · LN2_HI` is exact for `|k| < 2^21` (its low 32 bits are 0):
/// 6.93147180369123816490e-1 and 1.90821492927058770002e-10.
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// `1.5 · 2^52`: adding it rounds a number of magnitude below 2^51 to an integer, which
/// then sits in the low bits of the sum.
const ROUNDING: f64 = 6_755_399_441_055_744.0;
/// Below this `e^x` is subnormal; the lanes flush it to 0 (≤ 2.2e-308, nothing a force
/// or rate here can resolve).
const SMALLEST_NORMAL_ARGUMENT: f64 = -708.0;

/// `(2^k, e^r − 1)` with `e^x = 2^k (1 + (e^r − 1))`, for `−708 ≤ x ≤ 709`.
#[inline(always)]
fn exp_parts(x: f64) -> (f64, f64) {
    let shifted = x * std::f64::consts::LOG2_E + ROUNDING;
    let k = shifted - ROUNDING;
    let r = (x - k * LN2_HI) - k * LN2_LO;
    // e^r − 1 = r (1 + r/2! + r²/3! + … + r^12/13!), Horner from the highest term.
    const C: [f64; 12] = [
        1.0 / 2.0,
        1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 120.0,
        1.0 / 720.0,
        1.0 / 5040.0,
        1.0 / 40320.0,
        1.0 / 362880.0,
        1.0 / 3628800.0,
        1.0 / 39916800.0,
        1.0 / 479001600.0,
        1.0 / 6227020800.0,
    ];
    // q = Σ C_j r^j by Estrin's scheme: pairs `C_2i + C_2i+1 r`, combined with r², r⁴,
    // r⁸. Its dependency chain is 4 multiply-adds deep where Horner's is 11 (the
    // friction's exp and tanh lie on the path from the state to the acceleration, which
    // bounds a right-hand side's latency); 3 more multiplications.
    let (r2, pair) = (r * r, |j: usize| C[j] + C[j + 1] * r);
    let (r4, r8) = (r2 * r2, (r2 * r2) * (r2 * r2));
    let q = ((pair(0) + pair(2) * r2) + (pair(4) + pair(6) * r2) * r4) + (pair(8) + pair(10) * r2) * r8;
    let em1 = r * (1.0 + r * q);
    // 2^k: k + 1023 into the exponent field (k is the low bits of `shifted`).
    let k_bits = shifted.to_bits().wrapping_sub(ROUNDING.to_bits());
    let scale = f64::from_bits(k_bits.wrapping_add(1023) << 52);
    (scale, em1)
}

/// `e^x` for `x ≤ 0` (as the Stribeck decay takes it); 0 below `e^{−708}`.
#[inline(always)]
pub fn exp_nonpositive(x: f64) -> f64 {
    let clamped = if x < SMALLEST_NORMAL_ARGUMENT { SMALLEST_NORMAL_ARGUMENT } else { x };
    let (scale, em1) = exp_parts(clamped);
    let e = scale + scale * em1;
    if x < SMALLEST_NORMAL_ARGUMENT {
        0.0
    } else {
        e
    }
}

/// `tanh z`: `−expm1(−2|z|) / (2 + expm1(−2|z|))` with the sign of `z` (accurate near 0,
/// where `e^{−2|z|}` alone would cancel), `±1` from `|z| ≥ 20` on (where it is so in
/// double precision: `1 − tanh z ≈ 2 e^{−2z}` < 2⁻⁵⁴).
#[inline(always)]
pub fn tanh(z: f64) -> f64 {
    let a = z.abs();
    let saturated = a >= 20.0;
    let x = if saturated { -40.0 } else { -2.0 * a };
    let (scale, em1) = exp_parts(x);
    let expm1 = (scale - 1.0) + scale * em1;
    let t = -expm1 / (2.0 + expm1);
    (if saturated { 1.0 } else { t }).copysign(z)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in ulps (of the larger magnitude) between two finite numbers.
    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        let scale = a.abs().max(b.abs());
        let ulp = f64::from_bits(scale.to_bits() + 1) - scale;
        (a - b).abs() / ulp
    }

    #[test]
    fn lane_exp_and_tanh_are_within_a_few_ulps_of_libm() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut uniform = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut worst_exp, mut worst_tanh) = (0.0f64, 0.0f64);
        for n in 0..200_000 {
            // Arguments over the working ranges, log-spaced so tiny ones are covered too.
            let magnitude = 10f64.powf(-12.0 + 14.8 * uniform()).min(708.0);
            let x = -magnitude;
            worst_exp = worst_exp.max(ulps(exp_nonpositive(x), x.exp()));
            let z = if n % 2 == 0 { magnitude.min(25.0) } else { -magnitude.min(25.0) };
            worst_tanh = worst_tanh.max(ulps(tanh(z), z.tanh()));
        }
        eprintln!("lane exp: {worst_exp} ulp, lane tanh: {worst_tanh} ulp, worst against libm");
        assert!(worst_exp <= 2.0, "exp off by {worst_exp} ulp");
        assert!(worst_tanh <= 4.0, "tanh off by {worst_tanh} ulp");
        // Edges: exact values where they are exact, the flush below e^-708.
        assert_eq!((exp_nonpositive(0.0), exp_nonpositive(-0.0)), (1.0, 1.0));
        assert_eq!((exp_nonpositive(-746.0), exp_nonpositive(-1e300)), (0.0, 0.0));
        assert_eq!((tanh(0.0), tanh(20.0), tanh(-1e300)), (0.0, 1.0, -1.0));
        assert!(tanh(18.0) < 1.0 && tanh(-18.0) > -1.0);
        assert_eq!(tanh(1e-300), 1e-300);
    }
}
