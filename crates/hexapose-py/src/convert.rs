//! numpy <-> core value conversions, with shape checks that name the argument.

use hexapose::{GroundPlane, Mat3, Pose, Vec3};
use numpy::ndarray::{ArrayView2, ArrayView3};
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::errors::shape_error;

pub fn vec3(name: &str, a: &PyReadonlyArray1<'_, f64>) -> PyResult<Vec3> {
    let v = a.as_array();
    if v.len() != 3 {
        return Err(shape_error(format!("{name} must have shape (3,), got ({},)", v.len())));
    }
    Ok(Vec3::new(v[0], v[1], v[2]))
}

pub fn mat3_view(m: ArrayView2<'_, f64>) -> Mat3 {
    Mat3::new(m[[0, 0]], m[[0, 1]], m[[0, 2]], m[[1, 0]], m[[1, 1]], m[[1, 2]], m[[2, 0]], m[[2, 1]], m[[2, 2]])
}

pub fn mat3(name: &str, a: &PyReadonlyArray2<'_, f64>) -> PyResult<Mat3> {
    let m = a.as_array();
    if m.shape() != [3, 3] {
        return Err(shape_error(format!("{name} must have shape (3, 3), got {:?}", m.shape())));
    }
    Ok(mat3_view(m))
}

pub fn pose(position: &PyReadonlyArray1<'_, f64>, rotation: &PyReadonlyArray2<'_, f64>) -> PyResult<Pose> {
    Ok(Pose::new(mat3("rotation", rotation)?, vec3("position", position)?))
}

/// Rows of an (n, 3) array as points; `n` = None accepts any count.
pub fn points(name: &str, a: &PyReadonlyArray2<'_, f64>, n: Option<usize>) -> PyResult<Vec<Vec3>> {
    points_view(name, a.as_array(), n)
}

pub fn points_view(name: &str, p: ArrayView2<'_, f64>, n: Option<usize>) -> PyResult<Vec<Vec3>> {
    let rows = p.shape()[0];
    if p.shape()[1] != 3 || n.is_some_and(|n| n != rows) {
        let expected = n.map_or("n".to_string(), |n| n.to_string());
        return Err(shape_error(format!("{name} must have shape ({expected}, 3), got {:?}", p.shape())));
    }
    Ok(p.rows().into_iter().map(|r| Vec3::new(r[0], r[1], r[2])).collect())
}

/// Poses from (N, 3) positions and (N, 3, 3) rotations.
pub fn poses(positions: ArrayView2<'_, f64>, rotations: ArrayView3<'_, f64>) -> PyResult<Vec<Pose>> {
    let n = positions.shape()[0];
    if positions.shape()[1] != 3 || rotations.shape() != [n, 3, 3] {
        return Err(shape_error(format!(
            "positions must have shape (N, 3) and rotations (N, 3, 3), got {:?} and {:?}",
            positions.shape(),
            rotations.shape()
        )));
    }
    Ok((0..n)
        .map(|k| {
            let p = positions.row(k);
            Pose::new(mat3_view(rotations.index_axis(numpy::ndarray::Axis(0), k)), Vec3::new(p[0], p[1], p[2]))
        })
        .collect())
}

/// One ground plane per leg from (n, 3) points and (n, 3) normals; a bad plane is named by
/// its leg (`leg_names`, in leg order).
pub fn planes(
    points_a: &PyReadonlyArray2<'_, f64>,
    normals_a: &PyReadonlyArray2<'_, f64>,
    n: usize,
    leg_names: &[String],
) -> PyResult<Vec<GroundPlane>> {
    let p = points("plane_points", points_a, Some(n))?;
    let q = points("plane_normals", normals_a, Some(n))?;
    p.iter()
        .zip(&q)
        .enumerate()
        .map(|(i, (point, normal))| {
            GroundPlane::new(*point, *normal).map_err(|e| {
                let leg = leg_names.get(i).cloned().unwrap_or_else(|| i.to_string());
                crate::errors::value_error(format!(
                    "leg {leg}: ground plane (point {:?}, normal {:?}): {e}; the normal points out of the ground, e.g. (0, 0, 1)",
                    [point.x, point.y, point.z],
                    [normal.x, normal.y, normal.z]
                ))
            })
        })
        .collect()
}

/// Joint angles from an (n, 3) array.
pub fn joint_angles(name: &str, a: &PyReadonlyArray2<'_, f64>, n: usize) -> PyResult<Vec<[f64; 3]>> {
    Ok(points(name, a, Some(n))?.iter().map(|v| [v.x, v.y, v.z]).collect())
}

