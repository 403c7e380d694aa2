//! The servos' sag and its feed-forward (docs/controller.md, "Sag compensation").
//!
//! A position servo holds its joint with the torque tau = kp (q_ref - q): under a static load
//! it settles where that torque balances the load, q = q_ref - tau_load / kp, short of the
//! reference by the deflection tau_load / kp. Knowing the load (the robot's weight shared by
//! the stance feet, and each leg's own links), the joint's stiffness kp and the joint angles
//! the kinematics want (q_ik), the command q_ref = q_ik + tau_load / kp makes the joint settle
//! at q_ik.
//!
//! The model, per step:
//! 1. the COG of the whole robot in W: the body's mass at B's origin (the body's COG, as the
//!    robot file says) and each leg's four masses where the simulator puts them (coxa, femur
//!    and tibia at the middle of their rods, the foot at the foot's centre);
//! 2. the ground reaction at each stance foot: vertical (along the estimated up), the
//!    minimum-norm solution of the force balance (sum = M g) and of the two moment balances
//!    about the COG (`stance_forces`);
//! 3. each leg's servo torques holding it: the ground force at its contact point and the
//!    weight of its own links, through the leg's kinematics (`leg_torques`);
//! 4. the deflection tau / kp per joint (`SagModel::deflections`).
//!
//! No allocation: every output goes into the caller's slices.

use crate::body::{Robot, MAX_LEGS};
use crate::error::{Error, Result};
use crate::leg::{JointAngles, Leg};
use crate::math::{cos, sin};
use crate::pose::Pose;
use crate::rotation::{Mat3, Vec3};
// the ground reactions the deflections come from (the module's step 2), where they always were
pub use crate::load_share::{stance_forces, stance_forces_shared};

/// m/s^2, the gravity the simulator (MuJoCo's default) and most robots live in.
pub const STANDARD_GRAVITY: f64 = 9.81;

/// rad (about 5.7 deg), the largest deflection the feed-forward adds to one joint. The
/// paper's hexapod sags by a few milliradians under its weight (XL430-like stiffness); a
/// servo that would sag by more than this is not holding its load statically, and a robot
/// file whose stiffness or masses are wrong must not turn the feed-forward into a large move.
pub const MAX_DEFLECTION: f64 = 0.1;

/// The robot's masses and its servos' stiffness: everything the sag depends on, fixed for a
/// run (from the robot file's `[masses]` and `[servo]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SagModel {
    /// kg, the body without its legs, at B's origin (the body's COG)
    pub body_mass: f64,
    /// kg, each leg's coxa, femur, tibia and foot (every leg the same)
    pub link_masses: [f64; 4],
    /// N m/rad, each joint's stiffness (coxa, femur, tibia): the servo's kp
    pub stiffness: [f64; 3],
    /// m/s^2, > 0
    pub gravity: f64,
}

impl SagModel {
    /// A sag model; refuses a stiffness that is not finite and > 0 (a joint without
    /// stiffness would sag without bound: no feed-forward exists), negative or non-finite
    /// masses, a body without mass, and gravity that is not finite and > 0.
    pub fn new(body_mass: f64, link_masses: [f64; 4], stiffness: [f64; 3], gravity: f64) -> Result<SagModel> {
        let finite = body_mass.is_finite()
            && gravity.is_finite()
            && link_masses.iter().chain(stiffness.iter()).all(|x| x.is_finite());
        if !finite {
            return Err(Error::NonFinite { what: "sag model (masses, stiffness, gravity)" });
        }
        if stiffness.iter().any(|&k| k <= 0.0) {
            return Err(Error::InvalidArgument { what: "sag model: every joint stiffness (servo kp) must be > 0 N m/rad" });
        }
        if body_mass <= 0.0 || link_masses.iter().any(|&m| m < 0.0) {
            return Err(Error::InvalidArgument { what: "sag model: the body mass must be > 0 kg and each link mass >= 0 kg" });
        }
        if gravity <= 0.0 {
            return Err(Error::InvalidArgument { what: "sag model: gravity must be > 0 m/s^2" });
        }
        Ok(SagModel { body_mass, link_masses, stiffness, gravity })
    }

    /// kg, the whole robot of `n_legs` legs
    pub fn total_mass(&self, n_legs: usize) -> f64 {
        self.body_mass + n_legs as f64 * self.link_masses.iter().sum::<f64>()
    }

    /// The whole robot's COG in W, m, at body pose `X_WB` and joints `q` (n_legs).
    pub fn cog(&self, robot: &Robot, X_WB: &Pose, q: &[JointAngles]) -> Vec3 {
        let mut moment = X_WB.position * self.body_mass;
        for (i, leg) in robot.legs().iter().enumerate() {
            let points = LegPoints::new(leg, &q[i], robot.foot().radius());
            let R_WL = X_WB.rotation * leg.R_BL;
            let p_WO = X_WB.transform_point(&leg.p_BO);
            for (k, c) in points.coms.iter().enumerate() {
                moment += (R_WL * c + p_WO) * self.link_masses[k];
            }
        }
        moment / self.total_mass(robot.n_legs())
    }

    /// The joint deflections (n_legs, rad) the servos will sag by, `tau / kp`, with `tau` the
    /// torques holding each leg (`leg_torques`): the command `q + dq` settles at `q`.
    /// `p_WA`: each foot's contact point (W, m; a swinging foot's is not used), `stance`:
    /// which feet carry the body, `up_W`: unit vector against gravity in W. `f_W_out`
    /// (n_legs): the ground reactions found (zero for a swinging foot).
    #[allow(clippy::too_many_arguments)]
    pub fn deflections(
        &self,
        robot: &Robot,
        X_WB: &Pose,
        q: &[JointAngles],
        p_WA: &[Vec3],
        stance: &[bool],
        up_W: &Vec3,
        f_W_out: &mut [Vec3],
        dq_out: &mut [JointAngles],
    ) {
        let n = robot.n_legs();
        let mut share = [0.0; MAX_LEGS];
        for (s, &down) in share.iter_mut().zip(&stance[..n]) {
            *s = if down { 1.0 } else { 0.0 };
        }
        self.deflections_shared(robot, X_WB, q, p_WA, &share[..n], up_W, f_W_out, dq_out);
    }

    /// `deflections` with each foot's share of the load in [0, 1] (`stance_forces_shared`: 1 a
    /// stance foot, 0 a swinging one, between a foot taking or giving up its load over a
    /// hand-over, `handover_share`); with shares of 0 and 1 it is `deflections`, to the bit.
    #[allow(clippy::too_many_arguments)]
    pub fn deflections_shared(
        &self,
        robot: &Robot,
        X_WB: &Pose,
        q: &[JointAngles],
        p_WA: &[Vec3],
        share: &[f64],
        up_W: &Vec3,
        f_W_out: &mut [Vec3],
        dq_out: &mut [JointAngles],
    ) {
        let n = robot.n_legs();
        let c_W = self.cog(robot, X_WB, q);
        let weight = self.total_mass(n) * self.gravity;
        stance_forces_shared(&p_WA[..n], &share[..n], &c_W, up_W, weight, &mut f_W_out[..n]);
        for (i, leg) in robot.legs().iter().enumerate() {
            let tau = self.leg_torques(leg, X_WB, &q[i], &p_WA[i], &f_W_out[i], up_W, robot.foot().radius());
            for j in 0..3 {
                dq_out[i][j] = tau[j] / self.stiffness[j];
            }
        }
    }

    /// The feed-forward: adds to `command` (n_legs, rad; the joints the kinematics want,
    /// `q`) the deflection each joint will sag by (`deflections`), so that the servos settle
    /// at `q`. The arguments as `deflections`'.
    #[allow(clippy::too_many_arguments)]
    pub fn add_deflections(
        &self,
        robot: &Robot,
        X_WB: &Pose,
        q: &[JointAngles],
        p_WA: &[Vec3],
        stance: &[bool],
        up_W: &Vec3,
        command: &mut [JointAngles],
    ) {
        let mut f = [Vec3::zeros(); MAX_LEGS];
        let mut dq = [[0.0; 3]; MAX_LEGS];
        self.deflections(robot, X_WB, q, p_WA, stance, up_W, &mut f, &mut dq);
        for ((c, d), leg) in command.iter_mut().zip(dq.iter()).zip(robot.legs()).take(robot.n_legs()) {
            for j in 0..3 {
                // bounded, and never past the joint's limits: a wrong stiffness or mass in a
                // robot file must not turn a feed-forward of milliradians into a large move
                let d = d[j].clamp(-MAX_DEFLECTION, MAX_DEFLECTION);
                let [lo, hi] = leg.limits[j];
                c[j] = (c[j] + d).clamp(lo.min(c[j]), hi.max(c[j]));
            }
        }
    }

    /// The torques (N m, joint order) the servos of `leg` exert to hold it still at `q` under
    /// the ground force `f_W` (N, W) at its contact point `p_WA` and the weight of its own
    /// links: tau = -sum_k a_k . ((p - o_k) x F) over every force F at p distal to joint k
    /// (a_k its axis, o_k a point on it), the static balance of the chain beyond joint k,
    /// i.e. tau = -J^T f for the foot's force.
    #[allow(clippy::too_many_arguments)]
    pub fn leg_torques(&self, leg: &Leg, X_WB: &Pose, q: &JointAngles, p_WA: &Vec3, f_W: &Vec3, up_W: &Vec3, foot_radius: f64) -> [f64; 3] {
        let R_WL = X_WB.rotation * leg.R_BL;
        let p_WO = X_WB.transform_point(&leg.p_BO);
        let to_L = |p_W: &Vec3| R_WL.tr_mul(&(p_W - p_WO));
        let points = LegPoints::new(leg, q, foot_radius);
        let down_L = R_WL.tr_mul(up_W) * -self.gravity;
        let mut load = [0.0; 3];
        // the ground's force at the contact: beyond every joint
        points.add_load(&mut load, &to_L(p_WA), &R_WL.tr_mul(f_W), 3);
        self.add_link_weights(&points, &down_L, &mut load);
        [-load[0], -load[1], -load[2]]
    }

    /// adds each link's weight (`down_L`: gravity in L) to `load`, beyond the joints before it
    /// (coxa link: the coxa joint only)
    fn add_link_weights(&self, points: &LegPoints, down_L: &Vec3, load: &mut [f64; 3]) {
        for k in 0..4 {
            let first_not_moving = match k {
                0 => 1,
                1 => 2,
                _ => 3,
            };
            points.add_load(load, &points.coms[k], &(down_L * self.link_masses[k]), first_not_moving);
        }
    }
}

impl SagModel {
    /// The ground's force on a foot (N, W), read back from the torques its servos exert
    /// (`tau`, N m, coxa, femur, tibia: a servo's measured load, or kp times its position
    /// error) at joints `q`, the body's attitude `R_WB` (a measured one on a robot) and the up
    /// `up_W` (unit, against gravity): the inverse of `leg_torques`. The contact is the foot's
    /// lowest point along -up (its centre less the radius); the links' own weight is taken out
    /// first, then the 3x3 system
    ///     J^T f = -(tau + w),   row k of J^T: (a_k x (p - o_k))^T   (L frame)
    /// is solved for f, turned into W. None when the leg is at a singularity (the three rows
    /// nearly dependent, |det| below 1e-6 of the leg's reach cubed: a leg stretched straight,
    /// or the contact on the coxa axis), where a torque says nothing of some force. A foot's
    /// load is `up_W . f` (issue 17's "loaded" is above 1 N).
    ///
    /// A servo that measures its torque by its motor's current (a DYNAMIXEL's Present Load) also
    /// measures what accelerates its own rotor: give this `rotor_torques_removed` of it.
    #[allow(clippy::too_many_arguments)]
    pub fn contact_force(&self, leg: &Leg, R_WB: &Mat3, q: &JointAngles, tau: &[f64; 3], up_W: &Vec3, foot_radius: f64) -> Option<Vec3> {
        let R_WL = R_WB * leg.R_BL;
        let up_L = R_WL.tr_mul(up_W);
        let points = LegPoints::new(leg, q, foot_radius);
        let p_L = points.coms[3] - up_L * foot_radius;
        // the links' weight, as `leg_torques` adds it: the generalised force with no ground force
        let down_L = up_L * -self.gravity;
        let mut weight = [0.0; 3];
        self.add_link_weights(&points, &down_L, &mut weight);
        let mut jt = Mat3::zeros();
        for k in 0..3 {
            let row = points.axes[k].cross(&(p_L - points.origins[k]));
            for c in 0..3 {
                jt[(k, c)] = row[c];
            }
        }
        let reach = leg.coxa_length + leg.femur_length + leg.tibia_length;
        if !(jt.determinant().abs() > 1e-6 * reach * reach * reach) {
            return None;
        }
        let b = Vec3::new(-tau[0] - weight[0], -tau[1] - weight[1], -tau[2] - weight[2]);
        let f_L = jt.try_inverse()? * b;
        Some(R_WL * f_L)
    }
}

/// A leg's joint axes, their points and its links' centres of mass, in L.
struct LegPoints {
    axes: [Vec3; 3],
    origins: [Vec3; 3],
    /// coxa, femur and tibia rods' middles, the foot's centre
    coms: [Vec3; 4],
}

impl LegPoints {
    fn new(leg: &Leg, q: &JointAngles, foot_radius: f64) -> LegPoints {
        let (s1, c1) = (sin(q[0]), cos(q[0]));
        let (s2, c2) = (sin(q[1]), cos(q[1]));
        let (s23, c23) = (sin(q[1] + q[2]), cos(q[1] + q[2]));
        let radial = Vec3::new(c1, s1, 0.0);
        let femur = Vec3::new(c2 * c1, c2 * s1, s2);
        let tibia = Vec3::new(c23 * c1, c23 * s1, s23);
        // pitch joints turn about -e_phi = (s1, -c1, 0): positive angles raise the knee
        let pitch = Vec3::new(s1, -c1, 0.0);
        let o1 = radial * leg.coxa_length;
        let o2 = o1 + femur * leg.femur_length;
        let centre = leg.tibia_length - foot_radius;
        LegPoints {
            axes: [Vec3::z(), pitch, pitch],
            origins: [Vec3::zeros(), o1, o2],
            coms: [o1 * 0.5, o1 + femur * (0.5 * leg.femur_length), o2 + tibia * (0.5 * centre), o2 + tibia * centre],
        }
    }

    /// adds the generalised force of `f` at `p` (L) to the joints before `upto`: a_j . ((p - o_j) x f)
    fn add_load(&self, load: &mut [f64; 3], p: &Vec3, f: &Vec3, upto: usize) {
        for ((l, a), o) in load.iter_mut().zip(&self.axes).zip(&self.origins).take(upto) {
            *l += a.dot(&(p - o).cross(f));
        }
    }
}

/// N m: the torques `tau` a leg's servos measured less what accelerated their rotors,
///     tau_leg = tau - I_a qdd,
/// `armature` I_a the rotor's inertia reflected to the joint (kg m^2, the robot file's `[servo]
/// armature`) and `qdd` the joints' accelerations (rad/s^2). A servo that measures its torque by
/// its motor's current holds both: swinging a leg, the rotor's share is the whole reading (5 to
/// 10 N at the foot on the paper's hexapod, docs/hardware.md "The estimate in simulated time").
pub fn rotor_torques_removed(tau: &[f64; 3], qdd: &[f64; 3], armature: f64) -> [f64; 3] {
    [tau[0] - armature * qdd[0], tau[1] - armature * qdd[1], tau[2] - armature * qdd[2]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::foot::FootShape;
    use crate::leg::KneeBranch;
    use crate::rotation::rot_z;

    const LIMITS: [[f64; 2]; 3] = [[-3.0, 3.0], [-3.0, 3.0], [-3.0, 3.0]];

    fn hexapod(radius: f64) -> Robot {
        let mut legs = [Leg::new(Vec3::zeros(), 0.0, [0.05, 0.1, 0.2], KneeBranch::Up, LIMITS).unwrap(); 6];
        let roots = [(-0.15, -0.08), (0.0, -0.1), (0.15, -0.08), (-0.15, 0.08), (0.0, 0.1), (0.15, 0.08)];
        for (i, (x, y)) in roots.iter().enumerate() {
            let yaw = libm::atan2(*y, *x);
            legs[i] = Leg::new(Vec3::new(*x, *y, 0.0), yaw, [0.05, 0.1, 0.2], KneeBranch::Up, LIMITS).unwrap();
        }
        let foot = if radius > 0.0 { FootShape::Sphere { radius } } else { FootShape::Point };
        Robot::new(&legs, foot).unwrap()
    }

    fn model() -> SagModel {
        SagModel::new(2.0, [0.03, 0.05, 0.05, 0.01], [200.0, 150.0, 100.0], STANDARD_GRAVITY).unwrap()
    }

    /// a standing hexapod: body 0.15 m up, feet below their roots, out by 0.2 m
    fn standing(robot: &Robot) -> (Pose, [JointAngles; 6], [Vec3; 6]) {
        let X_WB = Pose::new(rot_z(0.1), Vec3::new(0.02, -0.01, 0.15));
        let mut q = [[0.0; 3]; 6];
        let mut p = [Vec3::zeros(); 6];
        for (i, leg) in robot.legs().iter().enumerate() {
            let p_WO = X_WB.transform_point(&leg.p_BO);
            let out = X_WB.rotation * leg.R_BL * Vec3::new(0.2, 0.0, 0.0);
            let p_WF = Vec3::new(p_WO.x + out.x, p_WO.y + out.y, 0.0);
            q[i] = robot.solve_leg(i, &X_WB, &p_WF, &crate::foot::GroundPlane::FLAT, crate::foot::Correction::None).unwrap();
            p[i] = p_WF;
        }
        (X_WB, q, p)
    }

    #[test]
    fn two_link_planar_leg_by_hand() {
        // coxa 0, femur 0.1 horizontal, tibia 0.2 straight down: a 10 N upward force at the
        // tip loads the femur joint by 10 N x 0.1 m = 1 N m (lifting the knee) and the knee by
        // nothing (the force is along the tibia); the servos hold -1 N m and 0
        let leg = Leg::new(Vec3::zeros(), 0.0, [0.0, 0.1, 0.2], KneeBranch::Up, LIMITS).unwrap();
        let q = [0.0, 0.0, -core::f64::consts::FRAC_PI_2];
        let massless = SagModel::new(1.0, [0.0; 4], [100.0; 3], 9.81).unwrap();
        let tip = leg.point_on_tibia(&q, 0.2);
        assert!((tip - Vec3::new(0.1, 0.0, -0.2)).norm() < 1e-12);
        let tau = massless.leg_torques(&leg, &Pose::identity(), &q, &tip, &Vec3::new(0.0, 0.0, 10.0), &Vec3::z(), 0.0);
        assert!(tau[0].abs() < 1e-12 && (tau[1] + 1.0).abs() < 1e-12 && tau[2].abs() < 1e-12, "{tau:?}");
        // an outward force along x at the tip, 0.2 m below both pitch joints: it swings the
        // foot outwards and up by 10 N x 0.2 m at each, which the servos hold with -2 N m
        let tau = massless.leg_torques(&leg, &Pose::identity(), &q, &tip, &Vec3::new(10.0, 0.0, 0.0), &Vec3::z(), 0.0);
        assert!((tau[1] + 2.0).abs() < 1e-12 && (tau[2] + 2.0).abs() < 1e-12, "{tau:?}");
        // the femur's own weight, 0.1 kg at 0.05 m: 0.1 x 9.81 x 0.05 N m held up by the servo
        let heavy = SagModel::new(1.0, [0.0, 0.1, 0.0, 0.0], [100.0; 3], 9.81).unwrap();
        let tau = heavy.leg_torques(&leg, &Pose::identity(), &q, &tip, &Vec3::zeros(), &Vec3::z(), 0.0);
        assert!((tau[1] - 0.1 * 9.81 * 0.05).abs() < 1e-12 && tau[2] == 0.0, "{tau:?}");
    }

    #[test]
    fn torques_are_minus_the_jacobian_transpose_of_the_foot_force() {
        // tau = -J^T f with J the foot's Jacobian by central differences of the forward
        // kinematics: the sign of the direct torque calculation
        let robot = hexapod(0.01);
        let massless = SagModel::new(1.0, [0.0; 4], [100.0; 3], 9.81).unwrap();
        let X_WB = Pose::new(rot_z(0.3) * crate::rotation::rot_x(0.1), Vec3::new(0.0, 0.0, 0.15));
        let leg = &robot.legs()[2];
        let q = [0.2, 0.4, -1.3];
        let s = leg.tibia_length;
        let p_W = |q: &JointAngles| X_WB.transform_point(&(leg.R_BL * leg.point_on_tibia(q, s) + leg.p_BO));
        let f = Vec3::new(1.0, -2.0, 7.0);
        let tau = massless.leg_torques(leg, &X_WB, &q, &p_W(&q), &f, &Vec3::z(), 0.01);
        for j in 0..3 {
            let h = 1e-6;
            let (mut qp, mut qm) = (q, q);
            qp[j] += h;
            qm[j] -= h;
            let column = (p_W(&qp) - p_W(&qm)) / (2.0 * h);
            assert!((tau[j] + column.dot(&f)).abs() < 1e-7, "joint {j}: {} vs {}", tau[j], -column.dot(&f));
        }
    }

    #[test]
    fn the_contact_force_read_back_from_the_torques_is_the_force_that_made_them() {
        // leg_torques of a force at the foot's lowest point, with the links' weight, then
        // contact_force of those torques: the same force, on a tilted body and a tilted up
        let robot = hexapod(0.01);
        let m = model();
        let R_WB = rot_z(0.3) * crate::rotation::rot_x(0.1);
        let X_WB = Pose::new(R_WB, Vec3::new(0.0, 0.0, 0.15));
        for (i, q) in [(2usize, [0.2, 0.4, -1.3]), (4, [-0.3, -0.2, -1.6]), (0, [0.0, 0.1, -1.9])] {
            let leg = &robot.legs()[i];
            for up in [Vec3::z(), Vec3::new(0.1, -0.2, 1.0).normalize()] {
                let centre = X_WB.transform_point(&(leg.R_BL * leg.point_on_tibia(&q, leg.tibia_length - 0.01) + leg.p_BO));
                let contact = centre - up * 0.01;
                for f in [Vec3::new(1.0, -2.0, 7.0), up * 9.5, Vec3::zeros()] {
                    let tau = m.leg_torques(leg, &X_WB, &q, &contact, &f, &up, 0.01);
                    let back = m.contact_force(leg, &R_WB, &q, &tau, &up, 0.01).unwrap();
                    assert!((back - f).norm() < 1e-9, "leg {i}: {back:?} against {f:?}");
                }
            }
        }
        // a swinging servo's reading is its load and its rotor's acceleration: taken off, the
        // same force again
        let (leg, q) = (&robot.legs()[2], [0.2, 0.4, -1.3]);
        let f = Vec3::new(0.5, 1.0, 6.0);
        let centre = X_WB.transform_point(&(leg.R_BL * leg.point_on_tibia(&q, leg.tibia_length - 0.01) + leg.p_BO));
        let tau = m.leg_torques(leg, &X_WB, &q, &(centre - Vec3::z() * 0.01), &f, &Vec3::z(), 0.01);
        let (qdd, armature) = ([120.0, -80.0, 300.0], 0.005);
        let measured = [tau[0] + armature * qdd[0], tau[1] + armature * qdd[1], tau[2] + armature * qdd[2]];
        let back = m.contact_force(leg, &R_WB, &q, &rotor_torques_removed(&measured, &qdd, armature), &Vec3::z(), 0.01).unwrap();
        assert!((back - f).norm() < 1e-9, "{back:?} against {f:?}");
        let raw = m.contact_force(leg, &R_WB, &q, &measured, &Vec3::z(), 0.01).unwrap();
        assert!((raw - f).norm() > 1.0, "the rotors' torques read as a force: {raw:?}");
        // a leg stretched straight out (femur and tibia in line, the foot on the pitch axes'
        // plane): the pitch rows are dependent, no force is read
        let leg = &robot.legs()[1];
        assert!(m.contact_force(leg, &R_WB, &[0.0, 0.0, 0.0], &[0.0; 3], &Vec3::z(), 0.0).is_none());
    }

    #[test]
    fn a_standing_robot_sags_its_knees_down_and_the_command_lowers_the_feet() {
        // the ground pushes the feet up: femur torque negative (the servo holds the knee down),
        // so the deflection is negative, the femur command below q_ik
        let robot = hexapod(0.01);
        let (X_WB, q, p) = standing(&robot);
        let (mut f, mut dq) = ([Vec3::zeros(); 6], [[0.0; 3]; 6]);
        let m = model();
        m.deflections(&robot, &X_WB, &q, &p, &[true; 6], &Vec3::z(), &mut f, &mut dq);
        let total: f64 = f.iter().map(|f| f.z).sum();
        assert!((total - m.total_mass(6) * 9.81).abs() < 1e-9);
        for i in 0..6 {
            assert!(dq[i][1] < 0.0, "leg {i}: {:?}", dq[i]);
            // the femur's torque is the foot's load times its horizontal reach from the femur
            // joint (0.15 m), less the leg's own links' weight (about a tenth)
            let held = -dq[i][1] * m.stiffness[1];
            assert!(held < f[i].z * 0.15 && held > f[i].z * 0.15 * 0.8, "leg {i}: {held} N m, {} N", f[i].z);
        }
    }

    #[test]
    fn a_wrong_stiffness_cannot_make_the_feed_forward_a_large_move_nor_pass_a_joint_limit() {
        // a robot file with servos 10^4 times too soft: the unbounded deflections are radians
        let robot = hexapod(0.01);
        let (X_WB, q, p) = standing(&robot);
        let soft = SagModel::new(2.0, [0.03, 0.05, 0.05, 0.01], [0.02, 0.015, 0.01], STANDARD_GRAVITY).unwrap();
        let (mut f, mut dq) = ([Vec3::zeros(); 6], [[0.0; 3]; 6]);
        soft.deflections(&robot, &X_WB, &q, &p, &[true; 6], &Vec3::z(), &mut f, &mut dq);
        assert!(dq.iter().flatten().any(|d| d.abs() > 1.0), "the case must need the bound: {dq:?}");
        let mut command = q;
        soft.add_deflections(&robot, &X_WB, &q, &p, &[true; 6], &Vec3::z(), &mut command);
        for (i, leg) in robot.legs().iter().enumerate() {
            for j in 0..3 {
                let added = command[i][j] - q[i][j];
                assert!(added.abs() <= MAX_DEFLECTION + 1e-15, "leg {i} joint {j}: {added}");
                let [lo, hi] = leg.limits[j];
                assert!(command[i][j] >= lo.min(q[i][j]) && command[i][j] <= hi.max(q[i][j]));
            }
        }
    }

    #[test]
    fn shares_of_one_and_zero_give_the_flags_deflections_to_the_bit_and_a_half_share_lies_between() {
        let robot = hexapod(0.01);
        let (X_WB, q, p) = standing(&robot);
        let m = model();
        let stance = [true, false, true, false, true, true];
        let share = [1.0, 0.0, 1.0, 0.0, 1.0, 1.0];
        let (mut f, mut a, mut b) = ([Vec3::zeros(); 6], [[0.0; 3]; 6], [[0.0; 3]; 6]);
        m.deflections(&robot, &X_WB, &q, &p, &stance, &Vec3::z(), &mut f, &mut a);
        m.deflections_shared(&robot, &X_WB, &q, &p, &share, &Vec3::z(), &mut f, &mut b);
        assert_eq!(a, b);
        // leg 1 half way through its touchdown: its femur between its swing and stance values
        let mut down = [[0.0; 3]; 6];
        m.deflections(&robot, &X_WB, &q, &p, &[true, true, true, false, true, true], &Vec3::z(), &mut f, &mut down);
        let mut half = [[0.0; 3]; 6];
        m.deflections_shared(&robot, &X_WB, &q, &p, &[1.0, 0.5, 1.0, 0.0, 1.0, 1.0], &Vec3::z(), &mut f, &mut half);
        assert!(down[1][1] < half[1][1] && half[1][1] < a[1][1], "{} {} {}", down[1][1], half[1][1], a[1][1]);
    }

    #[test]
    fn the_cog_includes_the_legs() {
        let robot = hexapod(0.0);
        let (X_WB, q, _) = standing(&robot);
        let m = model();
        let c = m.cog(&robot, &X_WB, &q);
        // the legs hang below the body: the COG is below B's origin, and within a few cm
        assert!(c.z < X_WB.position.z && c.z > X_WB.position.z - 0.05, "{c:?}");
        let body_only = SagModel::new(2.0, [0.0; 4], [1.0; 3], 9.81).unwrap();
        assert_eq!(body_only.cog(&robot, &X_WB, &q), X_WB.position);
    }

    #[test]
    fn zero_negative_or_nan_stiffness_is_refused() {
        for k in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(SagModel::new(2.0, [0.0; 4], [100.0, k, 100.0], 9.81).is_err(), "{k}");
        }
        assert!(SagModel::new(0.0, [0.0; 4], [100.0; 3], 9.81).is_err());
        assert!(SagModel::new(1.0, [0.0; 4], [100.0; 3], 0.0).is_err());
        assert!(SagModel::new(1.0, [-0.1, 0.0, 0.0, 0.0], [100.0; 3], 9.81).is_err());
    }
}
