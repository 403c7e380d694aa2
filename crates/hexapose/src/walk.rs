//! Walking with posture control: a statically stable walk planned offline, and its joint
//! angles with a foot correction on the stance legs (docs/math.md section 6).
//!
//! Frames: W world, H the heading frame (on the ground under the body, z up, x along the
//! body's heading), B body. The body's planar motion X_WH(t) integrates a velocity command
//! (forward, sideways, turn rate in H); its height and attitude X_HB(t) follow a posture path,
//! so X_WB = X_WH X_HB. Each leg lifts off at its group's phase (`GaitPattern`) and lands so
//! that its foot is at its nominal place under the body in the middle of the next stance:
//! F = X_WH(t_touchdown + duty T / 2) p_HF_nominal. After the commanded walk a stop cycle
//! brings every foot back to its nominal place (legs already there stay down).
//!
//! Storage is the caller's: `WalkSpec::sample_count` and `WalkSpec::phase_capacity` size the
//! slices `plan` fills, and `WalkSolver` steps through them without allocating.

use crate::body::{check_rolling_step, Robot, MAX_LEGS};
use crate::error::{Error, Joint, Result, StepError};
use crate::foot::{rolling_start, rolling_step_from, Convergence, Correction, FootContact, GroundPlane, LegPlacement};
use crate::gait::GaitPattern;
use crate::leg::JointAngles;
use crate::math::{atan2, cos, hypot, sin};
use crate::pose::Pose;
use crate::rotation::{rot_z, Vec3};
use crate::trajectory::{PosePath, Profile, SampleTimes};

/// A planar body velocity in the heading frame H: m/s, m/s, rad/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Twist {
    pub forward: f64,
    pub sideways: f64,
    pub turn: f64,
}

impl Twist {
    fn scaled(self, s: f64) -> Twist {
        Twist { forward: self.forward * s, sideways: self.sideways * s, turn: self.turn * s }
    }

    fn plus(self, o: Twist) -> Twist {
        Twist { forward: self.forward + o.forward, sideways: self.sideways + o.sideways, turn: self.turn + o.turn }
    }

    fn minus(self, o: Twist) -> Twist {
        self.plus(o.scaled(-1.0))
    }

    fn is_finite(&self) -> bool {
        self.forward.is_finite() && self.sideways.is_finite() && self.turn.is_finite()
    }
}

/// From `time` s on, the commanded velocity is `twist` (reached over the spec's ramp time).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityChange {
    pub time: f64,
    pub twist: Twist,
}

/// A posture change during the walk: X_HB goes from its start value to `goal` along a path of
/// `duration` s beginning at `start_time` s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Posture {
    /// the body in the heading frame at the end of the change
    pub goal: Pose,
    pub start_time: f64,
    pub duration: f64,
    pub profile: Profile,
    pub rotation: crate::trajectory::RotationInterp,
}

/// Everything a walk is planned from.
#[derive(Debug, Clone, Copy)]
pub struct WalkSpec<'a> {
    pub gait: GaitPattern,
    /// s, one gait cycle
    pub cycle_time: f64,
    /// m, how high a swinging foot's contact point rises above the ground
    pub step_height: f64,
    /// Hz, the control rate
    pub rate: f64,
    /// s, the commanded walk; a stop cycle follows
    pub duration: f64,
    /// velocity changes, in time order, all at or before `duration - ramp`
    pub commands: &'a [VelocityChange],
    /// s, every velocity change (and the stop at the end) is blended over this time
    pub ramp: f64,
    /// the body at t = 0, standing
    pub start: Pose,
    /// footholds at t = 0 (n_legs, W, m), on the flat ground z = 0
    pub footholds: &'a [Vec3],
    pub posture: Option<Posture>,
    /// m, the least distance of the COG's ground projection inside the support polygon
    pub min_margin: f64,
}

/// One stance phase of one leg: on the ground at `p_WF` from `touchdown` to `lift_off` (s).
/// The first phase of each leg starts at 0 (already down), its last ends at infinity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StancePhase {
    pub leg: usize,
    pub touchdown: f64,
    pub lift_off: f64,
    pub p_WF: Vec3,
}

/// The slices `plan` fills, all sized by the spec.
pub struct WalkPlanOut<'o> {
    /// (N) body poses X_WB
    pub poses: &'o mut [Pose],
    /// (N) the heading frame: x, y (m), heading (rad)
    pub heading_frames: &'o mut [[f64; 3]],
    /// (N * n_legs), step-major: leg on the ground
    pub stance: &'o mut [bool],
    /// (phase_capacity): stance phases, grouped by leg, each leg's in time order
    pub phases: &'o mut [StancePhase],
    /// (N) m: stability margin
    pub margins: &'o mut [f64],
}

impl<'a> WalkSpec<'a> {
    /// s: the walk, then a stop cycle in which every group steps once more, the last
    /// swing ending (1 - duty) cycles after it
    pub fn total_time(&self) -> f64 {
        self.duration + self.cycle_time * (1.0 + self.gait.swing_share())
    }

    pub fn times(&self) -> Result<SampleTimes> {
        SampleTimes::new(self.total_time(), self.rate)
    }

    /// N, the number of control instants of the plan.
    pub fn sample_count(&self) -> Result<usize> {
        Ok(self.times()?.len())
    }

    /// Enough room for every stance phase of every leg.
    pub fn phase_capacity(&self, n_legs: usize) -> usize {
        // a valid walk (see `check`) swings for at least two control periods a cycle, so it
        // has fewer gait windows than samples: bounding them by the sample count changes
        // nothing for a valid walk and keeps the storage of an invalid one (a cycle time of
        // 1e-300 s, NaN) within `MAX_SAMPLES` until `plan` refuses it
        let most = self.sample_count().unwrap_or(0) as f64;
        let windows = libm::ceil((self.duration + self.cycle_time) / self.cycle_time);
        let windows = if windows >= 0.0 { windows.min(most) as usize } else { 0 };
        n_legs * (windows + 2)
    }

    fn check(&self, robot: &Robot) -> Result<()> {
        let n = robot.n_legs();
        if self.footholds.len() != n {
            return Err(Error::LengthMismatch { what: "footholds", expected: n, got: self.footholds.len() });
        }
        if self.gait.groups().len() != n {
            return Err(Error::LengthMismatch { what: "gait legs", expected: n, got: self.gait.groups().len() });
        }
        let numbers = [self.cycle_time, self.step_height, self.rate, self.duration, self.ramp, self.min_margin];
        if !numbers.iter().all(|x| x.is_finite())
            || !self.start.is_finite()
            || !self.footholds.iter().flatten().all(|x| x.is_finite())
            || !self.commands.iter().all(|c| c.time.is_finite() && c.twist.is_finite())
        {
            return Err(Error::NonFinite { what: "walk" });
        }
        if self.cycle_time <= 0.0 || self.rate <= 0.0 || self.duration < 0.0 || self.step_height < 0.0 || self.ramp <= 0.0 {
            return Err(Error::InvalidWalk {
                what: "cycle time, rate and ramp must be positive, duration and step height not negative",
            });
        }
        if self.gait.swing_share() * self.cycle_time * self.rate < 2.0 {
            return Err(Error::InvalidWalk { what: "a swing must last at least two control periods" });
        }
        if self.commands.windows(2).any(|w| w[1].time < w[0].time)
            || self.commands.iter().any(|c| c.time < 0.0 || c.time > self.duration - self.ramp + 1e-9)
        {
            return Err(Error::InvalidWalk { what: "velocity changes must be in time order, from 0 to duration - ramp" });
        }
        if self.footholds.iter().any(|f| f.z.abs() > 1e-6) {
            return Err(Error::InvalidWalk { what: "walking plans footholds on the flat ground z = 0" });
        }
        if let Some(p) = &self.posture {
            if !p.goal.is_finite() || !p.start_time.is_finite() || !(p.duration > 0.0) || p.start_time < 0.0 {
                return Err(Error::InvalidWalk { what: "a posture change needs a finite goal, a start >= 0 and a duration > 0" });
            }
        }
        Ok(())
    }

    /// The commanded velocity at `t`: every change blended in by a minimum-jerk step over
    /// `ramp`, and blended out to rest over the last `ramp` before `duration`.
    pub fn twist_at(&self, t: f64) -> Twist {
        let step = |t0: f64| Profile::MinJerk.s((t - t0) / self.ramp);
        let mut v = Twist::default();
        let mut previous = Twist::default();
        for c in self.commands {
            v = v.plus(c.twist.minus(previous).scaled(step(c.time)));
            previous = c.twist;
        }
        v.minus(previous.scaled(step(self.duration - self.ramp)))
    }
}

/// Solves a planned walk (`poses`, `phases` as `plan` wrote them for `spec`) with
/// `correction`, control instant by control instant, and checks it: every step as
/// `WalkSolver::step` (reach, contact, joint limits) and every joint's speed between two
/// instants, |q_k - q_(k-1)| / (t_k - t_(k-1)), against `max_joint_speed` rad/s (infinity:
/// no speed check). Writes the angles into `q_out` ((N * n_legs), step-major) when given.
/// `plan_walk` runs this for each correction it is asked to check, so that a plan it accepts
/// solves; the error names the step, whose time is `spec.times()?.get(step)`.
pub fn solve_checked(
    robot: &Robot,
    spec: &WalkSpec<'_>,
    poses: &[Pose],
    phases: &[StancePhase],
    correction: Correction,
    max_joint_speed: f64,
    mut q_out: Option<&mut [JointAngles]>,
) -> core::result::Result<(), StepError> {
    let at0 = |error: Error| StepError { step: 0, error };
    if max_joint_speed.is_nan() || !(max_joint_speed > 0.0) {
        return Err(at0(Error::InvalidWalk { what: "the joint speed limit must be > 0" }));
    }
    let n = robot.n_legs();
    if let Some(q) = q_out.as_deref() {
        if q.len() != poses.len() * n {
            return Err(at0(Error::LengthMismatch { what: "walk joint output", expected: poses.len() * n, got: q.len() }));
        }
    }
    let times = spec.times().map_err(at0)?;
    let mut solver = WalkSolver::new(robot, spec, poses, phases, correction).map_err(at0)?;
    let mut q = [[0.0; 3]; MAX_LEGS];
    let mut q_prev = [[0.0; 3]; MAX_LEGS];
    for k in 0..poses.len() {
        let at = |error: Error| StepError { step: k, error };
        solver.step(&mut q[..n]).map_err(at)?;
        if k > 0 {
            let dt = times.get(k) - times.get(k - 1);
            for i in 0..n {
                for (j, joint) in Joint::ALL.into_iter().enumerate() {
                    let speed_rad_s = (q[i][j] - q_prev[i][j]).abs() / dt;
                    if speed_rad_s > max_joint_speed {
                        return Err(at(Error::JointSpeed { leg: i, joint, speed_rad_s, max_rad_s: max_joint_speed }));
                    }
                }
            }
        }
        if let Some(out) = q_out.as_deref_mut() {
            out[k * n..(k + 1) * n].copy_from_slice(&q[..n]);
        }
        q_prev = q;
    }
    Ok(())
}

/// s: phase times are sums of cycle fractions, so a touchdown and the next group's lift-off
/// that fall on the same instant may differ by round-off; times closer than this are equal
const PHASE_TIME_TOLERANCE_S: f64 = 1e-9;

/// Whether a phase change at `event` s has happened by the control instant `t` s.
#[inline]
fn reached(t: f64, event: f64) -> bool {
    t >= event - PHASE_TIME_TOLERANCE_S
}

/// The heading frame of a pose: (x, y) of its origin and the heading (yaw) of its x axis.
fn heading_frame(X: &Pose) -> [f64; 3] {
    [X.position.x, X.position.y, atan2(X.rotation[(1, 0)], X.rotation[(0, 0)])]
}

fn heading_pose(h: &[f64; 3]) -> Pose {
    Pose::new(rot_z(h[2]), Vec3::new(h[0], h[1], 0.0))
}

/// Plans the walk into `out`; returns the number of stance phases written.
/// Refuses a plan whose stability margin falls below `spec.min_margin` (`Error::Unstable`).
pub fn plan(robot: &Robot, spec: &WalkSpec<'_>, out: WalkPlanOut<'_>) -> Result<usize> {
    spec.check(robot)?;
    let n = robot.n_legs();
    let times = spec.times()?;
    let n_steps = times.len();
    if out.poses.len() != n_steps || out.heading_frames.len() != n_steps || out.margins.len() != n_steps {
        return Err(Error::LengthMismatch { what: "walk samples", expected: n_steps, got: out.poses.len() });
    }
    if out.stance.len() != n_steps * n {
        return Err(Error::LengthMismatch { what: "stance mask", expected: n_steps * n, got: out.stance.len() });
    }
    if out.phases.len() < spec.phase_capacity(n) {
        return Err(Error::LengthMismatch { what: "stance phases", expected: spec.phase_capacity(n), got: out.phases.len() });
    }

    // the heading frame: the twist integrated by the midpoint rule (second order)
    let h0 = heading_frame(&spec.start);
    let X_WH0 = heading_pose(&h0);
    let X_HB0 = Pose::new(X_WH0.rotation.tr_mul(&spec.start.rotation), X_WH0.inverse_transform_point(&spec.start.position));
    let posture = match &spec.posture {
        Some(p) => Some((PosePath::new(X_HB0, p.goal, p.duration, p.profile, p.rotation)?, p.start_time)),
        None => None,
    };
    let mut h = h0;
    for k in 0..n_steps {
        let t = times.get(k);
        if k > 0 {
            let t_prev = times.get(k - 1);
            let dt = t - t_prev;
            let v = spec.twist_at(0.5 * (t + t_prev));
            let heading_mid = h[2] + 0.5 * v.turn * dt;
            let (s, c) = (sin(heading_mid), cos(heading_mid));
            h = [
                h[0] + (c * v.forward - s * v.sideways) * dt,
                h[1] + (s * v.forward + c * v.sideways) * dt,
                h[2] + v.turn * dt,
            ];
        }
        out.heading_frames[k] = h;
        let X_HB = match &posture {
            Some((path, t0)) => path.at(t - t0),
            None => X_HB0,
        };
        let X_WH = heading_pose(&h);
        out.poses[k] = Pose::new(X_WH.rotation * X_HB.rotation, X_WH.transform_point(&X_HB.position));
    }

    // footholds: each swing lands the foot at its nominal place under the body at mid-stance
    let period = spec.cycle_time;
    let swing = spec.gait.swing_share() * period;
    let index_at = |t: f64| (libm::ceil(t * spec.rate - 1e-9).max(0.0) as usize).min(n_steps - 1);
    let mut n_phases = 0;
    for i in 0..n {
        let p_HF = X_WH0.inverse_transform_point(&spec.footholds[i]);
        let mut foothold = spec.footholds[i];
        let mut touchdown = 0.0;
        let mut cycle = 0.0;
        loop {
            let lift_off = (cycle + spec.gait.swing_start(i)) * period;
            cycle += 1.0;
            if lift_off >= spec.duration + period {
                break;
            }
            let next_touchdown = lift_off + swing;
            let k_mid = index_at(next_touchdown + 0.5 * spec.gait.duty() * period);
            let mut next = heading_pose(&out.heading_frames[k_mid]).transform_point(&p_HF);
            next.z = 0.0;
            // in the stop cycle a foot already at its place stays down
            if lift_off >= spec.duration && (next - foothold).norm() < 1e-3 {
                continue;
            }
            out.phases[n_phases] = StancePhase { leg: i, touchdown, lift_off, p_WF: foothold };
            n_phases += 1;
            foothold = next;
            touchdown = next_touchdown;
        }
        out.phases[n_phases] = StancePhase { leg: i, touchdown, lift_off: f64::INFINITY, p_WF: foothold };
        n_phases += 1;
    }
    let phases = &out.phases[..n_phases];

    // stance mask and stability margin at every instant
    let mut current = [0usize; MAX_LEGS]; // each leg's phase index, advanced with time
    for i in 0..n {
        current[i] = phases.iter().position(|p| p.leg == i).unwrap_or(0);
    }
    // the support polygon changes only when a foot lifts off or lands: its hull is kept
    let mut polygon = SupportPolygon::new(&[]);
    let mut support_key = (u32::MAX, [usize::MAX; MAX_LEGS]);
    for k in 0..n_steps {
        let t = times.get(k);
        let mut down_mask = 0u32;
        for i in 0..n {
            while reached(t, phases[current[i]].lift_off) && current[i] + 1 < n_phases && phases[current[i] + 1].leg == i {
                current[i] += 1;
            }
            let p = &phases[current[i]];
            let down = reached(t, p.touchdown) && !reached(t, p.lift_off);
            out.stance[k * n + i] = down;
            down_mask |= (down as u32) << i;
        }
        if (down_mask, current) != support_key {
            let mut support = [[0.0f64; 2]; MAX_LEGS];
            let mut n_support = 0;
            for i in (0..n).filter(|i| down_mask & (1 << i) != 0) {
                let f = phases[current[i]].p_WF;
                support[n_support] = [f.x, f.y];
                n_support += 1;
            }
            polygon = SupportPolygon::new(&support[..n_support]);
            support_key = (down_mask, current);
        }
        let cog = out.poses[k].position;
        out.margins[k] = polygon.margin([cog.x, cog.y]);
        if out.margins[k] < spec.min_margin {
            return Err(Error::Unstable { time_s: t, margin_m: out.margins[k], required_m: spec.min_margin });
        }
    }
    Ok(n_phases)
}

/// Signed distance (m) of `p` inside the convex hull of `points` (negative outside; -inf
/// without points).
pub fn support_margin(points: &[[f64; 2]], p: [f64; 2]) -> f64 {
    SupportPolygon::new(points).margin(p)
}

/// The convex hull of the feet on the ground (counter-clockwise), made once per set of feet,
/// with its edges' inward unit normals, so that a margin costs one dot product per edge.
pub(crate) struct SupportPolygon {
    pub(crate) hull: [[f64; 2]; 2 * MAX_LEGS],
    pub(crate) inward: [[f64; 2]; 2 * MAX_LEGS],
    pub(crate) len: usize,
}

impl SupportPolygon {
    pub(crate) fn new(points: &[[f64; 2]]) -> SupportPolygon {
        let mut hull = [[0.0f64; 2]; 2 * MAX_LEGS];
        let len = convex_hull(points, &mut hull);
        let mut inward = [[0.0f64; 2]; 2 * MAX_LEGS];
        if len >= 3 {
            for e in 0..len {
                let (a, b) = (hull[e], hull[(e + 1) % len]);
                let length = hypot(b[0] - a[0], b[1] - a[1]);
                // counter-clockwise: the interior is on the left of every edge
                inward[e] = [-(b[1] - a[1]) / length, (b[0] - a[0]) / length];
            }
        }
        SupportPolygon { hull, inward, len }
    }

    /// signed distance of `p` inside the polygon, m
    pub(crate) fn margin(&self, p: [f64; 2]) -> f64 {
        let hull = &self.hull[..self.len];
        match self.len {
            0 => f64::NEG_INFINITY,
            1 => -hypot(p[0] - hull[0][0], p[1] - hull[0][1]),
            2 => -segment_distance(p, hull[0], hull[1]),
            m => {
                let inside = (0..m)
                    .map(|e| self.inward[e][0] * (p[0] - hull[e][0]) + self.inward[e][1] * (p[1] - hull[e][1]))
                    .fold(f64::INFINITY, f64::min);
                if inside >= 0.0 {
                    return inside;
                }
                // outside: the distance to the nearest edge
                -(0..m).map(|e| segment_distance(p, hull[e], hull[(e + 1) % m])).fold(f64::INFINITY, f64::min)
            }
        }
    }
}

fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let len2 = ex * ex + ey * ey;
    let s = if len2 > 0.0 { (((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2).clamp(0.0, 1.0) } else { 0.0 };
    hypot(p[0] - a[0] - s * ex, p[1] - a[1] - s * ey)
}

/// Andrew's monotone chain: the convex hull of `points`, counter-clockwise, into `hull`;
/// returns its number of vertices (collinear points dropped).
fn convex_hull(points: &[[f64; 2]], hull: &mut [[f64; 2]]) -> usize {
    let mut sorted = [[0.0f64; 2]; MAX_LEGS];
    let n = points.len().min(MAX_LEGS);
    sorted[..n].copy_from_slice(&points[..n]);
    let sorted = &mut sorted[..n];
    sorted.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    if n < 3 {
        // two equal points are one
        let m = if n == 2 && sorted[0] == sorted[1] { 1 } else { n };
        hull[..m].copy_from_slice(&sorted[..m]);
        return m;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut m = 0;
    for pass in 0..2 {
        let start = m;
        for j in 0..n {
            let p = if pass == 0 { sorted[j] } else { sorted[n - 1 - j] };
            while m >= start + 2 && cross(hull[m - 2], hull[m - 1], p) <= 0.0 {
                m -= 1;
            }
            hull[m] = p;
            m += 1;
        }
        m -= 1; // the last point of a chain is the first of the other
    }
    m
}

/// The shape of the swing path `swing_point`, in shares of the swing (tau in [0, 1]).
pub mod swing_profile {
    /// where the foot is highest: it rises over the first half and descends over the second
    pub const PEAK: f64 = 0.5;
}

/// The swing path of a foot's reference point (its contact point, or its tip without a
/// correction) from `from` to `to` at swing share `tau` in [0, 1], lifted by `height` (its
/// peak, at tau = `swing_profile::PEAK`).
///
/// Height: the foot leaves the ground with a finite vertical speed (height / PEAK per unit of
/// tau), rises to the peak (a cubic with that start slope and zero slope at the top), and
/// descends to the ground at rest (a cubic Hermite, zero speed at both ends, landing with a
/// finite deceleration). Along the ground: minimum jerk, at rest at both ends. The servos'
/// sag holds a stance foot pressed into the ground and a swinging foot lower than planned
/// (about 0.3 mm on the default robot at kp 200): the former profile, 64 tau^3 (1 - tau)^3,
/// rose and landed so slowly that a foot stayed loaded 20-40 ms after the planned lift-off
/// and touched 30-40 ms early, moving along the ground meanwhile; this one clears a 0.3 mm
/// sag of a 15 mm step within 1 % of the swing and meets it in the last 5 %, when the
/// foot has less than 0.1 % of its step left to go. Position and velocity are continuous
/// over the swing (the vertical speed steps up at lift-off, from a stance at rest); its
/// horizontal velocity is zero at both ends, its vertical velocity zero at touchdown; its
/// fastest vertical speed, 3 height per swing time, is below the former profile's 3.44.
pub fn swing_point(from: &Vec3, to: &Vec3, height: f64, tau: f64) -> Vec3 {
    use swing_profile::PEAK;
    let tau = tau.clamp(0.0, 1.0);
    let lift = if tau <= PEAK {
        // z(0) = 0, z'(0) = 1, z(1) = 1, z'(1) = 0 in u: 3u^2 - 2u^3 + u (1 - u)^2
        let u = tau / PEAK;
        u + u * u - u * u * u
    } else {
        let u = (tau - PEAK) / (1.0 - PEAK);
        1.0 - 3.0 * u * u + 2.0 * u * u * u
    };
    from + (to - from) * Profile::MinJerk.s(tau) + Vec3::z() * (height * lift)
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum LegMode {
    /// on the ground, in `phases[phase]`; the rolling contact if the correction rolls, and how
    /// far its centre moved in the last step (the next step's first guess moves it as far)
    Stance { phase: usize, contact: Option<FootContact>, centre_step: Vec3 },
    /// in the air towards `phases[phase]`, the reference point going `from` -> `to`
    Swing { phase: usize, from: Vec3, to: Vec3, lift_off: f64 },
}

/// Steps through a planned walk, one control instant at a time, with one correction.
pub struct WalkSolver<'a> {
    robot: &'a Robot,
    correction: Correction,
    poses: &'a [Pose],
    times: SampleTimes,
    rate: f64,
    phases: &'a [StancePhase],
    step_height: f64,
    modes: [LegMode; MAX_LEGS],
    /// the joint angles and pose index of each leg's last step
    last_q: [JointAngles; MAX_LEGS],
    next_step: usize,
    convergence: Convergence,
}

impl<'a> WalkSolver<'a> {
    /// `poses` and `phases` as `plan` wrote them for `spec`.
    pub fn new(
        robot: &'a Robot,
        spec: &WalkSpec<'_>,
        poses: &'a [Pose],
        phases: &'a [StancePhase],
        correction: Correction,
    ) -> Result<WalkSolver<'a>> {
        let times = spec.times()?;
        if poses.len() != times.len() {
            return Err(Error::LengthMismatch { what: "walk poses", expected: times.len(), got: poses.len() });
        }
        let mut modes = [LegMode::Stance { phase: 0, contact: None, centre_step: Vec3::zeros() }; MAX_LEGS];
        for (i, mode) in modes.iter_mut().enumerate().take(robot.n_legs()) {
            let phase = phases
                .iter()
                .position(|p| p.leg == i)
                .ok_or(Error::InvalidWalk { what: "a leg has no stance phase" })?;
            *mode = LegMode::Stance { phase, contact: None, centre_step: Vec3::zeros() };
        }
        Ok(WalkSolver {
            robot,
            correction,
            poses,
            times,
            rate: spec.rate,
            phases,
            step_height: spec.step_height,
            modes,
            last_q: [[0.0; 3]; MAX_LEGS],
            next_step: 0,
            convergence: Convergence::default(),
        })
    }

    /// The correction actually applied: a point foot makes every correction `none`.
    fn rolls(&self) -> bool {
        self.correction == Correction::Rolling && self.robot.foot().radius() > 0.0
    }

    fn corrected(&self) -> bool {
        self.correction != Correction::None && self.robot.foot().radius() > 0.0
    }

    /// The joint angles at the next control instant (n_legs, rad). Steps must come in order.
    pub fn step(&mut self, q_out: &mut [JointAngles]) -> Result<()> {
        let n = self.robot.n_legs();
        if q_out.len() != n {
            return Err(Error::LengthMismatch { what: "joint output", expected: n, got: q_out.len() });
        }
        let k = self.next_step;
        if k >= self.poses.len() {
            return Err(Error::InvalidWalk { what: "stepped past the end of the walk" });
        }
        let t = self.times.get(k);
        let X_WB = self.poses[k];
        if self.rolls() && k > 0 {
            // the stance legs roll from the last instant's contacts: the same small-step bound
            // as `RollingState::step`
            check_rolling_step(&self.poses[k - 1], &X_WB)?;
        }
        for i in 0..n {
            q_out[i] = self.step_leg(i, k, t, &X_WB)?;
            self.last_q[i] = q_out[i];
        }
        self.next_step += 1;
        Ok(())
    }

    fn step_leg(&mut self, i: usize, k: usize, t: f64, X_WB: &Pose) -> Result<JointAngles> {
        let leg = &self.robot.legs()[i];
        let radius = self.robot.foot().radius();
        let plane = GroundPlane::FLAT;
        // a leg whose group lifts off at t = 0 has no step of its own yet: where it stands then
        if k == 0 {
            self.last_q[i] = self.stance_angles(i, X_WB)?;
        }
        // phase changes due at this instant
        loop {
            match self.modes[i] {
                LegMode::Stance { phase, .. } if reached(t, self.phases[phase].lift_off) => {
                    let from = self.reference_point(i, k.saturating_sub(1));
                    let to = self.touchdown_point(i, phase + 1)?;
                    let lift_off = self.phases[phase].lift_off;
                    self.modes[i] = LegMode::Swing { phase: phase + 1, from, to, lift_off };
                }
                LegMode::Swing { phase, .. } if reached(t, self.phases[phase].touchdown) => {
                    self.modes[i] = LegMode::Stance { phase, contact: None, centre_step: Vec3::zeros() };
                }
                _ => break,
            }
        }
        let placement = LegPlacement::new(leg, X_WB);
        let q = match self.modes[i] {
            LegMode::Stance { phase, contact, centre_step } => {
                let p_WF = self.phases[phase].p_WF;
                if self.rolls() {
                    // a new contact at touchdown (A0 = F), rolled from there until lift-off
                    let next = match contact {
                        None => rolling_start(leg, i, radius, &placement, &p_WF, &plane)?,
                        Some(previous) => rolling_step_from(
                            leg,
                            i,
                            &self.robot.foot(),
                            &placement,
                            &plane,
                            &previous,
                            &(previous.p_WC + centre_step),
                            &self.convergence,
                        )?,
                    };
                    let centre_step = contact.map_or(Vec3::zeros(), |previous| next.p_WC - previous.p_WC);
                    self.modes[i] = LegMode::Stance { phase, contact: Some(next), centre_step };
                    next.q
                } else {
                    return self.robot.solve_leg(i, X_WB, &p_WF, &plane, self.correction);
                }
            }
            LegMode::Swing { phase, from, to, lift_off } => {
                let tau = (t - lift_off) / (self.phases[phase].touchdown - lift_off);
                let p_W = swing_point(&from, &to, self.step_height, tau);
                // corrected: the sphere's lowest point on the path; else the tip
                let (target, s) = if self.corrected() {
                    (p_W + plane.normal * radius, leg.tibia_length - radius)
                } else {
                    (p_W, leg.tibia_length)
                };
                leg.inverse(i, &placement.to_leg(&target), s)?
            }
        };
        leg.check_limits(i, &q)?;
        Ok(q)
    }

    /// The stance joint angles of leg `i` at the start (for a leg that lifts off at once).
    fn stance_angles(&self, i: usize, X_WB: &Pose) -> Result<JointAngles> {
        let LegMode::Stance { phase, .. } = self.modes[i] else {
            return Err(Error::InvalidWalk { what: "a leg starts in the air" });
        };
        let p_WF = self.phases[phase].p_WF;
        if self.rolls() {
            let leg = &self.robot.legs()[i];
            let placement = LegPlacement::new(leg, X_WB);
            Ok(rolling_start(leg, i, self.robot.foot().radius(), &placement, &p_WF, &GroundPlane::FLAT)?.q)
        } else {
            self.robot.solve_leg(i, X_WB, &p_WF, &GroundPlane::FLAT, self.correction)
        }
    }

    /// Where the foot's reference point is after step `k`: its contact point (round-foot
    /// corrections) or its tip.
    fn reference_point(&self, i: usize, k: usize) -> Vec3 {
        let leg = &self.robot.legs()[i];
        let radius = self.robot.foot().radius();
        let placement = LegPlacement::new(leg, &self.poses[k]);
        if self.corrected() {
            placement.to_world(&leg.point_on_tibia(&self.last_q[i], leg.tibia_length - radius)) - Vec3::z() * radius
        } else {
            placement.to_world(&leg.point_on_tibia(&self.last_q[i], leg.tibia_length))
        }
    }

    /// Where the reference point must be at the touchdown of `phases[phase]` for the stance
    /// that follows to start without a jump: the foothold (tip, or a rolling contact's
    /// start), or the contact point the stateless correction computes there.
    fn touchdown_point(&self, i: usize, phase: usize) -> Result<Vec3> {
        let p = self.phases.get(phase).filter(|p| p.leg == i).ok_or(Error::InvalidWalk { what: "a swing has no touchdown" })?;
        if !self.corrected() || self.rolls() {
            return Ok(p.p_WF);
        }
        let k = (libm::ceil(p.touchdown * self.rate - 1e-9).max(0.0) as usize).min(self.poses.len() - 1);
        let X_WB = &self.poses[k];
        let q = self.robot.solve_leg(i, X_WB, &p.p_WF, &GroundPlane::FLAT, self.correction)?;
        let leg = &self.robot.legs()[i];
        let radius = self.robot.foot().radius();
        let centre = LegPlacement::new(leg, X_WB).to_world(&leg.point_on_tibia(&q, leg.tibia_length - radius));
        Ok(centre - Vec3::z() * radius)
    }

}
