//! Python bindings of the hexapose core, imported as `hexapose._core`.
//!
//! Thin by design: numpy arrays in and out, batch calls that loop in Rust,
//! core errors mapped to Python exception classes. Python users import
//! `hexapose`, never this module directly.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

// the bound core crate, so that the extension always links the same version
use hexapose as _;

/// Return a C-contiguous float64 copy of `points`.
///
/// points: float64 array of shape (n, 3), any strides; returns (n, 3) float64.
/// Raises ValueError when the shape is not (n, 3). Exists to test the numpy
/// round trip of the build; the real bindings use the same argument checks.
#[pyfunction]
fn _echo_points<'py>(
    py: Python<'py>,
    points: PyReadonlyArrayDyn<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let shape = points.shape();
    if shape.len() != 2 || shape[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "points must have shape (n, 3), got {:?}",
            shape
        )));
    }
    let view = points.as_array();
    // copy row by row into a fresh standard-layout array
    let mut out = Array2::<f64>::zeros((shape[0], 3));
    for (dst, src) in out.iter_mut().zip(view.iter()) {
        *dst = *src;
    }
    Ok(out.into_pyarray(py))
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(_echo_points, m)?)?;
    Ok(())
}
