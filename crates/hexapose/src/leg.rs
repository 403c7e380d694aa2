//! One 3-joint leg: geometry, forward and inverse kinematics, joint limits
//! (docs/math.md section 2; paper eq. 1 with a coxa link added).
//!
//! Leg root frame L: origin at the coxa joint, z along the coxa axis (parallel to body z),
//! x along the leg's zero direction (mount yaw psi about body z). Joints q = (theta1, theta2,
//! theta3): coxa yaw, femur pitch (0 horizontal, + knee up), tibia pitch relative to the femur.

use crate::error::{Error, Joint, Result};
use crate::math::{acos, atan2, atan2_fast, hypot, sin_cos, sqrt};
use crate::rotation::{rot_z, Mat3, Vec3};

/// Joint angles (theta1, theta2, theta3), rad.
pub type JointAngles = [f64; 3];

/// Which of the two inverse-kinematics solutions a leg uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KneeBranch {
    /// theta3 <= 0: the knee above the femur-tibia chord (the default, and the paper's legs)
    Up,
    /// theta3 >= 0
    Down,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Leg {
    /// coxa joint in the body frame, m
    pub p_BO: Vec3,
    /// rotation of the leg root frame in the body frame: Rz(mount yaw)
    pub R_BL: Mat3,
    /// L1, m (may be 0)
    pub coxa_length: f64,
    /// L2, m
    pub femur_length: f64,
    /// L3, knee to foot tip, m
    pub tibia_length: f64,
    pub knee: KneeBranch,
    /// joint limits [min, max] per joint, rad, in joint order
    pub limits: [[f64; 2]; 3],
}

impl Leg {
    /// A leg; checks lengths and limits (finite, positive, min < max).
    pub fn new(
        p_BO: Vec3,
        mount_yaw: f64,
        lengths: [f64; 3],
        knee: KneeBranch,
        limits: [[f64; 2]; 3],
    ) -> Result<Leg> {
        let finite = p_BO.iter().chain(lengths.iter()).chain(limits.iter().flatten()).all(|x| x.is_finite())
            && mount_yaw.is_finite();
        if !finite {
            return Err(Error::NonFinite { what: "leg geometry" });
        }
        if lengths[0] < 0.0 || lengths[1] <= 0.0 || lengths[2] <= 0.0 {
            return Err(Error::InvalidRobot { what: "link lengths must be positive (coxa may be 0)" });
        }
        if limits.iter().any(|l| l[0] >= l[1]) {
            return Err(Error::InvalidRobot { what: "joint limits must have min < max" });
        }
        Ok(Leg {
            p_BO,
            R_BL: rot_z(mount_yaw),
            coxa_length: lengths[0],
            femur_length: lengths[1],
            tibia_length: lengths[2],
            knee,
            limits,
        })
    }

    /// The point at distance `s` along the tibia from the knee, in L, m.
    /// s = L3 is the foot tip; s = L3 - R the centre of a round foot of radius R.
    #[inline]
    pub fn point_on_tibia(&self, q: &JointAngles, s: f64) -> Vec3 {
        JointTrig::from_angles(q).point_on_tibia(self, s)
    }

    /// Unit direction of the tibia, knee towards foot, in L.
    #[inline]
    pub fn tibia_direction(&self, q: &JointAngles) -> Vec3 {
        JointTrig::from_angles(q).tibia_direction()
    }

    /// Rotation of the tibia frame in L: Rz(theta1) Ry(-(theta2 + theta3)). Its x axis is the
    /// tibia direction, its y axis the knee (pitch) axis; pitch joints turn about -y so that
    /// positive angles raise the knee.
    #[inline]
    pub fn tibia_rotation(&self, q: &JointAngles) -> Mat3 {
        JointTrig::from_angles(q).tibia_rotation()
    }

    /// Inverse kinematics: the joint angles that put the point at distance `s` along the tibia
    /// on `p_L` (leg root frame, m), on this leg's knee branch. `leg` only labels errors.
    /// Limits are not checked here (see `check_limits`).
    #[inline]
    pub fn inverse(&self, leg: usize, p_L: &Vec3, s: f64) -> Result<JointAngles> {
        Ok(self.solve_point(leg, p_L, s)?.angles())
    }

    /// `inverse` stopped before the angle functions (docs/math.md section 2, written out
    /// below): square roots and products only. `inverse` takes the angles from it; the
    /// fixed-point iterations of the corrections take its sines and cosines (`trig`) and the
    /// angles only once, at the end.
    // always inlined: every correction's pass is mostly this, and LTO otherwise splits it
    #[inline(always)]
    pub(crate) fn solve_point(&self, leg: usize, p_L: &Vec3, s: f64) -> Result<LegSolution> {
        // coxa: theta1 = atan2(y, x)
        let rho = sqrt(p_L.x * p_L.x + p_L.y * p_L.y);
        // in the leg's vertical plane: r horizontal from the femur joint, z vertical
        let planar = self.solve_planar(leg, rho - self.coxa_length, p_L.z, s).map_err(|e| match e {
            // rho's squares overflow for a target beyond 1e154 m: measure the excess again
            // without squaring (cold path), so the message gives a finite distance
            Error::Unreachable { leg, excess_m } if !excess_m.is_finite() => {
                let dist = hypot(hypot(p_L.x, p_L.y) - self.coxa_length, p_L.z);
                Error::Unreachable { leg, excess_m: dist - (self.femur_length + s) }
            }
            e => e,
        })?;
        Ok(LegSolution { x1: p_L.x, y1: p_L.y, rho, planar })
    }

    /// The femur-tibia part of `solve_point`: the point at distance `s` along the tibia at
    /// (r, z) in the leg's vertical plane (r horizontal from the femur joint). `solve_paper`
    /// calls it directly, as its correction moves the foot within that plane only.
    #[inline(always)]
    pub(crate) fn solve_planar(&self, leg: usize, r: f64, z: f64, s: f64) -> Result<PlanarSolution> {
        let l2 = self.femur_length;
        let d2 = r * r + z * z;
        // the division by 2 L2 s waits only for the lengths, not for d2: taken as a product
        // with its reciprocal, it leaves the chain of dependent square roots and divisions
        let cos_knee = (d2 - l2 * l2 - s * s) * (0.5 / (l2 * s));
        if !(cos_knee.abs() <= 1.0 + 1e-12) {
            // hypot, not sqrt(d2): d2 overflows for targets beyond 1e154 m, and the message
            // would say "out of reach by inf mm" (cold path: the cost does not matter)
            let dist = hypot(r, z);
            let excess_m = if dist > l2 + s { dist - (l2 + s) } else { (l2 - s).abs() - dist };
            return Err(Error::Unreachable { leg, excess_m });
        }
        // knee: cos(theta3) = D, sin(theta3) = k sqrt(1 - D^2), k = -1 on the knee-up branch;
        // (1 - D)(1 + D) keeps 1 - D^2 accurate near full extension
        let k = match self.knee {
            KneeBranch::Up => -1.0,
            KneeBranch::Down => 1.0,
        };
        let c3 = cos_knee.clamp(-1.0, 1.0);
        let s3 = k * sqrt(((1.0 - c3) * (1.0 + c3)).max(0.0));
        // femur: theta2 = atan2(z, r) - atan2(b, a) with a = L2 + s cos(theta3), b = s sin(theta3);
        // by the angle-difference identity that is the angle of (r a + z b, z a - r b)
        let (a, b) = (l2 + s * c3, s * s3);
        Ok(PlanarSolution { x2: r * a + z * b, y2: z * a - r * b, c3, s3, d2 })
    }

    /// Ok when every angle is within its limits, else the first joint that is not.
    pub fn check_limits(&self, leg: usize, q: &JointAngles) -> Result<()> {
        for joint in Joint::ALL {
            let [min_rad, max_rad] = self.limits[joint as usize];
            let angle_rad = q[joint as usize];
            if !(angle_rad >= min_rad && angle_rad <= max_rad) {
                return Err(Error::JointLimit { leg, joint, angle_rad, min_rad, max_rad });
            }
        }
        Ok(())
    }
}

/// One inverse-kinematics solution before any angle is taken: theta1 is the angle of
/// (x1, y1), whose length is rho; theta2 and theta3 are in `planar`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct LegSolution {
    x1: f64,
    y1: f64,
    rho: f64,
    planar: PlanarSolution,
}

/// The femur and knee of an inverse-kinematics solution: theta2 is the angle of (x2, y2)
/// (not normalised), theta3 has cosine c3 and sine s3.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct PlanarSolution {
    x2: f64,
    y2: f64,
    c3: f64,
    s3: f64,
    /// r^2 + z^2, the squared distance of the target from the femur joint, m^2; also the
    /// length of (x2, y2): |(x2, y2)|^2 = (r^2 + z^2)(a^2 + b^2), and a^2 + b^2 =
    /// L2^2 + 2 L2 s cos(theta3) + s^2 is r^2 + z^2 again (the law of cosines that gave
    /// cos(theta3))
    d2: f64,
}

impl PlanarSolution {
    /// theta2, theta3, rad: as in `LegSolution::angles`
    #[inline]
    pub(crate) fn angles(&self) -> [f64; 2] {
        [atan2_fast(self.y2, self.x2), acos(self.c3).copysign(self.s3)]
    }

    /// The tibia's direction in the vertical plane, (cos, sin) of theta23 = theta2 + theta3
    /// times |(x2, y2)| > 0: the angle-sum identities on (x2, y2) unnormalised. Enough for
    /// anything that needs only the direction (`solve_paper`), without a square root.
    #[inline]
    pub(crate) fn tibia_in_plane(&self) -> (f64, f64) {
        (self.x2 * self.c3 - self.y2 * self.s3, self.y2 * self.c3 + self.x2 * self.s3)
    }
}

impl LegSolution {
    /// The joint angles, rad: theta1, theta2 in (-pi, pi] (atan2(0, 0) = 0 on the coxa axis),
    /// theta3 = k acos(cos(theta3)) with the sign k of its branch (the sign of sin(theta3),
    /// kept even when that is 0).
    #[inline]
    pub(crate) fn angles(&self) -> JointAngles {
        let [theta2, theta3] = self.planar.angles();
        [atan2_fast(self.y1, self.x1), theta2, theta3]
    }

    /// The sines and cosines of the angles: (x1, y1) and (x2, y2) normalised. On the coxa axis
    /// (rho = 0) theta1 = 0, as atan2(0, 0).
    #[inline]
    pub(crate) fn trig(&self) -> JointTrig {
        // one division per pair, then products
        let (c1, s1) = if self.rho > 0.0 {
            let inv = 1.0 / self.rho;
            (self.x1 * inv, self.y1 * inv)
        } else {
            (1.0, 0.0)
        };
        // (x2, y2) has length d2 (`PlanarSolution`), known before (x2, y2) itself: no square
        // root, and the division runs beside the knee's
        let PlanarSolution { x2, y2, c3, s3, d2 } = self.planar;
        let (c2, s2) = if d2 > 0.0 {
            let inv = 1.0 / d2;
            (x2 * inv, y2 * inv)
        } else {
            (1.0, 0.0)
        };
        JointTrig::new([(s1, c1), (s2, c2), (s3, c3)])
    }
}

/// The sines and cosines of a leg's joint angles, and of the tibia's elevation
/// theta23 = theta2 + theta3: the form in which forward kinematics uses the angles. Built once
/// per configuration, so that the tibia's point, direction and rotation share one set of
/// sin/cos calls, or from an inverse-kinematics solution without any (`LegSolution::trig`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct JointTrig {
    /// (sin, cos) of theta1, theta2, theta3, theta23
    s1: f64,
    c1: f64,
    s2: f64,
    c2: f64,
    s3: f64,
    c3: f64,
    s23: f64,
    c23: f64,
}

impl JointTrig {
    /// From (sin, cos) of theta1, theta2, theta3; theta23's by the angle-sum identities.
    #[inline]
    fn new(sc: [(f64, f64); 3]) -> JointTrig {
        let [(s1, c1), (s2, c2), (s3, c3)] = sc;
        JointTrig { s1, c1, s2, c2, s3, c3, s23: s2 * c3 + c2 * s3, c23: c2 * c3 - s2 * s3 }
    }

    #[inline]
    pub(crate) fn from_angles(q: &JointAngles) -> JointTrig {
        let (s1, c1) = sin_cos(q[0]);
        let (s2, c2) = sin_cos(q[1]);
        let (s3, c3) = sin_cos(q[2]);
        let (s23, c23) = sin_cos(q[1] + q[2]);
        JointTrig { s1, c1, s2, c2, s3, c3, s23, c23 }
    }

    /// The joint angles, rad, in (-pi, pi] (the iterations report their last update with it)
    pub(crate) fn angles(&self) -> JointAngles {
        [atan2(self.s1, self.c1), atan2(self.s2, self.c2), atan2(self.s3, self.c3)]
    }

    /// The largest change of a joint angle from `other` to `self`, rad, from the sines and
    /// cosines: |sin(a - b)| = |sin a cos b - cos a sin b| equals |a - b| to round-off for the
    /// small updates near convergence. Past 90 deg it is 2 - |sin(a - b)|, so that a large
    /// update can never look like a small one.
    #[inline]
    pub(crate) fn max_change(&self, other: &JointTrig) -> f64 {
        let change = |sa: f64, ca: f64, sb: f64, cb: f64| {
            let sin_d = (sa * cb - ca * sb).abs();
            if ca * cb + sa * sb >= 0.0 {
                sin_d
            } else {
                2.0 - sin_d
            }
        };
        change(self.s1, self.c1, other.s1, other.c1)
            .max(change(self.s2, self.c2, other.s2, other.c2))
            .max(change(self.s3, self.c3, other.s3, other.c3))
    }

    /// paper eq. 1 with a coxa link: the point at distance `s` along the tibia, in L, m
    #[inline]
    pub(crate) fn point_on_tibia(&self, leg: &Leg, s: f64) -> Vec3 {
        let rho = leg.coxa_length + leg.femur_length * self.c2 + s * self.c23;
        Vec3::new(rho * self.c1, rho * self.s1, leg.femur_length * self.s2 + s * self.s23)
    }

    /// The gradients, in L (1/m), of theta1 and of the tibia's elevation theta23 with respect
    /// to the point at distance `s` along the tibia, through the inverse kinematics: for a
    /// small move dp of that point, d theta1 = g1 . dp and d theta23 = g23 . dp. From the
    /// forward kinematics p = rho e_r + z e_z: theta1 turns p about the coxa axis at radius
    /// rho, and crossing dp = L2 a dtheta2 + s b dtheta23 (a, b the derivatives of the femur
    /// and tibia directions) with a gives s sin(theta3) dtheta23 = -(c2 dr + s2 dz).
    /// The Newton steps of the corrections use them; None where they do not exist (the
    /// point on the coxa axis, or the knee straight).
    #[inline]
    pub(crate) fn point_gradients(&self, leg: &Leg, s: f64) -> Option<(Vec3, Vec3)> {
        let rho = leg.coxa_length + leg.femur_length * self.c2 + s * self.c23;
        let knee = s * self.s3;
        if !(rho.abs() > 1e-9 && knee.abs() > 1e-9) {
            return None;
        }
        let g1 = Vec3::new(-self.s1, self.c1, 0.0) / rho;
        let k = -1.0 / knee;
        let g23 = Vec3::new(k * self.c2 * self.c1, k * self.c2 * self.s1, k * self.s2);
        Some((g1, g23))
    }

    /// cos(theta23)
    #[inline]
    pub(crate) fn c23(&self) -> f64 {
        self.c23
    }

    /// The knee axis e_phi = (-s1, c1, 0) and w = du/dtheta23, the tibia rotation's second and
    /// third columns, in L
    #[inline]
    pub(crate) fn tibia_axes(&self) -> (Vec3, Vec3) {
        (Vec3::new(-self.s1, self.c1, 0.0), Vec3::new(-self.c1 * self.s23, -self.s1 * self.s23, self.c23))
    }

    /// unit tibia direction, knee towards foot, in L
    #[inline]
    pub(crate) fn tibia_direction(&self) -> Vec3 {
        Vec3::new(self.c1 * self.c23, self.s1 * self.c23, self.s23)
    }

    /// Rz(theta1) Ry(-theta23), written out: columns tibia direction, knee axis, their cross
    #[inline]
    pub(crate) fn tibia_rotation(&self) -> Mat3 {
        let (s1, c1, s23, c23) = (self.s1, self.c1, self.s23, self.c23);
        Mat3::new(c1 * c23, -s1, -c1 * s23, s1 * c23, c1, -s1 * s23, s23, 0.0, c23)
    }
}
