//! The robot: body pose to leg targets (paper eqs. 20-23), solving, forward kinematics,
//! reachability of the paper's scenario, and input errors.
#![allow(non_snake_case)]

use approx::assert_relative_eq;
use crate::common::*;
use hexapose::rotation::from_euler;
use hexapose::*;

fn zero_fk() -> FootKinematics {
    FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() }
}

#[test]
fn leg_targets_follow_the_paper_eq23_written_out() {
    // paper eq. 23: p_BF = R^T (p_WF + p_WG_current - p_WG_target) with W measured from the
    // current COG; for the start pose at the origin of motion that is R^T (p_WF - p_WB)
    let robot = sphere_robot();
    let pose = goal_pose();
    let p_WF = paper_footholds();
    let mut p_LF = [Vec3::zeros(); 6];
    robot.leg_targets(&pose, &p_WF, &mut p_LF).unwrap();
    let G_c = Vec3::new(0.0, 0.0, 0.29);
    for (i, leg) in robot.legs().iter().enumerate() {
        // the footholds measured from the current COG, as in the paper
        let p_GF = p_WF[i] - G_c;
        let p_BF = pose.rotation.transpose() * (p_GF + G_c - pose.position);
        let expected = leg.R_BL.transpose() * (p_BF - leg.p_BO);
        assert_relative_eq!(p_LF[i], expected, epsilon = 1e-15);
    }
}

#[test]
fn solved_tips_land_on_the_footholds_at_random_poses() {
    let robot = sphere_robot();
    let (p_WF, planes) = (paper_footholds(), flat(6));
    let mut q = [[0.0; 3]; 6];
    let mut fk = [zero_fk(); 6];
    for k in 0..50 {
        let a = k as f64 / 50.0;
        let pose = Pose::new(
            from_euler(EulerConvention::Ypr, [(a - 0.5) * 0.1, (0.3 - a) * 0.1, (a * 7.0).sin() * 0.1]),
            Vec3::new(0.01 * (a * 5.0).cos(), -0.01 * a, 0.23 + 0.06 * a),
        );
        robot.solve(&pose, &p_WF, &planes, Correction::None, &mut q).unwrap();
        robot.forward(&pose, &q, &planes, &mut fk).unwrap();
        for i in 0..6 {
            assert_relative_eq!(fk[i].p_WT, p_WF[i], epsilon = 1e-12);
            // the centre is R back along the tibia
            assert_relative_eq!((fk[i].p_WT - fk[i].p_WC).norm(), 0.010, epsilon = 1e-12);
        }
    }
}

#[test]
fn the_whole_paper_path_is_reachable_within_limits_with_margin_for_every_correction() {
    let robot = sphere_robot();
    let (p_WF, planes) = (paper_footholds(), flat(6));
    let path = paper_path();
    let times = path.times(1000.0).unwrap();
    for correction in Correction::ALL {
        let mut q = vec![[0.0; 3]; 6 * times.len()];
        let n = robot.solve_path(times.iter().map(|t| path.at(t)), &p_WF, &planes, correction, &mut q).unwrap();
        assert_eq!(n, times.len());
        // margin: 10 deg from every limit
        let mut worst = f64::INFINITY;
        for (k, qk) in q.iter().enumerate() {
            let leg = &robot.legs()[k % 6];
            for j in 0..3 {
                worst = worst.min(qk[j] - leg.limits[j][0]).min(leg.limits[j][1] - qk[j]);
            }
        }
        assert!(worst > 10.0 * DEG, "{}: margin {} deg", correction.name(), worst / DEG);
    }
}

#[test]
fn solving_all_legs_together_gives_the_leg_by_leg_angles_bit_for_bit_and_the_first_legs_error() {
    let robot = sphere_robot();
    let (mut p_WF, planes) = (paper_footholds(), flat(6));
    let mut q = [[0.0; 3]; 6];
    for correction in [Correction::None, Correction::Paper, Correction::Holonomic] {
        for k in 0..20 {
            let a = k as f64 / 20.0;
            let pose = Pose::new(
                from_euler(EulerConvention::Ypr, [(a - 0.5) * 0.2, (0.4 - a) * 0.1, (a * 5.0).sin() * 0.1]),
                Vec3::new(0.02 * (a * 3.0).cos(), 0.01 * a, 0.22 + 0.07 * a),
            );
            robot.solve(&pose, &p_WF, &planes, correction, &mut q).unwrap();
            for i in 0..6 {
                let alone = robot.solve_leg(i, &pose, &p_WF[i], &planes[i], correction).unwrap();
                assert_eq!(q[i], alone, "{} leg {i}", correction.name());
            }
        }
    }
    // leg 4's foothold 0.5 m out and leg 1 turned past its coxa limit: leg 1's error, the first
    // in leg order, although leg 4's reach fails before any angle is taken
    p_WF[4].y += 0.5;
    p_WF[1].x += 0.3;
    let stance = stance_pose();
    let alone = robot.solve_leg(1, &stance, &p_WF[1], &planes[1], Correction::None).unwrap_err();
    assert!(matches!(alone, Error::JointLimit { leg: 1, joint: Joint::Coxa, .. }), "{alone:?}");
    assert!(matches!(robot.solve_leg(4, &stance, &p_WF[4], &planes[4], Correction::None), Err(Error::Unreachable { .. })));
    for correction in [Correction::None, Correction::Paper, Correction::Holonomic] {
        assert_eq!(robot.solve(&stance, &p_WF, &planes, correction, &mut q).unwrap_err(), alone, "{}", correction.name());
    }
}

#[test]
fn all_legs_together_match_leg_by_leg_for_4_6_and_8_legs_on_their_own_sloped_planes() {
    // 2, 3 or 4 legs per side, spread over the paper's body length, each foot on a plane of
    // its own tilt: the side-by-side iterations must not mix the legs' data
    for per_side in [2usize, 3, 4] {
        let xs: Vec<f64> = (0..per_side).map(|k| -0.2635 + 0.527 * k as f64 / (per_side - 1) as f64).collect();
        let mut legs = Vec::new();
        let mut p_WF = Vec::new();
        for (y, yaw) in [(-0.100, -90.0 * DEG), (0.100, 90.0 * DEG)] {
            for &x in &xs {
                let limits = [[-60.0 * DEG, 60.0 * DEG], [-90.0 * DEG, 90.0 * DEG], [-170.0 * DEG, 0.0]];
                legs.push(Leg::new(Vec3::new(x, y, 0.0), yaw, [0.04, 0.12, 0.28], KneeBranch::Up, limits).unwrap());
                p_WF.push(Vec3::new(x, 1.855 * y, 0.0));
            }
        }
        let robot = Robot::new(&legs, FootShape::Sphere { radius: 0.010 }).unwrap();
        let planes: Vec<GroundPlane> = (0..legs.len())
            .map(|i| GroundPlane::new(p_WF[i], Vec3::new(0.04 * i as f64 - 0.1, 0.03 * (i % 3) as f64 - 0.03, 1.0)).unwrap())
            .collect();
        let mut q = vec![[0.0; 3]; legs.len()];
        for k in 0..10 {
            let a = k as f64 / 10.0;
            let pose = Pose::new(
                from_euler(EulerConvention::Ypr, [(a - 0.5) * 0.1, (0.4 - a) * 0.1, a * 0.05]),
                Vec3::new(0.01 * a, -0.01 * a, 0.24 + 0.04 * a),
            );
            for correction in [Correction::None, Correction::Holonomic] {
                robot.solve(&pose, &p_WF, &planes, correction, &mut q).unwrap();
                for i in 0..legs.len() {
                    let alone = robot.solve_leg(i, &pose, &p_WF[i], &planes[i], correction).unwrap();
                    assert_eq!(q[i], alone, "{} legs, {} leg {i}", legs.len(), correction.name());
                }
            }
        }
    }
}

#[test]
fn solve_refuses_rolling_and_bad_inputs_with_typed_errors() {
    let robot = sphere_robot();
    let (p_WF, planes) = (paper_footholds(), flat(6));
    let mut q = [[0.0; 3]; 6];
    assert_eq!(robot.solve(&stance_pose(), &p_WF, &planes, Correction::Rolling, &mut q), Err(Error::StatefulCorrection));
    assert_eq!(
        robot.solve(&stance_pose(), &p_WF[..5], &planes, Correction::None, &mut q),
        Err(Error::LengthMismatch { what: "footholds", expected: 6, got: 5 })
    );
    assert!(matches!(robot.solve(&stance_pose(), &p_WF, &planes[..2], Correction::None, &mut q), Err(Error::LengthMismatch { .. })));
    let mut nan_feet = p_WF.clone();
    nan_feet[2].x = f64::NAN;
    assert_eq!(robot.solve(&stance_pose(), &nan_feet, &planes, Correction::None, &mut q), Err(Error::NonFinite { what: "footholds" }));
    // the body 10 cm too high for the legs
    let high = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.45));
    assert!(matches!(robot.solve(&high, &p_WF, &planes, Correction::Paper, &mut q), Err(Error::Unreachable { leg: 0, .. })));
    // a heading of 70 deg turns every coxa past its 60 deg limit
    let turned = Pose::new(from_euler(EulerConvention::Paper, [70.0 * DEG, 0.0, 0.0]), Vec3::new(0.0, 0.0, 0.29));
    assert!(matches!(robot.solve(&turned, &p_WF, &planes, Correction::None, &mut q), Err(Error::JointLimit { joint: Joint::Coxa, .. })));
    // the error message carries the numbers
    let msg = format!("{}", robot.solve(&high, &p_WF, &planes, Correction::None, &mut q).unwrap_err());
    assert!(msg.starts_with("leg 0: target out of reach by") && msg.ends_with("mm"), "{msg}");
}

#[test]
fn robots_are_validated() {
    let legs = paper_legs();
    assert!(matches!(Robot::new(&[], FootShape::Point), Err(Error::InvalidRobot { .. })));
    let nine: Vec<Leg> = (0..9).map(|i| legs[i % 6]).collect();
    assert!(matches!(Robot::new(&nine, FootShape::Point), Err(Error::InvalidRobot { .. })));
    assert!(matches!(Robot::new(&legs, FootShape::Sphere { radius: 0.3 }), Err(Error::InvalidRobot { .. })));
    assert!(matches!(Robot::new(&legs, FootShape::Sphere { radius: -0.01 }), Err(Error::InvalidRobot { .. })));
    assert!(matches!(Robot::new(&legs, FootShape::Cylinder { radius: f64::NAN }), Err(Error::NonFinite { .. })));
    assert!(matches!(GroundPlane::new(Vec3::zeros(), Vec3::zeros()), Err(Error::InvalidArgument { .. })));
    let tilted = GroundPlane::new(Vec3::zeros(), Vec3::new(0.0, 0.0, 2.0)).unwrap();
    assert_relative_eq!(tilted.normal.norm(), 1.0);
}

#[test]
fn corrections_on_a_sloped_plane_keep_the_centre_r_from_that_plane() {
    // a 10 deg slope under every foot, through each foothold
    let robot = sphere_robot();
    let normal = Vec3::new(0.0, (10.0 * DEG).sin(), (10.0 * DEG).cos());
    let p_WF = paper_footholds();
    let planes: Vec<GroundPlane> = p_WF.iter().map(|f| GroundPlane::new(*f, normal).unwrap()).collect();
    let mut q = [[0.0; 3]; 6];
    let mut fk = [zero_fk(); 6];
    robot.solve(&stance_pose(), &p_WF, &planes, Correction::Holonomic, &mut q).unwrap();
    robot.forward(&stance_pose(), &q, &planes, &mut fk).unwrap();
    for i in 0..6 {
        assert_relative_eq!(planes[i].height(&fk[i].p_WC), 0.010, epsilon = 1e-12);
        assert_relative_eq!(planes[i].height(&fk[i].p_WA), 0.0, epsilon = 1e-12);
    }
}
