//! The support polygon of the feet on the ground and the static stability margin: how far the
//! COG's ground projection lies inside it (docs/math.md section 6). The controller checks every
//! step against it, and the offline walk reports it.

use crate::body::MAX_LEGS;
use crate::math::hypot;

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

