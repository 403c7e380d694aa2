//! The reachable posture ranges (`hexapose::reach`, docs/controller.md): each end is a
//! posture the controller takes and holds without a reach clamp, and a little beyond it is
//! clamped; the checker agrees with the controller's own feasibility.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::controller::Clamps;
use hexapose::reach::{check_posture, posture_ranges, AXES};
use hexapose::*;

const RATE: f64 = 200.0;

fn config(correction: Correction) -> ControllerConfig {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    ControllerConfig::new(robot, correction, gait, RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap()
}

fn with_axis(p: BodyPosture, axis: usize, v: f64) -> BodyPosture {
    let mut p = p;
    match axis {
        0 => p.x = v,
        1 => p.y = v,
        2 => p.height = v,
        3 => p.roll = v,
        4 => p.pitch = v,
        _ => p.yaw = v,
    }
    p
}

fn axis_of(p: &BodyPosture, axis: usize) -> f64 {
    [p.x, p.y, p.height, p.roll, p.pitch, p.yaw][axis]
}

#[test]
fn each_range_end_is_reachable_and_a_little_beyond_is_not() {
    for correction in [Correction::Rolling, Correction::None, Correction::Paper, Correction::Holonomic] {
        let config = config(correction);
        let ranges = posture_ranges(&config).unwrap();
        let stance = config.standing_command().posture;
        let l = config.limits;
        let bounds = [l.max_offset, l.max_offset, 0.0, l.max_tilt, l.max_tilt, l.max_tilt];
        println!("{}: {ranges:?}", correction.name());
        for axis in 0..6 {
            for (end, sign) in [(0, -1.0), (1, 1.0)] {
                let v = ranges[axis][end];
                let at_bound = if axis == 2 { v == l.height_range[end] } else { v.abs() == bounds[axis] };
                assert!(check_posture(&config, &with_axis(stance, axis, v)).is_ok(), "{} {} end {v}", correction.name(), AXES[axis]);
                if !at_bound {
                    let beyond = v + sign * 1e-4;
                    assert!(check_posture(&config, &with_axis(stance, axis, beyond)).is_err(), "{} {} beyond {beyond}", correction.name(), AXES[axis]);
                }
                // the controller commanded to the end takes it (within its filter's rest) and
                // (stateless corrections) reports no reach clamp; commanded 1 mm or 0.1 deg past it, it stops short
                let mut c = Controller::new(&config).unwrap();
                let mut command = config.standing_command();
                command.posture = with_axis(stance, axis, v);
                for _ in 0..(4.0 * RATE) as usize {
                    c.step(&command, None);
                }
                let reached = axis_of(&c.state().posture, axis);
                // (`rolling` rolls there in the controller's steps, not the checker's: its edge
                // is the same to 1e-8)
                assert!((reached - v).abs() < 1e-6, "{} {}: commanded the end {v}, reached {reached}", correction.name(), AXES[axis]);
                if correction != Correction::Rolling {
                    assert!(!c.state().clamps.contains(Clamps::REACH) && !c.state().clamps.contains(Clamps::JOINT_LIMIT));
                }
                if !at_bound {
                    let past = v + sign * if axis >= 3 { 0.1 * DEG } else { 1e-3 };
                    command.posture = with_axis(stance, axis, past);
                    for _ in 0..(2.0 * RATE) as usize {
                        c.step(&command, None);
                    }
                    let stopped = axis_of(&c.state().posture, axis);
                    assert!(sign * (past - stopped) > 0.0 && sign * (stopped - v) > -1e-3, "{} {}: past the end {past}, at {stopped}", correction.name(), AXES[axis]);
                    assert!(!c.state().clamps.is_empty());
                }
            }
        }
    }
}
