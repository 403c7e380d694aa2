//! The heading frame H in W (on the ground under the body, z up, x along the heading) and its
//! motion by the body's planar velocity.

use crate::math::sin_cos;
use crate::rotation::{Mat3, Vec3};

use super::types::Twist;

/// (sin a, cos a) by their series for the small angle a heading turns in one step (|a| < 0.01:
/// the next terms are below 3e-22 relative), else from the library.
#[inline]
pub(super) fn sin_cos_small(a: f64) -> (f64, f64) {
    if a.abs() < 1e-2 {
        let a2 = a * a;
        (a * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0))), 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0))))
    } else {
        sin_cos(a)
    }
}

/// The heading frame H in W: origin (x, y), heading angle and its (cos, sin).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Heading {
    pub(super) x: f64,
    pub(super) y: f64,
    pub(super) angle: f64,
    pub(super) cos: f64,
    pub(super) sin: f64,
}

impl Heading {
    /// after moving with the planar velocity `v` (in H) for `dt`: midpoint rule
    pub(super) fn moved(&self, v: &Twist, dt: f64) -> Heading {
        let turn = v.turn * dt;
        let (sh, ch) = sin_cos_small(0.5 * turn);
        let (cm, sm) = (self.cos * ch - self.sin * sh, self.sin * ch + self.cos * sh);
        let (c, s) = (cm * ch - sm * sh, sm * ch + cm * sh);
        // one Newton step back onto the unit circle against round-off
        let k = 1.5 - 0.5 * (c * c + s * s);
        Heading {
            x: self.x + (cm * v.forward - sm * v.sideways) * dt,
            y: self.y + (sm * v.forward + cm * v.sideways) * dt,
            angle: self.angle + turn,
            cos: c * k,
            sin: s * k,
        }
    }

    #[inline]
    pub(super) fn point_in_world(&self, p_H: &Vec3) -> Vec3 {
        Vec3::new(self.x + self.cos * p_H.x - self.sin * p_H.y, self.y + self.sin * p_H.x + self.cos * p_H.y, p_H.z)
    }

    /// a direction in H turned into W (the heading's rotation about z, no translation)
    #[inline]
    pub(super) fn vector_in_world(&self, v_H: &Vec3) -> Vec3 {
        Vec3::new(self.cos * v_H.x - self.sin * v_H.y, self.sin * v_H.x + self.cos * v_H.y, v_H.z)
    }

    #[inline]
    pub(super) fn rotation(&self) -> Mat3 {
        Mat3::new(self.cos, -self.sin, 0.0, self.sin, self.cos, 0.0, 0.0, 0.0, 1.0)
    }
}
