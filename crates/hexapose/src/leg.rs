//! One 3-joint leg: geometry, forward and inverse kinematics, joint limits
//! (docs/math.md section 2; paper eq. 1 with a coxa link added).
//!
//! Leg root frame L: origin at the coxa joint, z along the coxa axis (parallel to body z),
//! x along the leg's zero direction (mount yaw psi about body z). Joints q = (theta1, theta2,
//! theta3): coxa yaw, femur pitch (0 horizontal, + knee up), tibia pitch relative to the femur.

use crate::error::{Error, Joint, Result};
use crate::math::{acos, atan2, cos, hypot, sin, wrap_angle};
use crate::rotation::{rot_y, rot_z, Mat3, Vec3};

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
        let (s1, c1) = (sin(q[0]), cos(q[0]));
        let (s2, c2) = (sin(q[1]), cos(q[1]));
        let t23 = q[1] + q[2];
        let (s23, c23) = (sin(t23), cos(t23));
        let rho = self.coxa_length + self.femur_length * c2 + s * c23;
        Vec3::new(rho * c1, rho * s1, self.femur_length * s2 + s * s23)
    }

    /// Unit direction of the tibia, knee towards foot, in L.
    #[inline]
    pub fn tibia_direction(&self, q: &JointAngles) -> Vec3 {
        let (s1, c1) = (sin(q[0]), cos(q[0]));
        let t23 = q[1] + q[2];
        let (s23, c23) = (sin(t23), cos(t23));
        Vec3::new(c1 * c23, s1 * c23, s23)
    }

    /// Rotation of the tibia frame in L: Rz(theta1) Ry(-(theta2 + theta3)). Its x axis is the
    /// tibia direction, its y axis the knee (pitch) axis; pitch joints turn about -y so that
    /// positive angles raise the knee.
    #[inline]
    pub fn tibia_rotation(&self, q: &JointAngles) -> Mat3 {
        rot_z(q[0]) * rot_y(-(q[1] + q[2]))
    }

    /// Inverse kinematics: the joint angles that put the point at distance `s` along the tibia
    /// on `p_L` (leg root frame, m), on this leg's knee branch. `leg` only labels errors.
    /// Limits are not checked here (see `check_limits`).
    pub fn inverse(&self, leg: usize, p_L: &Vec3, s: f64) -> Result<JointAngles> {
        let l2 = self.femur_length;
        let theta1 = atan2(p_L.y, p_L.x);
        // in the leg's vertical plane: r horizontal from the femur joint, z vertical
        let r = hypot(p_L.x, p_L.y) - self.coxa_length;
        let z = p_L.z;
        let d2 = r * r + z * z;
        let cos_knee = (d2 - l2 * l2 - s * s) / (2.0 * l2 * s);
        if !(cos_knee.abs() <= 1.0 + 1e-12) {
            let dist = hypot(r, z);
            let excess_m = if dist > l2 + s { dist - (l2 + s) } else { (l2 - s).abs() - dist };
            return Err(Error::Unreachable { leg, excess_m });
        }
        let k = match self.knee {
            KneeBranch::Up => -1.0,
            KneeBranch::Down => 1.0,
        };
        let theta3 = k * acos(cos_knee.clamp(-1.0, 1.0));
        let theta2 = wrap_angle(atan2(z, r) - atan2(s * sin(theta3), l2 + s * cos(theta3)));
        Ok([theta1, theta2, theta3])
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
