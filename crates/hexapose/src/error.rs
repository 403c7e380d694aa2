//! The one error type of the core. Every variant carries the numbers a user needs to fix
//! the input (which leg, how far, which limit), never a formatted string.

use core::fmt;

/// A leg joint, in the fixed joint order coxa, femur, tibia.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Joint {
    Coxa = 0,
    Femur = 1,
    Tibia = 2,
}

impl Joint {
    pub const ALL: [Joint; 3] = [Joint::Coxa, Joint::Femur, Joint::Tibia];

    pub fn name(self) -> &'static str {
        match self {
            Joint::Coxa => "coxa",
            Joint::Femur => "femur",
            Joint::Tibia => "tibia",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The target point is out of the leg's reach: `excess_m` > 0 is how far beyond the
    /// reachable shell (too far out, or too close to the femur joint) it lies.
    Unreachable { leg: usize, excess_m: f64 },
    /// A solved joint angle lies outside its limits.
    JointLimit { leg: usize, joint: Joint, angle_rad: f64, min_rad: f64, max_rad: f64 },
    /// An input value (named by `what`) is NaN or infinite.
    NonFinite { what: &'static str },
    /// The tibia does not point into the ground: the angle `phi_rad` between the tibia and
    /// the inward ground normal is 90 deg or more, so a round foot has no defined contact.
    InvalidContact { leg: usize, phi_rad: f64 },
    /// The implicit contact equation of the `holonomic` or `rolling` correction did not
    /// converge: `residual_rad` is the last joint update (max norm).
    NotConverged { leg: usize, iterations: u32, residual_rad: f64 },
    /// A foothold is not on its ground plane (only round-foot corrections need that).
    FootholdOffGround { leg: usize, distance_m: f64 },
    /// A gait is not valid (`what` says which rule it breaks).
    InvalidGait { what: &'static str },
    /// A walk is not statically stable: at `time_s` the COG's ground projection is only
    /// `margin_m` inside the support polygon (negative: outside), below the margin asked for.
    Unstable { time_s: f64, margin_m: f64, required_m: f64 },
    /// A walk is not valid (`what` says which rule it breaks).
    InvalidWalk { what: &'static str },
    /// A robot description is not valid (`what` says which rule it breaks).
    InvalidRobot { what: &'static str },
    /// An online controller's configuration is not valid (`what` says which rule it breaks).
    InvalidController { what: &'static str },
    /// `Robot::solve` was asked for the `rolling` correction, which depends on the path:
    /// use `RollingState` or `Robot::solve_path`.
    StatefulCorrection,
    /// An input slice has the wrong length (e.g. footholds for a different number of legs).
    LengthMismatch { what: &'static str, expected: usize, got: usize },
    /// A trajectory of `duration_s` s sampled at `rate_hz` would have `samples` samples, more
    /// than `limit` (`trajectory::MAX_SAMPLES`, which bounds the memory a trajectory takes).
    TooManySamples { duration_s: f64, rate_hz: f64, samples: f64, limit: usize },
    /// A joint moves faster than `max_rad_s` between two control instants of a walk.
    JointSpeed { leg: usize, joint: Joint, speed_rad_s: f64, max_rad_s: f64 },
    /// A step of the rolling correction whose body pose moved further than the correction's
    /// small-step bound (`body::MAX_ROLLING_STEP_M`, `body::MAX_ROLLING_STEP_RAD`): the
    /// contact is rolled along the step as one rotation, which is exact only for small steps.
    StepTooLarge { translation_m: f64, rotation_rad: f64, max_translation_m: f64, max_rotation_rad: f64 },
    /// An argument that is neither a robot nor a walk breaks a rule (`what` says which).
    InvalidArgument { what: &'static str },
    /// A walk's commanded velocity is more than the legs allow at its gait and cycle time (the
    /// controller's `SPEED` limit: every stance foot within the stride, the swinging joints
    /// within their share of the joint speed limit): at most `share` (< 1) of it passes.
    SpeedLimit { share: f64 },
}

/// An error at one step of a path or a walk: `step` is the index of the pose (control
/// instant) at which `error` happened, so a caller can name its time and pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepError {
    pub step: usize,
    pub error: Error,
}

impl From<StepError> for Error {
    fn from(e: StepError) -> Error {
        e.error
    }
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at step {}: {}", self.step, self.error)
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const DEG: f64 = 180.0 / core::f64::consts::PI;
        match *self {
            Error::Unreachable { leg, excess_m } => {
                if excess_m < 1e3 {
                    write!(f, "leg {leg}: target out of reach by {:.4} mm", excess_m * 1e3)
                } else {
                    // in mm a target 1e306 m away would print as "inf mm", and any far one as a
                    // long row of digits
                    write!(f, "leg {leg}: target out of reach by {excess_m:.4e} m")
                }
            }
            Error::JointLimit { leg, joint, angle_rad, min_rad, max_rad } => write!(
                f,
                "leg {leg}: {} angle {:.3} deg outside its limits [{:.3}, {:.3}] deg",
                joint.name(),
                angle_rad * DEG,
                min_rad * DEG,
                max_rad * DEG
            ),
            Error::NonFinite { what } => write!(f, "non-finite input: {what}"),
            Error::InvalidContact { leg, phi_rad } => write!(
                f,
                "leg {leg}: tibia at {:.2} deg from the ground normal; a round foot needs less than 90 deg",
                phi_rad * DEG
            ),
            Error::NotConverged { leg, iterations, residual_rad } => write!(
                f,
                "leg {leg}: contact equation not converged after {iterations} iterations (last update {residual_rad:.3e} rad)"
            ),
            Error::FootholdOffGround { leg, distance_m } => write!(
                f,
                "leg {leg}: foothold {:.4} mm off its ground plane",
                distance_m * 1e3
            ),
            Error::StatefulCorrection => {
                write!(f, "the rolling correction depends on the path: step a rolling tracker along it")
            }
            Error::InvalidGait { what } => write!(f, "invalid gait: {what}"),
            Error::Unstable { time_s, margin_m, .. } if margin_m == f64::NEG_INFINITY => {
                write!(f, "not statically stable at t = {time_s:.3} s: no foot is on the ground")
            }
            Error::Unstable { time_s, margin_m, required_m } if margin_m < 0.0 => write!(
                f,
                "not statically stable at t = {time_s:.3} s: the COG is {:.1} mm outside the support polygon, \
                 {:.1} mm inside required",
                -margin_m * 1e3,
                required_m * 1e3
            ),
            Error::Unstable { time_s, margin_m, required_m } => write!(
                f,
                "not statically stable at t = {time_s:.3} s: the COG is only {:.1} mm inside the support polygon, \
                 {:.1} mm required",
                margin_m * 1e3,
                required_m * 1e3
            ),
            Error::InvalidWalk { what } => write!(f, "invalid walk: {what}"),
            Error::InvalidRobot { what } => write!(f, "invalid robot: {what}"),
            Error::InvalidController { what } => write!(f, "invalid controller configuration: {what}"),
            Error::LengthMismatch { what, expected, got } => {
                write!(f, "{what}: expected {expected} entries, got {got}")
            }
            Error::JointSpeed { leg, joint, speed_rad_s, max_rad_s } => write!(
                f,
                "leg {leg}: {} joint speed {:.1} deg/s ({:.2} rad/s) above the limit {:.1} deg/s ({:.2} rad/s)",
                joint.name(),
                speed_rad_s * DEG,
                speed_rad_s,
                max_rad_s * DEG,
                max_rad_s
            ),
            Error::StepTooLarge { translation_m, rotation_rad, max_translation_m, max_rotation_rad } => write!(
                f,
                "the body moved {:.2} mm and {:.2} deg in one rolling step, more than the {:.0} mm or {:.0} deg \
                 the rolling correction assumes: step it along the path in smaller steps",
                translation_m * 1e3,
                rotation_rad * DEG,
                max_translation_m * 1e3,
                max_rotation_rad * DEG
            ),
            Error::InvalidArgument { what } => write!(f, "{what}"),
            Error::SpeedLimit { share } => write!(
                f,
                "the commanded velocity is more than the legs allow at this gait and cycle time (every stance foot \
                 within its stride, the swinging joints within 80 % of the joint speed limit): at most {:.1} % of it",
                libm::floor(share * 1e3) / 10.0
            ),
            Error::TooManySamples { duration_s, rate_hz, samples, limit } => {
                write!(
                    f,
                    "{} s at {} Hz is {samples:.4e} samples, above the limit of {limit} \
                     (MAX_SAMPLES, which bounds the memory a trajectory takes, about 2 kB a sample); ",
                    Short(duration_s),
                    Short(rate_hz)
                )?;
                // the largest rate and duration that stay within the limit (limit - 1 intervals);
                // a rate below 1 Hz is no control rate, so then only the duration is suggested
                let intervals = (limit - 1) as f64;
                let rate = intervals / duration_s;
                if rate >= 1.0 {
                    write!(f, "lower the rate to at most {rate:.3} Hz or the duration to at most {:.3} s", intervals / rate_hz)
                } else {
                    write!(f, "shorten it to at most {:.3} s at this rate", intervals / rate_hz)
                }
            }
        }
    }
}

/// A number as written (`4`, `0.0005`), or in scientific notation when huge or tiny, so that
/// 1e300 does not print as 301 digits.
struct Short(f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || (1e-4..1e7).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:.4e}")
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}

pub type Result<T> = core::result::Result<T, Error>;
