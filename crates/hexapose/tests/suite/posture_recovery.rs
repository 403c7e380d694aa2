//! The roll that jammed (issue 16, docs/controller.md): a posture held beyond the reach, then
//! centred while walking, must come back to the stance and walk, for every correction and
//! gait, open loop and levelled. Before the fix a 29 deg roll with `rolling` stopped a foot
//! 45 um from its coxa axis and every later step, even back, was infeasible; with levelling
//! the law's estimated up carried the body against that edge faster than the posture left it.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::controller::Clamps;
use hexapose::*;

const RATE: f64 = 200.0;
/// s the posture is held beyond the reach, then the walk after centring
const HOLD_S: f64 = 3.0;
const WALK_S: f64 = 5.0;
/// s: the body is back at the stance (attitude within 0.1 deg, height and offsets within 1 mm)
/// within this of the centring (the slowest measured: open loop 1.6 s, the lowest height with
/// wave; levelled 2.5 s, wave from the pitch's end, as the law's correction unwinds too)
const BACK_WITHIN_S: f64 = 3.0;

/// Each posture axis at the page's old slider ends (29 deg of roll; pitch and yaw at
/// `max_tilt`, the height range's ends, the offsets at `max_offset`), and all of them at once.
fn extremes(config: &ControllerConfig) -> Vec<(&'static str, BodyPosture)> {
    let l = config.limits;
    let s = config.standing_command().posture;
    let roll = 29.0 * DEG;
    vec![
        ("roll +29 deg", BodyPosture { roll, ..s }),
        ("roll -29 deg", BodyPosture { roll: -roll, ..s }),
        ("pitch +max", BodyPosture { pitch: l.max_tilt, ..s }),
        ("pitch -max", BodyPosture { pitch: -l.max_tilt, ..s }),
        ("yaw +max", BodyPosture { yaw: l.max_tilt, ..s }),
        ("yaw -max", BodyPosture { yaw: -l.max_tilt, ..s }),
        ("lowest", BodyPosture { height: l.height_range[0], ..s }),
        ("highest", BodyPosture { height: l.height_range[1], ..s }),
        ("x +max", BodyPosture { x: l.max_offset, ..s }),
        ("x -max", BodyPosture { x: -l.max_offset, ..s }),
        ("y +max", BodyPosture { y: l.max_offset, ..s }),
        ("y -max", BodyPosture { y: -l.max_offset, ..s }),
        ("all, high", BodyPosture { roll, pitch: l.max_tilt, yaw: l.max_tilt, height: l.height_range[1], x: l.max_offset, y: l.max_offset }),
        ("all, low", BodyPosture { roll: -roll, pitch: l.max_tilt, yaw: -l.max_tilt, height: l.height_range[0], x: -l.max_offset, y: l.max_offset }),
    ]
}

fn hold_centre_and_walk(level: bool) {
    let robot = sphere_robot();
    let mut failures = Vec::new();
    for correction in [Correction::Rolling, Correction::None, Correction::Paper, Correction::Holonomic] {
        for kind in GaitKind::ALL {
            let gait = GaitPattern::standard(&robot, kind, None).unwrap();
            let mut config = ControllerConfig::new(robot, correction, gait, RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap();
            if level {
                config.levelling = Levelling::on();
            }
            let stance = config.standing_command().posture;
            for (name, posture) in extremes(&config) {
                let mut c = Controller::new(&config).unwrap();
                let mut command = config.standing_command();
                command.posture = posture;
                // the plant of a level floor: the body's attitude against gravity is the
                // controller's own (W is level)
                let mut attitude = Mat3::identity();
                for _ in 0..(HOLD_S * RATE) as usize {
                    attitude = c.step(&command, level.then_some(&attitude)).X_WB.rotation;
                }
                let v = 0.5 * config.limits.max_forward;
                command = config.standing_command();
                command.twist.forward = v;
                let x0 = c.state().heading[0];
                let mut back_at = None;
                let mut held = 0;
                for k in 0..(WALK_S * RATE) as usize {
                    let s = *c.step(&command, level.then_some(&attitude));
                    attitude = s.X_WB.rotation;
                    held += s.clamps.contains(Clamps::HOLD) as usize;
                    let p = s.posture;
                    let home = p.roll.abs().max(p.pitch.abs()).max(p.yaw.abs()) < 0.1 * DEG
                        && (p.height - stance.height).abs() < 1e-3
                        && p.x.abs() < 1e-3
                        && p.y.abs() < 1e-3;
                    back_at = match (home, back_at) {
                        (true, None) => Some(k as f64 / RATE),
                        (true, t) => t,
                        (false, _) => None,
                    };
                }
                // the heading frame: where the robot walked, whatever the body's offset did
                let walked = c.state().heading[0] - x0;
                let ok = back_at.is_some_and(|t| t <= BACK_WITHIN_S) && walked >= 0.7 * v * WALK_S && held == 0;
                println!(
                    "{} {} {name}: back at the stance after {back_at:?} s, walked {walked:.3} m of {:.3}, {held} held steps",
                    correction.name(),
                    kind.name(),
                    v * WALK_S
                );
                if !ok {
                    failures.push(format!("{} {} {name}: back {back_at:?} s, walked {walked:.3} m", correction.name(), kind.name()));
                }
            }
        }
    }
    assert!(failures.is_empty(), "not back at the stance within {BACK_WITHIN_S} s and walking:\n{}", failures.join("\n"));
}

#[test]
fn a_posture_held_beyond_the_reach_comes_back_when_centred_and_the_robot_walks() {
    hold_centre_and_walk(false);
}

#[test]
fn levelled_a_posture_held_beyond_the_reach_comes_back_when_centred_and_the_robot_walks() {
    hold_centre_and_walk(true);
}

#[test]
fn no_solved_point_comes_closer_to_its_coxa_axis_than_the_clearance() {
    // a roll into the edge: every step's solved points (the foot centres of `rolling`) keep
    // `min_coxa_clearance` from their coxa axes, and the edge is the clearance (REACH)
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let config = ControllerConfig::new(robot, Correction::Rolling, gait, RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap();
    let clearance = config.limits.min_coxa_clearance;
    assert!(clearance >= MIN_COXA_CLEARANCE && clearance < 0.01, "{clearance}");
    let mut c = Controller::new(&config).unwrap();
    let mut command = config.standing_command();
    command.posture.roll = 29.0 * DEG;
    let mut nearest = f64::INFINITY;
    for _ in 0..(HOLD_S * RATE) as usize {
        let s = *c.step(&command, None);
        for (i, leg) in config.robot.legs().iter().enumerate() {
            let p_L = leg.point_on_tibia(&s.q[i], leg.tibia_length - R_FOOT);
            nearest = nearest.min(p_L.xy().norm());
        }
    }
    assert!(c.state().clamps.contains(Clamps::REACH));
    assert!(nearest >= clearance * (1.0 - 1e-9), "{nearest} m from a coxa axis, clearance {clearance}");
    assert!(nearest < clearance * 1.05, "the edge is the clearance: {nearest} m");
}

const R_FOOT: f64 = 0.010;
