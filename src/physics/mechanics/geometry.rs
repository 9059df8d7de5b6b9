//! Platform geometry (MODEL.md section 1): joint positions and the home height `H`.

use super::{MechanicsError, Result};
use crate::physics::params::{ParamSpec, Rule, SiUnit};
use nalgebra::Vector3;
use std::f64::consts::PI;

/// Geometric parameters (MODEL.md section 5). Angles in rad, lengths in m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// Upper joint radius `R_u`.
    pub r_u: f64,
    /// Lower joint radius `R_d`.
    pub r_d: f64,
    /// Upper joint pair half-spacing `α_u`.
    pub alpha_u: f64,
    /// Lower joint pair half-spacing `α_d`.
    pub alpha_d: f64,
    /// Height of the upper joint plane above the platform COM, `z_a`.
    pub z_a: f64,
    /// Joint-to-joint leg length at home (mid-stroke), `l0`.
    pub l0: f64,
    /// Full piston stroke `S`; legs range over `[l0 − S/2, l0 + S/2]`.
    pub stroke: f64,
}

impl Default for Geometry {
    fn default() -> Self {
        Self {
            r_u: 0.56,
            r_d: 1.20,
            alpha_u: 10f64.to_radians(),
            alpha_d: 10f64.to_radians(),
            z_a: 0.0,
            l0: 1.830,
            stroke: 0.74,
        }
    }
}

impl Geometry {
    /// Number of geometric parameters, `stroke` last.
    pub const COUNT: usize = 7;

    /// Every geometric parameter but `stroke`, in the order the FMUs declare them: FMI
    /// name, unit, rule, the range an interface accepts, description (`default` NaN: the
    /// defaults are [`Geometry::default`]'s, read through `get`). `stroke` is also the
    /// cylinder's and is declared from the hydraulic parameters' table, after these.
    pub const TABLE: [ParamSpec<Geometry>; Self::COUNT - 1] = {
        use Rule::*;
        use SiUnit::*;
        let third = std::f64::consts::FRAC_PI_3;
        [
            ParamSpec::row("R_u", "r_u", Metre, Positive, [1e-3, 100.0], "Upper joint radius", |g| g.r_u, |g, v| g.r_u = v),
            ParamSpec::row("R_d", "r_d", Metre, Positive, [1e-3, 100.0], "Lower joint radius", |g| g.r_d, |g, v| g.r_d = v),
            ParamSpec::row("alpha_u", "alpha_u", Radian, NonNegative, [0.0, third], "Upper joint pair half-spacing", |g| g.alpha_u, |g, v| g.alpha_u = v),
            ParamSpec::row("alpha_d", "alpha_d", Radian, NonNegative, [0.0, third], "Lower joint pair half-spacing", |g| g.alpha_d, |g, v| g.alpha_d = v),
            ParamSpec::row("z_a", "z_a", Metre, Finite, [-10.0, 10.0], "Upper joint plane above the platform COM", |g| g.z_a, |g, v| g.z_a = v),
            ParamSpec::row("l0", "l0", Metre, Positive, [1e-3, 100.0], "Joint-to-joint leg length at home (mid-stroke)", |g| g.l0, |g, v| g.l0 = v),
        ]
    };

    /// The parameters in [`Self::TABLE`]'s order, then `stroke`.
    pub fn values(&self) -> [f64; Self::COUNT] {
        let mut v = [self.stroke; Self::COUNT];
        for (v, spec) in v.iter_mut().zip(&Self::TABLE) {
            *v = (spec.get)(self);
        }
        v
    }

    /// Inverse of [`Self::values`].
    pub fn from_values(values: &[f64; Self::COUNT]) -> Self {
        let mut g = Self { stroke: values[Self::COUNT - 1], ..Self::default() };
        for (spec, v) in Self::TABLE.iter().zip(values) {
            (spec.set)(&mut g, *v);
        }
        g
    }
}

/// `Ok` if `value` is finite and `ok`, else the error naming the parameter.
pub(super) fn check(name: &'static str, value: f64, ok: bool, reason: &'static str) -> Result<()> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(MechanicsError::InvalidParameter {
            name,
            value,
            reason,
        })
    }
}

impl Geometry {
    /// Checks every parameter's physical range.
    pub fn validate(&self) -> Result<()> {
        check("R_u", self.r_u, self.r_u > 0.0, "must be positive")?;
        check("R_d", self.r_d, self.r_d > 0.0, "must be positive")?;
        let spacing = "must lie in [0, 60°] so the joint pairs do not swap";
        check(
            "alpha_u",
            self.alpha_u,
            (0.0..=PI / 3.0).contains(&self.alpha_u),
            spacing,
        )?;
        check(
            "alpha_d",
            self.alpha_d,
            (0.0..=PI / 3.0).contains(&self.alpha_d),
            spacing,
        )?;
        check("z_a", self.z_a, true, "must be finite")?;
        check("l0", self.l0, self.l0 > 0.0, "must be positive")?;
        check(
            "stroke",
            self.stroke,
            self.stroke >= 0.0 && self.stroke < 2.0 * self.l0,
            "must lie in [0, 2·l0) so the shortest leg is longer than zero",
        )?;
        Ok(())
    }

    /// Joint positions and the base height `H` that makes every leg `l0` long at home.
    pub fn joints(&self) -> Result<Joints> {
        self.validate()?;
        let deg120 = 2.0 * PI / 3.0;
        let deg60 = PI / 3.0;
        let mut lower_angle = [0.0; 6];
        let mut upper_angle = [0.0; 6];
        // MODEL.md section 1: per k, lower `120°k − α_d` pairs with upper
        // `120°k − 60° + α_u`, then lower `120°k + α_d` with upper `120°k + 60° − α_u`.
        for k in 0..3 {
            let base = deg120 * k as f64;
            lower_angle[2 * k] = base - self.alpha_d;
            upper_angle[2 * k] = base - deg60 + self.alpha_u;
            lower_angle[2 * k + 1] = base + self.alpha_d;
            upper_angle[2 * k + 1] = base + deg60 - self.alpha_u;
        }
        // By symmetry all legs have the same horizontal span at home; use leg 1.
        let horizontal = Vector3::new(
            self.r_u * upper_angle[0].cos() - self.r_d * lower_angle[0].cos(),
            self.r_u * upper_angle[0].sin() - self.r_d * lower_angle[0].sin(),
            0.0,
        )
        .norm();
        if horizontal >= self.l0 {
            return Err(MechanicsError::InvalidParameter {
                name: "l0",
                value: self.l0,
                reason: "shorter than the horizontal joint span: legs cannot reach at home",
            });
        }
        // Vertical leg extent at home is z_a + H.
        let base_height = (self.l0 * self.l0 - horizontal * horizontal).sqrt() - self.z_a;
        let upper =
            upper_angle.map(|a| Vector3::new(self.r_u * a.cos(), self.r_u * a.sin(), self.z_a));
        let lower =
            lower_angle.map(|b| Vector3::new(self.r_d * b.cos(), self.r_d * b.sin(), -base_height));
        Ok(Joints {
            upper,
            lower,
            base_height,
            l0: self.l0,
            stroke: self.stroke,
        })
    }
}

/// Joint positions derived from a [`Geometry`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joints {
    /// Upper (spherical) joints `a_i` in the body frame U.
    pub upper: [Vector3<f64>; 6],
    /// Lower (universal) joints `b_i` in the inertial frame L.
    pub lower: [Vector3<f64>; 6],
    /// `H`: depth of the lower joint plane below the home COM.
    pub base_height: f64,
    /// Leg length at home.
    pub l0: f64,
    /// Full stroke.
    pub stroke: f64,
}

impl Joints {
    /// Shortest leg length, `l0 − S/2`.
    pub fn min_length(&self) -> f64 {
        self.l0 - 0.5 * self.stroke
    }

    /// Longest leg length, `l0 + S/2`.
    pub fn max_length(&self) -> f64 {
        self.l0 + 0.5 * self.stroke
    }

    /// Whether every length is inside the stroke.
    #[cfg(test)]
    pub fn within_stroke(&self, lengths: &[f64; 6]) -> bool {
        lengths
            .iter()
            .all(|l| (self.min_length()..=self.max_length()).contains(l))
    }

    /// Angle of the legs from vertical at home (all legs lean equally).
    #[cfg(test)]
    pub fn home_lean_angle(&self) -> f64 {
        let leg = self.upper[0] - self.lower[0];
        (leg.z / leg.norm()).acos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    #[test]
    fn home_height_and_lean_match_model_md() {
        let joints = Geometry::default().joints().unwrap();
        // MODEL.md: H ≈ 1.620 m, lean ≈ 27.7°, both quoted to the last digit shown.
        assert!(
            (joints.base_height - 1.620).abs() < 0.0005,
            "H = {}",
            joints.base_height
        );
        let lean = joints.home_lean_angle().to_degrees();
        assert!((lean - 27.7).abs() < 0.05, "lean = {lean}°");
    }

    #[test]
    fn every_leg_is_l0_long_at_home() {
        for geometry in [
            Geometry::default(),
            Geometry {
                z_a: 0.1,
                alpha_u: 0.3,
                ..Geometry::default()
            },
        ] {
            let joints = geometry.joints().unwrap();
            for i in 0..6 {
                let length = (joints.upper[i] - joints.lower[i]).norm();
                assert!(
                    (length - geometry.l0).abs() < 1e-12,
                    "leg {} = {length}",
                    i + 1
                );
            }
        }
    }

    #[test]
    fn joints_have_threefold_symmetry() {
        let joints = Geometry::default().joints().unwrap();
        let turn = Rotation3::from_axis_angle(&Vector3::z_axis(), 2.0 * PI / 3.0);
        for i in 0..6 {
            // A 120° turn maps leg i onto leg i + 2 (same pair, next k).
            let j = (i + 2) % 6;
            assert!((turn * joints.upper[i] - joints.upper[j]).norm() < 1e-12);
            assert!((turn * joints.lower[i] - joints.lower[j]).norm() < 1e-12);
        }
    }

    #[test]
    fn leg_pairing_follows_model_md() {
        let g = Geometry::default();
        let joints = g.joints().unwrap();
        // Leg 1: lower at −α_d, upper at −60° + α_u; leg 2: lower at +α_d, upper at 60° − α_u.
        let angle = |v: &Vector3<f64>| v.y.atan2(v.x);
        assert!((angle(&joints.lower[0]) + g.alpha_d).abs() < 1e-12);
        assert!((angle(&joints.upper[0]) - (-PI / 3.0 + g.alpha_u)).abs() < 1e-12);
        assert!((angle(&joints.lower[1]) - g.alpha_d).abs() < 1e-12);
        assert!((angle(&joints.upper[1]) - (PI / 3.0 - g.alpha_u)).abs() < 1e-12);
        assert!((joints.upper[0].norm() - g.r_u).abs() < 1e-12);
        assert!((joints.lower[0].xy().norm() - g.r_d).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_are_rejected() {
        let bad = [
            Geometry {
                r_u: -0.1,
                ..Geometry::default()
            },
            Geometry {
                r_d: 0.0,
                ..Geometry::default()
            },
            Geometry {
                l0: f64::NAN,
                ..Geometry::default()
            },
            Geometry {
                alpha_u: 1.2,
                ..Geometry::default()
            },
            Geometry {
                stroke: 4.0,
                ..Geometry::default()
            },
            Geometry {
                l0: 0.5,
                ..Geometry::default()
            }, // too short to span joints
        ];
        for g in bad {
            assert!(
                matches!(g.joints(), Err(MechanicsError::InvalidParameter { .. })),
                "{g:?}"
            );
        }
    }
}
