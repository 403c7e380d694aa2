//! Leg forward and inverse kinematics (docs/math.md section 2).
#![allow(non_snake_case)]

use approx::assert_relative_eq;
use crate::common::*;
use hexapose::*;
use proptest::prelude::*;

fn test_leg(knee: KneeBranch) -> Leg {
    Leg::new(Vec3::new(0.1, -0.1, 0.0), -0.5, [0.04, 0.12, 0.28], knee, [[-3.2, 3.2]; 3]).unwrap()
}

#[test]
fn forward_matches_the_paper_eq1_when_the_coxa_is_zero() {
    // paper eq. 1: tip = (C1 C23 L3 + C1 C2 L2, S1 C23 L3 + S1 C2 L2, S23 L3 + S2 L2)
    let leg = Leg::new(Vec3::zeros(), 0.0, [0.0, 0.12, 0.28], KneeBranch::Up, [[-3.2, 3.2]; 3]).unwrap();
    let q: [f64; 3] = [0.3, -0.2, -1.4];
    let (c1, s1, c2, s2) = (q[0].cos(), q[0].sin(), q[1].cos(), q[1].sin());
    let (c23, s23) = ((q[1] + q[2]).cos(), (q[1] + q[2]).sin());
    let expected = Vec3::new(
        c1 * c23 * 0.28 + c1 * c2 * 0.12,
        s1 * c23 * 0.28 + s1 * c2 * 0.12,
        s23 * 0.28 + s2 * 0.12,
    );
    assert_relative_eq!(leg.point_on_tibia(&q, 0.28), expected, epsilon = 1e-15);
}

#[test]
fn stance_angles_of_the_paper_robot_are_as_derived_by_hand() {
    // foot 0.0855 m out from the root, 0.29 m below: r = 0.0455 from the femur joint
    // cos(theta3) = (r^2 + z^2 - L2^2 - L3^2) / (2 L2 L3)
    let (r, z): (f64, f64) = (0.0455, -0.29);
    let cos3 = (r * r + z * z - 0.12f64.powi(2) - 0.28f64.powi(2)) / (2.0 * 0.12 * 0.28);
    let theta3 = -cos3.acos();
    let theta2 = z.atan2(r) - (0.28 * theta3.sin()).atan2(0.12 + 0.28 * theta3.cos());
    let robot = sphere_robot();
    let mut q = [[0.0; 3]; 6];
    robot.solve(&stance_pose(), &paper_footholds(), &flat(6), Correction::None, &mut q).unwrap();
    for qi in q {
        assert_relative_eq!(qi[0], 0.0, epsilon = 1e-14);
        assert_relative_eq!(qi[1], theta2, epsilon = 1e-14);
        assert_relative_eq!(qi[2], theta3, epsilon = 1e-14);
    }
    // about (0, -9.43, -95.66) deg
    assert!((q[0][1] / DEG + 9.43).abs() < 0.01 && (q[0][2] / DEG + 95.66).abs() < 0.01);
}

#[test]
fn tibia_rotation_x_axis_is_the_tibia_direction_and_y_the_knee_axis() {
    let leg = test_leg(KneeBranch::Up);
    let q: [f64; 3] = [0.4, 0.3, -1.2];
    let r = leg.tibia_rotation(&q);
    assert_relative_eq!(r.column(0).into_owned(), leg.tibia_direction(&q), epsilon = 1e-15);
    // the knee axis is perpendicular to the leg's vertical plane
    assert_relative_eq!(r.column(1).into_owned(), Vec3::new(-q[0].sin(), q[0].cos(), 0.0), epsilon = 1e-15);
    // moving along the tibia direction moves along the tibia
    let d = leg.point_on_tibia(&q, 0.2) - leg.point_on_tibia(&q, 0.1);
    assert_relative_eq!(d / 0.1, leg.tibia_direction(&q), epsilon = 1e-13);
}

#[test]
fn unreachable_reports_how_far_out() {
    let leg = test_leg(KneeBranch::Up);
    // straight out, 1 cm past full extension of femur + tibia
    let p = Vec3::new(0.04 + 0.12 + 0.28 + 0.01, 0.0, 0.0);
    match leg.inverse(3, &p, 0.28) {
        Err(Error::Unreachable { leg: 3, excess_m }) => assert_relative_eq!(excess_m, 0.01, epsilon = 1e-12),
        other => panic!("expected Unreachable, got {other:?}"),
    }
    // too close: 1 cm from the femur joint, the shortest reach is L3 - L2 = 0.16
    let p = Vec3::new(0.04 + 0.01, 0.0, 0.0);
    match leg.inverse(0, &p, 0.28) {
        Err(Error::Unreachable { excess_m, .. }) => assert_relative_eq!(excess_m, 0.15, epsilon = 1e-12),
        other => panic!("expected Unreachable, got {other:?}"),
    }
}

#[test]
fn joint_limit_names_leg_joint_angle_and_limits() {
    let leg = Leg::new(Vec3::zeros(), 0.0, [0.04, 0.12, 0.28], KneeBranch::Up,
        [[-1.0, 1.0], [-0.5, 0.5], [-2.0, 0.0]]).unwrap();
    assert!(leg.check_limits(0, &[0.0, 0.0, -1.0]).is_ok());
    assert_eq!(
        leg.check_limits(2, &[0.0, 0.7, -1.0]),
        Err(Error::JointLimit { leg: 2, joint: Joint::Femur, angle_rad: 0.7, min_rad: -0.5, max_rad: 0.5 })
    );
    assert!(matches!(leg.check_limits(0, &[0.0, 0.0, f64::NAN]), Err(Error::JointLimit { joint: Joint::Tibia, .. })));
}

#[test]
fn invalid_leg_geometry_is_refused() {
    let ok_limits = [[-1.0, 1.0]; 3];
    assert!(matches!(Leg::new(Vec3::zeros(), 0.0, [0.0, -0.1, 0.2], KneeBranch::Up, ok_limits), Err(Error::InvalidRobot { .. })));
    assert!(matches!(Leg::new(Vec3::zeros(), 0.0, [0.0, 0.1, 0.2], KneeBranch::Up, [[1.0, -1.0]; 3]), Err(Error::InvalidRobot { .. })));
    assert!(matches!(Leg::new(Vec3::new(f64::NAN, 0.0, 0.0), 0.0, [0.0, 0.1, 0.2], KneeBranch::Up, ok_limits), Err(Error::NonFinite { .. })));
}

proptest! {
    /// FK(IK(p)) = p over the workspace, for the tip and for a point inside the tibia,
    /// on both knee branches.
    #[test]
    fn forward_of_inverse_is_identity_over_the_workspace(
        yaw in -2.5f64..2.5, reach in 0.17f64..0.395, elevation in -1.5f64..1.2, s_frac in 0.9f64..1.0,
        up in proptest::bool::ANY,
    ) {
        let knee = if up { KneeBranch::Up } else { KneeBranch::Down };
        let leg = test_leg(knee);
        let s = 0.28 * s_frac;
        // a point at distance `reach` from the femur joint: always reachable for L2 = 0.12, s >= 0.252
        prop_assume!(reach < 0.12 + s - 1e-6 && reach > s - 0.12 + 1e-6);
        let r = 0.04 + reach * elevation.cos();
        let p = Vec3::new(r * yaw.cos(), r * yaw.sin(), reach * elevation.sin());
        let q = leg.inverse(0, &p, s).unwrap();
        prop_assert!((leg.point_on_tibia(&q, s) - p).norm() < 1e-12);
        match knee {
            KneeBranch::Up => prop_assert!(q[2] <= 0.0),
            KneeBranch::Down => prop_assert!(q[2] >= 0.0),
        }
    }

    /// IK(FK(q)) = q for angles on the leg's branch with the foot in front of the coxa.
    #[test]
    fn inverse_of_forward_is_identity_on_the_branch(t1 in -1.5f64..1.5, t2 in -1.2f64..1.2, t3 in -2.8f64..-0.1) {
        let leg = test_leg(KneeBranch::Up);
        let q = [t1, t2, t3];
        let p = leg.point_on_tibia(&q, 0.28);
        prop_assume!(p.x * t1.cos() + p.y * t1.sin() > 0.05); // in front: theta1 = atan2(y, x) unique
        let back = leg.inverse(0, &p, 0.28).unwrap();
        for j in 0..3 {
            prop_assert!((back[j] - q[j]).abs() < 1e-9, "{:?} -> {:?}", q, back);
        }
    }
}
