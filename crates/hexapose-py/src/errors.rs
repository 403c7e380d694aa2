//! Core errors as Python exceptions. The classes live in `hexapose.errors` (Python), so
//! users can import, subclass and document them there; here each core variant becomes an
//! instance with the variant's numbers as attributes and the leg named as in the robot file.

use hexapose::Error;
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

/// A wrong array shape or length at the Python boundary.
pub fn shape_error(message: String) -> PyErr {
    plain("ShapeError", message)
}

/// A bad value (an unknown name) at the Python boundary.
pub fn value_error(message: String) -> PyErr {
    plain("HexaposeError", message)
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
        Error::TooManySamples { duration_s, rate_hz, samples, limit } => {
            kwargs.set_item("limit", "MAX_SAMPLES")?;
            kwargs.set_item("value", samples)?;
            kwargs.set_item("maximum", limit)?;
            kwargs.set_item("duration_s", duration_s)?;
            kwargs.set_item("rate_hz", rate_hz)?;
            "LimitError"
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
