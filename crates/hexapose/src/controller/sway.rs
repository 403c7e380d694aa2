//! Sway and support: the sway that puts the COG inside the support of the legs that stay down
//! at the next lift-off (and of those down while a foot is in the air), the region it aims
//! into, and the support polygon kept for the state.

use crate::body::MAX_LEGS;
use crate::math::sqrt;
use crate::rotation::Vec3;
use crate::support::SupportPolygon;

use super::types::{BodyPosture, LegMode};
use super::Controller;

/// The half-planes n . p >= c (W) that the sway aims into: the edges of the next support
/// polygon (`lines[..n_next_lines]`), then of the present one while a foot is in the air, each
/// moved in by the margin aimed at.
#[derive(Debug, Clone, Copy)]
pub(super) struct SwayRegion {
    /// (legs lifting next, legs down) bitmasks it was made for
    pub(super) key: Option<(u32, u32)>,
    pub(super) lines: [([f64; 2], f64); 4 * MAX_LEGS],
    pub(super) n_lines: usize,
    pub(super) n_next_lines: usize,
}

impl SwayRegion {
    pub(super) const EMPTY: SwayRegion = SwayRegion { key: None, lines: [([0.0; 2], 0.0); 4 * MAX_LEGS], n_lines: 0, n_next_lines: 0 };

    pub(super) fn new(legs: &[LegMode], lifting: &[bool; MAX_LEGS], swinging: bool, shrink: f64) -> SwayRegion {
        let mut region = SwayRegion::EMPTY;
        let add = |points: &[[f64; 2]], region: &mut SwayRegion| {
            let polygon = SupportPolygon::new(points);
            if polygon.len < 3 {
                return;
            }
            for e in 0..polygon.len {
                let (nrm, a) = (polygon.inward[e], polygon.hull[e]);
                region.lines[region.n_lines] = (nrm, nrm[0] * a[0] + nrm[1] * a[1] + shrink);
                region.n_lines += 1;
            }
        };
        let mut next_points = [[0.0f64; 2]; MAX_LEGS];
        let mut now_points = [[0.0f64; 2]; MAX_LEGS];
        let (mut n_next, mut n_now) = (0, 0);
        for (i, mode) in legs.iter().enumerate() {
            let (p, down) = match *mode {
                LegMode::Stance { p_WF, .. } => (p_WF, true),
                LegMode::Swing { p_WF, .. } => (p_WF, false),
            };
            if !lifting[i] {
                next_points[n_next] = [p.x, p.y];
                n_next += 1;
            }
            if down {
                now_points[n_now] = [p.x, p.y];
                n_now += 1;
            }
        }
        add(&next_points[..n_next], &mut region);
        region.n_next_lines = region.n_lines;
        if swinging {
            add(&now_points[..n_now], &mut region);
        }
        region
    }
}

impl Controller {
    /// The sway (in H, m) that puts the nominal COG `min_margin + sway_buffer` inside the
    /// support of the legs that will be down at the next lift-off, and inside the present
    /// support while a foot is in the air: the nearest such point, or none needed.
    pub(super) fn sway(&mut self, posture: &BodyPosture, walking: bool) -> [f64; 2] {
        let n = self.config.robot.n_legs();
        let l = self.config.limits;
        let mut lifting = [false; MAX_LEGS];
        let mut swinging = false;
        if walking {
            // the legs due first, else the group of the next lift-off among the legs down
            let first = self.due[..n].iter().cloned().fold(f64::INFINITY, f64::min);
            let mut next = f64::INFINITY;
            for i in 0..n {
                match self.legs[i] {
                    LegMode::Stance { .. } => {
                        let start = self.gait.swing_start(i);
                        next = next.min(start + libm::ceil(self.phase - start));
                    }
                    LegMode::Swing { .. } => swinging = true,
                }
            }
            for i in 0..n {
                if let LegMode::Stance { .. } = self.legs[i] {
                    let start = self.gait.swing_start(i);
                    lifting[i] = if first.is_finite() {
                        self.due[i] == first
                    } else {
                        start + libm::ceil(self.phase - start) == next
                    };
                }
            }
        }
        // the region changes only when a leg lifts, lands or comes next: kept until then (the
        // footholds of the feet in the air as they were planned when it was made)
        let mut key = (0u32, 0u32);
        for i in 0..n {
            key.0 |= (lifting[i] as u32) << i;
            key.1 |= (matches!(self.legs[i], LegMode::Stance { .. }) as u32) << i;
        }
        if self.sway_region.key != Some(key) {
            self.sway_region = SwayRegion::new(&self.legs[..n], &lifting, swinging, l.min_margin + l.sway_buffer);
            self.sway_region.key = Some(key);
        }
        let region = &self.sway_region;
        let (lines, n_lines, n_next_lines) = (&region.lines, region.n_lines, region.n_next_lines);
        let p_W = self.heading.point_in_world(&Vec3::new(posture.x, posture.y, 0.0));
        let p0 = [p_W.x, p_W.y];
        // both, else the present support alone while a foot is in the air, else the next one
        let target = nearest_feasible(&lines[..n_lines], p0)
            .or_else(|| if swinging { nearest_feasible(&lines[n_next_lines..n_lines], p0) } else { None })
            .or_else(|| nearest_feasible(&lines[..n_next_lines], p0));
        let Some(t) = target else { return [0.0; 2] };
        // into H, bounded
        let (dx, dy) = (t[0] - p0[0], t[1] - p0[1]);
        let (c, s) = (self.heading.cos, self.heading.sin);
        let (sx, sy) = (c * dx + s * dy, -s * dx + c * dy);
        let norm = sqrt(sx * sx + sy * sy);
        let k = if norm > l.max_sway { l.max_sway / norm } else { 1.0 };
        [sx * k, sy * k]
    }
}

/// `SupportPolygon`'s vertices, kept for the state.
#[derive(Clone, Copy)]
pub(super) struct SupportPolygonCopy {
    pub(super) hull: [[f64; 2]; 2 * MAX_LEGS],
    pub(super) len: usize,
}

pub(super) fn copy_hull(polygon: &SupportPolygon) -> SupportPolygonCopy {
    SupportPolygonCopy { hull: polygon.hull, len: polygon.len }
}

/// The point nearest `p0` that satisfies every n . p >= c of `lines` (a convex region in the
/// plane), None if there is none or no line: `p0` itself, its projection on one line, or a
/// vertex of two.
fn nearest_feasible(lines: &[([f64; 2], f64)], p0: [f64; 2]) -> Option<[f64; 2]> {
    if lines.is_empty() {
        return None;
    }
    let feasible = |p: [f64; 2]| lines.iter().all(|(nrm, c)| nrm[0] * p[0] + nrm[1] * p[1] >= c - 1e-12);
    if feasible(p0) {
        return Some(p0);
    }
    let mut best: Option<([f64; 2], f64)> = None;
    let mut consider = |p: [f64; 2]| {
        if feasible(p) {
            let d = (p[0] - p0[0]) * (p[0] - p0[0]) + (p[1] - p0[1]) * (p[1] - p0[1]);
            if best.map_or(true, |(_, bd)| d < bd) {
                best = Some((p, d));
            }
        }
    };
    for (nrm, c) in lines {
        let gap = c - (nrm[0] * p0[0] + nrm[1] * p0[1]);
        if gap > 0.0 {
            consider([p0[0] + gap * nrm[0], p0[1] + gap * nrm[1]]);
        }
    }
    for (j, (a, ca)) in lines.iter().enumerate() {
        for (b, cb) in &lines[j + 1..] {
            let det = a[0] * b[1] - a[1] * b[0];
            if det.abs() > 1e-12 {
                consider([(ca * b[1] - cb * a[1]) / det, (a[0] * cb - b[0] * ca) / det]);
            }
        }
    }
    best.map(|(p, _)| p)
}
