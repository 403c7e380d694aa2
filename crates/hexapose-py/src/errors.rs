//! Core errors as Python exceptions. The classes live in `hexapose.errors` (Python), so
//! users can import, subclass and document them there; here each core variant becomes an
//! instance with the variant's numbers as attributes and the leg named as in the robot file.

use hexapose::rotation::{to_euler, EulerConvention};
use hexapose::{Error, Pose};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The Python exception for a core error; `leg_names` (may be empty) names legs in messages.
pub fn to_py(err: Error, leg_names: &[String]) -> PyErr {
    Python::attach(|py| match build(py, err, leg_names) {
        Ok(e) => e,
        Err(e) => e,
    })
}

/// The Python exception for a core error at one step of a path or a walk: the message starts
/// with the step's time (from the core's sample times, when the caller has them) and the body
/// pose there, "at t = 2.345 s (pose 0.0000 0.0000 0.2200 m, heading/roll/pitch 5.000 8.000
/// 5.000 deg): leg ...", and the exception gets `step`, `time_s` (None without times),
/// `position_m` and `attitude_deg` (paper convention: heading, roll, pitch).
pub fn to_py_at(err: Error, leg_names: &[String], step: usize, time_s: Option<f64>, X_WB: &Pose) -> PyErr {
    let e = to_py(err, leg_names);
    Python::attach(|py| {
        // printed to 3 and 4 decimals: no "-0.000" for a round-off below that
        let tidy = |x: f64| if x.abs() < 5e-5 { 0.0 } else { x };
        let angles = to_euler(EulerConvention::Paper, &X_WB.rotation).map(|a| tidy(a.to_degrees()));
        let p = X_WB.position.map(tidy);
        let when = time_s.map_or(format!("at step {step}"), |t| format!("at t = {t:.3} s"));
        let value = e.value(py);
        let message = format!(
            "{when} (pose {:.4} {:.4} {:.4} m, heading/roll/pitch {:.3} {:.3} {:.3} deg): {value}",
            p.x, p.y, p.z, angles[0], angles[1], angles[2]
        );
        let annotate = || -> PyResult<()> {
            value.setattr("step", step)?;
            value.setattr("time_s", time_s)?;
            value.setattr("position_m", (p.x, p.y, p.z))?;
            value.setattr("attitude_deg", (angles[0], angles[1], angles[2]))?;
            value.setattr("args", (message,))?;
            Ok(())
        };
        match annotate() {
            Ok(()) => e,
            Err(other) => other,
        }
    })
}

/// A wrong array shape or length at the Python boundary.
pub fn shape_error(message: String) -> PyErr {
    plain("ShapeError", message)
}

/// A bad value (an unknown name) at the Python boundary.
pub fn value_error(message: String) -> PyErr {
    plain("HexaposeError", message)
}

/// A flag (an on/off input) that is not a bool, naming the argument.
pub fn flag_error(argument: &str, message: String) -> PyErr {
    Python::attach(|py| {
        let kwargs = PyDict::new(py);
        if let Err(e) = kwargs.set_item("argument", argument) {
            return e;
        }
        match instantiate(py, "FlagError", &message, kwargs) {
            Ok(e) => e,
            Err(e) => e,
        }
    })
}

fn plain(class: &str, message: String) -> PyErr {
    Python::attach(|py| match instantiate(py, class, &message, PyDict::new(py)) {
        Ok(e) => e,
        Err(e) => e,
    })
}

fn build(py: Python<'_>, err: Error, leg_names: &[String]) -> PyResult<PyErr> {
    let kwargs = PyDict::new(py);
    let leg_name = |leg: usize| leg_names.get(leg).cloned().unwrap_or_else(|| leg.to_string());
    let class = match err {
        Error::Unreachable { leg, excess_m } => {
            kwargs.set_item("leg", leg)?;
            kwargs.set_item("excess_m", excess_m)?;
            "UnreachableError"
        }
        Error::JointLimit { leg, joint, angle_rad, min_rad, max_rad } => {
            kwargs.set_item("leg", leg)?;
            kwargs.set_item("joint", joint.name())?;
            kwargs.set_item("angle_rad", angle_rad)?;
            kwargs.set_item("min_rad", min_rad)?;
            kwargs.set_item("max_rad", max_rad)?;
            "JointLimitError"
        }
        Error::NonFinite { what } => {
            kwargs.set_item("what", what)?;
            "NonFiniteError"
        }
        Error::InvalidContact { leg, phi_rad } => {
            kwargs.set_item("leg", leg)?;
            kwargs.set_item("phi_rad", phi_rad)?;
            "InvalidContactError"
        }
        Error::NotConverged { leg, iterations, residual_rad } => {
            kwargs.set_item("leg", leg)?;
            kwargs.set_item("iterations", iterations)?;
            kwargs.set_item("residual_rad", residual_rad)?;
            "NotConvergedError"
        }
        Error::FootholdOffGround { leg, distance_m } => {
            kwargs.set_item("leg", leg)?;
            kwargs.set_item("distance_m", distance_m)?;
            "FootholdOffGroundError"
        }
        Error::Unstable { time_s, margin_m, required_m } => {
            kwargs.set_item("time_s", time_s)?;
            kwargs.set_item("margin_m", margin_m)?;
            kwargs.set_item("required_m", required_m)?;
            "UnstableWalkError"
        }
        Error::JointSpeed { leg, joint, speed_rad_s, max_rad_s } => {
            kwargs.set_item("leg", leg)?;
            kwargs.set_item("joint", joint.name())?;
            kwargs.set_item("speed_rad_s", speed_rad_s)?;
            kwargs.set_item("max_rad_s", max_rad_s)?;
            "JointSpeedError"
        }
        Error::StepTooLarge { translation_m, rotation_rad, max_translation_m, max_rotation_rad } => {
            kwargs.set_item("translation_m", translation_m)?;
            kwargs.set_item("rotation_rad", rotation_rad)?;
            kwargs.set_item("max_translation_m", max_translation_m)?;
            kwargs.set_item("max_rotation_rad", max_rotation_rad)?;
            "StepTooLargeError"
        }
        Error::TooManySamples { duration_s, rate_hz, samples, limit } => {
            kwargs.set_item("limit", "MAX_SAMPLES")?;
            kwargs.set_item("value", samples)?;
            kwargs.set_item("maximum", limit)?;
            kwargs.set_item("duration_s", duration_s)?;
            kwargs.set_item("rate_hz", rate_hz)?;
            "LimitError"
        }
        Error::SpeedLimit { share } => {
            kwargs.set_item("share", share)?;
            "SpeedLimitError"
        }
        Error::InvalidGait { .. } | Error::InvalidWalk { .. } => "InvalidWalkError",
        Error::InvalidRobot { .. } => "InvalidRobotError",
        Error::LengthMismatch { .. } => "ShapeError",
        _ => "HexaposeError",
    };
    // the core says "leg <index>: ..."; users know legs by their names
    let mut message = err.to_string();
    if let Some(Ok(leg)) = kwargs.get_item("leg")?.map(|v| v.extract::<usize>()) {
        let prefix = format!("leg {leg}: ");
        if let Some(rest) = message.strip_prefix(&prefix) {
            message = format!("leg {}: {rest}", leg_name(leg));
        }
        kwargs.set_item("leg_name", leg_name(leg))?;
    }
    instantiate(py, class, &message, kwargs)
}

fn instantiate(py: Python<'_>, class: &str, message: &str, kwargs: Bound<'_, PyDict>) -> PyResult<PyErr> {
    let module = py.import("hexapose.errors").map_err(|e| {
        PyValueError::new_err(format!("{message} (and hexapose.errors could not be imported: {e})"))
    })?;
    let instance = module.getattr(class)?.call((message,), Some(&kwargs))?;
    Ok(PyErr::from_value(instance))
}
