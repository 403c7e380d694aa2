//! Python bindings of the hexapose core, imported as `hexapose._core`.
//!
//! Thin by design: numpy arrays in and out, batch calls that loop in Rust, core errors
//! mapped to the Python exception classes of `hexapose.errors`. Users import `hexapose`,
//! never this module directly.
#![allow(non_snake_case)] // frame names: X_WB, p_WF

mod controller;
mod controller_state;
mod convert;
mod errors;
mod pose;
mod robot;
mod walk;

use hexapose::rotation::{exp_so3, from_euler, log_so3, to_euler};
use hexapose::{EulerConvention, PosePath, Profile, RotationInterp};
use numpy::ndarray::{Array1, Array2, Array3, Axis};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;

use crate::errors::{shape_error, to_py, value_error};

fn convention(name: &str) -> PyResult<EulerConvention> {
    match name {
        "ypr" => Ok(EulerConvention::Ypr),
        "paper" => Ok(EulerConvention::Paper),
        other => Err(value_error(format!("unknown Euler convention {other:?}; expected \"ypr\" or \"paper\""))),
    }
}

fn mat_to_array(m: &hexapose::Mat3) -> Array2<f64> {
    Array2::from_shape_fn((3, 3), |(r, c)| m[(r, c)])
}

/// Rotation matrix (3, 3) from Euler angles (3,) rad in `convention` ("ypr" | "paper").
#[pyfunction]
fn euler_to_matrix<'py>(py: Python<'py>, angles: PyReadonlyArray1<'py, f64>, convention: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let a = convert::vec3("angles", &angles)?;
    Ok(mat_to_array(&from_euler(self::convention(convention)?, [a.x, a.y, a.z])).into_pyarray(py))
}

/// Euler angles (N, 3) rad in `convention` of rotations (N, 3, 3).
#[pyfunction]
fn matrices_to_euler<'py>(py: Python<'py>, rotations: PyReadonlyArray3<'py, f64>, convention: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let conv = self::convention(convention)?;
    let r = rotations.as_array();
    if r.shape()[1..] != [3, 3] {
        return Err(shape_error(format!("rotations must have shape (N, 3, 3), got {:?}", r.shape())));
    }
    let mut out = Array2::<f64>::zeros((r.shape()[0], 3));
    for (k, m) in r.axis_iter(Axis(0)).enumerate() {
        let e = to_euler(conv, &convert::mat3_view(m));
        out.row_mut(k).assign(&Array1::from(e.to_vec()));
    }
    Ok(out.into_pyarray(py))
}

/// Rotation vector (3,) (axis times angle, rad) of a rotation (3, 3): the log of SO(3).
#[pyfunction]
fn matrix_to_rotvec<'py>(py: Python<'py>, rotation: PyReadonlyArray2<'py, f64>) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let v = log_so3(&convert::mat3("rotation", &rotation)?);
    Ok(Array1::from(vec![v.x, v.y, v.z]).into_pyarray(py))
}

/// Rotation (3, 3) of a rotation vector (3,): the exp of SO(3).
#[pyfunction]
fn rotvec_to_matrix<'py>(py: Python<'py>, rotvec: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    Ok(mat_to_array(&exp_so3(&convert::vec3("rotvec", &rotvec)?)).into_pyarray(py))
}

/// A sampled body trajectory: (times (N,) s, positions (N, 3) m, rotations (N, 3, 3)).
#[pyfunction]
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
fn plan<'py>(
    py: Python<'py>,
    start_position: PyReadonlyArray1<'py, f64>,
    start_rotation: PyReadonlyArray2<'py, f64>,
    goal_position: PyReadonlyArray1<'py, f64>,
    goal_rotation: PyReadonlyArray2<'py, f64>,
    duration: f64,
    rate: f64,
    profile: &str,
    rotation: &str,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>, Bound<'py, PyArray3<f64>>)> {
    let profile = match profile {
        "linear" => Profile::Linear,
        "min_jerk" => Profile::MinJerk,
        other => return Err(value_error(format!("unknown profile {other:?}; expected \"linear\" or \"min_jerk\""))),
    };
    let interp = match rotation {
        "paper_euler" => RotationInterp::PaperEuler,
        "slerp" => RotationInterp::Slerp,
        other => return Err(value_error(format!("unknown rotation interpolation {other:?}; expected \"paper_euler\" or \"slerp\""))),
    };
    let start = convert::pose(&start_position, &start_rotation)?;
    let goal = convert::pose(&goal_position, &goal_rotation)?;
    let path = PosePath::new(start, goal, duration, profile, interp).map_err(|e| to_py(e, &[]))?;
    let times = path.times(rate).map_err(|e| to_py(e, &[]))?;
    let n = times.len();
    let mut t_out = Array1::<f64>::zeros(n);
    let mut p_out = Array2::<f64>::zeros((n, 3));
    let mut r_out = Array3::<f64>::zeros((n, 3, 3));
    for (k, t) in times.iter().enumerate() {
        let pose = path.at(t);
        t_out[k] = t;
        for i in 0..3 {
            p_out[[k, i]] = pose.position[i];
            for j in 0..3 {
                r_out[[k, i, j]] = pose.rotation[(i, j)];
            }
        }
    }
    Ok((t_out.into_pyarray(py), p_out.into_pyarray(py), r_out.into_pyarray(py)))
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("MAX_LEGS", hexapose::MAX_LEGS)?;
    m.add("MAX_ROLLING_STEP_M", hexapose::MAX_ROLLING_STEP_M)?;
    m.add("MAX_ROLLING_STEP_RAD", hexapose::MAX_ROLLING_STEP_RAD)?;
    m.add("MAX_SAMPLES", hexapose::MAX_SAMPLES)?;
    m.add_class::<pose::PyPose>()?;
    m.add_class::<robot::PyRobot>()?;
    m.add_class::<robot::PyRollingTracker>()?;
    m.add_function(wrap_pyfunction!(euler_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(matrices_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(matrix_to_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(rotvec_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_class::<walk::PyWalkPlan>()?;
    controller::register(m)?;
    m.add_function(wrap_pyfunction!(walk::plan_walk, m)?)?;
    Ok(())
}
