//! Body pose trajectories (docs/math.md section 5; paper eqs. 24-25): a time scaling
//! (the paper's linear profile or minimum jerk) and a rotation interpolation (linear in the
//! paper's Euler angles, as the paper does, or geodesic slerp), sampled at a control rate.

use crate::error::{Error, Result};
use crate::pose::Pose;
use crate::rotation::{exp_so3, from_euler, log_so3, to_euler, EulerConvention, Mat3, Vec3};

/// s(tau), the share of the motion done at normalised time tau in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    /// s = tau: the paper's eqs. 24-25; velocity jumps at both ends
    Linear,
    /// s = 10 tau^3 - 15 tau^4 + 6 tau^5: zero velocity and acceleration at both ends
    MinJerk,
}

impl Profile {
    #[inline]
    pub fn s(self, tau: f64) -> f64 {
        let tau = tau.clamp(0.0, 1.0);
        match self {
            Profile::Linear => tau,
            Profile::MinJerk => tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau)),
        }
    }
}

/// How the attitude goes from start to goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RotationInterp {
    /// each paper Euler angle (heading, roll, pitch) moves by s times its change (eq. 25)
    PaperEuler,
    /// along the geodesic: R0 exp(s log(R0^T R1))
    Slerp,
}

/// A straight move of the body from `start` to `goal` in `duration` s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PosePath {
    start: Pose,
    goal: Pose,
    duration: f64,
    profile: Profile,
    rotation: RotationInterp,
    // precomputed: start and goal paper Euler angles (PaperEuler), relative rotation vector (Slerp)
    euler_start: [f64; 3],
    euler_goal: [f64; 3],
    rotvec_start_goal: Vec3,
}

impl PosePath {
    pub fn new(start: Pose, goal: Pose, duration: f64, profile: Profile, rotation: RotationInterp) -> Result<PosePath> {
        if !start.is_finite() || !goal.is_finite() || !duration.is_finite() {
            return Err(Error::NonFinite { what: "trajectory" });
        }
        if duration <= 0.0 {
            return Err(Error::InvalidArgument { what: "trajectory duration must be positive" });
        }
        Ok(PosePath {
            start,
            goal,
            duration,
            profile,
            rotation,
            euler_start: to_euler(EulerConvention::Paper, &start.rotation),
            euler_goal: to_euler(EulerConvention::Paper, &goal.rotation),
            rotvec_start_goal: log_so3(&start.rotation.tr_mul(&goal.rotation)),
        })
    }

    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The body pose at time `t` s (clamped to [0, duration]).
    pub fn at(&self, t: f64) -> Pose {
        let s = self.profile.s(t / self.duration);
        // paper eq. 24
        let position = self.start.position + (self.goal.position - self.start.position) * s;
        let rotation: Mat3 = match self.rotation {
            // paper eq. 25
            RotationInterp::PaperEuler => {
                let mut angles = [0.0; 3];
                for j in 0..3 {
                    angles[j] = self.euler_start[j] + s * (self.euler_goal[j] - self.euler_start[j]);
                }
                from_euler(EulerConvention::Paper, angles)
            }
            RotationInterp::Slerp => self.start.rotation * exp_so3(&(self.rotvec_start_goal * s)),
        };
        Pose::new(rotation, position)
    }

    /// Sample times at `rate` Hz: t_k = k / rate, with a last sample at exactly `duration`.
    pub fn times(&self, rate: f64) -> Result<SampleTimes> {
        SampleTimes::new(self.duration, rate)
    }
}

/// The most samples a trajectory (a move, a walk, a rolling path) may have: 1000 s at 1 kHz.
///
/// Why: every sample is stored, and a sample costs about 0.7 kB in the core and numpy
/// (pose, joint angles, the copies handed to Python) and about 1.5 kB more while the
/// `hexapose plan` CSV or JSON text is built: 10^6 samples of the 6-legged robot measured 1.5
/// GB of peak memory (CSV) and 1.9 GB (JSON). Checked before anything is allocated
/// (`SampleTimes::new`), so an input such as a 10^9 Hz rate is an error, never an abort.
pub const MAX_SAMPLES: usize = 1_000_000;

/// t_k = min(k / rate, duration), k = 0 .. len-1: the control instants of a move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleTimes {
    duration: f64,
    rate: f64,
    len: usize,
}

impl SampleTimes {
    pub fn new(duration: f64, rate: f64) -> Result<SampleTimes> {
        if !duration.is_finite() || !rate.is_finite() {
            return Err(Error::NonFinite { what: "duration or rate" });
        }
        if !(duration >= 0.0) || !(rate > 0.0) {
            return Err(Error::InvalidArgument { what: "duration must be >= 0 and rate > 0" });
        }
        // the tolerance keeps 4 s at 1 kHz at 4001 samples despite round-off in duration * rate;
        // counted in floating point, so that no product overflows before the limit is checked.
        // A move has at least its start and its end, whatever the rate (1e-300 Hz: 2 samples)
        let steps = libm::ceil(duration * rate - 1e-9).max(if duration > 0.0 { 1.0 } else { 0.0 });
        if !(steps < MAX_SAMPLES as f64) {
            return Err(Error::TooManySamples { duration_s: duration, rate_hz: rate, samples: steps + 1.0, limit: MAX_SAMPLES });
        }
        Ok(SampleTimes { duration, rate, len: steps as usize + 1 })
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    #[inline]
    pub fn get(&self, k: usize) -> f64 {
        if k + 1 >= self.len {
            self.duration
        } else {
            k as f64 / self.rate
        }
    }

    pub fn iter(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.len).map(move |k| self.get(k))
    }
}
