//! One explicit embedded Runge–Kutta step: the stage sums (unrolled so that they
//! vectorize), its error estimate and first-same-as-last stage, the quaternion
//! projection of the solution.

use super::super::{Flat, Inputs, MechanicsTerms, Plant, PlantError, StateDerivative, N_STATE, QUATERNION};
use super::stiffness::stiffness_estimate;
use super::tableaus::Tableau;
use super::Stats;

/// One right-hand side, counting the work.
#[inline(always)]
pub(super) fn rhs(plant: &Plant, y: &Flat, inputs: &Inputs, terms: Option<&MechanicsTerms>, stats: &mut Stats) -> Result<Flat, PlantError> {
    stats.count_rhs(terms);
    plant.derivative(y, inputs, terms)
}

/// `out = base + Σ_j w_j rows_j`, component by component, summed in row order (the
/// same operations as the textbook loop). `S` is a constant, so the row loop unrolls
/// and the component loop vectorizes (a zero `w_j` adds an exact 0: the rates are
/// finite).
#[inline(always)]
pub(super) fn weighted_sum<const S: usize>(base: Option<&Flat>, w: &[f64; S], rows: [&Flat; S], out: &mut Flat) {
    for i in 0..N_STATE {
        let mut acc = match base {
            Some(b) => b[i],
            None => 0.0,
        };
        for j in 0..S {
            acc += w[j] * rows[j][i];
        }
        out[i] = acc;
    }
}

/// [`weighted_sum`] over the first `stages` rows of `k` (at most 7), dispatched to the
/// constant-size form.
#[inline(always)]
pub(super) fn stage_sum(base: Option<&Flat>, w: &[f64; 7], k: &[&Flat; 7], stages: usize, out: &mut Flat) {
    macro_rules! sum {
        ($n:literal) => {{
            let w: &[f64; $n] = w[..$n].try_into().expect("length $n");
            let rows: [&Flat; $n] = std::array::from_fn(|j| k[j]);
            weighted_sum::<$n>(base, w, rows, out)
        }};
    }
    match stages {
        1 => sum!(1),
        2 => sum!(2),
        3 => sum!(3),
        4 => sum!(4),
        5 => sum!(5),
        6 => sum!(6),
        _ => sum!(7),
    }
}

/// One step of the pair `tab` of size `h` from `y` with `k1 = f(y)`: into `err` the error
/// estimate vector (written only on success), into `last` the solution (its quaternion
/// renormalized) and the derivative there (FSAL, evaluated after the projection, so it is
/// exactly the next step's `f(y)`); returns the `h |λ|` estimate where the pair has one.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn erk_step(
    tab: &Tableau,
    plant: &Plant,
    y: &Flat,
    k1: &Flat,
    h: f64,
    inputs: &Inputs,
    terms: Option<&MechanicsTerms>,
    stats: &mut Stats,
    last: &mut StateDerivative,
    weights: &Flat,
    err: &mut Flat,
) -> Result<Option<f64>, PlantError> {
    // Stages 2 … n−1 (the first is `k1`, the last is evaluated into `last.rate`).
    let mut k = [[0.0; N_STATE]; 5];
    let n = tab.stages;
    let mut ys = [0.0; N_STATE];
    // The stage before the last, kept for the stiffness estimate (summed straight into it).
    let mut before_last = [0.0; N_STATE];
    for s in 1..n {
        let keep_stage = tab.stiffness_estimate && s == n - 2;
        // y + h Σ a_sj k_j, summed in stage order per component.
        let mut a = [0.0; 7];
        for j in 0..s {
            a[j] = tab.a[s][j] * h;
        }
        {
            let rows: [&Flat; 7] = std::array::from_fn(|j| if j == 0 { k1 } else { &k[(j - 1).min(4)] });
            stage_sum(Some(y), &a, &rows, s, if keep_stage { &mut before_last } else { &mut ys });
        }
        if s < n - 1 {
            stats.count_rhs(terms);
            plant.derivative_into(if keep_stage { &before_last } else { &ys }, inputs, terms, &mut k[s - 1])?;
            continue;
        }
        // The last stage is evaluated at the solution (FSAL). The projection onto
        // unit quaternions moves it by the quaternion's drift, O(tolerance), which
        // changes the error estimate by far less than the tolerance.
        normalize_quaternion(&mut ys);
        stats.count_rhs(terms);
        plant.derivative_keeping(&ys, inputs, terms, last)?;
        let e: [f64; 7] = std::array::from_fn(|j| tab.e[j] * h);
        let rows: [&Flat; 7] = std::array::from_fn(|j| match j {
            0 => k1,
            j if j == n - 1 => &last.rate,
            j => &k[(j - 1).min(4)],
        });
        stage_sum(None, &e, &rows, n, err);
        let stiffness =
            if tab.stiffness_estimate { Some(stiffness_estimate(h, [&last.rate, &k[n - 3]], [&ys, &before_last], weights)) } else { None };
        return Ok(stiffness);
    }
    unreachable!("the loop returns at its last stage")
}

pub(super) fn normalize_quaternion(y: &mut Flat) {
    let q = &mut y[QUATERNION];
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if n > 0.0 && n.is_finite() {
        q.iter_mut().for_each(|v| *v /= n);
    }
}
