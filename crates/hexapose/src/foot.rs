//! Round feet on the ground: foot shapes, ground planes, contact points, and the four
//! corrections of docs/math.md section 4 (`none`, `paper`, `holonomic`, `rolling`), per leg.
//!
//! Notation: F the foothold (world), n the ground's unit normal (world), u the tibia
//! direction (knee to foot), R the foot radius, C the foot's centre (at s = L3 - R along the
//! tibia), A the contact point, phi the angle between u and -n, t the unit tangential part of u.

use crate::error::{Error, Result};
use crate::leg::{JointAngles, JointTrig, Leg};
use crate::math::{atan2_fast, wrap_angle};
use crate::pose::Pose;
use crate::rotation::{log_so3, Mat3, Vec3};

/// The shape of every foot of a robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FootShape {
    /// the tip is the contact (R = 0): all corrections reduce to `none`
    Point,
    /// a hemisphere of `radius` m, centred on the tibia axis
    Sphere { radius: f64 },
    /// a cylinder of `radius` m whose axis lies along the knee axis; it rolls only about
    /// that axis (the tilt of the axis onto the rim is not modelled)
    Cylinder { radius: f64 },
}

impl FootShape {
    /// R, m (0 for a point foot)
    #[inline]
    pub fn radius(&self) -> f64 {
        match *self {
            FootShape::Point => 0.0,
            FootShape::Sphere { radius } | FootShape::Cylinder { radius } => radius,
        }
    }
}

/// A ground plane in the world: all points p with (p - point) . normal = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundPlane {
    /// a point on the plane, W, m
    pub point: Vec3,
    /// unit normal pointing out of the ground, W
    pub normal: Vec3,
}

impl GroundPlane {
    /// flat ground: z = 0, normal +z
    pub const FLAT: GroundPlane = GroundPlane {
        point: Vec3::new(0.0, 0.0, 0.0),
        normal: Vec3::new(0.0, 0.0, 1.0),
    };

    /// A plane through `point` with normal along `normal` (normalised here).
    pub fn new(point: Vec3, normal: Vec3) -> Result<GroundPlane> {
        if !point.iter().chain(normal.iter()).all(|x| x.is_finite()) {
            return Err(Error::NonFinite { what: "ground plane" });
        }
        let norm = normal.norm();
        if norm < 1e-9 {
            return Err(Error::InvalidRobot { what: "ground plane normal has zero length" });
        }
        Ok(GroundPlane { point, normal: normal / norm })
    }

    /// signed height of `p_W` above the plane, m
    #[inline]
    pub fn height(&self, p_W: &Vec3) -> f64 {
        (p_W - self.point).dot(&self.normal)
    }
}

/// The foot correction applied to the inverse kinematics (docs/math.md section 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Correction {
    /// the tip is placed on the foothold, as every other hexapod program does
    None,
    /// the paper's one-pass correction, normal = leg root frame's vertical (eqs. 5-19)
    Paper,
    /// the paper's model with the true ground normal, solved to convergence
    Holonomic,
    /// exact rolling without slip; stateful, stepped along a path (`RollingState`)
    Rolling,
}

impl Correction {
    pub const ALL: [Correction; 4] =
        [Correction::None, Correction::Paper, Correction::Holonomic, Correction::Rolling];

    pub fn name(self) -> &'static str {
        match self {
            Correction::None => "none",
            Correction::Paper => "paper",
            Correction::Holonomic => "holonomic",
            Correction::Rolling => "rolling",
        }
    }
}

/// Iteration settings of the implicit contact equations (`holonomic`, `rolling`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Convergence {
    /// stop when the joint update (max norm) is below this, rad
    pub tolerance_rad: f64,
    pub max_iterations: u32,
}

impl Default for Convergence {
    fn default() -> Self {
        // the fixed point contracts by about R / leg length (~0.03 for the paper's robot),
        // so 1e-12 rad is reached in a handful of iterations
        Convergence { tolerance_rad: 1e-12, max_iterations: 50 }
    }
}

/// Where a leg's root frame L is in the world at one body pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegPlacement {
    /// R_WL = R_WB R_BL
    pub R_WL: Mat3,
    /// coxa joint in W, m
    pub p_WO: Vec3,
}

impl LegPlacement {
    #[inline]
    pub fn new(leg: &Leg, X_WB: &Pose) -> LegPlacement {
        LegPlacement { R_WL: X_WB.rotation * leg.R_BL, p_WO: X_WB.transform_point(&leg.p_BO) }
    }

    /// p_L = R_WL^T (p_W - p_WO): paper eqs. 21-23 for one point (docs/math.md section 3)
    #[inline]
    pub fn to_leg(&self, p_W: &Vec3) -> Vec3 {
        self.R_WL.tr_mul(&(p_W - self.p_WO))
    }

    #[inline]
    pub fn to_world(&self, p_L: &Vec3) -> Vec3 {
        self.R_WL * p_L + self.p_WO
    }
}

/// The roll offset Lambda = R phi t of a foot whose tibia points along `u` onto ground of
/// normal `n` (same frame): the contact moved this far from where the tip would touch with
/// the tibia along -n (paper eqs. 12-13). Errors when phi >= 90 deg.
#[inline]
pub fn roll_offset(leg: usize, u: &Vec3, n: &Vec3, radius: f64) -> Result<Vec3> {
    let cos_phi = -u.dot(n);
    let u_t = u + n * cos_phi; // tangential part of u: u - (u . n) n
    let sin_phi = u_t.norm();
    let phi = atan2_fast(sin_phi, cos_phi);
    if !(cos_phi > 0.0) {
        return Err(Error::InvalidContact { leg, phi_rad: phi });
    }
    if sin_phi < 1e-15 {
        return Ok(Vec3::zeros());
    }
    Ok(u_t * (radius * phi / sin_phi))
}

/// The correction `none`: the tip on the foothold p_LF (leg frame).
#[inline]
pub fn solve_uncorrected(leg: &Leg, i: usize, p_LF: &Vec3) -> Result<JointAngles> {
    leg.inverse(i, p_LF, leg.tibia_length)
}

/// The correction `paper`: one pass, normal = leg frame z, phi and t from the uncorrected
/// solution (paper eq. 19); centre target C = F - Lambda + R n, solved with s = L3 - R.
pub fn solve_paper(leg: &Leg, i: usize, radius: f64, p_LF: &Vec3) -> Result<JointAngles> {
    // the uncorrected solution is needed only for its tibia direction: no angles taken
    let q_bar = leg.solve_point(i, p_LF, leg.tibia_length)?.trig();
    let n_L = Vec3::z();
    let lambda_L = roll_offset(i, &q_bar.tibia_direction(), &n_L, radius)?;
    let p_LC = p_LF - lambda_L + n_L * radius;
    leg.inverse(i, &p_LC, leg.tibia_length - radius)
}

/// The correction `holonomic`: C = F - R phi t + R n with the true ground normal and u in
/// the world, iterated to a fixed point from the uncorrected solution.
pub fn solve_holonomic(
    leg: &Leg,
    i: usize,
    radius: f64,
    placement: &LegPlacement,
    p_WF: &Vec3,
    n_W: &Vec3,
    convergence: &Convergence,
) -> Result<JointAngles> {
    // in the leg frame throughout: phi and t do not depend on the frame, and the world enters
    // only through the normal. The iterate is kept as sines and cosines (`JointTrig`): a pass
    // needs only the tibia direction, and the angles are taken once, from the converged solution.
    let p_LF = placement.to_leg(p_WF);
    let n_L = placement.R_WL.tr_mul(n_W);
    let s_centre = leg.tibia_length - radius;
    // the centre target of a tibia direction: C = F - R phi t + R n
    let centre = |q: &JointTrig| -> Result<Vec3> {
        Ok(p_LF - roll_offset(i, &q.tibia_direction(), &n_L, radius)? + n_L * radius)
    };
    let mut q = leg.solve_point(i, &p_LF, leg.tibia_length)?.trig();
    let mut p_LC = centre(&q)?;
    let mut previous = q;
    let mut accelerator = Anderson::default();
    for _ in 0..convergence.max_iterations {
        let solution = leg.solve_point(i, &p_LC, s_centre)?;
        previous = q;
        q = solution.trig();
        if q.max_change(&previous) < convergence.tolerance_rad {
            return Ok(solution.angles());
        }
        p_LC = accelerator.next(&p_LC, &centre(&q)?);
    }
    Err(not_converged(i, convergence, &q, &previous))
}

/// Anderson acceleration of depth 1 for a fixed point x = G(x) in R^3: the next iterate is
/// the combination (1 - gamma) G(x_k) + gamma G(x_(k-1)) that makes the linearised residual
/// G(x) - x smallest. The contact equations contract by about R / leg length per plain pass;
/// with this the digits per pass about double. Falls back to the plain step x = G(x) on the
/// first pass and whenever the two residuals are too alike to extrapolate from.
#[derive(Default)]
struct Anderson {
    /// (x, G(x)) of the previous pass
    last: Option<(Vec3, Vec3)>,
}

impl Anderson {
    #[inline]
    fn next(&mut self, x: &Vec3, g: &Vec3) -> Vec3 {
        let residual = g - x;
        let mut next = *g;
        if let Some((x0, g0)) = self.last {
            let d_residual = residual - (g0 - x0);
            let dd = d_residual.norm_squared();
            if dd > 0.0 {
                let gamma = residual.dot(&d_residual) / dd;
                // a contraction gives |gamma| well below 1; anything else is not extrapolated
                if gamma.abs() < 0.5 {
                    next = g - (g - g0) * gamma;
                }
            }
        }
        self.last = Some((*x, *g));
        next
    }
}

/// The state of one rolling foot between control steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootContact {
    /// centre of the foot, W, m
    pub p_WC: Vec3,
    /// contact point on the ground, W, m
    pub p_WA: Vec3,
    /// tibia rotation in W (x along the tibia, y along the knee axis)
    pub R_WT: Mat3,
    /// the joint angles that put the centre at p_WC, rad
    pub q: JointAngles,
}

/// The first contact of a rolling foot: it touches the ground at the foothold, A0 = F, so
/// its centre is C0 = F + R n whatever the tibia's tilt.
pub fn rolling_start(
    leg: &Leg,
    i: usize,
    radius: f64,
    placement: &LegPlacement,
    p_WF: &Vec3,
    plane: &GroundPlane,
) -> Result<FootContact> {
    let n_W = plane.normal;
    let distance_m = plane.height(p_WF);
    if distance_m.abs() > 1e-6 {
        return Err(Error::FootholdOffGround { leg: i, distance_m });
    }
    let p_WC = p_WF + n_W * radius;
    let q = leg.inverse(i, &placement.to_leg(&p_WC), leg.tibia_length - radius)?;
    let R_WT = placement.R_WL * leg.tibia_rotation(&q);
    // the foot must point into the ground for the contact to exist
    roll_offset(i, &R_WT.column(0).into_owned(), &n_W, radius)?;
    Ok(FootContact { p_WC, p_WA: *p_WF, R_WT, q })
}

/// One control step of rolling without slip (docs/math.md section 4):
///
///   C_k = C_{k-1} + R (rotvec(R_k R_{k-1}^T) x n),   R_k = R_W_tibia(q_k)
///
/// an implicit equation in q_k, solved by fixed-point iteration. A sphere rolls about any
/// axis; a cylinder only about its own axis a, so only (w . a) a of the rotation counts.
/// Spin about n moves nothing, which is what `holonomic` gets wrong.
#[allow(clippy::too_many_arguments)]
pub fn rolling_step(
    leg: &Leg,
    i: usize,
    shape: &FootShape,
    placement: &LegPlacement,
    plane: &GroundPlane,
    previous: &FootContact,
    convergence: &Convergence,
) -> Result<FootContact> {
    rolling_step_from(leg, i, shape, placement, plane, previous, &previous.p_WC, convergence)
}

/// `rolling_step` whose iteration starts from the centre `p_WC_guess` (W, m) instead of the
/// previous centre. `RollingState` passes the previous centre moved as in the step before:
/// along a smooth path that guess is off by the change of the rolling speed only, which saves
/// about two passes per step at 1 kHz.
#[allow(clippy::too_many_arguments)]
pub(crate) fn rolling_step_from(
    leg: &Leg,
    i: usize,
    shape: &FootShape,
    placement: &LegPlacement,
    plane: &GroundPlane,
    previous: &FootContact,
    p_WC_guess: &Vec3,
    convergence: &Convergence,
) -> Result<FootContact> {
    let radius = shape.radius();
    let n_W = plane.normal;
    let s_centre = leg.tibia_length - radius;
    // The passes run in the leg frame L: with R_WT = R_WL R_LT, the step's rotation is
    // R_WT R_WT,prev^T = R_WL (R_LT R_LT,prev^T) R_WL^T, so its rotation vector is R_WL times
    // that of R_LT R_LT,prev^T, and the rolled centre can be formed in L without going through
    // W on every pass; the state is stored in W.
    let R_LT_prev = placement.R_WL.tr_mul(&previous.R_WT);
    let p_LC_prev = placement.to_leg(&previous.p_WC);
    let n_L = placement.R_WL.tr_mul(&n_W);
    // the plane in L: height(p_L) = p_L . n_L + (p_WO - plane point) . n_W
    let height0 = (placement.p_WO - plane.point).dot(&n_W);
    // C_{k-1} + R (w x n) for the tibia rotating from R_LT,prev to R_LT, kept on the plane's
    // offset surface (C . n = height + R) against round-off
    let rolled_centre_L = |R_LT: &Mat3| -> Vec3 {
        let mut w_L = log_so3(&(R_LT * R_LT_prev.transpose()));
        match *shape {
            FootShape::Point => return p_LC_prev,
            FootShape::Sphere { .. } => {}
            FootShape::Cylinder { .. } => {
                // the knee axis halfway through the step, as in `rolled_centre`
                let a = (R_LT.column(1) + R_LT_prev.column(1)).normalize();
                w_L = a * w_L.dot(&a);
            }
        }
        let p_LC = p_LC_prev + w_L.cross(&n_L) * radius;
        p_LC - n_L * (p_LC.dot(&n_L) + height0 - radius)
    };
    // the iterate is kept as sines and cosines (`JointTrig`), so a pass costs square roots
    // and products, no angle functions
    let mut p_LC = placement.to_leg(p_WC_guess);
    let mut solution = leg.solve_point(i, &p_LC, s_centre)?;
    let mut q = solution.trig();
    let mut last = q;
    let mut accelerator = Anderson::default();
    for _ in 0..convergence.max_iterations {
        p_LC = accelerator.next(&p_LC, &rolled_centre_L(&q.tibia_rotation()));
        last = q;
        solution = leg.solve_point(i, &p_LC, s_centre)?;
        q = solution.trig();
        if q.max_change(&last) < convergence.tolerance_rad {
            // commit the state consistent with the final angles
            let R_LT = q.tibia_rotation();
            roll_offset(i, &R_LT.column(0).into_owned(), &n_L, radius)?;
            let p_WC = placement.to_world(&rolled_centre_L(&R_LT));
            return Ok(FootContact { p_WC, p_WA: p_WC - n_W * radius, R_WT: placement.R_WL * R_LT, q: solution.angles() });
        }
    }
    Err(not_converged(i, convergence, &q, &last))
}

/// The error of an iteration that ran out of passes; the residual is the last update of the
/// angles themselves (taken here, off the hot path), rad.
#[cold]
fn not_converged(i: usize, convergence: &Convergence, q: &JointTrig, previous: &JointTrig) -> Error {
    let (a, b) = (q.angles(), previous.angles());
    // no pass at all (max_iterations = 0): no update to report
    let residual_rad = if convergence.max_iterations == 0 {
        f64::INFINITY
    } else {
        (0..3).map(|j| wrap_angle(a[j] - b[j]).abs()).fold(0.0, f64::max)
    };
    Error::NotConverged { leg: i, iterations: convergence.max_iterations, residual_rad }
}

