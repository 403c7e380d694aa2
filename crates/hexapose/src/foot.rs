//! Round feet on the ground: foot shapes, ground planes, contact points, and the four
//! corrections of docs/math.md section 4 (`none`, `paper`, `holonomic`, `rolling`), per leg.
//!
//! Notation: F the foothold (world), n the ground's unit normal (world), u the tibia
//! direction (knee to foot), R the foot radius, C the foot's centre (at s = L3 - R along the
//! tibia), A the contact point, phi the angle between u and -n, t the unit tangential part of u.

use crate::error::{Error, Result};
use crate::leg::{JointAngles, JointTrig, Leg, LegSolution};
use crate::math::{asin_small, atan, atan2_fast, sqrt, ASIN_SMALL_MAX};
use crate::pose::Pose;
use crate::rotation::product::{mul, mul_tr, mul_vec, tr_mul, tr_mul_vec};
use crate::rotation::{log_so3_small, Mat3, Vec3};

mod iteration;
use iteration::{not_converged, NewtonStep, Stopping};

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
            return Err(Error::InvalidArgument { what: "ground plane normal has zero length" });
        }
        Ok(GroundPlane { point, normal: normal / norm })
    }

    /// The least-squares plane z = a x + b y + c through `points` (3 or more, not all on one
    /// vertical plane): through their centroid, normal (-a, -b, 1) normalised (pointing up).
    /// The residuals are taken along z, so the plane must not be vertical; the ground never is.
    pub fn fit(points: &[Vec3]) -> Result<GroundPlane> {
        if points.len() < 3 {
            return Err(Error::InvalidArgument { what: "a ground plane fit needs at least three points" });
        }
        let k = points.len() as f64;
        let centroid = points.iter().fold(Vec3::zeros(), |s, p| s + p) / k;
        // the normal equations of the centred problem: [sxx sxy; sxy syy] (a, b) = (sxz, syz)
        let (mut sxx, mut sxy, mut syy, mut sxz, mut syz) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for p in points {
            let d = p - centroid;
            sxx += d.x * d.x;
            sxy += d.x * d.y;
            syy += d.y * d.y;
            sxz += d.x * d.z;
            syz += d.y * d.z;
        }
        let det = sxx * syy - sxy * sxy;
        if !(det > 1e-12 * (sxx + syy) * (sxx + syy)) {
            return Err(Error::InvalidArgument { what: "a ground plane fit needs points not all on one line" });
        }
        let a = (sxz * syy - syz * sxy) / det;
        let b = (syz * sxx - sxz * sxy) / det;
        GroundPlane::new(centroid, Vec3::new(-a, -b, 1.0))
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
    /// stop when the joint angles' remaining error (max norm) is estimated below this, rad:
    /// when the last update d is below it, or, from the second update on, when c d / (1 - c)
    /// is, c = d / (the update before) the contraction ratio the iteration has shown (the
    /// error left after an update d of a contraction of ratio c is at most c d / (1 - c))
    pub tolerance_rad: f64,
    pub max_iterations: u32,
}

impl Default for Convergence {
    fn default() -> Self {
        // the iterations are Newton steps on a map that contracts by about R / leg length
        // (~0.03 for the paper's robot) by itself: 1e-12 rad takes two or three passes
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
        LegPlacement { R_WL: mul(&X_WB.rotation, &leg.R_BL), p_WO: mul_vec(&X_WB.rotation, &leg.p_BO) + X_WB.position }
    }

    /// p_L = R_WL^T (p_W - p_WO): paper eqs. 21-23 for one point (docs/math.md section 3)
    #[inline]
    pub fn to_leg(&self, p_W: &Vec3) -> Vec3 {
        tr_mul_vec(&self.R_WL, &(p_W - self.p_WO))
    }

    #[inline]
    pub fn to_world(&self, p_L: &Vec3) -> Vec3 {
        mul_vec(&self.R_WL, p_L) + self.p_WO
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

/// Errors unless the tibia along `u` points into ground of normal `n` (phi < 90 deg); phi is
/// taken only for the error.
#[inline]
fn check_contact(leg: usize, u: &Vec3, n: &Vec3) -> Result<()> {
    if -u.dot(n) > 0.0 {
        Ok(())
    } else {
        Err(contact_error(leg, u, n))
    }
}

#[cold]
fn contact_error(leg: usize, u: &Vec3, n: &Vec3) -> Error {
    let cos_phi = -u.dot(n);
    Error::InvalidContact { leg, phi_rad: atan2_fast((u + n * cos_phi).norm(), cos_phi) }
}

/// The roll offset of `roll_offset` and its derivative with respect to u, for the Newton
/// steps of `holonomic`: Lambda = R f(phi) u_t with f = phi / sin(phi) and u_t = u - (u . n) n,
/// so dLambda = R (f du_t + g u_t (n . du)), g = f'(phi) / sin(phi), as
/// d phi = n . du / sin(phi). Returns (Lambda, R f, R g, u_t), and keeps (phi, sin, cos) in
/// `last`: when the next call's phi differs from it by under `ASIN_SMALL_MAX` (0.01 rad; every
/// pass after the first), phi is the last one plus asin(sin(phi - phi_last)), the sine from the
/// angle-difference identity and asin from its series, exact to round-off, instead of an atan.
// always inlined: it is most of a pass of `holonomic_solutions`, which LLVM otherwise calls
#[inline(always)]
fn roll_offset_and_slope(
    leg: usize,
    u: &Vec3,
    n: &Vec3,
    radius: f64,
    last: &mut Option<(f64, f64, f64)>,
) -> Result<(Vec3, f64, f64, Vec3)> {
    let cos_phi = -u.dot(n);
    let u_t = u + n * cos_phi;
    if !(cos_phi > 0.0) {
        return Err(contact_error(leg, u, n));
    }
    let sin_phi = u_t.norm();
    if sin_phi < 1e-15 {
        // f = 1, g = 1/3 at phi = 0 (the limits of the series)
        *last = None;
        return Ok((Vec3::zeros(), radius, radius / 3.0, u_t));
    }
    let phi = match *last {
        Some((phi0, s0, c0)) if c0 * cos_phi + s0 * sin_phi > 0.0 && (sin_phi * c0 - cos_phi * s0).abs() <= ASIN_SMALL_MAX => {
            phi0 + asin_small(sin_phi * c0 - cos_phi * s0)
        }
        // cos_phi > 0: atan2 of the right half-plane
        _ => atan(sin_phi / cos_phi),
    };
    *last = Some((phi, sin_phi, cos_phi));
    // one division, which runs beside the angle's computation rather than after it
    let inv_sin = 1.0 / sin_phi;
    let f = phi * inv_sin;
    // g = (sin phi - phi cos phi) / sin^3 phi, which cancels for small phi; it only shapes
    // the Newton step, not the solution, so its limit 1/3 serves below 1e-3
    let g = if sin_phi < 1e-3 { 1.0 / 3.0 } else { (sin_phi - phi * cos_phi) * (inv_sin * inv_sin * inv_sin) };
    Ok((u_t * (radius * f), radius * f, radius * g, u_t))
}


/// The correction `none`: the tip on the foothold p_LF (leg frame).
#[inline]
pub fn solve_uncorrected(leg: &Leg, i: usize, p_LF: &Vec3) -> Result<JointAngles> {
    leg.inverse(i, p_LF, leg.tibia_length)
}

/// The correction `paper`: one pass, normal = leg frame z, phi and t from the uncorrected
/// solution (paper eq. 19); centre target C = F - Lambda + R n, solved with s = L3 - R.
pub fn solve_paper(leg: &Leg, i: usize, radius: f64, p_LF: &Vec3) -> Result<JointAngles> {
    // With n = z_L the tangential part of u = (c1 c23, s1 c23, s23) is c23 e_r, e_r the leg's
    // horizontal direction: Lambda = R phi t is radial, so the centre C = F - Lambda + R z has
    // F's theta1, and both solves are in the same vertical plane. There sin(phi) = |c23|,
    // cos(phi) = -s23 and Lambda . e_r = R phi sign(c23) = R atan(c23 / -s23): one angle
    // function, no normalisation (the ratio is that of the unnormalised tibia direction).
    let rho = sqrt(p_LF.x * p_LF.x + p_LF.y * p_LF.y);
    if rho > 0.0 {
        let bar = leg.solve_planar(i, rho - leg.coxa_length, p_LF.z, leg.tibia_length)?;
        let (x23, y23) = bar.tibia_in_plane();
        // (x23, y23) = (0, 0) only for a point on the femur joint: left to the general case
        if x23 != 0.0 || y23 != 0.0 {
            if !(-y23 > 0.0) {
                return Err(contact_error(i, &Vec3::new(x23, 0.0, y23), &Vec3::z()));
            }
            let rho_c = rho - radius * atan(x23 / -y23);
            // a centre across the coxa axis turns theta1 by pi: the general case
            if rho_c > 0.0 {
                let planar = leg.solve_planar(i, rho_c - leg.coxa_length, p_LF.z + radius, leg.tibia_length - radius)?;
                let [theta2, theta3] = planar.angles();
                return Ok([atan2_fast(p_LF.y, p_LF.x), theta2, theta3]);
            }
        }
    }
    // the general construction (as written in the paper)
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
    let target = HolonomicTarget::new(leg, i, placement, p_WF, n_W);
    let mut solution = [LegSolution::default()];
    holonomic_solutions::<1>(&[target], radius, convergence, &mut solution)?;
    Ok(solution[0].angles())
}

/// One leg's foothold for `holonomic_solutions`, in its leg frame L.
#[derive(Debug, Clone, Copy)]
pub(crate) struct HolonomicTarget<'a> {
    pub leg: &'a Leg,
    /// the leg's index, for errors
    pub i: usize,
    /// foothold F, L, m
    pub p_LF: Vec3,
    /// ground normal n, L
    pub n_L: Vec3,
}

impl<'a> HolonomicTarget<'a> {
    #[inline]
    pub(crate) fn new(leg: &'a Leg, i: usize, placement: &LegPlacement, p_WF: &Vec3, n_W: &Vec3) -> HolonomicTarget<'a> {
        HolonomicTarget { leg, i, p_LF: placement.to_leg(p_WF), n_L: placement.R_WL.tr_mul(n_W) }
    }
}

/// `solve_holonomic` for several legs at once (up to N, the size of its storage), stopped
/// before the angle functions: one solution per target into `out`. The legs' iterations go
/// step by step side by side, so that the processor overlaps their chains of dependent square
/// roots and divisions (one leg's pass alone leaves it mostly waiting on them); each leg's
/// solution is the one it has alone, to the bit. The first error of any leg is returned.
pub(crate) fn holonomic_solutions<const N: usize>(
    targets: &[HolonomicTarget<'_>],
    radius: f64,
    convergence: &Convergence,
    out: &mut [LegSolution],
) -> Result<()> {
    // in the leg frame throughout: phi and t do not depend on the frame, and the world enters
    // only through the normal. The iterate is kept as sines and cosines (`JointTrig`): a pass
    // needs only the tibia direction, and the angles are taken once, from the converged solution.
    //
    // Newton steps on C = G(C) = F + R n - Lambda(u(C)), from the uncorrected solution: that
    // puts the tip on F, so its centre F - R u is where the iteration starts, with its tibia
    // direction u known. The Jacobian is that of the first pass: dG/dC = -dLambda/du du/dC,
    // and du = c23 e_phi (g1 . dC) + w (g23 . dC) with w = du/dtheta23 (leg.rs
    // `point_gradients`). A step from there lands within about 1e-7 rad for the paper's robot,
    // and the next one or two show it.
    let n = targets.len();
    debug_assert!(n <= N && out.len() == n);
    let solution = &mut out[..n];
    let mut q = [JointTrig::default(); N];
    let mut p_LC = [Vec3::zeros(); N];
    for (l, t) in targets.iter().enumerate() {
        solution[l] = t.leg.solve_point(t.i, &t.p_LF, t.leg.tibia_length)?;
        q[l] = solution[l].trig();
        p_LC[l] = t.p_LF - q[l].tibia_direction() * radius;
    }
    let mut previous = q;
    let mut newton: [Option<NewtonStep>; N] = [None; N];
    let mut stopping = [Stopping::new(convergence); N];
    let mut last_phi = [None; N];
    let mut converged = [false; N];
    for _ in 0..convergence.max_iterations {
        // each step of a pass for every leg in turn: a step is short enough that the
        // processor holds it for two or more legs at once
        for (l, t) in targets.iter().enumerate() {
            if converged[l] {
                continue;
            }
            let (n_L, q_l) = (t.n_L, q[l]);
            let s_centre = t.leg.tibia_length - radius;
            let (lambda, rf, rg, u_t) = roll_offset_and_slope(t.i, &q_l.tibia_direction(), &n_L, radius, &mut last_phi[l])?;
            let step = newton[l].get_or_insert_with(|| {
                // dLambda = R f (du - n (n . du)) + R g u_t (n . du) for each rank-one part of du
                let d_lambda = |du: Vec3| du * rf + n_L * (-rf * n_L.dot(&du)) + u_t * (rg * n_L.dot(&du));
                NewtonStep::new(q_l.point_gradients(t.leg, s_centre).map(|(g1, g23)| {
                    let (e_phi, w) = q_l.tibia_axes();
                    [(-d_lambda(e_phi * q_l.c23()), g1), (-d_lambda(w), g23)]
                }))
            });
            p_LC[l] = step.next(&p_LC[l], &(t.p_LF + n_L * radius - lambda));
        }
        for (l, t) in targets.iter().enumerate() {
            if converged[l] {
                continue;
            }
            previous[l] = q[l];
            solution[l] = t.leg.solve_point(t.i, &p_LC[l], t.leg.tibia_length - radius)?;
            q[l] = solution[l].trig();
        }
        let mut all = true;
        for l in 0..n {
            converged[l] = converged[l] || stopping[l].done(q[l].max_change(&previous[l]));
            all &= converged[l];
        }
        if all {
            return Ok(());
        }
    }
    let l = converged[..n].iter().position(|c| !c).unwrap_or(0);
    Err(not_converged(targets[l].i, convergence, &q[l], &previous[l]))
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
    // written whole on success (so this placeholder costs nothing once inlined)
    let mut next = FootContact { p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::zeros(), q: [0.0; 3] };
    rolling_step_into(leg, i, shape, placement, plane, previous, p_WC_guess, convergence, &mut next)?;
    Ok(next)
}

/// `rolling_step_from` written into `next` (left as it was on error), for `RollingState`,
/// whose contacts a returned value would be copied into twice.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn rolling_step_into(
    leg: &Leg,
    i: usize,
    shape: &FootShape,
    placement: &LegPlacement,
    plane: &GroundPlane,
    previous: &FootContact,
    p_WC_guess: &Vec3,
    convergence: &Convergence,
    next: &mut FootContact,
) -> Result<()> {
    let radius = shape.radius();
    let n_W = plane.normal;
    let s_centre = leg.tibia_length - radius;
    // The passes run in the leg frame L: with R_WT = R_WL R_LT, the step's rotation is
    // R_WT R_WT,prev^T = R_WL (R_LT R_LT,prev^T) R_WL^T, so its rotation vector is R_WL times
    // that of R_LT R_LT,prev^T, and the rolled centre can be formed in L without going through
    // W on every pass; the state is stored in W.
    let R_LT_prev = tr_mul(&placement.R_WL, &previous.R_WT);
    let p_LC_prev = placement.to_leg(&previous.p_WC);
    let n_L = tr_mul_vec(&placement.R_WL, &n_W);
    // the plane in L: height(p_L) = p_L . n_L + (p_WO - plane point) . n_W
    let height0 = (placement.p_WO - plane.point).dot(&n_W);
    // C_{k-1} + R (w x n) for the tibia rotating from R_LT,prev to R_LT, kept on the plane's
    // offset surface (C . n = height + R) against round-off
    let rolled_centre_L = |R_LT: &Mat3| -> Vec3 {
        let mut w_L = log_so3_small(&mul_tr(R_LT, &R_LT_prev));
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
    // Newton steps with the Jacobian of the first pass: the step's rotation changes by
    // dw = e_z dtheta1 - e_phi dtheta23 (R_LT = Rz(theta1) Ry(-theta23)), so the rolled
    // centre by R (dw x n), of which a cylinder keeps only the part about its axis e_phi
    let jacobian = q.point_gradients(leg, s_centre).map(|(g1, g23)| {
        let (e_phi, _) = q.tibia_axes();
        let spin = match *shape {
            FootShape::Sphere { .. } => Vec3::z().cross(&n_L) * radius,
            FootShape::Point | FootShape::Cylinder { .. } => Vec3::zeros(),
        };
        let tilt = match *shape {
            FootShape::Point => Vec3::zeros(),
            FootShape::Sphere { .. } | FootShape::Cylinder { .. } => e_phi.cross(&n_L) * -radius,
        };
        [(spin, g1), (tilt, g23)]
    });
    let newton = NewtonStep::new(jacobian);
    let mut stopping = Stopping::new(convergence);
    for _ in 0..convergence.max_iterations {
        p_LC = newton.next(&p_LC, &rolled_centre_L(&q.tibia_rotation()));
        last = q;
        solution = leg.solve_point(i, &p_LC, s_centre)?;
        q = solution.trig();
        if stopping.done(q.max_change(&last)) {
            // commit the state consistent with the final angles: they put the centre on p_LC
            // (to round-off), which is on the plane's offset surface and, to the tolerance,
            // the rolled centre of their tibia rotation
            let R_LT = q.tibia_rotation();
            check_contact(i, &R_LT.column(0).into_owned(), &n_L)?;
            let p_WC = placement.to_world(&p_LC);
            *next = FootContact { p_WC, p_WA: p_WC - n_W * radius, R_WT: mul(&placement.R_WL, &R_LT), q: solution.angles() };
            return Ok(());
        }
    }
    Err(not_converged(i, convergence, &q, &last))
}

