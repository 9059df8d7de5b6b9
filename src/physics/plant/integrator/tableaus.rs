//! The explicit embedded pairs' Butcher tableaus (Dormand–Prince 5(4), Bogacki–Shampine
//! 3(2)) and how each [`Method`] steps.

use super::{rosenbrock, Method};

/// An explicit embedded Runge–Kutta pair with first same as last: `stages` stages (the
/// last at the solution), rows `a` (zero-padded), error weights `e` (higher- minus
/// lower-order weights) and the step-size exponent `1/(lower order + 1)`.
pub(super) struct Tableau {
    pub(super) stages: usize,
    /// Whether the last two stages are both at `c = 1` (DP5): then
    /// `h ‖k_n − k_{n−1}‖ / ‖y_n − y_{n−1}‖` estimates `h |λ|` of the dominant mode.
    pub(super) stiffness_estimate: bool,
    pub(super) a: [[f64; 6]; 7],
    pub(super) e: [f64; 7],
    pub(super) exponent: f64,
}

/// Dormand–Prince 5(4).
pub(super) const DP5: Tableau = Tableau {
    stages: 7,
    stiffness_estimate: true,
    a: [
        [0.0; 6],
        [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
        [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
        [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
        [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
    ],
    e: [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0],
    exponent: 0.2,
};

/// Bogacki–Shampine 3(2).
pub(super) const BS3: Tableau = Tableau {
    stages: 4,
    stiffness_estimate: false,
    a: [
        [0.0; 6],
        [1.0 / 2.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 3.0 / 4.0, 0.0, 0.0, 0.0, 0.0],
        [2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0, 0.0, 0.0, 0.0],
        [0.0; 6],
        [0.0; 6],
        [0.0; 6],
    ],
    e: [2.0 / 9.0 - 7.0 / 24.0, 1.0 / 3.0 - 1.0 / 4.0, 4.0 / 9.0 - 1.0 / 3.0, -1.0 / 8.0, 0.0, 0.0, 0.0],
    exponent: 1.0 / 3.0,
};

/// How a [`Method`] steps.
pub(super) enum Scheme {
    Explicit(&'static Tableau),
    LinearlyImplicit(&'static rosenbrock::WTableau),
}

impl Method {
    pub(super) fn scheme(self) -> Scheme {
        match self {
            Method::Dp5 => Scheme::Explicit(&DP5),
            Method::Bs3 => Scheme::Explicit(&BS3),
            Method::Ros34pw2 => Scheme::LinearlyImplicit(&rosenbrock::ROS34PW2),
        }
    }
}

impl Scheme {
    pub(super) fn exponent(&self) -> f64 {
        match self {
            Scheme::Explicit(tab) => tab.exponent,
            Scheme::LinearlyImplicit(tab) => tab.exponent,
        }
    }
}
