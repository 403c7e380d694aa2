//! A rigid pose X_AB = (R_AB, p_AB): frame B's attitude and origin in frame A.

use crate::rotation::{Mat3, Vec3};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// attitude of B in A
    pub rotation: Mat3,
    /// origin of B in A, m
    pub position: Vec3,
}

impl Pose {
    pub fn new(rotation: Mat3, position: Vec3) -> Self {
        Pose { rotation, position }
    }

    pub fn identity() -> Self {
        Pose { rotation: Mat3::identity(), position: Vec3::zeros() }
    }

    /// p_A = R_AB p_B + p_AB
    #[inline]
    pub fn transform_point(&self, p_B: &Vec3) -> Vec3 {
        self.rotation * p_B + self.position
    }

    /// p_B = R_AB^T (p_A - p_AB)
    #[inline]
    pub fn inverse_transform_point(&self, p_A: &Vec3) -> Vec3 {
        self.rotation.tr_mul(&(p_A - self.position))
    }

    /// true when every entry is finite
    pub fn is_finite(&self) -> bool {
        self.rotation.iter().all(|x| x.is_finite()) && self.position.iter().all(|x| x.is_finite())
    }
}
