//! The postures the robot can reach from its stance, one axis at a time (docs/controller.md,
//! "Reachable posture ranges"): for each posture axis of the controller (x and y offset,
//! height, roll, pitch, yaw; `BodyPosture`, in the heading frame H), the largest interval
//! around the stance over which every foot stays on its stance foothold and the legs solve
//! with the controller's correction, within their joint limits, the controller's coxa
//! clearance (`Limits::min_coxa_clearance`), its stability margin and its posture bounds.
//!
//! What a person may command (the page's sliders) is bounded by these, so that a slider's
//! end is a posture the robot takes, and the range beyond it is not offered. Each end is found
//! by bisection (`math::bisect_highest`) to `ITERATIONS` halvings of the bound; with
//! `rolling` every posture tried is rolled to from the stance along the straight path, in the
//! steps `Robot.solve` takes (`STEP_RAD`, `STEP_M`), each step checked. The axes are taken
//! alone: a combination (roll and pitch both at their ends) may be out of reach; the
//! controller clamps that at run time (`REACH`, `JOINT_LIMIT`) and says so.

use crate::body::{RollingState, MAX_LEGS};
use crate::controller::{contact_point, coxa_clear, BodyPosture, ControllerConfig};
use crate::error::{Error, Result};
use crate::foot::{Correction, GroundPlane};
use crate::math::{bisect_highest, sqrt};
use crate::pose::Pose;
use crate::rotation::{from_euler, EulerConvention, Vec3};
use crate::support::SupportPolygon;

/// The posture axes in `PostureRanges` order (`BodyPosture`'s filter order).
pub const AXES: [&str; 6] = ["x", "y", "height", "roll", "pitch", "yaw"];
/// Halvings of each end's search: the bound (at most 0.5 rad, 0.2 m) to below 1e-6
pub const ITERATIONS: u32 = 20;
/// rad, m: the largest step of a rolling path (as `Robot.solve` with `rolling`)
pub const STEP_RAD: f64 = 5e-4;
pub const STEP_M: f64 = 1e-4;

/// Per axis (`AXES`), the [low, high] reachable from the stance alone on that axis: m for x, y
/// and height (the height absolute, the others offsets), rad for roll, pitch and yaw.
pub type PostureRanges = [[f64; 2]; 6];

/// The reachable range of every posture axis of `config`'s stance, with its correction.
/// Errors only when the stance itself is out of reach (`Controller::new` refuses it too).
pub fn posture_ranges(config: &ControllerConfig) -> Result<PostureRanges> {
    let stance = config.standing_command().posture;
    check_posture(config, &stance)?;
    let l = &config.limits;
    let origin = stance_axes(&stance);
    // the controller's own bounds on each axis (`clamp_command`)
    let bounds = [
        [-l.max_offset, l.max_offset],
        [-l.max_offset, l.max_offset],
        l.height_range,
        [-l.max_tilt, l.max_tilt],
        [-l.max_tilt, l.max_tilt],
        [-l.max_tilt, l.max_tilt],
    ];
    let mut ranges = [[0.0; 2]; 6];
    for axis in 0..6 {
        for (end, bound) in bounds[axis].iter().enumerate() {
            let span = bound - origin[axis];
            let at = |t: f64| {
                let mut a = origin;
                a[axis] += t * span;
                a
            };
            let passes = |t: f64| check_posture(config, &from_axes(at(t))).is_ok();
            let t = if passes(1.0) { 1.0 } else { bisect_highest(0.0, 1.0, ITERATIONS, passes) };
            ranges[axis][end] = at(t)[axis];
        }
    }
    Ok(ranges)
}

/// Ok when the robot can take `posture` (in H = W, the body over its stance footholds) from
/// its stance, with `config`'s correction: every leg solved within its joint limits and the
/// coxa clearance, the margin at least `min_margin`; with `rolling` along the straight path
/// from the stance, every step of it. Err: the first failure (the leg's, or `Unstable`).
pub fn check_posture(config: &ControllerConfig, posture: &BodyPosture) -> Result<()> {
    let robot = &config.robot;
    let n = robot.n_legs();
    let feet = &config.footholds[..n];
    let flat = [GroundPlane::FLAT; MAX_LEGS];
    let radius = robot.foot().radius();
    let corrected = config.correction != Correction::None && radius > 0.0;
    let along = |i: usize| robot.legs()[i].tibia_length - if corrected { radius } else { 0.0 };
    let target = body_pose(posture);
    let mut contacts = [[0.0f64; 2]; MAX_LEGS];
    if config.correction == Correction::Rolling && radius > 0.0 {
        let start = body_pose(&config.standing_command().posture);
        let mut rolling = RollingState::new(robot, &start, feet, &flat[..n])?;
        let mut q = [[0.0; 3]; MAX_LEGS];
        let (angle, distance) = path_length(&start, &target);
        let steps = libm::ceil((angle / STEP_RAD).max(distance / STEP_M)).max(1.0);
        if !(steps < 1e7) {
            return Err(Error::InvalidController { what: "a posture too far from the stance to roll to" });
        }
        let stance = config.standing_command().posture;
        for k in 1..=steps as u64 {
            let s = k as f64 / steps;
            let mut a = stance_axes(&stance);
            let b = stance_axes(posture);
            for j in 0..6 {
                a[j] += s * (b[j] - a[j]);
            }
            let X_WB = body_pose(&from_axes(a));
            rolling.step(robot, &X_WB, &mut q[..n])?;
            for (i, c) in rolling.contacts().iter().enumerate() {
                coxa_clear(i, &robot.legs()[i].point_on_tibia(&c.q, along(i)), config.limits.min_coxa_clearance)?;
            }
        }
        for (i, c) in rolling.contacts().iter().enumerate() {
            contacts[i] = [c.p_WA.x, c.p_WA.y];
        }
    } else {
        let correction = if corrected { config.correction } else { Correction::None };
        for i in 0..n {
            let q = robot.solve_leg(i, &target, &feet[i], &GroundPlane::FLAT, correction)?;
            coxa_clear(i, &robot.legs()[i].point_on_tibia(&q, along(i)), config.limits.min_coxa_clearance)?;
            let p = if corrected { contact_point(robot, i, &target, &q) } else { feet[i] };
            contacts[i] = [p.x, p.y];
        }
    }
    let margin = SupportPolygon::new(&contacts[..n]).margin([target.position.x, target.position.y]);
    if margin < config.limits.min_margin {
        return Err(Error::Unstable { time_s: 0.0, margin_m: margin, required_m: config.limits.min_margin });
    }
    Ok(())
}

/// The body in W for a posture in H = W: X_WB = ((x, y, height), Rz(yaw) Ry(pitch) Rx(roll)).
fn body_pose(p: &BodyPosture) -> Pose {
    Pose::new(from_euler(EulerConvention::Ypr, [p.yaw, p.pitch, p.roll]), Vec3::new(p.x, p.y, p.height))
}

/// (rotation angle, distance) between two poses
fn path_length(a: &Pose, b: &Pose) -> (f64, f64) {
    let R = a.rotation.tr_mul(&b.rotation);
    let cos = ((R[(0, 0)] + R[(1, 1)] + R[(2, 2)] - 1.0) * 0.5).clamp(-1.0, 1.0);
    let angle = libm::acos(cos);
    let d = b.position - a.position;
    (angle, sqrt(d.dot(&d)))
}

fn stance_axes(p: &BodyPosture) -> [f64; 6] {
    [p.x, p.y, p.height, p.roll, p.pitch, p.yaw]
}

fn from_axes(a: [f64; 6]) -> BodyPosture {
    BodyPosture { x: a[0], y: a[1], height: a[2], roll: a[3], pitch: a[4], yaw: a[5] }
}
