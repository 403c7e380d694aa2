//! The `rolling` correction: rolling without slip, stepped along a path (docs/math.md 4).
#![allow(non_snake_case)]

use approx::assert_relative_eq;
use crate::common::*;
use hexapose::rotation::{from_euler, rot_z};
use hexapose::*;
use nalgebra::Rotation3;

const R: f64 = 0.010;

fn zero_fk() -> FootKinematics {
    FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() }
}

/// Rotation vector by nalgebra's own log, an implementation independent of ours.
fn rotvec_reference(r: &Mat3) -> Vec3 {
    Rotation3::from_matrix_unchecked(*r).scaled_axis()
}

/// Steps a rolling state along the paper path at `rate`; returns the final contacts.
fn roll_paper_path(robot: &Robot, rate: f64) -> Vec<FootContact> {
    let path = paper_path();
    let (p_WF, planes) = (paper_footholds(), flat(6));
    let mut state = RollingState::new(robot, &path.at(0.0), &p_WF, &planes).unwrap();
    let mut q = [[0.0; 3]; 6];
    for t in path.times(rate).unwrap().iter().skip(1) {
        state.step(robot, &path.at(t), &mut q).unwrap();
    }
    state.contacts().to_vec()
}

#[test]
fn rolling_keeps_the_centre_at_height_r_and_satisfies_the_no_slip_step_equation() {
    let robot = sphere_robot();
    let path = paper_path();
    let (p_WF, planes) = (paper_footholds(), flat(6));
    let mut state = RollingState::new(&robot, &path.at(0.0), &p_WF, &planes).unwrap();
    // the start: the contact is the foothold, the centre R above it
    for (c, f) in state.contacts().iter().zip(&p_WF) {
        assert_relative_eq!(c.p_WA, *f, epsilon = 1e-15);
        assert_relative_eq!(c.p_WC, f + Vec3::z() * R, epsilon = 1e-15);
    }
    let mut q = [[0.0; 3]; 6];
    let mut fk_prev = [zero_fk(); 6];
    state.joint_angles(&mut q);
    robot.forward(&path.at(0.0), &q, &planes, &mut fk_prev).unwrap();
    let mut worst_step = 0.0f64;
    let mut worst_height = 0.0f64;
    let mut moved = 0.0f64;
    for t in path.times(1000.0).unwrap().iter().skip(1) {
        let pose = path.at(t);
        state.step(&robot, &pose, &mut q).unwrap();
        // check against forward kinematics of the returned angles, not the tracker's state
        let mut fk = [zero_fk(); 6];
        robot.forward(&pose, &q, &planes, &mut fk).unwrap();
        for i in 0..6 {
            let w = rotvec_reference(&(fk[i].R_WT * fk_prev[i].R_WT.transpose()));
            let predicted = fk_prev[i].p_WC + w.cross(&Vec3::z()) * R;
            worst_step = worst_step.max((fk[i].p_WC - predicted).norm());
            worst_height = worst_height.max((fk[i].p_WC.z - R).abs());
        }
        fk_prev = fk;
    }
    for (c, f) in state.contacts().iter().zip(&p_WF) {
        moved = moved.max((c.p_WA - f).norm());
    }
    assert!(worst_step < 1e-9, "no-slip step equation residual {worst_step:e} m");
    assert!(worst_height < 1e-12, "centre height error {worst_height:e} m");
    // and the feet really rolled: contacts moved by a good part of a millimetre
    assert!(moved > 2e-4, "contacts moved only {moved:e} m");
}

#[test]
fn rolling_about_a_fixed_axis_moves_the_contact_r_times_the_angle() {
    // One leg in the x-z plane; the body slides along x so the tibia tilts in that plane only:
    // the sphere rolls about the fixed y axis and its contact moves by exactly -R dphi along x,
    // dphi the change of the tibia's elevation, whatever the step size.
    let leg = Leg::new(Vec3::zeros(), 0.0, [0.0, 0.12, 0.28], KneeBranch::Up, [[-3.2, 3.2]; 3]).unwrap();
    let robot = Robot::new(&[leg], FootShape::Sphere { radius: R }).unwrap();
    let p_WF = [Vec3::new(0.2, 0.0, 0.0)];
    let planes = [GroundPlane::FLAT];
    let pose = |x: f64| Pose::new(Mat3::identity(), Vec3::new(x, 0.0, 0.3));
    let mut state = RollingState::new(&robot, &pose(0.0), &p_WF, &planes).unwrap();
    let elevation = |c: &FootContact| c.R_WT[(2, 0)].atan2(c.R_WT[(0, 0)]);
    let start = state.contacts()[0];
    let mut q = [[0.0; 3]];
    for k in 1..=37 {
        state.step(&robot, &pose(0.05 * k as f64 / 37.0), &mut q).unwrap();
    }
    let end = state.contacts()[0];
    let d_elevation = elevation(&end) - elevation(&start);
    assert!(d_elevation.abs() > 0.05);
    // raising the tibia's elevation by d turns it by w = -d y, so the centre moves by
    // R (w x z) = -R d x
    let expected = Vec3::new(-R * d_elevation, 0.0, 0.0);
    assert_relative_eq!(end.p_WA - start.p_WA, expected, epsilon = 1e-13);
}

#[test]
fn spin_about_the_normal_does_not_move_a_rolling_contact_but_moves_the_holonomic_one() {
    // One leg; the body yaws by delta about the vertical line through the foot's centre. The
    // leg keeps its angles, the tibia spins about n: a rolling contact stays put. The holonomic
    // contact F - R phi t turns with t and moves by 2 R phi sin(delta / 2).
    let leg = Leg::new(Vec3::zeros(), 0.0, [0.0, 0.12, 0.28], KneeBranch::Up, [[-3.2, 3.2]; 3]).unwrap();
    let robot = Robot::new(&[leg], FootShape::Sphere { radius: R }).unwrap();
    let p_WF = [Vec3::new(0.2, 0.0, 0.0)];
    let planes = [GroundPlane::FLAT];
    let X0 = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.3));
    let mut state = RollingState::new(&robot, &X0, &p_WF, &planes).unwrap();
    let c0 = state.contacts()[0];
    let pivot = c0.p_WC;
    let delta = 20.0 * DEG;
    let yawed = |a: f64| {
        let r = rot_z(a);
        Pose::new(r, pivot + r * (X0.position - pivot))
    };
    let mut q = [[0.0; 3]];
    for k in 1..=200 {
        state.step(&robot, &yawed(delta * k as f64 / 200.0), &mut q).unwrap();
    }
    let c1 = state.contacts()[0];
    assert_relative_eq!(c1.p_WA, c0.p_WA, epsilon = 1e-12);
    for j in 0..3 {
        assert_relative_eq!(c1.q[j], c0.q[j], epsilon = 1e-10);
    }
    // the holonomic contact turns with the leg: from yaw 0 to yaw delta it moves by about
    // 2 R phi sin(delta / 2) (about: the pivot is the rolling centre, not the holonomic one)
    let holonomic_contact = |pose: &Pose| {
        let mut q_h = [[0.0; 3]];
        let mut fk = [zero_fk()];
        robot.solve(pose, &p_WF, &planes, Correction::Holonomic, &mut q_h).unwrap();
        robot.forward(pose, &q_h, &planes, &mut fk).unwrap();
        (fk[0].p_WA, (-fk[0].R_WT[(2, 0)]).acos())
    };
    let (a0, phi) = holonomic_contact(&yawed(0.0));
    let (a1, _) = holonomic_contact(&yawed(delta));
    let moved = (a1 - a0).norm();
    assert!(phi > 0.1);
    assert_relative_eq!(moved, 2.0 * R * phi * (delta / 2.0).sin(), max_relative = 0.05);
}

#[test]
fn rolling_converges_at_second_order_as_the_step_shrinks() {
    // the discrete no-slip update sums rotation vectors of the steps; their difference from
    // the integral of the angular velocity is O(dt^3) per step, so O(dt^2) over the path
    let robot = sphere_robot();
    let reference = roll_paper_path(&robot, 8000.0);
    let error_at = |rate: f64| {
        roll_paper_path(&robot, rate)
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a.p_WA - b.p_WA).norm())
            .fold(0.0, f64::max)
    };
    let errors: Vec<f64> = [62.5, 125.0, 250.0, 500.0].iter().map(|&r| error_at(r)).collect();
    let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("contact error vs 8 kHz at 62.5, 125, 250, 500 Hz: {errors:?}; observed orders {orders:.2?}");
    assert!(errors[0] > errors[3], "errors do not shrink: {errors:?}");
    for order in &orders {
        assert!(*order > 1.5, "observed order {order} (errors {errors:?})");
    }
    // already at 125 Hz the contact is within a micrometre of the converged one
    assert!(errors[1] < 1e-6);
}

#[test]
fn cylinder_rolls_only_about_its_axis() {
    // Under pure spin about the normal a cylinder (axis = knee axis, horizontal here) does not
    // roll either; in the leg's plane it rolls like a sphere.
    let leg = Leg::new(Vec3::zeros(), 0.0, [0.0, 0.12, 0.28], KneeBranch::Up, [[-3.2, 3.2]; 3]).unwrap();
    let cyl = Robot::new(&[leg], FootShape::Cylinder { radius: R }).unwrap();
    let sph = Robot::new(&[leg], FootShape::Sphere { radius: R }).unwrap();
    let p_WF = [Vec3::new(0.2, 0.0, 0.0)];
    let planes = [GroundPlane::FLAT];
    let pose = |x: f64| Pose::new(Mat3::identity(), Vec3::new(x, 0.0, 0.3));
    let mut a = RollingState::new(&cyl, &pose(0.0), &p_WF, &planes).unwrap();
    let mut b = RollingState::new(&sph, &pose(0.0), &p_WF, &planes).unwrap();
    let mut q = [[0.0; 3]];
    for k in 1..=50 {
        a.step(&cyl, &pose(0.001 * k as f64), &mut q).unwrap();
        b.step(&sph, &pose(0.001 * k as f64), &mut q).unwrap();
    }
    assert_relative_eq!(a.contacts()[0].p_WA, b.contacts()[0].p_WA, epsilon = 1e-14);
    // a body roll about x tilts the knee axis: the sphere rolls sideways, the cylinder not
    let rolled = |r: f64| Pose::new(from_euler(EulerConvention::Paper, [0.0, r, 0.0]), Vec3::new(0.05, 0.0, 0.3));
    let start_a = a.contacts()[0].p_WA;
    let start_b = b.contacts()[0].p_WA;
    for k in 1..=50 {
        a.step(&cyl, &rolled(0.1 * DEG * k as f64), &mut q).unwrap();
        b.step(&sph, &rolled(0.1 * DEG * k as f64), &mut q).unwrap();
    }
    let side_a = (a.contacts()[0].p_WA - start_a).y.abs();
    let side_b = (b.contacts()[0].p_WA - start_b).y.abs();
    assert!(side_b > 1e-5 && side_a < 0.05 * side_b, "sideways roll: cylinder {side_a:e}, sphere {side_b:e}");
}

#[test]
fn rolling_errors_are_typed_and_leave_the_state_unchanged() {
    let robot = sphere_robot();
    let (p_WF, planes) = (paper_footholds(), flat(6));
    // off the ground
    let mut off = p_WF.clone();
    off[3].z = 0.002;
    assert_eq!(
        RollingState::new(&robot, &stance_pose(), &off, &planes).map(|_| ()),
        Err(Error::FootholdOffGround { leg: 3, distance_m: 0.002 })
    );
    // not converged when allowed one iteration
    let mut state = RollingState::new(&robot, &stance_pose(), &p_WF, &planes).unwrap();
    let before = state;
    state.convergence.max_iterations = 1;
    let mut q = [[0.0; 3]; 6];
    let err = state.step(&robot, &paper_path().at(0.5), &mut q).unwrap_err();
    assert!(matches!(err, Error::NotConverged { leg: 0, iterations: 1, .. }), "{err:?}");
    assert_eq!(state.contacts(), before.contacts());
    // a jump: the body lifted far above the feet in one step
    state.convergence = Convergence::default();
    let high = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.6));
    assert!(matches!(state.step(&robot, &high, &mut q), Err(Error::StepTooLarge { .. })));
    assert_eq!(state.contacts(), before.contacts());
    // out of reach: the body lifted in 5 mm steps until the legs cannot follow
    let mut lifted = state;
    let err = (1..100)
        .map(|k| Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.29 + 0.005 * k as f64)))
        .find_map(|pose| {
            let last = lifted;
            lifted.step(&robot, &pose, &mut q).err().map(|e| (e, last))
        })
        .unwrap();
    assert!(matches!(err.0, Error::Unreachable { leg: 0, .. }), "{:?}", err.0);
    assert_eq!(lifted, err.1, "the failed step leaves the state as it was");
    // a non-finite pose
    let nan = Pose::new(Mat3::identity(), Vec3::new(f64::NAN, 0.0, 0.29));
    assert_eq!(state.step(&robot, &nan, &mut q), Err(Error::NonFinite { what: "body pose" }));
    // wrong output length
    let mut short = [[0.0; 3]; 5];
    assert!(matches!(state.step(&robot, &stance_pose(), &mut short), Err(Error::LengthMismatch { .. })));
}

#[test]
fn invalid_contact_when_the_tibia_points_away_from_the_ground() {
    // One knee-down leg reaching for a foothold above the femur joint: the tibia points up.
    let leg = Leg::new(Vec3::zeros(), 0.0, [0.0, 0.12, 0.28], KneeBranch::Down, [[-3.2, 3.2]; 3]).unwrap();
    let robot = Robot::new(&[leg], FootShape::Sphere { radius: R }).unwrap();
    let pose = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, -0.1));
    let p_WF = [Vec3::new(0.3, 0.0, 0.0)];
    let mut q = [[0.0; 3]];
    let err = robot.solve(&pose, &p_WF, &[GroundPlane::FLAT], Correction::Holonomic, &mut q).unwrap_err();
    assert!(matches!(err, Error::InvalidContact { leg: 0, phi_rad } if phi_rad > std::f64::consts::FRAC_PI_2), "{err:?}");
    assert!(matches!(
        RollingState::new(&robot, &pose, &p_WF, &[GroundPlane::FLAT]),
        Err(Error::InvalidContact { .. })
    ));
}

#[test]
fn a_rolling_step_that_jumps_beyond_the_small_step_bound_is_refused_and_leaves_the_state() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let start = stance_pose();
    let planes = [GroundPlane::FLAT; 6];
    let mut state = RollingState::new(&robot, &start, &feet, &planes).unwrap();
    let before = state;
    let mut q = [[0.0; 3]; 6];
    let mut jump = start;
    jump.position.x += MAX_ROLLING_STEP_M * 1.5;
    match state.step(&robot, &jump, &mut q) {
        Err(Error::StepTooLarge { translation_m, max_translation_m, .. }) => {
            assert_relative_eq!(translation_m, MAX_ROLLING_STEP_M * 1.5, epsilon = 1e-12);
            assert_eq!(max_translation_m, MAX_ROLLING_STEP_M);
        }
        other => panic!("expected StepTooLarge, got {other:?}"),
    }
    assert_eq!(state, before);
    let mut turn = start;
    turn.rotation = rot_z(MAX_ROLLING_STEP_RAD * 1.2) * start.rotation;
    assert!(matches!(state.step(&robot, &turn, &mut q), Err(Error::StepTooLarge { .. })));
    // the same move cut into steps within the bound goes through
    for k in 1..=3 {
        let mut p = start;
        p.position.x += MAX_ROLLING_STEP_M * 1.5 * k as f64 / 3.0;
        state.step(&robot, &p, &mut q).unwrap();
    }
}

#[test]
fn solve_path_steps_names_the_first_pose_that_fails() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let planes = [GroundPlane::FLAT; 6];
    let start = stance_pose();
    // straight up, 5 mm per pose: the legs run out of reach at some pose
    let poses: Vec<Pose> = (0..200)
        .map(|k| {
            let mut p = start;
            p.position.z += 0.005 * k as f64;
            p
        })
        .collect();
    for correction in Correction::ALL {
        let mut q = vec![[0.0; 3]; poses.len() * 6];
        let err = robot.solve_path_steps(poses.iter().copied(), &feet, &planes, correction, &mut q).unwrap_err();
        assert!(err.step > 0 && err.step < poses.len(), "{correction:?} {err:?}");
        // the poses before it solve, the pose itself does not
        let mut q_ok = vec![[0.0; 3]; err.step * 6];
        robot.solve_path(poses[..err.step].iter().copied(), &feet, &planes, correction, &mut q_ok).unwrap();
        assert_eq!(robot.solve_path(poses[..=err.step].iter().copied(), &feet, &planes, correction, &mut q).unwrap_err(), err.error);
    }
}
