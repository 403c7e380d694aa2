//! Levelling on the attitude sensor (docs/controller.md, "Levelling"): closed loop on a tilted
//! plane with a plant model here, anti-windup, the rate limit, the slope estimate, holding
//! without a measurement, and levelling off (or never measured) being the open loop to the bit.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::rotation::exp_so3;
use hexapose::*;
use std::collections::VecDeque;

const RATE: f64 = 1000.0;
/// the sensor's delay in the plant model, control steps (20 ms: an attitude filter's lag)
const DELAY: usize = 20;

fn config(correction: Correction, levelling: Levelling) -> ControllerConfig {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let mut c = ControllerConfig::new(robot, correction, gait, RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap();
    c.levelling = levelling;
    c
}

/// The ground's tilt: the rotation R_GW of the controller's W (attached to the ground) in the
/// level frame, `angle` about a horizontal axis at `azimuth` from W's x.
fn tilt(angle: f64, azimuth: f64) -> Mat3 {
    exp_so3(&(Vec3::new(azimuth.cos(), azimuth.sin(), 0.0) * angle))
}

/// The body's tilt from level (rad): the angle between its z axis and up.
fn tilt_from_level(R_GB: &Mat3) -> f64 {
    R_GB[(2, 2)].clamp(-1.0, 1.0).acos()
}

/// The plant: the body's attitude w.r.t. gravity is the ground's tilt times the attitude the
/// controller gave it relative to the ground; the sensor reports it `DELAY` steps late.
struct Plant {
    delayed: VecDeque<Mat3>,
}

impl Plant {
    fn new() -> Plant {
        Plant { delayed: VecDeque::new() }
    }

    /// the true attitude now, and the measurement handed to the next step
    fn sense(&mut self, R_GW: &Mat3, state: &State) -> (Mat3, Mat3) {
        let truth = R_GW * state.X_WB.rotation;
        self.delayed.push_back(truth);
        let measured = if self.delayed.len() > DELAY { self.delayed.pop_front().unwrap() } else { self.delayed[0] };
        (truth, measured)
    }
}

/// Runs `steps` with the ground tilted by `R_GW(k)`, returns each step's true tilt from level
/// and the states.
fn closed_loop(config: &ControllerConfig, command: &Command, steps: usize, R_GW: impl Fn(usize) -> Mat3) -> (Vec<f64>, Vec<State>) {
    let mut controller = Controller::new(config).unwrap();
    let mut plant = Plant::new();
    let (_, mut measured) = plant.sense(&R_GW(0), controller.state());
    let (mut tilts, mut states) = (Vec::new(), Vec::new());
    for k in 0..steps {
        let s = *controller.step(command, Some(&measured));
        let (truth, m) = plant.sense(&R_GW(k), &s);
        measured = m;
        tilts.push(tilt_from_level(&truth));
        states.push(s);
    }
    (tilts, states)
}

/// The correction's overshoot past its final value, as a share of the move from its first
/// value: the largest excess of its projection on the move's direction.
fn overshoot(states: &[State]) -> f64 {
    let c = |s: &State| Vec3::new(s.levelling.correction[0], s.levelling.correction[1], s.levelling.correction[2]);
    let (c0, c1) = (c(&states[0]), c(states.last().unwrap()));
    let d = c1 - c0;
    let len = d.norm();
    states.iter().map(|s| (c(s) - c0).dot(&d) / (len * len) - 1.0).fold(0.0, f64::max)
}

/// The first step from which the tilt stays within `bound` to the end.
fn settled_at(tilts: &[f64], bound: f64) -> Option<usize> {
    let last_out = tilts.iter().rposition(|t| *t > bound);
    match last_out {
        None => Some(0),
        Some(k) if k + 1 < tilts.len() => Some(k + 1),
        _ => None,
    }
}

#[test]
fn levelling_brings_the_body_level_on_a_10_deg_plane_within_2_s_standing_and_walking() {
    for correction in [Correction::Rolling, Correction::None] {
        let config = config(correction, Levelling::on());
        for (name, forward) in [("standing", 0.0), ("walking", 0.05)] {
            let mut command = config.standing_command();
            command.twist.forward = forward;
            let R_GW = tilt(10.0 * DEG, 0.5);
            let (tilts, states) = closed_loop(&config, &command, 5000, |_| R_GW);
            let at = settled_at(&tilts, 0.5 * DEG).expect("never settled");
            let overshoot = overshoot(&states);
            let worst = states.iter().map(|s| s.levelling.correction[0].abs().max(s.levelling.correction[1].abs())).fold(0.0, f64::max);
            println!(
                "{} {name}: within 0.5 deg from {:.3} s on, overshoot {:.1} %, largest correction {:.2} deg",
                correction.name(),
                at as f64 / RATE,
                100.0 * overshoot,
                worst / DEG
            );
            assert!(at as f64 / RATE <= 2.0, "{} {name}: settled at {} s", correction.name(), at as f64 / RATE);
            assert!(overshoot < 0.05, "{} {name}: overshoot {} %", correction.name(), 100.0 * overshoot);
            assert!(states.iter().all(|s| !s.clamps.contains(Clamps::HOLD)));
            // the estimated up is the true one (the ground's normal seen from W is R_GW^T z)
            let s = states.last().unwrap();
            let up_true = R_GW.tr_mul(&Vec3::z());
            let off = s.levelling.up.dot(&up_true).clamp(-1.0, 1.0).acos();
            assert!(off < 0.5 * DEG, "{} {name}: up estimate off by {} deg", correction.name(), off / DEG);
            // the ground estimate's slope is 10 deg
            let slope = s.ground.normal.z.acos();
            assert!((slope - 10.0 * DEG).abs() < 0.5 * DEG, "{} {name}: slope {} deg", correction.name(), slope / DEG);
            if forward > 0.0 {
                assert!(s.X_WB.position.x > 0.15, "did not walk: {}", s.X_WB.position.x);
            }
            // the COG's projection along the estimated up is at the posture's offset in H
            let u = s.levelling.up;
            let p = s.X_WB.position;
            let cog = p - u * (p.z / u.z);
            let home = Vec3::new(s.heading[0], s.heading[1], 0.0);
            let offset = Vec3::new(s.posture.x, s.posture.y, 0.0);
            let (c, sn) = (s.heading[2].cos(), s.heading[2].sin());
            let expected = home + Vec3::new(c * offset.x - sn * offset.y, sn * offset.x + c * offset.y, 0.0);
            assert!((cog - expected).norm() < 1e-9, "COG projection {cog:?} vs {expected:?}");
        }
    }
}

#[test]
fn a_saturated_correction_recovers_without_a_long_overshoot() {
    // a 12 deg tilt against a 0.1 rad (5.7 deg) correction bound, with an integrator bound
    // far above it: without anti-windup the integrator would run to 1 rad in 3 s and take
    // seconds to come back when the tilt drops to 3 deg
    let mut levelling = Levelling::on();
    levelling.max_correction = 0.1;
    levelling.max_integral = 1.0;
    let config = config(Correction::Rolling, levelling);
    let command = config.standing_command();
    let drop = 3000;
    let (tilts, states) = closed_loop(&config, &command, 6000, |k| tilt(if k < drop { 12.0 } else { 3.0 } * DEG, -1.0));
    let before = &states[drop - 1].levelling;
    assert!(before.limited[0] && before.limited[1], "not at the bound: {before:?}");
    assert_eq!(before.correction[0].abs(), levelling.max_correction);
    assert_eq!(before.correction[1].abs(), levelling.max_correction);
    let integral = before.integral[0].abs().max(before.integral[1].abs());
    assert!(integral <= levelling.max_correction, "the integrator wound up to {integral} rad");
    assert!(states.iter().all(|s| !s.clamps.contains(Clamps::HOLD)));
    let after = &tilts[drop..];
    let at = settled_at(after, 0.5 * DEG).expect("never recovered");
    let overshoot = overshoot(&states[drop..]);
    println!(
        "at the bound: tilt {:.2} deg, integrator {integral:.3} rad; after the drop within 0.5 deg in {:.3} s, overshoot {:.1} %",
        tilts[drop - 1] / DEG,
        at as f64 / RATE,
        100.0 * overshoot
    );
    assert!(at as f64 / RATE < 1.5, "recovery took {} s", at as f64 / RATE);
    assert!(overshoot < 0.1, "overshoot {} %", 100.0 * overshoot);
}

#[test]
fn a_correction_at_its_size_bound_is_reported_as_the_levelling_clamp_and_only_there() {
    // a 12 deg tilt against a 0.1 rad (5.7 deg) bound, then 3 deg (within it): the clamp is
    // set exactly on the steps whose correction sits at the bound, on no other (the rate
    // bound, which holds the correction while it moves, is not it)
    let mut levelling = Levelling::on();
    levelling.max_correction = 0.1;
    let config = config(Correction::Rolling, levelling);
    let drop = 3000;
    let (_, states) = closed_loop(&config, &config.standing_command(), 6000, |k| tilt(if k < drop { 12.0 } else { 3.0 } * DEG, -1.0));
    let mut at_bound = 0;
    for s in &states {
        let sits = s.levelling.correction[..2].iter().any(|c| c.abs() >= levelling.max_correction);
        assert_eq!(s.clamps.contains(Clamps::LEVELLING), sits, "at t = {} s: {:?}", s.time, s.levelling);
        at_bound += sits as usize;
    }
    assert!(at_bound > 2000, "only {at_bound} steps at the bound");
    assert!(states[drop - 1].clamps.names().any(|n| n == "levelling"));
    // after the drop the correction leaves the bound: the clamp goes with it
    assert!(!states.last().unwrap().clamps.contains(Clamps::LEVELLING));
    // the rate bound alone (a 10 deg plane, within the default bound) never reports it
    let config = config_on();
    let (_, states) = closed_loop(&config, &config.standing_command(), 3000, |_| tilt(10.0 * DEG, 0.5));
    assert!(states.iter().any(|s| s.levelling.limited[0] || s.levelling.limited[1]));
    assert!(states.iter().all(|s| !s.clamps.contains(Clamps::LEVELLING)));
}

fn config_on() -> ControllerConfig {
    config(Correction::Rolling, Levelling::on())
}

#[test]
fn the_correction_never_moves_faster_than_its_rate_limit() {
    let levelling = Levelling::on();
    let config = config(Correction::Rolling, levelling);
    let mut command = config.standing_command();
    command.twist.forward = 0.04;
    // a tilt that jumps between 15 deg one way and the other every second
    let (_, states) = closed_loop(&config, &command, 5000, |k| tilt(if (k / 1000) % 2 == 0 { 15.0 } else { -15.0 } * DEG, 0.3));
    let bound = levelling.max_rate / RATE;
    let mut worst = 0.0f64;
    let mut at_rate = 0;
    for w in states.windows(2) {
        for j in 0..3 {
            let d = (w[1].levelling.correction[j] - w[0].levelling.correction[j]).abs();
            worst = worst.max(d);
            at_rate += (d > 0.999 * bound) as usize;
        }
    }
    assert!(worst <= bound * (1.0 + 1e-12), "the correction moved {worst} rad in a step (bound {bound})");
    assert!(at_rate > 500, "the rate bound was reached only {at_rate} times");
    // the heading is not levelled by default: no yaw correction
    assert!(states.iter().all(|s| s.levelling.correction[2] == 0.0));
}

#[test]
fn the_ground_fit_of_points_on_a_known_plane_is_its_normal() {
    let normal = Vec3::new(0.12, -0.2, 0.97).normalize();
    let point = Vec3::new(0.3, -0.1, 0.05);
    // two in-plane directions
    let a = normal.cross(&Vec3::x()).normalize();
    let b = normal.cross(&a);
    let feet: Vec<Vec3> = [(0.26, 0.19), (-0.01, 0.19), (-0.26, 0.18), (0.27, -0.2), (0.0, -0.18), (-0.25, -0.19)]
        .iter()
        .map(|(s, t)| point + a * *s + b * *t)
        .collect();
    for n_feet in [3, 4, 6] {
        let plane = GroundPlane::fit(&feet[..n_feet]).unwrap();
        assert!((plane.normal - normal).norm() < 1e-9, "{n_feet} feet: {:?} vs {normal:?}", plane.normal);
        assert!(plane.height(&point).abs() < 1e-9);
    }
    assert!(GroundPlane::fit(&feet[..2]).is_err());
    assert!(GroundPlane::fit(&[Vec3::zeros(), Vec3::x(), Vec3::x() * 2.0]).is_err());
    // the controller's estimate: the stance contacts (on W's z = 0) seen from the level frame
    // give the slope of W to round-off
    let config = config(Correction::Rolling, Levelling::on());
    let (_, states) = closed_loop(&config, &config.standing_command(), 1500, |_| tilt(10.0 * DEG, 2.0));
    for s in &states[100..] {
        assert!((s.ground.normal.z - s.levelling.up.z).abs() < 1e-9, "{} vs {}", s.ground.normal.z, s.levelling.up.z);
    }
}

#[test]
fn without_a_measurement_the_last_correction_is_held() {
    let config = config(Correction::Rolling, Levelling::on());
    let mut controller = Controller::new(&config).unwrap();
    let command = config.standing_command();
    let R_GW = tilt(8.0 * DEG, 0.0);
    for _ in 0..1000 {
        let R = R_GW * controller.state().X_WB.rotation;
        controller.step(&command, Some(&R));
    }
    let held = controller.state().levelling;
    assert!(held.measured && held.correction[0].abs() > 5.0 * DEG);
    for _ in 0..500 {
        let s = controller.step(&command, None);
        assert!(!s.levelling.measured);
        assert_eq!(s.levelling.correction, held.correction);
        assert_eq!(s.levelling.integral, held.integral);
    }
    // a non-finite measurement counts as none
    let nan = Mat3::from_element(f64::NAN);
    let s = controller.step(&command, Some(&nan));
    assert!(!s.levelling.measured && s.X_WB.is_finite());
}

#[test]
fn levelling_off_or_never_measured_is_the_open_loop_controller_bit_for_bit() {
    let off = config(Correction::Rolling, Levelling::default());
    assert!(!off.levelling.enabled, "levelling is off by default (the open loop)");
    let on = config(Correction::Rolling, Levelling::on());
    let mut script = Vec::new();
    let mut command = off.standing_command();
    for k in 0..6000 {
        command.twist = Twist { forward: if k < 4000 { 0.05 } else { 0.0 }, sideways: 0.01, turn: 0.1 };
        command.posture.roll = if k > 2000 { 0.05 } else { 0.0 };
        command.posture.height = if k > 3000 { 0.27 } else { 0.29 };
        script.push(command);
    }
    let run = |config: &ControllerConfig, measure: bool| {
        let mut controller = Controller::new(config).unwrap();
        let R = tilt(10.0 * DEG, 1.0);
        let mut out = Vec::new();
        for command in &script {
            let m = R * controller.state().X_WB.rotation;
            let s = controller.step(command, if measure { Some(&m) } else { None });
            out.extend(s.joints().iter().flatten().map(|x| x.to_bits()));
            out.extend(s.X_WB.position.iter().map(|x| x.to_bits()));
        }
        out
    };
    let reference = run(&off, false);
    assert!(reference == run(&off, true), "levelling off: the measured attitude changed the output");
    assert!(reference == run(&on, false), "levelling on, never measured: the output differs from the open loop");
    assert!(reference != run(&on, true), "levelling on and measured changed nothing");
}

#[test]
fn bad_levelling_settings_are_refused_with_typed_errors() {
    let good = Levelling::on();
    let bad = [
        (Levelling { kp: [-0.1, 0.5, 0.5], ..good }, "invalid"),
        (Levelling { ki: [4.0, f64::NAN, 2.0], ..good }, "nonfinite"),
        (Levelling { max_rate: 0.0, ..good }, "invalid"),
        (Levelling { max_correction: -0.1, ..good }, "invalid"),
        (Levelling { max_correction: 1.5, ..good }, "invalid"),
        (Levelling { max_integral: f64::INFINITY, ..good }, "nonfinite"),
    ];
    for (levelling, kind) in bad {
        let c = config(Correction::Rolling, levelling);
        match (Controller::new(&c), kind) {
            (Err(Error::InvalidController { .. }), "invalid") | (Err(Error::NonFinite { .. }), "nonfinite") => {}
            (other, _) => panic!("{levelling:?}: {:?}", other.map(|_| ())),
        }
    }
    assert!(Controller::new(&config(Correction::Rolling, good)).is_ok());
}


#[test]
fn a_slope_beyond_the_reach_is_levelled_as_far_as_the_legs_reach_and_reported() {
    // 25 deg: the legs cannot tilt the body that far at the stance height; the posture's
    // back-off holds the body at the reach (REACH reported, never HOLD), the integrator stands
    // still meanwhile, and the body is levelled as far as it can be
    let config = config(Correction::Rolling, Levelling::on());
    let (tilts, states) = closed_loop(&config, &config.standing_command(), 4000, |_| tilt(25.0 * DEG, -1.0));
    let reach = states.iter().filter(|s| s.clamps.contains(Clamps::REACH)).count();
    assert!(reach > 100, "only {reach} steps at the reach");
    assert!(states.iter().all(|s| !s.clamps.contains(Clamps::HOLD)));
    let last = states.last().unwrap();
    assert!(last.levelling.limited[0] || last.levelling.limited[1]);
    let wound = states.iter().map(|s| s.levelling.integral[0].abs().max(s.levelling.integral[1].abs())).fold(0.0, f64::max);
    assert!(wound <= config.levelling.max_integral);
    let end = *tilts.last().unwrap();
    println!("25 deg slope: {reach} steps at the reach, body tilted {:.2} deg at the end", end / DEG);
    assert!(end < 15.0 * DEG, "levelled only to {} deg", end / DEG);
    // every stance foot still on the ground of W
    for i in 0..6 {
        assert!(!last.stance[i] || last.contacts[i].z.abs() < 1e-9);
    }
}

#[test]
fn with_the_heading_levelled_a_heading_offset_is_taken_out_by_turning_the_body() {
    // the plant's heading is 3 deg off the controller's (feet that slipped): with `heading`
    // on the yaw correction takes it out; off, it stays
    for heading in [true, false] {
        let config = config(Correction::Rolling, Levelling { heading, ..Levelling::on() });
        let offset = hexapose::rotation::rot_z(3.0 * DEG);
        let R_GW = offset * tilt(5.0 * DEG, 0.0);
        let (_, states) = closed_loop(&config, &config.standing_command(), 5000, |_| R_GW);
        let s = states.last().unwrap();
        let yaw = (R_GW * s.X_WB.rotation)[(1, 0)].atan2((R_GW * s.X_WB.rotation)[(0, 0)]);
        println!("heading {heading}: yaw correction {:.3} deg, body yaw w.r.t. gravity {:.3} deg", s.levelling.correction[2] / DEG, yaw / DEG);
        if heading {
            assert!(yaw.abs() < 0.05 * DEG, "yaw {} deg", yaw / DEG);
            assert!((s.levelling.correction[2] + 3.0 * DEG).abs() < 0.1 * DEG);
        } else {
            assert!((yaw - 3.0 * DEG).abs() < 0.1 * DEG, "yaw {} deg", yaw / DEG);
            assert_eq!(s.levelling.correction[2], 0.0);
        }
    }
}

#[test]
fn turning_on_a_10_deg_slope_the_body_stays_level() {
    // the slope's direction turns in H as the robot turns: the correction must follow it
    let config = config(Correction::Rolling, Levelling::on());
    let mut command = config.standing_command();
    command.twist = Twist { forward: 0.03, sideways: 0.0, turn: config.limits.max_turn };
    let (tilts, states) = closed_loop(&config, &command, 12_000, |_| tilt(10.0 * DEG, 0.0));
    let worst = tilts[3000..].iter().cloned().fold(0.0, f64::max);
    let turned = states.last().unwrap().heading[2];
    println!("turning at {:.3} rad/s on 10 deg: turned {:.2} rad, largest tilt after 3 s {:.3} deg", config.limits.max_turn, turned, worst / DEG);
    assert!(turned > 2.0);
    assert!(worst < 0.5 * DEG, "tilt {} deg", worst / DEG);
}
