//! `Pose`: a body pose X_WB held on the Rust side, behind `hexapose.Pose`.
//!
//! Why it exists: a pose made and solved from Python per control step must not pay for numpy
//! conversions and checks (issue 11: 19.6 us for `Pose.from_euler` + `Robot.solve`, 17 times the
//! solve). So the pose's numbers stay here, the binding's solve reads them directly, and the
//! read-only numpy arrays `position` and `rotation` are built only when Python asks for them.
//!
//! The constructors take what a caller passes most often, a list or tuple of numbers or a float64
//! numpy array, and check it fully (shape, finite, a rotation matrix). Anything they do not
//! accept gives None: `hexapose.Pose` then converts the input with numpy as it always has and
//! raises the error that names the problem, so every message stays the one of python/hexapose/pose.py.

use hexapose::rotation::{exp_so3, from_euler};
use hexapose::{EulerConvention, Mat3, Pose, Vec3};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyFloat, PyInt, PyList, PyTuple};

/// A rotation matrix, not Euler angles or a scaled matrix: max |R^T R - I| <= this, det R >= 0
/// (the tolerance hexapose.Pose has always used).
const ROTATION_TOLERANCE: f64 = 1e-6;

/// A body pose X_WB: position (m, W) and rotation R_WB, finite and a rotation by construction.
#[pyclass(frozen, module = "hexapose._core", name = "Pose")]
pub struct PyPose {
    pub pose: Pose,
    /// read-only (3,) and (3, 3) float64 arrays, made on first use
    position: PyOnceLock<Py<PyArray1<f64>>>,
    rotation: PyOnceLock<Py<PyArray2<f64>>>,
}

impl PyPose {
    pub fn new(pose: Pose) -> Self {
        PyPose { pose, position: PyOnceLock::new(), rotation: PyOnceLock::new() }
    }
}

#[pymethods]
impl PyPose {
    /// The pose at `position` (3,) with `rotation` (3, 3) (None: the identity), or None when
    /// either is not a finite list/tuple/float64 array of that shape or `rotation` is not a
    /// rotation matrix.
    #[staticmethod]
    #[pyo3(signature = (position, rotation=None))]
    fn checked(position: &Bound<'_, PyAny>, rotation: Option<&Bound<'_, PyAny>>) -> Option<PyPose> {
        let p = finite(floats3(position)?)?;
        let r = match rotation {
            None => Mat3::identity(),
            Some(r) => {
                let rows = floats3x3(r)?;
                if !rows.iter().flatten().all(|x| x.is_finite()) {
                    return None;
                }
                let m = Mat3::from_fn(|i, j| rows[i][j]);
                is_rotation(&m).then_some(m)?
            }
        };
        Some(PyPose::new(Pose::new(r, Vec3::from(p))))
    }

    /// The pose at `position` (3,) m with Euler angles (3,) in `convention` ("ypr" | "paper")
    /// order, rad (deg when `degrees` is true); None when an input is not accepted (see
    /// `checked`) or the convention is unknown. The rotation is the core's `from_euler`, a
    /// rotation by construction, so it is not checked again.
    #[staticmethod]
    fn from_euler(
        position: &Bound<'_, PyAny>,
        angles: &Bound<'_, PyAny>,
        convention: &Bound<'_, PyAny>,
        degrees: &Bound<'_, PyAny>,
    ) -> Option<PyPose> {
        let convention = match convention.extract::<&str>().ok()? {
            "ypr" => EulerConvention::Ypr,
            "paper" => EulerConvention::Paper,
            _ => return None,
        };
        let mut a = finite(floats3(angles)?)?;
        if degrees.is_truthy().ok()? {
            // as numpy.radians does it: x * (pi / 180), so both paths agree to the bit
            a = a.map(|x| x * (core::f64::consts::PI / 180.0));
        }
        let p = finite(floats3(position)?)?;
        Some(PyPose::new(Pose::new(from_euler(convention, a), Vec3::from(p))))
    }

    /// The pose at `position` (3,) m with rotation vector `rotvec` (3,) (axis times angle,
    /// rad); None when an input is not accepted (see `checked`).
    #[staticmethod]
    fn from_rotvec(position: &Bound<'_, PyAny>, rotvec: &Bound<'_, PyAny>) -> Option<PyPose> {
        let w = finite(floats3(rotvec)?)?;
        let p = finite(floats3(position)?)?;
        Some(PyPose::new(Pose::new(exp_so3(&Vec3::from(w)), Vec3::from(p))))
    }

    /// (3,) m, W: the body origin, a read-only float64 array (the same one on every call).
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let p = &self.pose.position;
        self.position
            .get_or_init(py, || read_only(PyArray1::from_slice(py, &[p.x, p.y, p.z])).unbind())
            .bind(py)
            .clone()
    }

    /// (3, 3), R_WB: the body axes in W as columns, a read-only float64 array (C order, the
    /// same one on every call).
    #[getter]
    fn rotation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let r = &self.pose.rotation;
        self.rotation
            .get_or_init(py, || {
                let a = unsafe { PyArray2::<f64>::new(py, [3, 3], false) };
                // SAFETY: `a` was just made, C-contiguous, and no one else holds it
                let out = unsafe { a.as_slice_mut() }.expect("a new array is contiguous");
                for (k, x) in out.iter_mut().enumerate() {
                    *x = r[(k / 3, k % 3)];
                }
                read_only(a).unbind()
            })
            .bind(py)
            .clone()
    }
}

/// `a` with numpy's WRITEABLE flag cleared.
fn read_only<'py, D: numpy::ndarray::Dimension>(a: Bound<'py, numpy::PyArray<f64, D>>) -> Bound<'py, numpy::PyArray<f64, D>> {
    a.readwrite().make_nonwriteable();
    a
}

fn finite(v: [f64; 3]) -> Option<[f64; 3]> {
    v.iter().all(|x| x.is_finite()).then_some(v)
}

/// max |R^T R - I| <= ROTATION_TOLERANCE and det R >= 0, the test of hexapose.Pose.
fn is_rotation(r: &Mat3) -> bool {
    let e = r.transpose() * r - Mat3::identity();
    e.iter().all(|x| x.abs() <= ROTATION_TOLERANCE) && r.determinant() >= 0.0
}

/// A plain number as numpy would take it into a float64 array: a Python float (numpy's float64
/// scalars are floats) or int (bools are ints), converted as `float()` does. Anything else
/// (strings, 0-d arrays, other numpy scalars...) is left to numpy.
fn number(item: &Bound<'_, PyAny>) -> Option<f64> {
    if item.is_instance_of::<PyFloat>() || item.is_instance_of::<PyInt>() {
        item.extract::<f64>().ok()
    } else {
        None
    }
}

/// Three numbers from a list or tuple of length 3 or a float64 numpy array of shape (3,).
pub(crate) fn floats3<'py>(obj: &Bound<'py, PyAny>) -> Option<[f64; 3]> {
    if let Ok(a) = obj.cast::<PyArray1<f64>>() {
        if a.len() != 3 {
            return None;
        }
        let view = a.try_readonly().ok()?;
        let v = view.as_array();
        return Some([v[0], v[1], v[2]]);
    }
    let three = |get: &dyn Fn(usize) -> PyResult<Bound<'py, PyAny>>| -> Option<[f64; 3]> {
        Some([number(&get(0).ok()?)?, number(&get(1).ok()?)?, number(&get(2).ok()?)?])
    };
    if let Ok(list) = obj.cast::<PyList>() {
        return if list.len() == 3 { three(&|k| list.get_item(k)) } else { None };
    }
    if let Ok(tuple) = obj.cast::<PyTuple>() {
        return if tuple.len() == 3 { three(&|k| tuple.get_item(k)) } else { None };
    }
    None
}

/// Rows of a 3 x 3 matrix from a float64 numpy array of shape (3, 3) or a list or tuple of
/// three rows of three numbers.
pub(crate) fn floats3x3(obj: &Bound<'_, PyAny>) -> Option<[[f64; 3]; 3]> {
    if let Ok(a) = obj.cast::<PyArray2<f64>>() {
        if a.shape() != [3, 3] {
            return None;
        }
        let view = a.try_readonly().ok()?;
        let m = view.as_array();
        return Some([0, 1, 2].map(|i| [m[[i, 0]], m[[i, 1]], m[[i, 2]]]));
    }
    let rows: Vec<Bound<'_, PyAny>> = if let Ok(list) = obj.cast::<PyList>() {
        list.iter().collect()
    } else if let Ok(tuple) = obj.cast::<PyTuple>() {
        tuple.iter().collect()
    } else {
        return None;
    };
    if rows.len() != 3 {
        return None;
    }
    Some([floats3_row(&rows[0])?, floats3_row(&rows[1])?, floats3_row(&rows[2])?])
}

/// A row of a nested list: a list or tuple of three numbers (a numpy row goes to numpy).
fn floats3_row(obj: &Bound<'_, PyAny>) -> Option<[f64; 3]> {
    if obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok() {
        floats3(obj)
    } else {
        None
    }
}

/// Joint angles (n, 3) rad as a new float64 array, made by numpy (no Rust-owned buffer behind it).
pub fn angles_array<'py>(py: Python<'py>, q: &[[f64; 3]]) -> Bound<'py, PyArray2<f64>> {
    let a = unsafe { PyArray2::<f64>::new(py, [q.len(), 3], false) };
    // SAFETY: `a` was just made, C-contiguous, and no one else holds it
    let out = unsafe { a.as_slice_mut() }.expect("a new array is contiguous");
    for (row, angles) in out.chunks_exact_mut(3).zip(q) {
        row.copy_from_slice(angles);
    }
    a
}
