//! `M = L D Lᵀ` of the 6×6 mass matrix, and solves with it: what the plant's right-hand
//! side does with `M` at every evaluation in force mode (once per macro step in
//! hydraulic mode).
//!
//! nalgebra's `Cholesky` does the same through generic column views and copies of the
//! whole matrix; at this size those dominate (≈ 290 instructions to factor and ≈ 150 to
//! solve, against ≈ 100 and ≈ 70 floating-point operations). This one works on the packed
//! lower triangle, needs no square roots (`D` instead of `√D`) and multiplies by the
//! stored `1/d_j`. Plain `+ − × ÷` in a fixed order: the same results on every target.

use nalgebra::{Matrix6, Vector6};

/// Index of `(i, j)`, `j ≤ i`, in the row-packed lower triangle.
const fn packed(i: usize, j: usize) -> usize {
    i * (i + 1) / 2 + j
}

/// The factors of a symmetric positive definite 6×6 matrix `M = L D Lᵀ` (`L` unit lower
/// triangular, `D` diagonal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ldl6 {
    /// `L` below its unit diagonal, row-packed (the diagonal slots are unused).
    lower: [f64; 21],
    /// `1 / d_j`.
    inverse_diagonal: [f64; 6],
}

impl Ldl6 {
    /// Factors `m` from its lower triangle; `None` unless every pivot `d_j` is positive
    /// and finite (`m` positive definite).
    #[inline(always)]
    pub fn new(m: &Matrix6<f64>) -> Option<Self> {
        // Loops over all six indices with the triangle as a condition: constant trip
        // counts, which the compiler unrolls into straight-line code.
        let mut lower = [0.0; 21];
        let mut diagonal = [0.0; 6];
        let mut inverse_diagonal = [0.0; 6];
        for j in 0..6 {
            // l_jk d_k for k < j, reused down the column.
            let mut ld = [0.0; 6];
            let mut d = m[(j, j)];
            for k in 0..6 {
                if k < j {
                    ld[k] = lower[packed(j, k)] * diagonal[k];
                    d -= lower[packed(j, k)] * ld[k];
                }
            }
            diagonal[j] = d;
            inverse_diagonal[j] = 1.0 / d;
            for i in 0..6 {
                if i > j {
                    let mut s = m[(i, j)];
                    for k in 0..6 {
                        if k < j {
                            s -= lower[packed(i, k)] * ld[k];
                        }
                    }
                    lower[packed(i, j)] = s * inverse_diagonal[j];
                }
            }
        }
        // Checked once at the end: a bad pivot makes the later ones garbage, not a panic.
        // (`!(d > 0)` also catches NaN.)
        let positive_definite = diagonal.iter().fold(true, |ok, &d| ok & (d > 0.0) & (d < f64::INFINITY));
        positive_definite.then_some(Self { lower, inverse_diagonal })
    }

    /// `M⁻¹ b`: `L y = b`, `z = D⁻¹ y`, `Lᵀ x = z`.
    pub fn solve(&self, b: &Vector6<f64>) -> Vector6<f64> {
        let mut y = [0.0; 6];
        for i in 0..6 {
            let mut s = b[i];
            for k in 0..6 {
                if k < i {
                    s -= self.lower[packed(i, k)] * y[k];
                }
            }
            y[i] = s;
        }
        let mut x = [0.0; 6];
        for i in (0..6).rev() {
            let mut s = y[i] * self.inverse_diagonal[i];
            for k in 0..6 {
                if k > i {
                    s -= self.lower[packed(k, i)] * x[k];
                }
            }
            x[i] = s;
        }
        Vector6::from(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::mechanics::test_util::Prng;

    /// A random symmetric positive definite matrix with condition number around `1e3`.
    fn spd(rng: &mut Prng) -> Matrix6<f64> {
        let a = Matrix6::from_fn(|_, _| rng.symmetric());
        a * a.transpose() + Matrix6::identity() * 0.05
    }

    #[test]
    fn solves_like_nalgebras_cholesky() {
        let mut rng = Prng::new(21);
        for _ in 0..200 {
            let m = spd(&mut rng);
            let b = rng.vector6(10.0);
            let ours = Ldl6::new(&m).expect("positive definite").solve(&b);
            let reference = m.cholesky().unwrap().solve(&b);
            let residual = (m * ours - b).amax() / b.amax();
            assert!((ours - reference).amax() <= 1e-10 * reference.amax(), "{ours} vs {reference}");
            assert!(residual < 1e-12, "residual {residual:e}");
        }
    }

    #[test]
    fn refuses_what_is_not_positive_definite() {
        let mut m = Matrix6::identity();
        m[(3, 3)] = -1.0;
        assert!(Ldl6::new(&m).is_none());
        let mut singular = Matrix6::identity();
        singular[(5, 5)] = 0.0;
        assert!(Ldl6::new(&singular).is_none());
        let mut nan = Matrix6::identity();
        nan[(2, 0)] = f64::NAN;
        nan[(0, 2)] = f64::NAN;
        assert!(Ldl6::new(&nan).is_none());
        // Indefinite through an off-diagonal entry: [[1, 2], [2, 1]] in the corner.
        let mut indefinite = Matrix6::identity();
        indefinite[(1, 0)] = 2.0;
        indefinite[(0, 1)] = 2.0;
        assert!(Ldl6::new(&indefinite).is_none());
    }
}
