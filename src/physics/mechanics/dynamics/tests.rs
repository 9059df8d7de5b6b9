//! The 13-body dynamics against their definitions: M the Hessian of the kinetic energy, G
//! the gradient of the potential, C q̄̇ the inertial forces by differences, energy
//! conserved, static forces that hold; the closed-form and lane passes against the body by body one.

use super::*;
use crate::physics::mechanics::test_util::Prng;

fn default_mechanics() -> Mechanics {
    Mechanics::new(Geometry::default(), MassProperties::default()).unwrap()
}

/// A less symmetric variant, so no term hides behind z_a = 0 or e_a = e_b.
fn variant_mechanics() -> Mechanics {
    let geometry = Geometry {
        z_a: 0.15,
        alpha_u: 0.25,
        ..Geometry::default()
    };
    let mass = MassProperties {
        e_a: 0.35,
        e_b: 0.6,
        i_a: [0.02, 0.9],
        i_p: [10.0, 14.0, 20.0],
        ..MassProperties::default()
    };
    Mechanics::new(geometry, mass).unwrap()
}

fn without_gravity(mechanics: Mechanics) -> Mechanics {
    Mechanics {
        mass: MassProperties {
            gravity: Vector3::zeros(),
            ..mechanics.mass
        },
        ..mechanics
    }
}

/// Positions of the 13 bodies, computed only from the geometry (no Jacobians),
/// so that finite differences of them test the analytic velocity maps.
struct BodyPositions {
    platform: Vector3<f64>,
    rotation: Matrix3<f64>,
    rod: [Vector3<f64>; 6],
    cylinder: [Vector3<f64>; 6],
    axis: [Vector3<f64>; 6],
}

fn body_positions(mech: &Mechanics, pose: &PoseState) -> BodyPositions {
    let rotation = pose.rotation();
    let mut rod = [Vector3::zeros(); 6];
    let mut cylinder = [Vector3::zeros(); 6];
    let mut axis = [Vector3::zeros(); 6];
    for i in 0..6 {
        let upper = pose.position + rotation * mech.joints.upper[i];
        let lower = mech.joints.lower[i];
        let n = (upper - lower).normalize();
        rod[i] = upper - n * mech.mass.e_a;
        cylinder[i] = lower + n * mech.mass.e_b;
        axis[i] = n;
    }
    BodyPositions {
        platform: pose.position,
        rotation,
        rod,
        cylinder,
        axis,
    }
}

/// Body velocities by central differences along `pose ⊕ t·twist`.
struct BodyVelocities {
    platform: Vector3<f64>,
    omega: Vector3<f64>,
    rod: [Vector3<f64>; 6],
    cylinder: [Vector3<f64>; 6],
    /// Leg angular velocity without spin, `n × ṅ`.
    swing: [Vector3<f64>; 6],
    axis: [Vector3<f64>; 6],
}

fn body_velocities(mech: &Mechanics, pose: &PoseState, twist: &Vector6<f64>) -> BodyVelocities {
    let h = 1e-6;
    let plus = body_positions(mech, &pose.displaced(&(twist * h)));
    let minus = body_positions(mech, &pose.displaced(&(twist * -h)));
    let here = body_positions(mech, pose);
    let d = |a: Vector3<f64>, b: Vector3<f64>| (a - b) / (2.0 * h);
    let skew = (plus.rotation - minus.rotation) / (2.0 * h) * here.rotation.transpose();
    BodyVelocities {
        platform: d(plus.platform, minus.platform),
        omega: Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]),
        rod: std::array::from_fn(|i| d(plus.rod[i], minus.rod[i])),
        cylinder: std::array::from_fn(|i| d(plus.cylinder[i], minus.cylinder[i])),
        swing: std::array::from_fn(|i| here.axis[i].cross(&d(plus.axis[i], minus.axis[i]))),
        axis: here.axis,
    }
}

fn leg_inertia(n: &Vector3<f64>, [axial, transverse]: [f64; 2]) -> Matrix3<f64> {
    n * n.transpose() * axial + (Matrix3::identity() - n * n.transpose()) * transverse
}

fn platform_inertia(mech: &Mechanics, rotation: &Matrix3<f64>) -> Matrix3<f64> {
    let i = mech.mass.i_p;
    rotation * Matrix3::from_diagonal(&Vector3::new(i[0], i[1], i[2])) * rotation.transpose()
}

/// Σ ½ m v² + ½ ωᵀ I ω over the 13 bodies, with finite-difference velocities.
fn kinetic_energy_by_differences(
    mech: &Mechanics,
    pose: &PoseState,
    twist: &Vector6<f64>,
) -> f64 {
    let v = body_velocities(mech, pose, twist);
    let m = &mech.mass;
    let mut energy = 0.5 * m.m_p * v.platform.norm_squared()
        + 0.5
            * v.omega
                .dot(&(platform_inertia(mech, &pose.rotation()) * v.omega));
    for i in 0..6 {
        let inertia = leg_inertia(&v.axis[i], m.i_a) + leg_inertia(&v.axis[i], m.i_b);
        energy += 0.5 * m.m_a * v.rod[i].norm_squared()
            + 0.5 * m.m_b * v.cylinder[i].norm_squared()
            + 0.5 * v.swing[i].dot(&(inertia * v.swing[i]));
    }
    energy
}

fn rk4_step(
    mech: &Mechanics,
    pose: &PoseState,
    twist: &Vector6<f64>,
    forces: &[f64; 6],
    dt: f64,
) -> (PoseState, Vector6<f64>) {
    let wrench = Vector6::zeros();
    let f = |p: &PoseState, v: &Vector6<f64>| {
        let (rate, acc) = mech.rigid_body_derivative(p, v, forces, &wrench).unwrap();
        (rate.coordinates(), acc)
    };
    let advance = |p: &PoseState, v: &Vector6<f64>, k: &([f64; 7], Vector6<f64>), h: f64| {
        let mut c = p.coordinates();
        for (coordinate, rate) in c.iter_mut().zip(k.0) {
            *coordinate += h * rate;
        }
        (PoseState::from_coordinates(&c).unwrap(), v + k.1 * h)
    };
    let k1 = f(pose, twist);
    let (p2, v2) = advance(pose, twist, &k1, 0.5 * dt);
    let k2 = f(&p2, &v2);
    let (p3, v3) = advance(pose, twist, &k2, 0.5 * dt);
    let k3 = f(&p3, &v3);
    let (p4, v4) = advance(pose, twist, &k3, dt);
    let k4 = f(&p4, &v4);
    let mut sum = ([0.0; 7], (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) / 6.0);
    for j in 0..7 {
        sum.0[j] = (k1.0[j] + 2.0 * k2.0[j] + 2.0 * k3.0[j] + k4.0[j]) / 6.0;
    }
    advance(pose, twist, &sum, dt)
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_over_workspace() {
    let mech = default_mechanics();
    let mut poses = Vec::new();
    let deg10 = 10f64.to_radians();
    // Every corner, edge and face centre of ±0.1 m, ±10° (3⁶ poses).
    for code in 0..729usize {
        let mut q = Vector6::zeros();
        let mut rest = code;
        for k in 0..6 {
            let level = (rest % 3) as f64 - 1.0;
            rest /= 3;
            q[k] = level * if k < 3 { 0.1 } else { deg10 };
        }
        poses.push(PoseState::from_pose(&q).unwrap());
    }
    // The stroke limits: all legs at l0 ± S/2 (pure heave, by FK), and along rays
    // of the six pose directions and random ones, the pose where the first leg
    // reaches its limit (bisection on the inverse kinematics).
    for lengths in [[mech.joints.min_length(); 6], [mech.joints.max_length(); 6]] {
        let fk = mech
            .joints
            .forward_kinematics(&lengths, &PoseState::home(), 1e-12, 50)
            .unwrap();
        poses.push(fk.pose);
    }
    let mut rng = Prng::new(21);
    let mut directions: Vec<Vector6<f64>> = (0..12)
        .map(|k| {
            Vector6::from_fn(|r, _| {
                if r == k / 2 {
                    if k % 2 == 0 {
                        1.0
                    } else {
                        -1.0
                    }
                } else {
                    0.0
                }
            })
        })
        .collect();
    directions.extend((0..40).map(|_| rng.vector6(1.0)));
    for direction in directions {
        let at = |s: f64| PoseState::from_pose(&(direction * s)).unwrap();
        let inside = |s: f64| {
            mech.joints
                .within_stroke(&mech.leg_kinematics(&at(s)).unwrap().lengths())
        };
        // March out to the first pose outside the stroke, then bisect that bracket.
        let (mut lo, mut hi) = (0.0, 0.01);
        while inside(hi) {
            (lo, hi) = (hi, hi + 0.01);
            assert!(hi < 2.0, "{direction} never leaves the stroke");
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if inside(mid) {
                lo = mid
            } else {
                hi = mid
            }
        }
        poses.push(at(lo));
    }
    let mut smallest = f64::INFINITY;
    for pose in &poses {
        let m = mech.mass_matrix(&mech.leg_kinematics(pose).unwrap());
        let asymmetry = (m - m.transpose()).amax() / m.amax();
        assert!(
            asymmetry < 1e-14,
            "asymmetry {asymmetry:e} at {}",
            pose.pose()
        );
        assert!(m.cholesky().is_some(), "Cholesky fails at {}", pose.pose());
        let eigen_min = m.symmetric_eigenvalues().min();
        assert!(eigen_min > 0.0);
        smallest = smallest.min(eigen_min);
    }
    eprintln!(
        "M over {} poses: smallest eigenvalue {smallest:.4}",
        poses.len()
    );
    // The legs only add inertia: M is at least the bare platform's (min inertia 12 kg·m²).
    assert!(smallest >= 12.0 * (1.0 - 1e-12));
}

#[test]
fn closed_form_terms_equal_the_body_by_body_products() {
    let mut rng = Prng::new(14);
    for mech in [default_mechanics(), variant_mechanics()] {
        for _ in 0..50 {
            let pose = rng.pose_near_home();
            let twist = rng.vector6(0.5);
            let legs = mech.leg_kinematics(&pose).unwrap();
            let fast = mech.dynamics_terms(&legs, &twist);
            let reference = mech.dynamics_terms_by_body_jacobians(&legs, &twist);
            let close = |a: &[f64], b: &[f64]| {
                let scale = b.iter().fold(1e-300f64, |s, v| s.max(v.abs()));
                a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-12 * scale)
            };
            assert!(close(fast.mass_matrix.as_slice(), reference.mass_matrix.as_slice()), "{} vs {}", fast.mass_matrix, reference.mass_matrix);
            assert!(close(fast.velocity_product.as_slice(), reference.velocity_product.as_slice()));
            assert!(close(fast.gravity.as_slice(), reference.gravity.as_slice()));
        }
    }
}

#[test]
fn the_terms_over_lanes_equal_the_leg_by_leg_pass_bit_for_bit() {
    let mut rng = Prng::new(19);
    for mech in [default_mechanics(), variant_mechanics()] {
        for _ in 0..200 {
            let pose = rng.pose_near_home();
            let twist = rng.vector6(2.0);
            let legs = mech.leg_kinematics(&pose).unwrap();
            let (lanes, by_leg) = (mech.dynamics_terms(&legs, &twist), mech.dynamics_terms_leg_by_leg(&legs, &twist));
            let bits = |t: &DynamicsTerms| -> Vec<u64> {
                t.mass_matrix.iter().chain(t.velocity_product.iter()).chain(t.gravity.iter()).map(|v| v.to_bits()).collect()
            };
            assert_eq!(bits(&lanes), bits(&by_leg), "at {} with twist {twist}", pose.pose());
            assert!(lanes.velocity_product.amax() > 0.0);
        }
    }
}

#[test]
fn kinetic_energy_matches_body_velocities_by_differences() {
    for mech in [default_mechanics(), variant_mechanics()] {
        let mut rng = Prng::new(5);
        let mut worst: f64 = 0.0;
        for _ in 0..50 {
            let pose = rng.pose_near_home();
            let twist = rng.vector6(0.5);
            let analytic = mech.kinetic_energy(&pose, &twist).unwrap();
            let differences = kinetic_energy_by_differences(&mech, &pose, &twist);
            worst = worst.max((analytic - differences).abs() / analytic);
        }
        eprintln!("KE analytic vs differences: worst relative error {worst:e}");
        assert!(worst < 1e-8);
    }
}

#[test]
fn mass_matrix_is_hessian_of_kinetic_energy() {
    for mech in [default_mechanics(), variant_mechanics()] {
        let mut rng = Prng::new(9);
        let mut worst: f64 = 0.0;
        for _ in 0..50 {
            let pose = rng.pose_near_home();
            let m = mech.mass_matrix(&mech.leg_kinematics(&pose).unwrap());
            // KE is quadratic in the twist, so polarization gives its Hessian exactly:
            // M_jk = KE(e_j + e_k) − KE(e_j) − KE(e_k), and M_jj = 2 KE(e_j).
            let ke = |v: Vector6<f64>| mech.kinetic_energy(&pose, &v).unwrap();
            let unit = |j: usize| Vector6::from_fn(|r, _| if r == j { 1.0 } else { 0.0 });
            for j in 0..6 {
                for k in 0..6 {
                    let hessian = if j == k {
                        2.0 * ke(unit(j))
                    } else {
                        ke(unit(j) + unit(k)) - ke(unit(j)) - ke(unit(k))
                    };
                    worst = worst.max((hessian - m[(j, k)]).abs() / m.amax());
                }
            }
        }
        eprintln!("M vs KE Hessian: worst error {worst:e} of max |M|");
        assert!(worst < 1e-12);
    }
}

#[test]
fn gravity_is_minus_gradient_of_potential_energy() {
    for mech in [default_mechanics(), variant_mechanics()] {
        let mut rng = Prng::new(13);
        let mut worst: f64 = 0.0;
        for _ in 0..50 {
            let pose = rng.pose_near_home();
            let g = mech.gravity(&mech.leg_kinematics(&pose).unwrap());
            let h = 1e-5;
            for j in 0..6 {
                // Same twist convention: translation, then rotation about axes of L.
                let e = Vector6::from_fn(|r, _| if r == j { h } else { 0.0 });
                let gradient = (mech.potential_energy(&pose.displaced(&e)).unwrap()
                    - mech.potential_energy(&pose.displaced(&-e)).unwrap())
                    / (2.0 * h);
                worst = worst.max((g[j] + gradient).abs() / g.amax());
            }
        }
        eprintln!("G vs -grad V: worst error {worst:e} of max |G|");
        assert!(worst < 1e-8);
    }
}

#[test]
fn velocity_product_matches_inertial_forces_by_differences() {
    // Along a constant twist (ċ, ω fixed in L), q̄̈ = 0, so each body's acceleration is
    // its bias acceleration. Then C q̄̇ · δq̄̇ is the power of the bodies' inertial forces
    // over the virtual twist δq̄̇; every quantity here comes from differences of
    // positions, independent of the analytic Jacobians.
    for mech in [default_mechanics(), variant_mechanics()] {
        let mut rng = Prng::new(17);
        let m = mech.mass;
        let mut worst: f64 = 0.0;
        for _ in 0..20 {
            let pose = rng.pose_near_home();
            let twist = rng.vector6(0.6);
            let analytic = mech.velocity_product(&mech.leg_kinematics(&pose).unwrap(), &twist);
            // Second differences of positions along the constant twist.
            let h = 3e-4;
            let plus = body_positions(&mech, &pose.displaced(&(twist * h)));
            let minus = body_positions(&mech, &pose.displaced(&(twist * -h)));
            let here = body_positions(&mech, &pose);
            let v = body_velocities(&mech, &pose, &twist);
            let second =
                |a: Vector3<f64>, b: Vector3<f64>, c: Vector3<f64>| (a - b * 2.0 + c) / (h * h);
            let rod_acc: [Vector3<f64>; 6] =
                std::array::from_fn(|i| second(plus.rod[i], here.rod[i], minus.rod[i]));
            let cyl_acc: [Vector3<f64>; 6] = std::array::from_fn(|i| {
                second(plus.cylinder[i], here.cylinder[i], minus.cylinder[i])
            });
            // d/dt (n × ṅ) = n × n̈.
            let swing_acc: [Vector3<f64>; 6] = std::array::from_fn(|i| {
                here.axis[i].cross(&second(plus.axis[i], here.axis[i], minus.axis[i]))
            });
            let mut expected = Vector6::zeros();
            for j in 0..6 {
                let delta = body_velocities(
                    &mech,
                    &pose,
                    &Vector6::from_fn(|r, _| if r == j { 1.0 } else { 0.0 }),
                );
                let i_p = platform_inertia(&mech, &pose.rotation());
                let mut power = delta.omega.dot(&v.omega.cross(&(i_p * v.omega)));
                for i in 0..6 {
                    let inertia =
                        leg_inertia(&v.axis[i], m.i_a) + leg_inertia(&v.axis[i], m.i_b);
                    power += m.m_a * rod_acc[i].dot(&delta.rod[i])
                        + m.m_b * cyl_acc[i].dot(&delta.cylinder[i])
                        + delta.swing[i].dot(
                            &(inertia * swing_acc[i]
                                + v.swing[i].cross(&(inertia * v.swing[i]))),
                        );
                }
                expected[j] = power;
            }
            worst = worst.max((analytic - expected).amax() / analytic.amax());
        }
        eprintln!("C qdot vs differences: worst error {worst:e} of max |C qdot|");
        assert!(worst < 1e-6);
    }
}

#[test]
fn kinetic_energy_is_conserved_without_forces() {
    for mech in [
        without_gravity(default_mechanics()),
        without_gravity(variant_mechanics()),
    ] {
        let mut pose =
            PoseState::from_pose(&Vector6::new(0.03, -0.02, 0.05, 0.05, -0.04, 0.1)).unwrap();
        let mut twist = Vector6::new(0.1, -0.05, 0.08, 0.3, -0.2, 0.25);
        let initial = mech.kinetic_energy(&pose, &twist).unwrap();
        let (dt, mut drift) = (1e-3, 0.0f64);
        for _ in 0..1000 {
            (pose, twist) = rk4_step(&mech, &pose, &twist, &[0.0; 6], dt);
            drift = drift
                .max((mech.kinetic_energy(&pose, &twist).unwrap() - initial).abs() / initial);
        }
        // The motion must be non-trivial for the test to mean anything.
        let moved = (pose.pose() - Vector6::new(0.03, -0.02, 0.05, 0.05, -0.04, 0.1)).amax();
        eprintln!("energy drift over 1 s: {drift:e} (pose moved {moved:.3})");
        assert!(moved > 0.05);
        assert!(drift <= 1e-6);
    }
}

#[test]
fn static_leg_forces_hold_the_platform() {
    let mech = default_mechanics();
    let home = PoseState::home();
    let forces = mech.static_leg_forces(&home).unwrap();
    let acceleration = mech
        .forward_dynamics(&home, &Vector6::zeros(), &forces, &Vector6::zeros())
        .unwrap();
    assert!(acceleration.amax() < 1e-12, "{acceleration}");

    let (mut pose, mut twist) = (home, Vector6::zeros());
    for _ in 0..500 {
        (pose, twist) = rk4_step(&mech, &pose, &twist, &forces, 1e-3);
    }
    let q = pose.pose();
    eprintln!("static hold 0.5 s: max |q| {:e}", q.amax());
    assert!(q.fixed_rows::<3>(0).amax() < 1e-6 && q.fixed_rows::<3>(3).amax() < 1e-6);

    // Σ F_i n_i,z = −G_z: the platform's weight plus what the legs hang on it.
    let legs = mech.leg_kinematics(&home).unwrap();
    let vertical: f64 = (0..6).map(|i| forces[i] * legs.legs[i].unit.z).sum();
    let g_z = mech.gravity(&legs)[2];
    assert!((vertical + g_z).abs() < 1e-9 * g_z.abs());
    // Independent share by virtual work: lifting the platform by δ lifts the rod COM
    // (at l − e_a from b) by δ(1 − e_a sin²λ / l) and the cylinder COM by δ e_b sin²λ / l,
    // λ the lean from vertical (ṅ = P v / l).
    let m = mech.mass;
    let sin2 = mech.joints.home_lean_angle().sin().powi(2);
    let l0 = mech.joints.l0;
    let supported_mass =
        m.m_p + 6.0 * (m.m_a * (1.0 - m.e_a * sin2 / l0) + m.m_b * m.e_b * sin2 / l0);
    let weight = 9.81 * supported_mass;
    eprintln!(
        "supported weight {weight:.3} N = {supported_mass:.3} kg; each leg {:.3} N",
        forces[0]
    );
    assert!((vertical - weight).abs() < 1e-9 * weight);
    // By symmetry the six forces are equal and push (positive).
    assert!(forces
        .iter()
        .all(|f| (f - forces[0]).abs() < 1e-9 * forces[0] && *f > 0.0));

    // Away from home the same helper must also give zero acceleration.
    let pose =
        PoseState::from_pose(&Vector6::new(0.05, -0.03, 0.08, 0.1, -0.05, 0.12)).unwrap();
    let forces = mech.static_leg_forces(&pose).unwrap();
    let acceleration = mech
        .forward_dynamics(&pose, &Vector6::zeros(), &forces, &Vector6::zeros())
        .unwrap();
    assert!(acceleration.amax() < 1e-12, "{acceleration}");
}

#[test]
fn symmetric_forces_in_heave_give_pure_heave() {
    let mech = default_mechanics();
    for z in [0.0, 0.1, -0.15] {
        let pose = PoseState::from_pose(&Vector6::new(0.0, 0.0, z, 0.0, 0.0, 0.0)).unwrap();
        let twist = Vector6::new(0.0, 0.0, 0.3, 0.0, 0.0, 0.0);
        let forces = [mech.static_leg_forces(&pose).unwrap()[0] + 500.0; 6];
        let acc = mech
            .forward_dynamics(&pose, &twist, &forces, &Vector6::zeros())
            .unwrap();
        assert!(acc[2].abs() > 1.0, "heave acceleration {}", acc[2]);
        for k in [0, 1, 3, 4, 5] {
            assert!(
                acc[k].abs() < 1e-12 * acc[2].abs(),
                "component {k} = {:e} at z = {z}",
                acc[k]
            );
        }
    }
}

#[test]
fn external_wrench_enters_like_a_force_on_the_platform() {
    // A wrench equal to J_lᵀ F must act exactly like the leg forces F.
    let mech = default_mechanics();
    let pose =
        PoseState::from_pose(&Vector6::new(0.02, 0.01, -0.03, 0.05, 0.02, -0.04)).unwrap();
    let twist = Vector6::new(0.1, 0.0, -0.1, 0.2, 0.1, 0.0);
    let forces = [1500.0, 1700.0, 1600.0, 1400.0, 1550.0, 1650.0];
    let legs = mech.leg_kinematics(&pose).unwrap();
    let by_legs = mech
        .forward_dynamics(&pose, &twist, &forces, &Vector6::zeros())
        .unwrap();
    let by_wrench = mech
        .forward_dynamics(
            &pose,
            &twist,
            &[0.0; 6],
            &legs.wrench_from_leg_forces(&forces),
        )
        .unwrap();
    assert!((by_legs - by_wrench).amax() < 1e-12 * by_legs.amax());
}

#[test]
fn bad_inputs_are_errors() {
    let bad = [
        MassProperties {
            m_p: 0.0,
            ..MassProperties::default()
        },
        MassProperties {
            i_p: [1.0, -1.0, 1.0],
            ..MassProperties::default()
        },
        MassProperties {
            m_a: f64::NAN,
            ..MassProperties::default()
        },
        MassProperties {
            gravity: Vector3::new(0.0, 0.0, f64::INFINITY),
            ..MassProperties::default()
        },
    ];
    for mass in bad {
        assert!(matches!(
            Mechanics::new(Geometry::default(), mass),
            Err(MechanicsError::InvalidParameter { .. })
        ));
    }
    let mech = default_mechanics();
    let home = PoseState::home();
    assert!(mech
        .forward_dynamics(
            &home,
            &Vector6::repeat(f64::NAN),
            &[0.0; 6],
            &Vector6::zeros()
        )
        .is_err());
    assert!(mech
        .forward_dynamics(
            &home,
            &Vector6::zeros(),
            &[f64::INFINITY; 6],
            &Vector6::zeros()
        )
        .is_err());
}

/// The mass table reads and writes every field, each row its own (distinct values come
/// back in their places), and validation names the row that breaks its rule.
#[test]
fn the_mass_table_covers_every_field_and_names_a_refused_element() {
    let values: [f64; MassProperties::COUNT] = std::array::from_fn(|k| 1.0 + k as f64);
    let m = MassProperties::from_values(&values);
    assert_eq!(m.values(), values);
    assert_eq!((m.m_p, m.i_p, m.i_b, m.gravity), (1.0, [2.0, 3.0, 4.0], [11.0, 12.0], Vector3::new(0.0, 0.0, -13.0)));
    assert_eq!(MassProperties::default().values()[MassProperties::COUNT - 1], 9.81);
    let mut bad = MassProperties::default();
    bad.i_p[1] = 0.0;
    match bad.validate() {
        Err(MechanicsError::InvalidParameter { name, reason, .. }) => assert_eq!((name, reason), ("I_p[2]", "must be positive")),
        other => panic!("{other:?}"),
    }
    bad = MassProperties { m_b: -1.0, ..MassProperties::default() };
    assert!(matches!(bad.validate(), Err(MechanicsError::InvalidParameter { name: "m_b", .. })));
}

/// The geometry table and `stroke` after it: every field in its place.
#[test]
fn the_geometry_table_covers_every_field() {
    let values: [f64; Geometry::COUNT] = std::array::from_fn(|k| 0.1 * (1.0 + k as f64));
    let g = Geometry::from_values(&values);
    assert_eq!(g.values(), values);
    assert_eq!((g.r_u, g.alpha_d, g.l0, g.stroke), (values[0], values[3], values[5], values[6]));
}

#[test]
fn dual_numbers_give_the_exact_derivatives_of_the_terms() {
    use crate::physics::scalar::finite_difference::richardson;
    use num_dual::Dual64;
    // The terms as a function of (pose 6-vector, twist): M, C q̄̇, G flattened.
    fn terms_at<T: RealField + Copy>(mech: &Mechanics, z: &[T; 12]) -> Vec<T> {
        let pose = Vector6::from_fn(|k, _| z[k]);
        let twist = Vector6::from_fn(|k, _| z[6 + k]);
        let t = mech.dynamics_terms_in(&mech.joints.legs_at_pose(&pose).unwrap(), &twist);
        t.mass_matrix.iter().chain(t.velocity_product.iter()).chain(t.gravity.iter()).copied().collect()
    }
    let mut rng = Prng::new(29);
    let mut worst: f64 = 0.0;
    for mech in [default_mechanics(), variant_mechanics()] {
        for _ in 0..30 {
            let (pose, twist) = (rng.pose_near_home().pose(), rng.vector6(1.0));
            let z: [f64; 12] = std::array::from_fn(|k| if k < 6 { pose[k] } else { twist[k - 6] });
            for seed in 0..12 {
                let direction: [f64; 12] = std::array::from_fn(|k| if k == seed { 1.0 } else { 0.0 });
                let dual: [Dual64; 12] = std::array::from_fn(|k| Dual64::new(z[k], direction[k]));
                let exact: Vec<f64> = terms_at(&mech, &dual).iter().map(|v| v.eps).collect();
                let fd: [f64; 48] = richardson(|z| terms_at(&mech, z).try_into().unwrap(), &z, &direction, 1e-3);
                let scale = exact.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);
                for (e, f) in exact.iter().zip(fd) {
                    let err = (e - f).abs() / e.abs().max(1e-3 * scale);
                    assert!(err <= 1e-6, "seed {seed}: exact {e:e}, difference {f:e}");
                    worst = worst.max(err);
                }
            }
        }
    }
    eprintln!("13-body terms, worst relative error {worst:e}");
}
