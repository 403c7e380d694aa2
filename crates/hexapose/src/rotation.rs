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
