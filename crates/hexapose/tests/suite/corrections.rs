//! The stateless corrections `none`, `paper`, `holonomic` (docs/math.md section 4) against
//! values worked out by hand from the paper's construction.
#![allow(non_snake_case)]

use approx::assert_relative_eq;
use crate::common::*;
use hexapose::foot::{roll_offset, solve_holonomic, solve_paper, Convergence, LegPlacement};
use hexapose::rotation::from_euler;
use hexapose::*;
use proptest::prelude::*;

const R: f64 = 0.010;

/// A leg whose frame is the world frame (root at the origin, no mount yaw, level body).
fn planar_leg() -> Leg {
    Leg::new(Vec3::zeros(), 0.0, [0.0, 0.12, 0.28], KneeBranch::Up, [[-3.2, 3.2]; 3]).unwrap()
}

#[test]
fn paper_correction_matches_the_hand_computed_centre() {
    // Uncorrected: q_bar = (0, 0, -60 deg), so the tibia is 30 deg from the vertical,
    // pointing outwards: u = (1/2, 0, -sqrt(3)/2), phi = pi/6, t = (1, 0, 0).
    // Foothold = the tip: (L2 + L3 cos(-60 deg), 0, L3 sin(-60 deg)) = (0.26, 0, -0.14 sqrt 3).
    let leg = planar_leg();
    let sqrt3 = 3f64.sqrt();
    let p_LF = Vec3::new(0.26, 0.0, -0.14 * sqrt3);
    // eqs. 12-13: Lambda = R phi t = (R pi/6, 0, 0); centre target C = F - Lambda + R n
    let expected_C = Vec3::new(0.26 - R * std::f64::consts::PI / 6.0, 0.0, -0.14 * sqrt3 + R);
    let q = solve_paper(&leg, 0, R, &p_LF).unwrap();
    assert_relative_eq!(leg.point_on_tibia(&q, 0.28 - R), expected_C, epsilon = 1e-14);
    // and the uncorrected solution really was the one assumed above
    let q_bar = leg.inverse(0, &p_LF, 0.28).unwrap();
    assert_relative_eq!(q_bar[2], -60.0 * DEG, epsilon = 1e-13);
    assert_relative_eq!(q_bar[1], 0.0, epsilon = 1e-13);
}

#[test]
fn holonomic_correction_recovers_a_hand_built_configuration() {
    // Choose the corrected angles q_h = (0.3, 0, -60 deg): the centre is at s = L3 - R, the tibia
    // is 30 deg off vertical with t = (cos 0.3, sin 0.3, 0). The foothold that makes q_h the
    // fixed point is F = C + R phi t - R n.
    let leg = planar_leg();
    let q_h = [0.3, 0.0, -60.0 * DEG];
    let rho = 0.12 + (0.28 - R) * 0.5;
    let p_C = Vec3::new(rho * 0.3f64.cos(), rho * 0.3f64.sin(), -(0.28 - R) * 3f64.sqrt() / 2.0);
    let t = Vec3::new(0.3f64.cos(), 0.3f64.sin(), 0.0);
    let p_F = p_C + t * (R * std::f64::consts::PI / 6.0) - Vec3::z() * R;
    let placement = LegPlacement { R_WL: Mat3::identity(), p_WO: Vec3::zeros() };
    let q = solve_holonomic(&leg, 0, R, &placement, &p_F, &Vec3::z(), &Convergence::default()).unwrap();
    for j in 0..3 {
        assert_relative_eq!(q[j], q_h[j], epsilon = 1e-11);
    }
}

#[test]
fn paper_and_holonomic_agree_for_a_level_body_only_to_first_order() {
    // level body: the leg frame's vertical is the true normal, so the two differ only because
    // `paper` takes phi from the uncorrected angles (one pass): a difference of order R^2/L
    let robot = sphere_robot();
    let (p_WF, planes) = (paper_footholds(), flat(6));
    let mut q_paper = [[0.0; 3]; 6];
    let mut q_holo = [[0.0; 3]; 6];
    robot.solve(&stance_pose(), &p_WF, &planes, Correction::Paper, &mut q_paper).unwrap();
    robot.solve(&stance_pose(), &p_WF, &planes, Correction::Holonomic, &mut q_holo).unwrap();
    let d = max_abs(&q_paper, &q_holo);
    assert!(d > 0.0 && d < 1e-3, "difference {d}");
}

#[test]
fn paper_uses_the_leg_frame_vertical_and_ignores_the_body_tilt() {
    // With the body rolled 8 deg, `paper` still offsets the centre along the leg frame's z and
    // puts the roll offset in the leg frame's horizontal plane; `holonomic` uses the world's z.
    let robot = sphere_robot();
    let pose = Pose::new(from_euler(EulerConvention::Paper, [0.0, 8.0 * DEG, 0.0]), Vec3::new(0.0, 0.0, 0.27));
    let (p_WF, planes) = (paper_footholds(), flat(6));
    let mut q = [[0.0; 3]; 6];
    robot.solve(&pose, &p_WF, &planes, Correction::Paper, &mut q).unwrap();
    for (i, leg) in robot.legs().iter().enumerate() {
        let placement = LegPlacement::new(leg, &pose);
        let p_LF = placement.to_leg(&p_WF[i]);
        let p_LC = leg.point_on_tibia(&q[i], leg.tibia_length - R);
        // C - F = R z_L - Lambda_L with Lambda_L horizontal in L
        assert_relative_eq!(p_LC.z - p_LF.z, R, epsilon = 1e-13);
    }
    robot.solve(&pose, &p_WF, &planes, Correction::Holonomic, &mut q).unwrap();
    let mut out = [FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() }; 6];
    robot.forward(&pose, &q, &planes, &mut out).unwrap();
    for (i, fk) in out.iter().enumerate() {
        // holonomic: the centre is exactly R above the ground in the world
        assert_relative_eq!(fk.p_WC.z, R, epsilon = 1e-12);
        // and the contact is F - R phi t with phi, t of the corrected tibia
        let lambda = roll_offset(i, &fk.R_WT.column(0).into_owned(), &Vec3::z(), R).unwrap();
        assert_relative_eq!(fk.p_WA, p_WF[i] - lambda, epsilon = 1e-11);
    }
}

#[test]
fn roll_offset_is_r_phi_along_the_tangential_tibia_direction() {
    let n = Vec3::z();
    // tibia straight down: no offset
    assert_relative_eq!(roll_offset(0, &-n, &n, R).unwrap(), Vec3::zeros());
    // 45 deg towards +x
    let u = Vec3::new(1.0, 0.0, -1.0).normalize();
    assert_relative_eq!(roll_offset(0, &u, &n, R).unwrap(), Vec3::new(R * std::f64::consts::FRAC_PI_4, 0.0, 0.0), epsilon = 1e-16);
    // horizontal or upward tibia: no contact
    assert!(matches!(roll_offset(4, &Vec3::x(), &n, R), Err(Error::InvalidContact { leg: 4, .. })));
    assert!(matches!(roll_offset(4, &Vec3::new(0.0, 0.6, 0.8), &n, R), Err(Error::InvalidContact { .. })));
}

proptest! {
    /// A point foot (R = 0) makes every stateless correction the uncorrected solution.
    #[test]
    fn point_foot_makes_all_corrections_identical(
        z in 0.22f64..0.30, heading in -6.0f64..6.0, roll in -8.0f64..8.0, pitch in -6.0f64..6.0,
        x in -0.01f64..0.01,
    ) {
        let robot = paper_robot(FootShape::Point);
        let pose = Pose::new(from_euler(EulerConvention::Paper, [heading * DEG, roll * DEG, pitch * DEG]), Vec3::new(x, 0.0, z));
        let (p_WF, planes) = (paper_footholds(), flat(6));
        let mut q_none = [[0.0; 3]; 6];
        // the property is about poses the legs can take: near the top of the range a strong
        // roll turns a rear coxa past its 60 deg limit, which is not this test's business
        prop_assume!(robot.solve(&pose, &p_WF, &planes, Correction::None, &mut q_none).is_ok());
        for c in [Correction::Paper, Correction::Holonomic] {
            let mut q = [[0.0; 3]; 6];
            robot.solve(&pose, &p_WF, &planes, c, &mut q).unwrap();
            prop_assert_eq!(q, q_none);
        }
        // rolling from the stance along the straight path to this pose also ends on `none`
        let path = PosePath::new(stance_pose(), pose, 1.0, Profile::Linear, RotationInterp::Slerp).unwrap();
        let times = path.times(50.0).unwrap();
        let mut q_path = vec![[0.0; 3]; 6 * times.len()];
        robot.solve_path(times.iter().map(|t| path.at(t)), &p_WF, &planes, Correction::Rolling, &mut q_path).unwrap();
        prop_assert!(max_abs(&q_path[q_path.len() - 6..], &q_none) < 1e-12);
    }

    /// The corrected tip never lies below the ground for a level body: the correction lifts
    /// the sphere so it touches instead of sinking R (1 - cos phi) in.
    #[test]
    fn round_foot_corrections_keep_the_sphere_on_not_in_the_ground(z in 0.22f64..0.30) {
        let robot = sphere_robot();
        let pose = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, z));
        let (p_WF, planes) = (paper_footholds(), flat(6));
        let mut out = [FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() }; 6];
        let mut q = [[0.0; 3]; 6];
        robot.solve(&pose, &p_WF, &planes, Correction::None, &mut q).unwrap();
        robot.forward(&pose, &q, &planes, &mut out).unwrap();
        // uncorrected: the centre is lower than R wherever the tibia is tilted
        prop_assert!(out.iter().all(|f| f.p_WC.z < R - 1e-6));
        for c in [Correction::Paper, Correction::Holonomic] {
            robot.solve(&pose, &p_WF, &planes, c, &mut q).unwrap();
            robot.forward(&pose, &q, &planes, &mut out).unwrap();
            prop_assert!(out.iter().all(|f| (f.p_WC.z - R).abs() < 1e-12));
        }
    }
}
