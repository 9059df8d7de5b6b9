//! SI units as the model description declares them: exponents of the SI base
//! units (and rad), plus the display units engineers read (deg, mm, bar, L/min).

/// Exponents of kg, m, s, A, K, mol, cd, rad, in the order FMI's `<BaseUnit>` names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BaseExponents {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub rad: i32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    /// display value = factor · SI value + offset
    pub factor: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub base: BaseExponents,
    pub display: &'static [DisplayUnit],
}

impl Unit {
    /// The display unit an engineer would pick by default, if any.
    pub fn default_display(&self) -> Option<&'static str> {
        self.display.first().map(|d| d.name)
    }
}

const fn base(kg: i32, m: i32, s: i32, a: i32, rad: i32) -> BaseExponents {
    BaseExponents { kg, m, s, a, rad }
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

pub const ONE: Unit = Unit { name: "1", base: base(0, 0, 0, 0, 0), display: &[] };
pub const M: Unit = Unit {
    name: "m",
    base: base(0, 1, 0, 0, 0),
    display: &[DisplayUnit { name: "mm", factor: 1e3 }],
};
pub const M_PER_S: Unit = Unit {
    name: "m/s",
    base: base(0, 1, -1, 0, 0),
    display: &[DisplayUnit { name: "mm/s", factor: 1e3 }],
};
pub const M_PER_S2: Unit = Unit { name: "m/s2", base: base(0, 1, -2, 0, 0), display: &[] };
pub const RAD: Unit = Unit {
    name: "rad",
    base: base(0, 0, 0, 0, 1),
    display: &[DisplayUnit { name: "deg", factor: DEG }],
};
pub const RAD_PER_S: Unit = Unit {
    name: "rad/s",
    base: base(0, 0, -1, 0, 1),
    display: &[DisplayUnit { name: "deg/s", factor: DEG }],
};
pub const RAD_PER_S2: Unit = Unit {
    name: "rad/s2",
    base: base(0, 0, -2, 0, 1),
    display: &[DisplayUnit { name: "deg/s2", factor: DEG }],
};
pub const S: Unit = Unit {
    name: "s",
    base: base(0, 0, 1, 0, 0),
    display: &[DisplayUnit { name: "ms", factor: 1e3 }],
};
pub const HZ: Unit = Unit { name: "Hz", base: base(0, 0, -1, 0, 0), display: &[] };
pub const V: Unit = Unit { name: "V", base: base(1, 2, -3, -1, 0), display: &[] };
pub const N: Unit = Unit {
    name: "N",
    base: base(1, 1, -2, 0, 0),
    display: &[DisplayUnit { name: "kN", factor: 1e-3 }],
};
pub const N_M: Unit = Unit { name: "N.m", base: base(1, 2, -2, 0, 0), display: &[] };
pub const PA: Unit = Unit {
    name: "Pa",
    base: base(1, -1, -2, 0, 0),
    display: &[DisplayUnit { name: "bar", factor: 1e-5 }, DisplayUnit { name: "MPa", factor: 1e-6 }],
};
pub const KG: Unit = Unit { name: "kg", base: base(1, 0, 0, 0, 0), display: &[] };
pub const KG_M2: Unit = Unit { name: "kg.m2", base: base(1, 2, 0, 0, 0), display: &[] };
pub const M2: Unit = Unit {
    name: "m2",
    base: base(0, 2, 0, 0, 0),
    display: &[DisplayUnit { name: "cm2", factor: 1e4 }],
};
pub const M3: Unit = Unit {
    name: "m3",
    base: base(0, 3, 0, 0, 0),
    display: &[DisplayUnit { name: "L", factor: 1e3 }],
};
pub const M3_PER_S: Unit = Unit {
    name: "m3/s",
    base: base(0, 3, -1, 0, 0),
    display: &[DisplayUnit { name: "L/min", factor: 6e4 }],
};
pub const KG_PER_M3: Unit = Unit { name: "kg/m3", base: base(1, -3, 0, 0, 0), display: &[] };
/// Leakage coefficient, volume flow per pressure.
pub const M3_PER_S_PA: Unit = Unit { name: "m3/(s.Pa)", base: base(-1, 4, 1, 0, 0), display: &[] };
/// Valve flow gain, volume flow per volt.
pub const M3_PER_S_V: Unit = Unit { name: "m3/(s.V)", base: base(-1, 1, 2, 1, 0), display: &[] };
pub const M_PER_V: Unit = Unit { name: "m/V", base: base(-1, -1, 3, 1, 0), display: &[] };
pub const N_S_PER_M: Unit = Unit { name: "N.s/m", base: base(1, 0, -1, 0, 0), display: &[] };
pub const N_PER_M: Unit = Unit { name: "N/m", base: base(1, 0, -2, 0, 0), display: &[] };
pub const PER_S: Unit = Unit { name: "1/s", base: base(0, 0, -1, 0, 0), display: &[] };
pub const PER_S2: Unit = Unit { name: "1/s2", base: base(0, 0, -2, 0, 0), display: &[] };

/// Pose components: metres for (x, y, z), radians for (roll, pitch, yaw).
pub fn pose(k: usize) -> Unit {
    if k < 3 { M } else { RAD }
}

pub fn pose_rate(k: usize) -> Unit {
    if k < 3 { M_PER_S } else { RAD_PER_S }
}

pub fn pose_acceleration(k: usize) -> Unit {
    if k < 3 { M_PER_S2 } else { RAD_PER_S2 }
}

/// Wrench components: newtons for the force, newton-metres for the torque.
pub fn wrench(k: usize) -> Unit {
    if k < 3 { N } else { N_M }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn volt_is_watt_per_ampere() {
        // V = W/A = kg·m²·s⁻³·A⁻¹
        assert_eq!(V.base, base(1, 2, -3, -1, 0));
        // m3/(s.V) · V = m3/s
        let q = M3_PER_S_V.base;
        assert_eq!(
            (q.kg + V.base.kg, q.m + V.base.m, q.s + V.base.s, q.a + V.base.a),
            (M3_PER_S.base.kg, M3_PER_S.base.m, M3_PER_S.base.s, M3_PER_S.base.a)
        );
        // m3/(s.Pa) · Pa = m3/s
        let c = M3_PER_S_PA.base;
        assert_eq!(
            (c.kg + PA.base.kg, c.m + PA.base.m, c.s + PA.base.s),
            (M3_PER_S.base.kg, M3_PER_S.base.m, M3_PER_S.base.s)
        );
        // m/V · V = m
        let k = M_PER_V.base;
        assert_eq!((k.kg + 1, k.m + 2, k.s - 3, k.a - 1), (0, 1, 0, 0));
    }

    #[test]
    fn display_factors_convert_to_what_engineers_read() {
        assert!((RAD.display[0].factor * std::f64::consts::PI - 180.0).abs() < 1e-12);
        assert!((PA.display[0].factor * 7.3e6 - 73.0).abs() < 1e-9);
        // 100 L/min is 1/600 m³/s
        assert!((M3_PER_S.display[0].factor / 600.0 - 100.0).abs() < 1e-9);
    }
}
