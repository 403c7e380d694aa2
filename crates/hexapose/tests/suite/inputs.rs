//! Inputs that cannot be true are not acted on (issue 16, item 4): a measured attitude that is
//! not a rotation (a mirror, a scaled or NaN matrix) or that the robot cannot be at while
//! standing on its feet (upside down) is held and reported; a cycle time is bounded, so that
//! a long one cannot leave feet in the air, and a change takes effect within one cycle.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::rotation::exp_so3;
use hexapose::*;

const RATE: f64 = 1000.0;

fn config(levelling: Levelling) -> ControllerConfig {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let mut c = ControllerConfig::new(robot, Correction::Rolling, gait, RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap();
    c.levelling = levelling;
    c
}

/// a 10 deg tilt about a horizontal axis
fn tilted() -> Mat3 {
    exp_so3(&(Vec3::new(0.6, 0.8, 0.0) * (10.0 * DEG)))
}

/// `steps` steps of `command` with `attitude` at each; the joints of each step
fn run(controller: &mut Controller, command: &Command, attitude: Option<&Mat3>, steps: usize) -> Vec<JointAngles> {
    let mut q = Vec::new();
    for _ in 0..steps {
        q.extend_from_slice(controller.step(command, attitude).joints());
    }
    q
}

#[test]
fn a_mirror_attitude_is_held_and_reported_not_levelled() {
    let config = config(Levelling::on());
    let command = config.standing_command();
    // a reflection of a 10 deg tilt: orthonormal, det -1, its z axis 10 deg from up (so only
    // the determinant tells it from a true reading)
    let mirror = tilted() * Mat3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0);
    let mut fed = Controller::new(&config).unwrap();
    let mut none = Controller::new(&config).unwrap();
    let q_fed = run(&mut fed, &command, Some(&mirror), 2000);
    let q_none = run(&mut none, &command, None, 2000);
    // levelling did nothing: the joints are those of no measurement at all, to the bit
    assert_eq!(q_fed, q_none);
    let s = fed.state();
    assert_eq!(s.levelling.correction, [0.0; 3]);
    assert!(!s.levelling.measured);
    match s.attitude_rejected {
        Some(AttitudeRejection::Mirror { det }) => assert!((det + 1.0).abs() < 1e-9, "det {det}"),
        other => panic!("not reported as a mirror: {other:?}"),
    }
    assert_eq!(s.attitude_rejected.unwrap().name(), "mirror");
    assert_eq!(s.attitudes_rejected, 2000);
    // the matrix itself is still recorded as given
    assert_eq!(s.measured_attitude, Some(mirror));
}

#[test]
fn an_upside_down_reading_is_held_with_the_last_correction() {
    let config = config(Levelling::on());
    let command = config.standing_command();
    let mut c = Controller::new(&config).unwrap();
    // a true 10 deg tilt for 0.3 s: the correction builds up (the plant is not modelled: the
    // reading stays, the correction runs on at its rate)
    run(&mut c, &command, Some(&tilted()), 300);
    let before = c.state().levelling;
    assert!(before.correction[0].abs() + before.correction[1].abs() > 2.0 * DEG, "{before:?}");
    assert_eq!(c.state().attitude_rejected, None);
    // then upside down: a rotation, but no robot standing on its feet is there
    let upside_down = exp_so3(&(Vec3::x() * core::f64::consts::PI)) * tilted();
    run(&mut c, &command, Some(&upside_down), 500);
    let s = c.state();
    assert_eq!(s.levelling.correction, before.correction, "the correction moved on an upside-down reading");
    assert_eq!(s.levelling.integral, before.integral);
    match s.attitude_rejected {
        Some(AttitudeRejection::Implausible { tilt_rad, bound_rad }) => {
            assert!(tilt_rad > 160.0 * DEG, "tilt {} deg", tilt_rad / DEG);
            // the bound: the commanded tilt (here the correction) + the levelling's 0.3 rad + the margin
            assert!(bound_rad > 0.3 + ATTITUDE_MARGIN && bound_rad < 1.2, "bound {} deg", bound_rad / DEG);
        }
        other => panic!("not reported as implausible: {other:?}"),
    }
    assert_eq!(s.attitudes_rejected, 500);
    // and a true reading again is acted on, and the report clears
    run(&mut c, &command, Some(&tilted()), 10);
    assert_eq!(c.state().attitude_rejected, None);
    assert_eq!(c.state().attitudes_rejected, 500);
    assert_ne!(c.state().levelling.correction, before.correction, "{:?} {:?}", c.state().levelling, c.state().clamps);
}

#[test]
fn scaled_nan_and_garbage_matrices_are_not_acted_on_and_named() {
    let config = config(Levelling::on());
    let command = config.standing_command();
    let cases = [
        (tilted() * 1.01, "not_rotation"),
        (Mat3::new(f64::NAN, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0), "not_finite"),
        (Mat3::new(1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0), "not_rotation"),
        (Mat3::zeros(), "not_rotation"),
        (Mat3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0) * Mat3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0), "mirror"),
    ];
    for (m, name) in cases {
        let mut fed = Controller::new(&config).unwrap();
        let mut none = Controller::new(&config).unwrap();
        assert_eq!(run(&mut fed, &command, Some(&m), 300), run(&mut none, &command, None, 300), "{name}: acted on");
        assert_eq!(fed.state().attitude_rejected.map(|r| r.name()), Some(name), "{m:?}");
        assert_eq!(fed.state().levelling.correction, [0.0; 3]);
    }
}

#[test]
fn rotations_from_float_sensors_pass_the_check() {
    // a quaternion rounded to f32, and one in 14-bit fixed point not renormalised (as a
    // BNO055 gives it), made into matrices by the unit-quaternion formula
    let (w, x, y, z): (f64, f64, f64, f64) = (0.9, 0.3, -0.2, 0.25);
    let norm = (w * w + x * x + y * y + z * z).sqrt();
    let from_q = |q: [f64; 4]| {
        let [w, x, y, z] = q;
        Mat3::new(
            1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
            2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
            2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y),
        )
    };
    let f32q = [w, x, y, z].map(|c| ((c / norm) as f32) as f64);
    let fixed = [w, x, y, z].map(|c| (c / norm * 16384.0).round() / 16384.0);
    for q in [f32q, fixed] {
        let m = from_q(q);
        // a rotation (whatever its tilt)
        assert_eq!(check_attitude(&m, core::f64::consts::PI), Ok(()), "{q:?}");
    }
    // a 0.1 % scale is not
    assert!(matches!(check_attitude(&(from_q(f32q) * 1.001), 1.0), Err(AttitudeRejection::NotRotation { .. })));
}

/// Steps until `done(state)`, at most `limit`; the steps taken (None: not within the limit).
fn steps_until(c: &mut Controller, command: &Command, limit: usize, done: impl Fn(&State) -> bool) -> Option<usize> {
    (1..=limit).find(|_| done(c.step(command, None)))
}

fn all_down_at_rest(s: &State) -> bool {
    !s.walking && s.stance[..s.n_legs()].iter().all(|d| *d) && s.twist == Twist::default()
}

#[test]
fn a_cycle_time_of_1e7_s_is_clamped_and_does_not_latch() {
    let config = config(Levelling::default());
    let mut c = Controller::new(&config).unwrap();
    let mut walk = config.standing_command();
    walk.twist.forward = 0.04;
    run(&mut c, &walk, None, 1300);
    walk.cycle_time = 1e7;
    c.step(&walk, None);
    assert!(c.state().clamps.contains(Clamps::GAIT), "1e7 s not reported: {:?}", c.state().clamps);
    // it takes effect at the next cycle start, brought to the longest cycle
    let switched = steps_until(&mut c, &walk, 1100, |s| s.cycle_time != 1.0).expect("the change never took effect");
    assert!(switched <= 1000, "took effect after {switched} steps");
    assert_eq!(c.state().cycle_time, DEFAULT_MAX_CYCLE_TIME);
    // a stop then lands every foot within the longest swing (half of 10 s on a tripod) and a
    // cycle's stepping home
    let mut stop = walk;
    stop.twist = Twist::default();
    let limit = (2.0 * DEFAULT_MAX_CYCLE_TIME * RATE) as usize;
    let at = steps_until(&mut c, &stop, limit, all_down_at_rest);
    assert!(at.is_some(), "latched: feet still in the air {} s after the stop: {:?}", limit as f64 / RATE, &c.state().stance[..6]);
    println!("all feet down at rest {:.2} s after the stop", at.unwrap() as f64 / RATE);
}

#[test]
fn a_cycle_time_change_lands_within_one_old_cycle_and_back_with_all_feet_down_at_rest() {
    let config = config(Levelling::default());
    let mut c = Controller::new(&config).unwrap();
    let mut walk = config.standing_command();
    walk.twist.forward = 0.03;
    run(&mut c, &walk, None, 1700);
    // 1 s -> 2 s: within one cycle of 1 s
    walk.cycle_time = 2.0;
    let up = steps_until(&mut c, &walk, 3000, |s| s.cycle_time == 2.0).expect("1 s -> 2 s never took effect");
    assert!(up <= (1.0 * RATE) as usize + 1, "1 s -> 2 s took {up} steps");
    assert!(!c.state().clamps.contains(Clamps::GAIT));
    run(&mut c, &walk, None, 700);
    // and back: within one cycle of 2 s
    walk.cycle_time = 1.0;
    let down = steps_until(&mut c, &walk, 5000, |s| s.cycle_time == 1.0).expect("2 s -> 1 s never took effect");
    assert!(down <= (2.0 * RATE) as usize + 1, "2 s -> 1 s took {down} steps");
    println!("1 -> 2 s after {up} steps, 2 -> 1 s after {down} steps");
    let mut stop = walk;
    stop.twist = Twist::default();
    let at = steps_until(&mut c, &stop, 4000, all_down_at_rest).expect("not at rest with all feet down 4 s after the stop");
    assert!(c.state().clamps.is_empty() || !c.state().clamps.contains(Clamps::HOLD));
    println!("at rest {at} steps after the stop");
}

#[test]
fn a_configured_cycle_beyond_the_longest_is_refused() {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let c = ControllerConfig::new(robot, Correction::Rolling, gait, RATE, 20.0, 0.03, 0.29, &paper_footholds()).unwrap();
    assert!(matches!(Controller::new(&c), Err(Error::InvalidController { .. })));
    let mut ok = c;
    ok.limits.max_cycle_time = 25.0;
    assert!(Controller::new(&ok).is_ok(), "a raised max_cycle_time lets a 20 s cycle through");
    let mut bad = c;
    bad.limits.max_cycle_time = f64::INFINITY;
    assert!(Controller::new(&bad).is_err());
}
