//! Rotations: elementary rotations, the two Euler conventions of docs/math.md section 3,
//! rotation vectors (exp/log of SO(3)) and slerp.
//!
//! A rotation is a 3x3 matrix `R_AB` (columns: B's axes in A). Euler angles are stored in
//! the order their convention names them:
//! - `Ypr`: (yaw, pitch, roll), R = Rz(yaw) Ry(pitch) Rx(roll), the default elsewhere;
//! - `Paper`: (heading, roll, pitch), R = Rz(alpha) Rx(beta) Ry(-gamma), paper eq. 20 with its
//!   typos fixed and its axes (x right, y forward) converted to ours (x forward, y left).

use crate::math::{acos, atan2, cos, hypot, sin, sin_cos, sqrt};
use nalgebra::{Matrix3, Vector3};

/// A vector in R^3; its frame and unit are in the name of each variable.
pub type Vec3 = Vector3<f64>;
/// A 3x3 matrix; as a rotation `R_AB` it maps B coordinates to A coordinates.
pub type Mat3 = Matrix3<f64>;

/// Rotation about x by `a` rad.
#[inline]
pub fn rot_x(a: f64) -> Mat3 {
    let (s, c) = sin_cos(a);
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Rotation about y by `a` rad.
#[inline]
pub fn rot_y(a: f64) -> Mat3 {
    let (s, c) = sin_cos(a);
    Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Rotation about z by `a` rad.
#[inline]
pub fn rot_z(a: f64) -> Mat3 {
    let (s, c) = sin_cos(a);
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// An Euler-angle convention (docs/math.md section 3). The two are different sequences:
/// never mix their angles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EulerConvention {
    /// (yaw, pitch, roll): R = Rz(yaw) Ry(pitch) Rx(roll).
    Ypr,
    /// (heading, roll, pitch) of the paper: R = Rz(alpha) Rx(beta) Ry(-gamma).
    Paper,
}

/// Rotation matrix from Euler angles, rad, in the order of `convention`.
pub fn from_euler(convention: EulerConvention, angles: [f64; 3]) -> Mat3 {
    match convention {
        EulerConvention::Ypr => rot_z(angles[0]) * rot_y(angles[1]) * rot_x(angles[2]),
        EulerConvention::Paper => rot_z(angles[0]) * rot_x(angles[1]) * rot_y(-angles[2]),
    }
}

/// Euler angles, rad, in the order of `convention`. The middle angle is in [-pi/2, pi/2];
/// at gimbal lock (middle angle = +-pi/2) the first angle takes all of the free rotation.
pub fn to_euler(convention: EulerConvention, r: &Mat3) -> [f64; 3] {
    match convention {
        EulerConvention::Ypr => {
            // R20 = -sin(pitch), R10/R00 = tan(yaw), R21/R22 = tan(roll)
            let pitch = atan2(-r[(2, 0)], hypot(r[(0, 0)], r[(1, 0)]));
            if hypot(r[(0, 0)], r[(1, 0)]) < 1e-12 {
                [atan2(-r[(0, 1)], r[(1, 1)]), pitch, 0.0]
            } else {
                [atan2(r[(1, 0)], r[(0, 0)]), pitch, atan2(r[(2, 1)], r[(2, 2)])]
            }
        }
        EulerConvention::Paper => {
            // R = Rz(a) Rx(b) Ry(c), c = -gamma:
            // R21 = sin b, R01 = -sin a cos b, R11 = cos a cos b, R20 = -cos b sin c, R22 = cos b cos c
            let roll = atan2(r[(2, 1)], hypot(r[(0, 1)], r[(1, 1)]));
            if hypot(r[(0, 1)], r[(1, 1)]) < 1e-12 {
                [atan2(r[(1, 0)], r[(0, 0)]), roll, 0.0]
            } else {
                let c = atan2(-r[(2, 0)], r[(2, 2)]);
                [atan2(-r[(0, 1)], r[(1, 1)]), roll, -c]
            }
        }
    }
}

/// The skew-symmetric matrix [v]x with [v]x w = v x w.
#[inline]
pub fn skew(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// exp: the rotation by |v| rad about v/|v| (Rodrigues' formula).
pub fn exp_so3(v: &Vec3) -> Mat3 {
    let theta2 = v.norm_squared();
    let k = skew(v);
    // sin(t)/t and (1 - cos t)/t^2, with their Taylor series near 0 where the quotients
    // lose precision
    let (a, b) = if theta2 < 1e-8 {
        (1.0 - theta2 / 6.0, 0.5 - theta2 / 24.0)
    } else {
        let theta = sqrt(theta2);
        (sin(theta) / theta, (1.0 - cos(theta)) / theta2)
    };
    Mat3::identity() + k * a + k * k * b
}

/// The products of the per-step path written out: every entry is (t0 + t1) + t2 over k = 0, 1,
/// 2, the order nalgebra's products sum in (`gemm`, `gemv`, `dot`), so that the bits are the
/// same; without its loops, bounds checks and temporaries (docs/performance.md, round 6).
/// Matrices are column-major (`m.data.0[column][row]`).
pub(crate) mod product {
    use super::{Mat3, Vec3};

    /// A B
    #[inline(always)]
    pub(crate) fn mul(a: &Mat3, b: &Mat3) -> Mat3 {
        let (a, b) = (&a.data.0, &b.data.0);
        let e = |i: usize, j: usize| a[0][i] * b[j][0] + a[1][i] * b[j][1] + a[2][i] * b[j][2];
        Mat3::new(e(0, 0), e(0, 1), e(0, 2), e(1, 0), e(1, 1), e(1, 2), e(2, 0), e(2, 1), e(2, 2))
    }

    /// A^T B (nalgebra's `tr_mul`: the columns' dot products)
    #[inline(always)]
    pub(crate) fn tr_mul(a: &Mat3, b: &Mat3) -> Mat3 {
        let (a, b) = (&a.data.0, &b.data.0);
        let e = |i: usize, j: usize| a[i][0] * b[j][0] + a[i][1] * b[j][1] + a[i][2] * b[j][2];
        Mat3::new(e(0, 0), e(0, 1), e(0, 2), e(1, 0), e(1, 1), e(1, 2), e(2, 0), e(2, 1), e(2, 2))
    }

    /// A B^T (nalgebra's `a * b.transpose()`)
    #[inline(always)]
    pub(crate) fn mul_tr(a: &Mat3, b: &Mat3) -> Mat3 {
        let (a, b) = (&a.data.0, &b.data.0);
        let e = |i: usize, j: usize| a[0][i] * b[0][j] + a[1][i] * b[1][j] + a[2][i] * b[2][j];
        Mat3::new(e(0, 0), e(0, 1), e(0, 2), e(1, 0), e(1, 1), e(1, 2), e(2, 0), e(2, 1), e(2, 2))
    }

    /// A v
    #[inline(always)]
    pub(crate) fn mul_vec(a: &Mat3, v: &Vec3) -> Vec3 {
        let a = &a.data.0;
        let e = |i: usize| a[0][i] * v.x + a[1][i] * v.y + a[2][i] * v.z;
        Vec3::new(e(0), e(1), e(2))
    }

    /// A^T v (nalgebra's `tr_mul`)
    #[inline(always)]
    pub(crate) fn tr_mul_vec(a: &Mat3, v: &Vec3) -> Vec3 {
        let a = &a.data.0;
        let e = |i: usize| a[i][0] * v.x + a[i][1] * v.y + a[i][2] * v.z;
        Vec3::new(e(0), e(1), e(2))
    }
}

/// `log_so3` with its small-rotation branch inlined (the rotation of one control step), the
/// rest out of line: the same vector, to the bit, without the call for a small rotation.
#[inline(always)]
pub(crate) fn log_so3_small(r: &Mat3) -> Vec3 {
    let w = Vec3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]);
    let sin2_sq = w.norm_squared();
    let cos2 = r.trace() - 1.0;
    if cos2 > 0.0 && sin2_sq < 4e-6 {
        let x2 = 0.25 * sin2_sq;
        return w * (0.5 * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0)))));
    }
    log_so3(r)
}

/// log: the rotation vector v (axis times angle, angle in [0, pi]) with exp(v) = R.
///
/// The angle comes from atan2(|axis part|, cos part), accurate near 0 where acos of the trace
/// loses half the digits. Past pi/2 the axis comes from the symmetric part of R, which stays
/// well conditioned up to pi where the antisymmetric part vanishes.
pub fn log_so3(r: &Mat3) -> Vec3 {
    // w = 2 sin(theta) a
    let w = Vec3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]);
    let sin2_sq = w.norm_squared(); // 4 sin^2(theta)
    let cos2 = r.trace() - 1.0; // 2 cos(theta)
    if cos2 > 0.0 && sin2_sq < 4e-6 {
        // a small rotation (below 1e-3 rad; a control step's rotation is one): v = w theta /
        // (2 sin theta), and with x = sin(theta), theta / x = asin(x) / x
        // = 1 + x^2/6 + 3 x^4/40 + 5 x^6/112 + O(x^8), exact to round-off here (x^8 < 1e-24);
        // no angle function needed
        let x2 = 0.25 * sin2_sq;
        return w * (0.5 * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0)))));
    }
    let sin2 = sqrt(sin2_sq);
    let theta = atan2(sin2, cos2);
    if cos2 >= 0.0 {
        return w * (theta / sin2);
    }
    // (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) a a^T, with 1 - cos(theta) >= 1 here:
    // take its largest column
    let b = (r + r.transpose()) * 0.5 - Mat3::identity() * (0.5 * cos2);
    let mut best = 0;
    for j in 1..3 {
        if b[(j, j)] > b[(best, best)] {
            best = j;
        }
    }
    let mut axis = b.column(best).into_owned();
    axis /= axis.norm();
    // the axis' sign: along w (either sign is right at theta = pi exactly)
    if axis.dot(&w) < 0.0 {
        axis = -axis;
    }
    axis * theta
}

/// Geodesic interpolation from `r0` (s = 0) to `r1` (s = 1): r0 exp(s log(r0^T r1)).
pub fn slerp(r0: &Mat3, r1: &Mat3, s: f64) -> Mat3 {
    let v = log_so3(&(r0.transpose() * r1));
    r0 * exp_so3(&(v * s))
}

/// The angle between two rotations, rad, in [0, pi].
pub fn angle_between(r0: &Mat3, r1: &Mat3) -> f64 {
    let c = ((r0.transpose() * r1).trace() - 1.0) * 0.5;
    acos(c.clamp(-1.0, 1.0))
}
