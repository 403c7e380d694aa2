//! The fixed-point iterations of the corrections `holonomic` and `rolling` (foot.rs): the
//! Newton step on the foot's centre, the stopping rule of `Convergence`, and the error of an
//! iteration that ran out of passes.

use crate::error::Error;
use crate::leg::JointTrig;
use crate::math::wrap_angle;
use crate::rotation::Vec3;

use super::Convergence;

/// The stopping rule of `Convergence` over the updates of one iteration.
#[derive(Debug, Clone, Copy)]
pub(super) struct Stopping {
    tolerance: f64,
    /// the update before the last one, rad (infinite before the second update)
    previous: f64,
}

impl Stopping {
    #[inline]
    pub(super) fn new(convergence: &Convergence) -> Stopping {
        Stopping { tolerance: convergence.tolerance_rad, previous: f64::INFINITY }
    }

    /// true when an update of `d` rad leaves an error below the tolerance: d itself below it,
    /// or the error c d / (1 - c) left by a contraction of the ratio c = d / (previous update)
    /// the iteration has shown (only a clear contraction, c <= 1/2, is trusted)
    #[inline]
    pub(super) fn done(&mut self, d: f64) -> bool {
        let c = d / self.previous;
        let first = self.previous == f64::INFINITY;
        self.previous = d;
        d < self.tolerance || (!first && c <= 0.5 && c * d < self.tolerance * (1.0 - c))
    }
}

/// One Newton step on a fixed point C = G(C) in R^3 whose Jacobian dG/dC is
/// a1 b1^T + a2 b2^T (rank 2, as the contact equations': the foot's centre moves G through the
/// joints theta1 and theta23 only): C + (I - J)^-1 (G(C) - C). The plain step C = G(C)
/// contracts by about R / leg length; with the Jacobian of the first pass the error is squared
/// instead, roughly. `None` (no usable Jacobian) gives the plain step.
///
/// With J = U V^T, U = [a1 a2], V = [b1 b2], the inverse is the Woodbury identity
/// (I - U V^T)^-1 = I + U S^-1 V^T with the 2x2 S = I - V^T U: a few dot products per step
/// instead of a 3x3 inverse.
#[derive(Debug, Clone, Copy)]
pub(super) struct NewtonStep {
    /// a1, a2, and the rows of S^-1 V^T as (b1', b2'): the step is r + a1 (b1' . r) + a2 (b2' . r)
    terms: Option<[(Vec3, Vec3); 2]>,
}

impl NewtonStep {
    #[inline]
    pub(super) fn new(jacobian: Option<[(Vec3, Vec3); 2]>) -> NewtonStep {
        let terms = jacobian.and_then(|[(a1, b1), (a2, b2)]| {
            let (s11, s12, s21, s22) = (1.0 - b1.dot(&a1), -b1.dot(&a2), -b2.dot(&a1), 1.0 - b2.dot(&a2));
            let det = s11 * s22 - s12 * s21;
            // |J| ~ R / leg length keeps S near I; anything else is no Jacobian to trust
            if !(det > 0.25) {
                return None;
            }
            let inv = 1.0 / det;
            // S^-1 = [s22 -s12; -s21 s11] / det applied to the rows b1^T, b2^T
            Some([(a1, (b1 * s22 - b2 * s12) * inv), (a2, (b2 * s11 - b1 * s21) * inv)])
        });
        NewtonStep { terms }
    }

    #[inline]
    pub(super) fn next(&self, c: &Vec3, g: &Vec3) -> Vec3 {
        let r = g - c;
        match &self.terms {
            Some([(a1, b1), (a2, b2)]) => g + a1 * b1.dot(&r) + a2 * b2.dot(&r),
            None => *g,
        }
    }
}

/// The error of an iteration that ran out of passes; the residual is the last update of the
/// angles themselves (taken here, off the hot path), rad.
#[cold]
pub(super) fn not_converged(i: usize, convergence: &Convergence, q: &JointTrig, previous: &JointTrig) -> Error {
    let (a, b) = (q.angles(), previous.angles());
    // no pass at all (max_iterations = 0): no update to report
    let residual_rad = if convergence.max_iterations == 0 {
        f64::INFINITY
    } else {
        (0..3).map(|j| wrap_angle(a[j] - b[j]).abs()).fold(0.0, f64::max)
    };
    Error::NotConverged { leg: i, iterations: convergence.max_iterations, residual_rad }
}
