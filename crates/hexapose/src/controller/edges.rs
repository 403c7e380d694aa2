//! A step's edge the feet have seen, and the footholds kept off it: a foot that lifted off on
//! a step's top and landed below it (a fall steeper than `EDGE_GRADE`, by more than
//! `EDGE_DROP`) crossed an edge somewhere along its line; taken as straight across that line
//! (a kerb), the edge lies in a band along it, narrowed by every foot that crosses it next.
//! A swing's foothold within a foot's radius plus `EDGE_MARGIN` of that band goes to the
//! nearer side of it (`Controller::off_edge`).
//!
//! A swing that met a step's face (`faces`) and landed on its top, `EDGE_DROP` or more above
//! its lift-off, saw the face where it met it: a band too (`EdgeBand::climbed`), footholds
//! kept off it the same way, and a foothold beyond it from a lift-off short of it planned on
//! the top (`Controller::on_top`: the lift-off's height plus the rise the climbing foot saw),
//! not at the lower ground's height its gradient carries. An edge stepped off is such a face
//! seen from below: a foothold from below it back on its top's side is planned on the top
//! (the lift-off's height plus the drop seen, `EdgeBand::drop`). A new band is narrowed by
//! every foot that stood at its step's start, those lifting off in it too. A band's normal is
//! the body's way where the foot's line is near it (`square_to`), and a face climbed keeps the
//! band its other side saw beside the latest (`edge_bands`).
//!
//! Why: walking down the 4 cm step, the ripple's front left foot landed right on its edge
//! (contact x -0.350, the edge), slid off it at 16.75 s while its neighbours swung, the body
//! pitched 1.19 deg and that foot carried nothing for 1.6 s; nothing kept a foothold off an
//! edge its neighbours had already crossed. Up the 4 cm step, the wave's right middle foot
//! (foothold at the face, at the lower ground's height) was caught on the step's edge, rose
//! over it with 3 cm of swing above a foothold 4 cm below the top, met the edge twice and
//! landed on it (13.6 s, roll 0.58 deg).

use crate::body::MAX_LEGS;
use crate::math::sqrt;
use crate::rotation::Vec3;

use super::footholds::{foothold_height, MAX_FALLING_GRADE};
use super::refusal::{StepRefusal, StepRefusalReason};
use super::types::{ByFace, LegMode};
use super::Controller;

/// m: the least fall from a lift-off to the landing that says the foot stepped off an edge,
/// and the least climb that says it climbed a face (below it, the unevenness of a ground
/// walked on, the servos' lag, or a step low enough to slide off). Until session 14 2.5 cm:
/// the 2 cm step was no edge, and feet landed on its corner and slid off it (the tripod up it
/// with the hardware-like sensor and `landing_share` 0.5: the rear feet landed 7 mm past the
/// edge, carried nothing for 60 ms while their tripod stood, the body rolled 1.0 deg, then
/// pitched 1.0). At 1.5 cm over the terrain table (docs/controller.md, session 14) every cell
/// is levelled (65 -> 66 of 66: the tripod's stones 0.72 -> 0.19 deg, the 2 cm steps up
/// 0.24-0.39 -> 0.16-0.18, the 15 deg ramps down 0.31-0.36 -> 0.18-0.26), the tripod's 2 cm
/// step down a little worse (0.16 -> 0.20, hardware-like 0.19 -> 0.29); at 1 cm (tried before)
/// that step down 0.32.
pub(super) const EDGE_DROP: f64 = 0.015;

/// dz per m: the least fall of a foot's line from its lift-off to its landing (by `EDGE_DROP` or
/// more) that says it stepped off an edge. Below `MAX_FALLING_GRADE` (above which the ground's
/// slope is no longer carried on to the next foothold): walking down the 2 cm step the ripple's
/// lines fell 1.6-1.9 cm over its 6.4 cm stride (0.25-0.29; the drop seen less than the step's,
/// W tilting with the body), no band was made, and its middle and front feet landed on the
/// edge's corner and slid off it (0.67 / 0.72 deg, the only cells of the terrain table not
/// levelled, session 15). At 0.2 a 15 deg ramp's line (0.27) may make a band too, which keeps a
/// foothold at most a foot's radius and `EDGE_MARGIN` from where it was: the table's 15 deg
/// ramps are the same to the printed digit
pub(super) const EDGE_GRADE: f64 = 0.2;

/// m: how much further than the foot's radius a foothold is kept from the band the edge lies in
pub(super) const EDGE_MARGIN: f64 = 0.005;

/// m: a foothold short of a climbed face by less than this (along the band's normal, from its
/// near side) lands on the default path, not the vertical one (`Controller::by_face`): the band's
/// normal is one climbing foot's line, and the wave's front right foot's (drifting 9 mm sideways
/// over its 8.7 cm step) slanted it 5.6 deg, 3.6 cm across the 37 cm to the feet of the other
/// side: the middle foot's foothold, kept its 1.5 cm off that band, came down straight beside the
/// real face, on its edge (landing_share 0.5: the right side lifted off its feet for 0.3 s,
/// 1.2 deg of roll)
pub(super) const FACE_NEAR: f64 = 0.03;

/// m: a point this close to a side of a widened band is on that side (`kept_off_beside`)
const ON_SIDE: f64 = 1e-9;

/// the least cosine between two feet's lines for the second to narrow the first's band (the
/// same edge); below it, the second's band replaces it (another edge)
pub(super) const SAME_EDGE_COS: f64 = 0.94;

/// the least cosine between a foot's line and the body's way for the way to be its band's
/// normal (`square_to`; 26 deg)
const WALKED_COS: f64 = 0.9;

/// m/s: the least speed of the body for its way to be a band's normal (`walked_W`)
const WALKING_MPS: f64 = 0.005;

/// Where an edge lies: across the unit direction `normal_W` (W, xy: from the top towards the
/// ground below), between `top` and `below` along it (m, from W's origin).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct EdgeBand {
    pub normal_W: [f64; 2],
    pub top: f64,
    pub below: f64,
    /// m: how much higher than its lift-off the foot that climbed the face landed (the step's
    /// height as the feet saw it, at least `EDGE_DROP`; 0 for an edge stepped off): `rises`
    pub rise: f64,
    /// m: how much lower than its lift-off the foot that stepped off the edge landed (0 for a
    /// face climbed): the top's height above the ground below, for a foothold back up on it
    /// (`on_top`)
    pub drop: f64,
}

/// The normal of a band whose foot's line is the unit `line` (W, xy): the body's way `walked`
/// (W, unit) where the line is within `WALKED_COS` of it, else the line. Both take the edge as
/// square to the walk (a kerb); a foot's line of a few cm is slanted 2-5 deg by a few mm
/// sideways at its landing, 1.3-3 cm across the robot's 37 cm (`edge_bands`).
fn square_to(walked: Option<[f64; 2]>, line: [f64; 2]) -> [f64; 2] {
    match walked {
        Some(way) if line[0] * way[0] + line[1] * way[1] >= WALKED_COS => way,
        _ => line,
    }
}

impl EdgeBand {
    /// A step's face a foot climbed (`top` then the near side, the lower ground's, and `below`
    /// the far one, the top's), not an edge it stepped off.
    #[inline]
    pub(super) fn rises(&self) -> bool {
        self.rise > 0.0
    }

    /// The band a foot's line from its lift-off `from` to its landing `to` (W) says an edge
    /// lies in, for a foot of radius `radius`: None if the line is no step down. The edge is
    /// beyond the lift-off's contact and short of the landing's by the foot's radius (the foot
    /// came down the last of its swing nearly straight, past the top's height there). The
    /// normal: `square_to` the body's way `walked`.
    pub(super) fn seen(from: &Vec3, to: &Vec3, radius: f64, walked: Option<[f64; 2]>) -> Option<EdgeBand> {
        let (dx, dy) = (to.x - from.x, to.y - from.y);
        let d = sqrt(dx * dx + dy * dy);
        let fall = from.z - to.z;
        // (written so that a contact that is not a number is no edge)
        if !(d >= 1e-2 && fall >= EDGE_DROP && fall >= EDGE_GRADE * d) {
            return None;
        }
        let n = square_to(walked, [dx / d, dy / d]);
        let top = from.x * n[0] + from.y * n[1];
        let below = (to.x * n[0] + to.y * n[1] - radius).max(top);
        Some(EdgeBand { normal_W: n, top, below, rise: 0.0, drop: fall })
    }

    /// The band a step's face lies in, seen by a foot that lifted off at `from` and landed at
    /// `to` (W) at least `EDGE_DROP` higher (on the step's top), its swing having met the face
    /// at `met` (where it last rose from: its foot's front on the face or on the top's edge),
    /// or, with no face met (its foothold was planned on the top), a climb as steep as a step
    /// down's fall (`MAX_FALLING_GRADE`): None else. The face is across the line from `from`
    /// to `to`, beyond the lift-off's contact by the foot's radius (the foot stood below,
    /// short of it) and short of the met point (or, without one, the landing's contact).
    /// Along the line, `top` is then the band's near side and `below` its far one (`rises`).
    /// With a face met the line's grade says nothing: the wave's 13 cm stride climbs the 4 cm
    /// step at a grade of 0.25, a 15 deg ramp's.
    /// The normal: `square_to` the body's way `walked`.
    pub(super) fn climbed(from: &Vec3, met: Option<&Vec3>, to: &Vec3, radius: f64, walked: Option<[f64; 2]>) -> Option<EdgeBand> {
        let (dx, dy) = (to.x - from.x, to.y - from.y);
        let d = sqrt(dx * dx + dy * dy);
        let rise = to.z - from.z;
        // (written so that a contact that is not a number is no face)
        if !(d >= 1e-2 && rise >= EDGE_DROP) {
            return None;
        }
        let n = square_to(walked, [dx / d, dy / d]);
        let top = from.x * n[0] + from.y * n[1] + radius;
        match met {
            Some(met) if met.x.is_finite() && met.y.is_finite() => {
                // (a swing that met the face again over its top rose last from there: the face
                // is short of it, beyond the lift-off)
                let below = (met.x * n[0] + met.y * n[1]).max(top);
                Some(EdgeBand { normal_W: n, top, below, rise, drop: 0.0 })
            }
            // no face met on the way (its foothold was planned on the top): a climb as steep
            // as a step down's fall says where the face lies, beyond the lift-off's contact by
            // the foot's radius and short of the landing's
            None if rise >= MAX_FALLING_GRADE * d => {
                let below = (to.x * n[0] + to.y * n[1]).max(top);
                Some(EdgeBand { normal_W: n, top, below, rise, drop: 0.0 })
            }
            _ => None,
        }
    }

    /// This band narrowed by `other` where both say the same edge (lines within
    /// `SAME_EDGE_COS`, bands that overlap); `other` where they do not.
    pub(super) fn narrowed(&self, other: &EdgeBand) -> EdgeBand {
        let [a, b] = self.normal_W;
        let [c, d] = other.normal_W;
        if a * c + b * d < SAME_EDGE_COS || self.rises() != other.rises() {
            return *other;
        }
        // `other`'s band along this normal (the feet's lines nearly parallel)
        let (top, below) = (self.top.max(other.top), self.below.min(other.below));
        if top > below {
            return *other;
        }
        EdgeBand { normal_W: self.normal_W, top, below, rise: self.rise, drop: self.drop }
    }

    /// Foothold `p` (W) of a swing from `from`: where this band is a face's (`rises`), `from`
    /// short of it and `p` beyond it, at least `from`'s height plus `rise`; where it is an edge
    /// stepped off (`drop`), `from` below it and `p` back on its top's side, at least `from`'s
    /// height plus `drop` (the edge seen from below is a face: the ripple's left rear foot,
    /// standing after its walk up the 4 cm step, stepped home off the top, and its next home
    /// step back over the edge was planned at the lower ground's height, its 4 cm top more than
    /// `FOUND_MOST` above that plan: it struck the face at 50 N and the walk stopped
    /// `unloaded`); else `p`.
    pub(super) fn on_top(&self, from: &Vec3, p: Vec3) -> Vec3 {
        let [nx, ny] = self.normal_W;
        let (s_from, s_p) = (from.x * nx + from.y * ny, p.x * nx + p.y * ny);
        if self.rises() && s_from < self.top && s_p > self.below {
            Vec3::new(p.x, p.y, p.z.max(from.z + self.rise))
        } else if self.drop > 0.0 && s_from > self.below && s_p < self.top {
            Vec3::new(p.x, p.y, p.z.max(from.z + self.drop))
        } else {
            p
        }
    }

    /// `p` (W) moved along the normal to a side of this band widened by `keep` m, if it is
    /// within it (else `p`): to the side `beside` (W) is on where that is off the widened band (a
    /// swing's foothold as its lift-off planned it), else to the nearer side.
    pub(super) fn kept_off_beside(&self, p: Vec3, keep: f64, beside: Option<&Vec3>) -> Vec3 {
        let [nx, ny] = self.normal_W;
        let s = p.x * nx + p.y * ny;
        let (lo, hi) = (self.top - keep, self.below + keep);
        if !(s > lo && s < hi) {
            return p;
        }
        // (a foothold kept to a side lies on it to rounding: within `ON_SIDE` of it counts)
        let side = beside.map(|b| b.x * nx + b.y * ny).filter(|&b| !(b > lo + ON_SIDE && b < hi - ON_SIDE));
        let to = match side {
            Some(b) if b <= lo + ON_SIDE => lo,
            Some(_) => hi,
            None if s - lo < hi - s => lo,
            None => hi,
        };
        Vec3::new(p.x + (to - s) * nx, p.y + (to - s) * ny, p.z)
    }
}

impl Controller {
    /// Foot `i` lifted off at `from` and landed at `to` (W), the legs now in `modes`, its swing
    /// risen from a step's face at `face`: `note_edge` with the other feet's contacts that stood
    /// at this step's start (a foot lifting off in this step stood where it was until now: up
    /// the 4 cm step the tripod's left front foot, 3.3 cm short of the face, lifted off as its
    /// right front neighbour landed on the top, and left the band's near side at that
    /// neighbour's lift-off, 1.7 cm behind it: its foothold was not put on the top, and it struck
    /// the face).
    pub(super) fn note_landing_edge(&mut self, i: usize, from: &Vec3, to: &Vec3, modes: &[LegMode; MAX_LEGS], face: Option<Vec3>) {
        let mut stood = [Vec3::zeros(); MAX_LEGS];
        let mut k = 0;
        for (j, mode) in modes[..self.config.robot.n_legs()].iter().enumerate() {
            if j != i && (matches!(mode, LegMode::Stance { .. }) || matches!(self.legs[j], LegMode::Stance { .. })) {
                stood[k] = self.state.contacts[j];
                k += 1;
            }
        }
        self.note_edge(from, to, &stood[..k], face);
    }

    /// A step down refused (`TooDeep`): the edge its foot searched past, from where it lifted
    /// off to where its search ended (W), noted as an edge stepped off is (`note_edge`): the
    /// footholds after it, and a foot left on it (`step_off_refused_edge`), are kept off it.
    /// Not narrowed by the feet standing (`note_edge`'s `stood`): the foot a refusal leaves on
    /// the edge's corner stands on the top's height, a few mm past the edge, and would say the
    /// edge is beyond it (the ripple off the 7 cm step: its controller's contact 6 mm past the
    /// edge, 1.6 mm low; it stepped 6 mm in, and stood there with its foot over the edge).
    pub(super) fn note_refused_edge(&mut self, r: &StepRefusal) {
        if let (Some(from), StepRefusalReason::TooDeep { .. }) = (self.lifted_from[r.leg], r.reason) {
            self.note_edge(&from, &r.at_W, &[], None);
        }
    }

    /// The unit direction (W, xy) the body is walking in, None while it walks slower than
    /// `WALKING_MPS` (turning on the spot, or standing).
    fn walked_W(&self) -> Option<[f64; 2]> {
        let (f, s) = (self.twist[0].value, self.twist[1].value);
        let (c, h) = (self.heading.cos, self.heading.sin);
        let (x, y) = (c * f - h * s, h * f + c * s);
        let v = sqrt(x * x + y * y);
        (v >= WALKING_MPS).then(|| [x / v, y / v])
    }

    /// A foot that lifted off at `from` and landed at `to` (W): the edge it stepped off, if it
    /// did, narrows (or replaces) the edge band seen so far.
    /// The band is narrowed too by every foot standing (`stood`, W contacts) on the top
    /// (within `EDGE_DROP` / 2 of the lift-off's height: the edge is beyond it) or below it (more
    /// than `EDGE_DROP` lower: the edge is short of it by the foot's radius).
    /// A swing that met a step's face at `face` (the point it rose from) and landed on its top
    /// (`EdgeBand::climbed`) replaces the band with the face's.
    pub(super) fn note_edge(&mut self, from: &Vec3, to: &Vec3, stood: &[Vec3], face: Option<Vec3>) {
        let (radius, walked) = (self.config.robot.foot().radius(), self.walked_W());
        if let Some(mut band) = EdgeBand::climbed(from, face.as_ref(), to, radius, walked) {
            // the band of the latest foot up, not narrowed by older ones: W drifts from the
            // ground under a walk (2.5 cm in 12 s up the 4 cm step), and a band seen by the
            // front feet put the tripod's rear foot, 12 s later, on the step's edge, planned
            // beyond it; the feet standing now narrow it: one below it (within `EDGE_DROP` / 2
            // of the lift-off's height) has the face beyond it by its radius, one on the top
            // (`EDGE_DROP` or more higher) has it short of it
            for p in stood {
                let s = p.x * band.normal_W[0] + p.y * band.normal_W[1];
                if p.z < from.z + 0.5 * EDGE_DROP && s + radius > band.top && s + radius < band.below {
                    band.top = s + radius;
                } else if p.z > from.z + EDGE_DROP && s > band.top && s < band.below {
                    band.below = s;
                }
            }
            self.edge.note(band, from);
        } else if let Some(seen) = EdgeBand::seen(from, to, radius, walked) {
            let mut band = match self.edge.latest() {
                Some(band) => band.narrowed(&seen),
                None => seen,
            };
            for p in stood {
                let s = p.x * band.normal_W[0] + p.y * band.normal_W[1];
                if p.z > from.z - 0.5 * EDGE_DROP && s > band.top && s < band.below {
                    band.top = s;
                } else if p.z < from.z - EDGE_DROP && s - radius > band.top && s - radius < band.below {
                    band.below = s - radius;
                }
            }
            self.edge.note(band, from);
        }
    }

    /// The height of foothold `p` (W, its height planned from the lift-off `from`) on a
    /// step's top: where the band is a face's (`rises`), `from` short of it and `p` beyond it,
    /// at least `from`'s height plus the step's rise as the climbing foot saw it; where it is an
    /// edge stepped off, `from` below it and `p` back on its top's side, plus the drop seen
    /// (`EdgeBand::on_top`); else `p`'s.
    /// Why: the wave's right middle foot, its foothold kept just beyond the 4 cm step's face
    /// but planned at the lower ground's height, swung into the step's edge (3 cm of swing
    /// over a foothold 4 cm below the top), was caught, and pushed the body 1.2 deg over.
    pub(super) fn on_top(&self, from: &Vec3, p: Vec3) -> Vec3 {
        match self.edge.near(from) {
            Some(band) => band.on_top(from, p),
            None => p,
        }
    }

    /// Where the foothold `p` (W, `sensed_foothold`'s) of a swing from `from` along `grade` lies
    /// against the face a foot climbed (`ByFace`): `Climbs` where it is planned more than the
    /// landing's band (`Controller::landing_band`) above the height its gradient carries (`on_top`: the face
    /// stands across its way, and a path that goes along before it is above the top runs into
    /// the edge: the vertical landing, 125 N on the 4 cm step up); `Short` from short of the face
    /// to within `FACE_NEAR` of it; else `Away` (on a ramp, whatever its slope, the foothold is
    /// the gradient's: no climb).
    pub(super) fn by_face(&self, from: &Vec3, grade: &[f64; 2], p: &Vec3) -> ByFace {
        if p.z - foothold_height(from, grade, p, self.max_graded_rise()) > self.landing_band() {
            return ByFace::Climbs;
        }
        match self.edge.near(from) {
            Some(band) if band.rises() => {
                let [nx, ny] = band.normal_W;
                let (s_from, s_p) = (from.x * nx + from.y * ny, p.x * nx + p.y * ny);
                if s_from < band.top && s_p > band.top - FACE_NEAR && s_p <= band.below {
                    ByFace::Short
                } else {
                    ByFace::Away
                }
            }
            _ => ByFace::Away,
        }
    }

    /// `q` and `p` (W) lie on the same side of the edge seen (of its band's middle), or none is
    /// seen: the ground found at `q` may say the height at `p` (`found`). Why: up the 4 cm step
    /// the wave's middle foot, its foothold below the step beside the face, was planned on the
    /// top from a landing 3 cm away on it, landed on the edge's corner and carried nothing for
    /// 0.82 s.
    pub(super) fn beside_edge(&self, q: &Vec3, p: &Vec3) -> bool {
        match self.edge.near(p) {
            Some(band) => {
                let [nx, ny] = band.normal_W;
                let mid = 0.5 * (band.top + band.below);
                ((q.x * nx + q.y * ny) < mid) == ((p.x * nx + p.y * ny) < mid)
            }
            None => true,
        }
    }

    /// Foothold `p` (W) kept a foot's radius plus `EDGE_MARGIN` off the edge seen (`p` if none).
    pub(super) fn off_edge(&self, p: Vec3) -> Vec3 {
        self.off_edge_beside(p, None)
    }

    /// `off_edge`, kept on the side of the edge `beside` is on (`EdgeBand::kept_off_beside`): a
    /// swing's foothold, which follows the prediction in the air, stays on the side its lift-off
    /// planned it on. Why: walking down the 2 cm step the ripple's front foot was planned beyond
    /// the band; as the command slowed its prediction crossed the band's middle, the side kept
    /// flipped to the top's, and the foothold, following at its bounded speed, was over the edge
    /// when the foot landed: on the edge's corner (x -0.357 for the edge at -0.35), where it
    /// carried 0-14 N by turns and slid off, the body tipping 0.64 deg.
    pub(super) fn off_edge_beside(&self, p: Vec3, beside: Option<&Vec3>) -> Vec3 {
        match self.edge.near(&p) {
            Some(band) => band.kept_off_beside(p, self.config.robot.foot().radius() + EDGE_MARGIN, beside),
            None => p,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_foothold_on_an_edge_two_feet_stepped_off_goes_to_the_nearer_side_of_it() {
        // walking in -x down a 4 cm step whose edge is at x = -0.350, a 1 cm foot: the rear foot
        // from its top at -0.319 to -0.370 below; the middle one from -0.338 to -0.395
        let r = 0.01;
        let rear = EdgeBand::seen(&Vec3::new(-0.319, -0.2, 0.04), &Vec3::new(-0.370, -0.2, 0.0), r, None).unwrap();
        assert_eq!(rear.normal_W, [-1.0, 0.0]);
        assert!((rear.top - 0.319).abs() < 1e-12 && (rear.below - 0.360).abs() < 1e-12);
        let middle = EdgeBand::seen(&Vec3::new(-0.338, 0.0, 0.04), &Vec3::new(-0.395, 0.0, 0.001), r, None).unwrap();
        let band = rear.narrowed(&middle);
        // the edge lies between the middle's lift-off and the rear's landing less its radius
        assert!((band.top - 0.338).abs() < 1e-12 && (band.below - 0.360).abs() < 1e-12);
        assert!(band.top <= 0.350 && 0.350 <= band.below);
        // the front foot's foothold right on the edge: beyond the band by the radius and margin
        // (nearer that side), its height and its y kept
        let keep = r + EDGE_MARGIN;
        let p = band.kept_off_beside(Vec3::new(-0.352, 0.2, 0.04), keep, None);
        assert!((p.x + 0.360 + keep).abs() < 1e-12 && p.y == 0.2 && p.z == 0.04);
        // nearer the top: back on the top, short of the band
        let p = band.kept_off_beside(Vec3::new(-0.345, 0.2, 0.04), keep, None);
        assert!((p.x + 0.338 - keep).abs() < 1e-12);
        // off the band: untouched, on either side
        for x in [-0.300, -0.400] {
            assert_eq!(band.kept_off_beside(Vec3::new(x, 0.2, 0.04), keep, None), Vec3::new(x, 0.2, 0.04));
        }
    }

    #[test]
    fn a_swings_foothold_that_crosses_the_bands_middle_in_the_air_stays_on_the_side_it_was_planned_on() {
        // the ripple down the 2 cm step (W, walking in -x, the band s in [0.357, 0.3705] along
        // the normal -x, a 1 cm foot): planned beyond the band at its lift-off (on the widened
        // band's far side, s 0.3855); as the command slowed, its prediction came back past the
        // widened band's middle (s 0.3638)
        let r = 0.01;
        let keep = r + EDGE_MARGIN;
        let band = EdgeBand { normal_W: [-1.0, 0.0], top: 0.357, below: 0.3705, rise: 0.0, drop: 0.02 };
        // (kept there at its lift-off: on the widened band's far side, to rounding)
        let planned = band.kept_off_beside(Vec3::new(-0.3659, -0.185, 0.0018), keep, None);
        assert!((planned.x + band.below + keep).abs() < 1e-12);
        let wanted = Vec3::new(-0.355, -0.185, 0.0018);
        // alone, the nearer side: the top's, short of the band
        let near = band.kept_off_beside(wanted, keep, None);
        assert!((near.x + band.top - keep).abs() < 1e-12, "{near:?}");
        // beside the foothold planned beyond it: beyond it still, never dragged across the edge
        let kept = band.kept_off_beside(wanted, keep, Some(&planned));
        assert!((kept.x + band.below + keep).abs() < 1e-12 && kept.y == wanted.y && kept.z == wanted.z, "{kept:?}");
        // planned short of it: short of it whatever the side nearer
        let short = Vec3::new(-0.33, -0.185, 0.0018);
        let kept = band.kept_off_beside(Vec3::new(-0.37, -0.185, 0.0018), keep, Some(&short));
        assert!((kept.x + band.top - keep).abs() < 1e-12, "{kept:?}");
        // a planned point within the band (the band changed under the swing): the nearer side
        let inside = Vec3::new(-0.36, -0.185, 0.0018);
        assert_eq!(band.kept_off_beside(wanted, keep, Some(&inside)), near);
        // off the band: untouched, wherever the swing was planned
        let off = Vec3::new(-0.40, -0.185, 0.0018);
        assert_eq!(band.kept_off_beside(off, keep, Some(&short)), off);
    }

    #[test]
    fn an_edge_stepped_off_is_a_face_seen_from_below_and_a_foothold_back_over_it_goes_on_its_top() {
        // the ripple's left rear foot standing after its walk up the 4 cm step (W, the edge at
        // x = 0.350, a 1 cm foot): a home step from the top at 0.3969 back down to 0.3146
        let r = 0.01;
        let off = EdgeBand::seen(&Vec3::new(0.3969, 0.1842, 0.0396), &Vec3::new(0.3146, 0.1849, -0.0024), r, None).unwrap();
        assert!(!off.rises() && (off.drop - 0.042).abs() < 1e-12);
        // its next home step, from below back over the edge, planned at the lower ground's
        // height: on the top, the lift-off's height plus the drop seen, its x and y kept
        let from = Vec3::new(0.3145, 0.1850, -0.0031);
        let p = off.on_top(&from, Vec3::new(0.4119, 0.1841, -0.0031));
        assert!((p.z - (from.z + off.drop)).abs() < 1e-12 && p.x == 0.4119 && p.y == 0.1841, "{p:?}");
        // a foothold that stays below, or a lift-off on the top's side: as they were
        let below = Vec3::new(0.28, 0.1841, -0.0031);
        assert_eq!(off.on_top(&from, below), below);
        let on = Vec3::new(0.42, 0.1842, 0.0396);
        assert_eq!(off.on_top(&Vec3::new(0.40, 0.1842, 0.0396), on), on);
        // a face climbed has no drop: its own rule, as before
        let climbed = EdgeBand::climbed(&Vec3::new(0.29, -0.2, 0.0), None, &Vec3::new(0.35, -0.2, 0.04), r, None).unwrap();
        assert!(climbed.rises() && climbed.drop == 0.0);
    }

    #[test]
    fn a_face_met_and_climbed_keeps_footholds_off_it_and_plans_those_beyond_it_on_the_top() {
        // the wave's front foot up the 4 cm step (W, the face at x = 0.350): lifted off 8.6 cm
        // short of it, met it at 0.3535 2.7 cm up, landed on the top 13.3 cm on, 3.35 cm up: a
        // grade of 0.25, a 15 deg ramp's, which says nothing; the face it met does
        let r = 0.01;
        let from = Vec3::new(0.2639, 0.1847, -0.0072);
        let met = Vec3::new(0.3535, 0.1911, 0.0202);
        let to = Vec3::new(0.3973, 0.1928, 0.0263);
        assert_eq!(EdgeBand::seen(&from, &to, r, None), None);
        let face = EdgeBand::climbed(&from, Some(&met), &to, r, None).unwrap();
        assert!(face.rises() && (face.rise - 0.0335).abs() < 1e-12);
        let [nx, ny] = face.normal_W;
        let s_met = met.x * nx + met.y * ny;
        // the face lies beyond the lift-off by the foot's radius, short of the met point
        assert!((face.below - s_met).abs() < 1e-12 && (face.top - (from.x * nx + from.y * ny + r)).abs() < 1e-12);
        // the right middle foot's foothold at the face: off it, to the nearer side, far enough
        // that the foot (radius r) touches neither the face nor the top's edge
        let keep = r + EDGE_MARGIN;
        let at_face = Vec3::new(0.3535, -0.1795, -0.0328);
        let p = face.kept_off_beside(at_face, keep, None);
        let s = p.x * nx + p.y * ny;
        assert!(s >= face.below + keep - 1e-12 || s <= face.top - keep + 1e-12, "still on the face at {s}");
        assert_eq!(p.z, at_face.z);
        // planned from a lift-off short of the face and beyond it: on the top (the lift-off's
        // height plus the rise seen), not at the lower ground's height it was planned at
        let lift = Vec3::new(0.2688, -0.1817, -0.0270);
        let beyond = Vec3::new(0.3912, -0.1783, -0.0339);
        assert!((face.on_top(&lift, beyond).z - (lift.z + face.rise)).abs() < 1e-12);
        // a foothold planned higher already keeps its height; one short of the face, or a
        // lift-off from the top (its grade plans it there), is untouched
        let high = Vec3::new(0.3912, -0.1783, 0.02);
        assert_eq!(face.on_top(&lift, high), high);
        let short = Vec3::new(0.32, -0.1783, -0.0339);
        assert_eq!(face.on_top(&lift, short), short);
        let on_top = Vec3::new(0.40, -0.18, 0.006);
        assert_eq!(face.on_top(&on_top, Vec3::new(0.50, -0.18, 0.006)), Vec3::new(0.50, -0.18, 0.006));
        // an edge stepped off is no face: its footholds keep their heights
        let down = EdgeBand::seen(&to, &Vec3::new(0.45, 0.19, -0.02), r, None).unwrap();
        assert!(!down.rises() && down.on_top(&lift, beyond) == beyond);
        // a climb smaller than EDGE_DROP (a 1 cm step), a met point or a landing that is not
        // a number: no face
        assert_eq!(EdgeBand::climbed(&from, Some(&met), &Vec3::new(0.3973, 0.1928, 0.0028), r, None), None);
        assert_eq!(EdgeBand::climbed(&from, Some(&Vec3::new(f64::NAN, 0.19, 0.02)), &to, r, None), None);
        assert_eq!(EdgeBand::climbed(&from, Some(&met), &Vec3::new(0.3973, 0.1928, f64::NAN), r, None), None);
        // no face met: the same climb over 13 cm, a ramp's grade, is none; over 5 cm (the
        // tripod's step up) the face lies beyond the lift-off by the radius, short of the landing
        assert_eq!(EdgeBand::climbed(&from, None, &to, r, None), None);
        let short = Vec3::new(0.325, -0.184, -0.032);
        let up = Vec3::new(0.3795, -0.1824, 0.013);
        let line = EdgeBand::climbed(&short, None, &up, r, None).unwrap();
        let [lx, ly] = line.normal_W;
        assert!(line.rises() && (line.top - (short.x * lx + short.y * ly + r)).abs() < 1e-12);
        assert!((line.below - (up.x * lx + up.y * ly)).abs() < 1e-12);
        // a face and an edge along the same line are two edges: the second replaces the first
        assert_eq!(face.narrowed(&down), down);
    }

    #[test]
    fn a_ramps_fall_a_small_fall_a_step_up_or_nan_is_no_edge_and_another_line_replaces_the_band() {
        let r = 0.01;
        let from = Vec3::new(-0.30, 0.0, 0.04);
        // down a 15 deg ramp over 5 cm: 1.3 cm, too small a fall (its grade 0.27 is above
        // EDGE_GRADE: over a longer stride it makes a band, which keeps footholds a few mm off it)
        let t15 = libm::tan(15f64.to_radians());
        assert_eq!(EdgeBand::seen(&from, &Vec3::new(-0.35, 0.0, 0.04 - t15 * 0.05), r, None), None);
        // down a 10 deg ramp over 10 cm: 1.8 cm, but a ramp's grade (0.18)
        let t10 = libm::tan(10f64.to_radians());
        assert_eq!(EdgeBand::seen(&from, &Vec3::new(-0.40, 0.0, 0.04 - t10 * 0.10), r, None), None);
        // the ripple down the 2 cm step: 1.6 cm over its 6.4 cm stride (0.25, below
        // MAX_FALLING_GRADE): an edge
        assert!(EdgeBand::seen(&from, &Vec3::new(-0.364, 0.0, 0.024), r, None).is_some());
        // a 1 cm step's fall over 3 cm: steep, but too small a fall (the 2 cm step's is an edge)
        assert_eq!(EdgeBand::seen(&from, &Vec3::new(-0.33, 0.0, 0.03), r, None), None);
        assert!(EdgeBand::seen(&from, &Vec3::new(-0.33, 0.0, 0.02), r, None).is_some());
        // up a step
        assert_eq!(EdgeBand::seen(&from, &Vec3::new(-0.35, 0.0, 0.08), r, None), None);
        // a landing that is not a number: none (a band of NaN would move every foothold to NaN)
        assert_eq!(EdgeBand::seen(&from, &Vec3::new(f64::NAN, 0.0, 0.0), r, None), None);
        assert_eq!(EdgeBand::seen(&from, &Vec3::new(-0.35, 0.0, f64::NAN), r, None), None);
        // a foot that crossed an edge along another line (sideways): a band of its own
        let one = EdgeBand::seen(&from, &Vec3::new(-0.35, 0.0, 0.0), r, None).unwrap();
        let side = EdgeBand::seen(&from, &Vec3::new(-0.30, 0.05, 0.0), r, None).unwrap();
        assert_eq!(one.narrowed(&side), side);
        // and one whose band misses the first (another edge further on): replaces it
        let further = EdgeBand::seen(&Vec3::new(-0.45, 0.0, 0.0), &Vec3::new(-0.50, 0.0, -0.04), r, None).unwrap();
        assert_eq!(one.narrowed(&further), further);
    }
}
