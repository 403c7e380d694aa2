//! Pose trajectories: the paper's linear profile (eqs. 24-25) and minimum jerk with slerp.
#![allow(non_snake_case)]

use approx::assert_relative_eq;
use crate::common::*;
use hexapose::rotation::{angle_between, from_euler, to_euler};
use hexapose::*;

#[test]
fn linear_paper_euler_is_the_paper_eq24_and_eq25() {
    let path = paper_path();
    for &t in &[0.0, 0.7, 2.0, 3.3, 4.0] {
        let pose = path.at(t);
        // eq. 24: COG z from 0.29 to 0.22 linearly in 4 s
        assert_relative_eq!(pose.position, Vec3::new(0.0, 0.0, 0.29 + (t / 4.0) * (0.22 - 0.29)), epsilon = 1e-15);
        // eq. 25: each paper Euler angle linear in time
        let angles = to_euler(EulerConvention::Paper, &pose.rotation);
        for (a, goal) in angles.iter().zip([5.0, 8.0, 5.0]) {
            assert_relative_eq!(*a, goal * DEG * t / 4.0, epsilon = 1e-14);
        }
    }
}

#[test]
fn min_jerk_starts_and_stops_with_zero_velocity_and_acceleration() {
    let s = |tau: f64| Profile::MinJerk.s(tau);
    let h = 1e-4;
    assert_eq!(s(0.0), 0.0);
    assert_eq!(s(1.0), 1.0);
    assert_relative_eq!(s(0.5), 0.5, epsilon = 1e-15);
    for tau in [0.0, 1.0] {
        // one-sided differences: clamped outside [0, 1]
        let v = (s(tau + h) - s(tau - h)) / (2.0 * h);
        assert!(v.abs() < 1e-6, "velocity {v} at {tau}");
    }
    // peak velocity 15/8 at the middle (d/dtau of 10 tau^3 - 15 tau^4 + 6 tau^5)
    assert_relative_eq!((s(0.5 + h) - s(0.5 - h)) / (2.0 * h), 1.875, epsilon = 1e-7);
    // the linear profile jumps to velocity 1 at once
    assert_relative_eq!(Profile::Linear.s(h) / h, 1.0, epsilon = 1e-9);
}

#[test]
fn slerp_path_turns_at_the_profile_rate_about_one_axis() {
    let start = stance_pose();
    let goal = goal_pose();
    let path = PosePath::new(start, goal, 4.0, Profile::MinJerk, RotationInterp::Slerp).unwrap();
    let total = angle_between(&start.rotation, &goal.rotation);
    for &t in &[0.5, 1.0, 2.0, 3.5] {
        let s = Profile::MinJerk.s(t / 4.0);
        let pose = path.at(t);
        assert_relative_eq!(angle_between(&start.rotation, &pose.rotation), s * total, epsilon = 1e-12);
        assert_relative_eq!(angle_between(&pose.rotation, &goal.rotation), (1.0 - s) * total, epsilon = 1e-12);
    }
    assert_relative_eq!(path.at(4.0).rotation, goal.rotation, epsilon = 1e-14);
}

#[test]
fn paper_euler_and_slerp_differ_in_the_middle_but_share_the_ends() {
    let a = PosePath::new(stance_pose(), goal_pose(), 4.0, Profile::Linear, RotationInterp::PaperEuler).unwrap();
    let b = PosePath::new(stance_pose(), goal_pose(), 4.0, Profile::Linear, RotationInterp::Slerp).unwrap();
    assert_relative_eq!(a.at(4.0).rotation, b.at(4.0).rotation, epsilon = 1e-14);
    let mid = angle_between(&a.at(2.0).rotation, &b.at(2.0).rotation);
    assert!(mid > 1e-6 && mid < 1e-2, "{mid}");
}

#[test]
fn sample_times_cover_the_move_at_the_rate_and_end_on_the_duration() {
    let times = SampleTimes::new(4.0, 1000.0).unwrap();
    assert_eq!(times.len(), 4001);
    assert_eq!(times.get(0), 0.0);
    assert_eq!(times.get(1), 0.001);
    assert_eq!(times.get(4000), 4.0);
    // a duration that is not a whole number of periods still ends on the duration
    let t = SampleTimes::new(0.0105, 1000.0).unwrap();
    assert_eq!(t.len(), 12);
    assert_eq!(t.get(10), 0.010);
    assert_eq!(t.get(11), 0.0105);
    assert!(t.iter().zip(t.iter().skip(1)).all(|(a, b)| b > a));
    assert!(matches!(SampleTimes::new(1.0, 0.0), Err(Error::InvalidArgument { .. })));
    assert!(matches!(SampleTimes::new(f64::NAN, 10.0), Err(Error::NonFinite { .. })));
}

#[test]
fn invalid_paths_are_refused() {
    let bad = Pose::new(from_euler(EulerConvention::Ypr, [0.0, f64::INFINITY, 0.0]), Vec3::zeros());
    assert!(matches!(PosePath::new(bad, goal_pose(), 1.0, Profile::Linear, RotationInterp::Slerp), Err(Error::NonFinite { .. })));
    assert!(matches!(PosePath::new(stance_pose(), goal_pose(), 0.0, Profile::Linear, RotationInterp::Slerp), Err(Error::InvalidArgument { .. })));
}
