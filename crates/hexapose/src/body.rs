//! The robot: a body with legs and one foot shape. Body pose -> foothold targets in each leg
//! frame (paper eqs. 20-23) -> joint angles with a foot correction; forward kinematics back.
//!
//! `Robot` never changes during a run; the only mutable state, the rolling contacts, lives in
//! `RollingState` and is passed explicitly. All outputs are written into caller slices: the
//! per-step path does not allocate.

use crate::error::{Error, Result, StepError};
use crate::foot::{
    holonomic_solutions, rolling_start, rolling_step_into, solve_holonomic, solve_paper, solve_uncorrected,
    Convergence, Correction, FootContact, FootShape, GroundPlane, HolonomicTarget, LegPlacement,
};
use crate::leg::{JointAngles, JointTrig, Leg, LegSolution};
use crate::pose::Pose;
use crate::rotation::product::tr_mul;
use crate::rotation::{log_so3_small, Mat3, Vec3};

/// The most legs a robot may have (fixed-size storage, no allocation).
pub const MAX_LEGS: usize = 8;

/// The largest body translation (m) and rotation (rad) of one `RollingState::step`.
/// A step rolls each contact along one rotation of the tibia (docs/math.md section 4), which
/// is exact when the rolling axis stays put during the step and otherwise errs at about the
/// third order of the step. Measured on the packaged sphere and cylinder robots, one step of
/// 10 mm and 5 deg puts the contact 10 um (and the joints 0.16 mrad) from the same move in
/// 0.1 mm steps, 1 um at half of it. A body moves 10 to 100 times less per control step at
/// 1 kHz (the paper's motion: 0.02 mm and 0.002 deg), so only a jump is refused, not a path.
pub const MAX_ROLLING_STEP_M: f64 = 0.010;
pub const MAX_ROLLING_STEP_RAD: f64 = 5.0 * core::f64::consts::PI / 180.0;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Robot {
    legs: [Leg; MAX_LEGS],
    n_legs: usize,
    foot: FootShape,
}

/// Forward kinematics of one leg at one body pose, all in W.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootKinematics {
    /// foot tip (s = L3), m
    pub p_WT: Vec3,
    /// foot centre (s = L3 - R), m
    pub p_WC: Vec3,
    /// contact point on the foot's ground plane if the foot touches it: C - R n, m
    pub p_WA: Vec3,
    /// tibia rotation: x along the tibia (knee to foot), y along the knee axis
    pub R_WT: Mat3,
}

impl Robot {
    /// A robot of 1 to `MAX_LEGS` legs, all with feet of `foot`'s shape.
    pub fn new(legs: &[Leg], foot: FootShape) -> Result<Robot> {
        if legs.is_empty() || legs.len() > MAX_LEGS {
            return Err(Error::InvalidRobot { what: "a robot has 1 to 8 legs" });
        }
        let radius = foot.radius();
        if !radius.is_finite() {
            return Err(Error::NonFinite { what: "foot radius" });
        }
        if radius < 0.0 {
            return Err(Error::InvalidRobot { what: "foot radius must not be negative" });
        }
        if legs.iter().any(|leg| radius >= leg.tibia_length) {
            return Err(Error::InvalidRobot { what: "foot radius must be below the tibia length" });
        }
        let mut storage = [legs[0]; MAX_LEGS];
        storage[..legs.len()].copy_from_slice(legs);
        Ok(Robot { legs: storage, n_legs: legs.len(), foot })
    }

    #[inline]
    pub fn legs(&self) -> &[Leg] {
        &self.legs[..self.n_legs]
    }

    #[inline]
    pub fn n_legs(&self) -> usize {
        self.n_legs
    }

    #[inline]
    pub fn foot(&self) -> FootShape {
        self.foot
    }

    /// Foothold targets in each leg frame: p_LiF = R_BLi^T (R_WB^T (p_WF - p_WB) - p_BOi)
    /// (paper eqs. 21-23 combined; docs/math.md section 3). `p_WF`, `p_LF_out`: (n_legs), m.
    pub fn leg_targets(&self, X_WB: &Pose, p_WF: &[Vec3], p_LF_out: &mut [Vec3]) -> Result<()> {
        self.check_inputs(X_WB, p_WF, p_LF_out.len())?;
        for i in 0..self.n_legs {
            p_LF_out[i] = self.leg_target(i, X_WB, &p_WF[i]);
        }
        Ok(())
    }

    /// Joint angles that place every foot on its foothold at body pose `X_WB`, with a
    /// stateless correction (`None`, `Paper`, `Holonomic`); `Rolling` depends on the path and
    /// is solved by `RollingState` (or `solve_path`). Checks joint limits.
    /// `p_WF`: footholds (n_legs), W, m; `planes`: one per leg; `q_out`: (n_legs), rad.
    pub fn solve(
        &self,
        X_WB: &Pose,
        p_WF: &[Vec3],
        planes: &[GroundPlane],
        correction: Correction,
        q_out: &mut [JointAngles],
    ) -> Result<()> {
        self.check_inputs(X_WB, p_WF, q_out.len())?;
        self.check_planes(planes)?;
        // `none` and `holonomic` solve all legs before any angle is taken (faster, the same
        // angles) and stop at the first error of any leg; that error is looked for again leg by
        // leg, so that the one reported is always that of the first leg in order, out of reach
        // (or not converged) before out of limits, whatever the correction
        let all_legs = match correction {
            _ if self.foot.radius() == 0.0 => self.uncorrected_together(X_WB, p_WF, q_out),
            Correction::None => self.uncorrected_together(X_WB, p_WF, q_out),
            Correction::Holonomic => self.holonomic_together(X_WB, p_WF, planes, q_out),
            Correction::Paper | Correction::Rolling => {
                return self.solve_leg_by_leg(X_WB, p_WF, planes, correction, q_out);
            }
        };
        all_legs.or_else(|_| self.solve_leg_by_leg(X_WB, p_WF, planes, correction, q_out))
    }

    /// `solve` one leg after the other, each to the end (`solve_leg`).
    fn solve_leg_by_leg(
        &self,
        X_WB: &Pose,
        p_WF: &[Vec3],
        planes: &[GroundPlane],
        correction: Correction,
        q_out: &mut [JointAngles],
    ) -> Result<()> {
        for i in 0..self.n_legs {
            q_out[i] = self.solve_leg(i, X_WB, &p_WF[i], &planes[i], correction)?;
        }
        Ok(())
    }

    /// `solve` with the correction `none`, the hot path of most users, in two passes: first
    /// every leg's inverse kinematics up to the angle functions (square roots, divisions and
    /// products, which the processor overlaps across the legs), then the angle functions and
    /// the limits. Leg by leg measured 0.50 us against 0.38 us for the paper's hexapod: the
    /// library calls of the angles (atan, acos) sit between one leg's long chain of square
    /// roots and divisions and the next, and the legs no longer overlap.
    fn uncorrected_together(&self, X_WB: &Pose, p_WF: &[Vec3], q_out: &mut [JointAngles]) -> Result<()> {
        let mut solutions = [LegSolution::default(); MAX_LEGS];
        for (i, leg) in self.legs().iter().enumerate() {
            solutions[i] = leg.solve_point(i, &self.leg_target(i, X_WB, &p_WF[i]), leg.tibia_length)?;
        }
        self.angles_within_limits(&solutions, q_out)
    }

    /// The second pass of `uncorrected_together` and `holonomic_together`: every leg's
    /// angles from its solution, and its limits, in leg order, into `q_out` (n_legs, rad).
    fn angles_within_limits(&self, solutions: &[LegSolution; MAX_LEGS], q_out: &mut [JointAngles]) -> Result<()> {
        for (i, leg) in self.legs().iter().enumerate() {
            let q = solutions[i].angles();
            leg.check_limits(i, &q)?;
            q_out[i] = q;
        }
        Ok(())
    }

    /// `solve` with the correction `holonomic`: all legs side by side
    /// (`holonomic_solutions`), then the angle functions and limits as in
    /// `uncorrected_together`. Leg by leg measured 2.3 us against 1.9 us for the paper's
    /// hexapod.
    fn holonomic_together(
        &self,
        X_WB: &Pose,
        p_WF: &[Vec3],
        planes: &[GroundPlane],
        q_out: &mut [JointAngles],
    ) -> Result<()> {
        // unused entries stay leg 0 with a placeholder foothold; only the first n_legs are solved
        let mut targets = [HolonomicTarget { leg: &self.legs[0], i: 0, p_LF: Vec3::zeros(), n_L: Vec3::z() }; MAX_LEGS];
        for (i, leg) in self.legs().iter().enumerate() {
            targets[i] = HolonomicTarget::new(leg, i, &LegPlacement::new(leg, X_WB), &p_WF[i], &planes[i].normal);
        }
        let n = self.n_legs;
        let mut solutions = [LegSolution::default(); MAX_LEGS];
        holonomic_solutions::<MAX_LEGS>(&targets[..n], self.foot.radius(), &Convergence::default(), &mut solutions[..n])?;
        self.angles_within_limits(&solutions, q_out)
    }

    /// The foothold `p_WF` (W, m) in leg `i`'s root frame at body pose `X_WB`, m:
    /// p_LF = R_BL^T (R_WB^T (p_WF - p_WB) - p_BO), two matrix-vector products, cheaper than
    /// forming R_WL = R_WB R_BL (only `holonomic`, which goes back and forth between W and L,
    /// needs that placement).
    #[inline(always)]
    fn leg_target(&self, i: usize, X_WB: &Pose, p_WF: &Vec3) -> Vec3 {
        let leg = &self.legs[i];
        leg.R_BL.tr_mul(&(X_WB.inverse_transform_point(p_WF) - leg.p_BO))
    }

    /// One leg of `solve`: the joint angles (rad) that put leg `i`'s foot on `p_WF` (W, m) at
    /// body pose `X_WB`, with a stateless correction; checks the leg's limits. The caller has
    /// checked that the inputs are finite and `i` is a leg.
    #[inline]
    pub fn solve_leg(
        &self,
        i: usize,
        X_WB: &Pose,
        p_WF: &Vec3,
        plane: &GroundPlane,
        correction: Correction,
    ) -> Result<JointAngles> {
        let leg = &self.legs[i];
        let radius = self.foot.radius();
        let p_LF = self.leg_target(i, X_WB, p_WF);
        let q = match correction {
            _ if radius == 0.0 => solve_uncorrected(leg, i, &p_LF)?,
            Correction::None => solve_uncorrected(leg, i, &p_LF)?,
            Correction::Paper => solve_paper(leg, i, radius, &p_LF)?,
            Correction::Holonomic => solve_holonomic(
                leg,
                i,
                radius,
                &LegPlacement::new(leg, X_WB),
                p_WF,
                &plane.normal,
                &Convergence::default(),
            )?,
            Correction::Rolling => return Err(Error::StatefulCorrection),
        };
        leg.check_limits(i, &q)?;
        Ok(q)
    }

    /// Solves a whole path of body poses with any correction; `q_out` holds n_legs angles per
    /// pose, pose-major ((n_poses * n_legs), rad). With `Rolling` the feet touch the footholds
    /// at the first pose and roll from there. Returns the number of poses solved.
    pub fn solve_path<I: IntoIterator<Item = Pose>>(
        &self,
        poses: I,
        p_WF: &[Vec3],
        planes: &[GroundPlane],
        correction: Correction,
        q_out: &mut [JointAngles],
    ) -> Result<usize> {
        self.solve_path_steps(poses, p_WF, planes, correction, q_out).map_err(Error::from)
    }

    /// `solve_path`, whose error also says at which pose (`StepError::step`) it happened, so
    /// that a caller can name that pose's time.
    pub fn solve_path_steps<I: IntoIterator<Item = Pose>>(
        &self,
        poses: I,
        p_WF: &[Vec3],
        planes: &[GroundPlane],
        correction: Correction,
        q_out: &mut [JointAngles],
    ) -> core::result::Result<usize, StepError> {
        let n = self.n_legs;
        let mut rolling: Option<RollingState> = None;
        let mut count = 0;
        let capacity = q_out.len();
        for (k, X_WB) in poses.into_iter().enumerate() {
            let at = |error: Error| StepError { step: k, error };
            let out = q_out
                .get_mut(k * n..(k + 1) * n)
                .ok_or(at(Error::LengthMismatch { what: "joint output", expected: (k + 1) * n, got: capacity }))?;
            match (correction, rolling.as_mut()) {
                (Correction::Rolling, None) => {
                    let state = RollingState::new(self, &X_WB, p_WF, planes).map_err(at)?;
                    state.joint_angles(out);
                    rolling = Some(state);
                }
                (Correction::Rolling, Some(state)) => state.step(self, &X_WB, out).map_err(at)?,
                _ => self.solve(&X_WB, p_WF, planes, correction, out).map_err(at)?,
            }
            count = k + 1;
        }
        Ok(count)
    }

    /// Forward kinematics: for joint angles `q` (n_legs, rad) at body pose `X_WB`, each foot's
    /// tip, centre, contact point on its plane and tibia rotation, in W.
    pub fn forward(
        &self,
        X_WB: &Pose,
        q: &[JointAngles],
        planes: &[GroundPlane],
        out: &mut [FootKinematics],
    ) -> Result<()> {
        let n = self.n_legs;
        if q.len() != n {
            return Err(Error::LengthMismatch { what: "joint angles", expected: n, got: q.len() });
        }
        if out.len() != n {
            return Err(Error::LengthMismatch { what: "forward output", expected: n, got: out.len() });
        }
        if !X_WB.is_finite() || !q.iter().flatten().all(|x| x.is_finite()) {
            return Err(Error::NonFinite { what: "pose or joint angles" });
        }
        self.check_planes(planes)?;
        let radius = self.foot.radius();
        for (i, leg) in self.legs().iter().enumerate() {
            let placement = LegPlacement::new(leg, X_WB);
            // one set of sin/cos for the tip, the centre and the tibia rotation
            let trig = JointTrig::from_angles(&q[i]);
            let p_WC = placement.to_world(&trig.point_on_tibia(leg, leg.tibia_length - radius));
            out[i] = FootKinematics {
                p_WT: placement.to_world(&trig.point_on_tibia(leg, leg.tibia_length)),
                p_WC,
                p_WA: p_WC - planes[i].normal * radius,
                R_WT: placement.R_WL * trig.tibia_rotation(),
            };
        }
        Ok(())
    }

    fn check_inputs(&self, X_WB: &Pose, p_WF: &[Vec3], out_len: usize) -> Result<()> {
        let n = self.n_legs;
        if p_WF.len() != n {
            return Err(Error::LengthMismatch { what: "footholds", expected: n, got: p_WF.len() });
        }
        if out_len != n {
            return Err(Error::LengthMismatch { what: "output", expected: n, got: out_len });
        }
        if !X_WB.is_finite() {
            return Err(Error::NonFinite { what: "body pose" });
        }
        if !p_WF.iter().flatten().all(|x| x.is_finite()) {
            return Err(Error::NonFinite { what: "footholds" });
        }
        Ok(())
    }

    fn check_planes(&self, planes: &[GroundPlane]) -> Result<()> {
        if planes.len() != self.n_legs {
            return Err(Error::LengthMismatch { what: "ground planes", expected: self.n_legs, got: planes.len() });
        }
        Ok(())
    }
}

/// `Error::StepTooLarge` when the body moves from `from` to `to` further than one rolling
/// step may (`MAX_ROLLING_STEP_M`, `MAX_ROLLING_STEP_RAD`).
pub(crate) fn check_rolling_step(from: &Pose, to: &Pose) -> Result<()> {
    let translation_m = (to.position - from.position).norm();
    let rotation_rad = log_so3_small(&tr_mul(&from.rotation, &to.rotation)).norm();
    if translation_m > MAX_ROLLING_STEP_M || rotation_rad > MAX_ROLLING_STEP_RAD {
        return Err(Error::StepTooLarge {
            translation_m,
            rotation_rad,
            max_translation_m: MAX_ROLLING_STEP_M,
            max_rotation_rad: MAX_ROLLING_STEP_RAD,
        });
    }
    Ok(())
}

/// The contacts of all feet of a robot rolling along a path (the `rolling` correction).
/// Start it where the feet touch their footholds, then `step` it once per control step.
#[derive(Debug, Clone, Copy)]
pub struct RollingState {
    /// the contacts of the last step (`contacts[current]`) and the spare set the next step is
    /// written into, which becomes the last when the step succeeds: a step copies no
    /// contacts, and one that fails leaves the last as it was
    contacts: [[FootContact; MAX_LEGS]; 2],
    current: usize,
    planes: [GroundPlane; MAX_LEGS],
    /// how far each foot's centre moved in the last step (W, m): the next step's first guess
    /// moves it as far again
    centre_steps: [Vec3; MAX_LEGS],
    /// the body pose of the last step, to refuse a jump (`MAX_ROLLING_STEP_M`, `_RAD`)
    last_pose: Pose,
    n_legs: usize,
    pub convergence: Convergence,
}

/// Two states are equal when their last contacts (not the spare set a step writes into) and
/// everything else are.
impl PartialEq for RollingState {
    fn eq(&self, other: &RollingState) -> bool {
        self.contacts() == other.contacts()
            && self.planes == other.planes
            && self.centre_steps == other.centre_steps
            && self.last_pose == other.last_pose
            && self.n_legs == other.n_legs
            && self.convergence == other.convergence
    }
}

impl RollingState {
    /// Feet touching the ground at `p_WF` (n_legs, W, m; on `planes`) at body pose `X_WB`.
    pub fn new(robot: &Robot, X_WB: &Pose, p_WF: &[Vec3], planes: &[GroundPlane]) -> Result<RollingState> {
        robot.check_inputs(X_WB, p_WF, robot.n_legs)?;
        robot.check_planes(planes)?;
        let radius = robot.foot.radius();
        let mut contacts = [FootContact {
            p_WC: Vec3::zeros(),
            p_WA: Vec3::zeros(),
            R_WT: Mat3::identity(),
            q: [0.0; 3],
        }; MAX_LEGS];
        let mut plane_storage = [GroundPlane::FLAT; MAX_LEGS];
        for (i, leg) in robot.legs().iter().enumerate() {
            let placement = LegPlacement::new(leg, X_WB);
            contacts[i] = rolling_start(leg, i, radius, &placement, &p_WF[i], &planes[i])?;
            leg.check_limits(i, &contacts[i].q)?;
            plane_storage[i] = planes[i];
        }
        Ok(RollingState {
            contacts: [contacts; 2],
            current: 0,
            planes: plane_storage,
            centre_steps: [Vec3::zeros(); MAX_LEGS],
            last_pose: *X_WB,
            n_legs: robot.n_legs,
            convergence: Convergence::default(),
        })
    }

    /// Advances every foot to body pose `X_WB`; writes the joint angles (n_legs, rad).
    /// On error the state is left as it was before the call.
    pub fn step(&mut self, robot: &Robot, X_WB: &Pose, q_out: &mut [JointAngles]) -> Result<()> {
        let n = self.n_legs;
        if robot.n_legs != n {
            return Err(Error::LengthMismatch { what: "robot legs", expected: n, got: robot.n_legs });
        }
        if q_out.len() != n {
            return Err(Error::LengthMismatch { what: "joint output", expected: n, got: q_out.len() });
        }
        if !X_WB.is_finite() {
            return Err(Error::NonFinite { what: "body pose" });
        }
        check_rolling_step(&self.last_pose, X_WB)?;
        let shape = robot.foot;
        let [first, second] = &mut self.contacts;
        let (last, next) = if self.current == 0 { (&*first, second) } else { (&*second, first) };
        for (i, leg) in robot.legs().iter().enumerate() {
            let placement = LegPlacement::new(leg, X_WB);
            let previous = &last[i];
            let guess = previous.p_WC + self.centre_steps[i];
            rolling_step_into(leg, i, &shape, &placement, &self.planes[i], previous, &guess, &self.convergence, &mut next[i])?;
            leg.check_limits(i, &next[i].q)?;
        }
        for i in 0..n {
            self.centre_steps[i] = next[i].p_WC - last[i].p_WC;
        }
        self.current = 1 - self.current;
        self.last_pose = *X_WB;
        self.joint_angles(q_out);
        Ok(())
    }

    /// The current contact state of every foot (n_legs).
    #[inline]
    pub fn contacts(&self) -> &[FootContact] {
        &self.contacts[self.current][..self.n_legs]
    }

    /// The joint angles of the last step (n_legs, rad) into `q_out`.
    pub fn joint_angles(&self, q_out: &mut [JointAngles]) {
        for (out, contact) in q_out.iter_mut().zip(self.contacts()) {
            *out = contact.q;
        }
    }
}
