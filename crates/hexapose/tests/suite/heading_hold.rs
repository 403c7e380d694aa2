//! The heading held on the measured attitude with the contact signal (`controller::heading_hold`,
//! docs/controller.md "The heading held"): W turning in the world (the pressed feet's twist,
//! which nothing commanded sees) is taken back by a turn of the walk; without the signal, or
//! standing, the measured heading changes nothing.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::rotation::rot_z;
use hexapose::*;

const RATE: f64 = 200.0;

fn controller() -> Controller {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let config = ControllerConfig::new(robot, Correction::Rolling, gait, RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap();
    Controller::new(&config).unwrap()
}

fn command(c: &Controller, forward: f64) -> Command {
    let mut cmd = c.config().standing_command();
    cmd.twist = Twist { forward, sideways: 0.0, turn: 0.0 };
    cmd
}

/// `steps` steps, every foot on flat ground z <= 0 loaded, the measured heading the body's in W
/// plus `offset` (the sensor's heading of W) plus `w_turn(k)` (W's turn in the world by step k)
fn walk(c: &mut Controller, forward: f64, steps: usize, sensed: bool, offset: f64, w_turn: &dyn Fn(usize) -> f64) {
    let cmd = command(c, forward);
    for k in 0..steps {
        let st = c.state();
        let loaded: Vec<bool> = st.contacts[..st.n_legs()].iter().map(|p| p.z <= 1e-12).collect();
        let body_yaw = st.X_WB.rotation[(1, 0)].atan2(st.X_WB.rotation[(0, 0)]);
        let R = rot_z(body_yaw + offset + w_turn(k));
        c.step_sensed(&cmd, Some(&R), if sensed { Some(&loaded) } else { None });
    }
}

#[test]
fn with_the_contact_signal_a_turn_of_w_in_the_world_is_taken_back_by_the_walk() {
    // W turns 0.02 rad in the world after 1 s (the sensor's own heading of W 0.5 rad, taken at
    // the first step): within 15 s (at most 0.01 rad/s, critically damped after) the body's
    // heading in W must go to -0.02 rad, so that its heading in the world is the commanded one
    let mut c = controller();
    walk(&mut c, 0.03, 15 * RATE as usize, true, 0.5, &|k| if k >= RATE as usize { 0.02 } else { 0.0 });
    let heading = c.state().heading[2];
    assert!((heading + 0.02).abs() < 1e-3, "heading in W {heading} rad, wanted -0.02");
    assert!((c.state().heading_error).abs() < 1e-3, "error left {}", c.state().heading_error);
}

#[test]
fn without_the_contact_signal_or_standing_the_measured_heading_turns_nothing() {
    let turned = |k: usize| if k >= 100 { 0.02 } else { 0.0 };
    // no signal: the controller of before (straight, to the bit)
    let mut c = controller();
    walk(&mut c, 0.03, 1200, false, 0.5, &turned);
    assert_eq!(c.state().heading[2], 0.0);
    // the signal but standing: the error is seen and kept, no step is taken for it
    let mut c = controller();
    walk(&mut c, 0.0, 1200, true, 0.5, &turned);
    assert_eq!(c.state().heading[2], 0.0);
    assert!(!c.state().walking);
    assert!((c.state().heading_error - 0.02).abs() < 1e-9);
}

/// The body's heading in W after `steps` steps of a walk whose sensor's heading drifts at
/// `drift` rad/s from the first (a gyro-only sensor's), with `max_rate` the hold's bound
fn heading_after_drift(max_rate: f64, drift: f64, steps: usize) -> f64 {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let mut config = ControllerConfig::new(robot, Correction::Rolling, gait, RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap();
    config.limits.max_heading_hold_rate = max_rate;
    let mut c = Controller::new(&config).unwrap();
    walk(&mut c, 0.03, steps, true, 0.0, &|k| drift * k as f64 / RATE);
    c.state().heading[2]
}

#[test]
fn a_drifting_sensor_heading_turns_the_walk_no_faster_than_max_heading_hold_rate_and_not_at_all_at_zero() {
    // what a wrong heading does to the robot: the hold follows a drift below its bound (the
    // walk turns with the sensor, against it in W), one above it only at the bound, and at 0
    // the sensor's heading turns nothing (the commanded walk, straight)
    let seconds = 20.0;
    let steps = (seconds * RATE) as usize;
    assert_eq!(DEFAULT_MAX_HEADING_HOLD_RATE, 0.01);
    let slow = heading_after_drift(0.01, 0.002, steps);
    // the PI hold has no steady lag on a ramp: after its 1 s transient W's heading is -drift t
    assert!((slow + 0.002 * seconds).abs() < 0.002 * 2.0, "followed a 0.002 rad/s drift to {slow} rad in {seconds} s");
    let fast = heading_after_drift(0.01, 0.05, steps);
    assert!(fast <= 0.0 && fast.abs() <= 0.01 * seconds + 1e-9, "a 0.05 rad/s drift turned {fast} rad in {seconds} s, more than 0.01 rad/s");
    assert!(fast.abs() > 0.9 * 0.01 * (seconds - 2.0), "the bound is what it turns at: {fast} rad");
    let off = heading_after_drift(0.0, 0.05, steps);
    assert_eq!(off, 0.0, "with the hold off the drift turned the walk {off} rad");
}

#[test]
fn a_negative_or_non_finite_heading_hold_bound_is_refused() {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    for bad in [-0.01, f64::NAN, f64::INFINITY] {
        let mut config = ControllerConfig::new(robot.clone(), Correction::Rolling, gait.clone(), RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap();
        config.limits.max_heading_hold_rate = bad;
        assert!(Controller::new(&config).is_err(), "max_heading_hold_rate {bad} was taken");
    }
}
