//! The edge bands the controller keeps (`edges`): the latest foot's, and, where that was a
//! climb of a step's face, the band a foot on the robot's other side saw of the same face
//! (normals within `edges::SAME_EDGE_COS`, as two lines of one edge; its line at least
//! `SIDES_APART` across from the latest's). A foothold takes the band whose
//! line lies nearer it across the normal.
//!
//! Why: a band is placed along its normal by one foot's lift-off, landing and met point, and
//! its normal is the body's way (`edges::square_to`; a foot's line of a few cm, a few mm
//! sideways at its landing, is slanted 3-5 deg). Up the 4 cm step with the hardware-like
//! sensor the wave's left front foot climbed 4 mm sideways over its 5.9 cm (3.4 deg); its band,
//! which replaced the right front foot's, put the face 2 cm beyond where it was at the right
//! middle foot, whose foothold, kept off that band, landed on the step's corner (contact at the
//! face's x), slid off and carried nothing for 355 ms (the ripple at another phase of the face:
//! 4.8 deg, 310 ms). The right front foot's band, seen on that side, had the face within 1.4 mm.
//! Square to the way the slant is gone, but a face is not square to every walk: the band seen
//! on a foot's own side is still the nearer evidence.

use crate::rotation::Vec3;

use super::edges::{EdgeBand, SAME_EDGE_COS};

/// m: the least distance across the normal between two climbing feet's lines for the older
/// band to be kept beside the newer (feet of the robot's two sides, not one foot after another
/// along one side: the paper's hexapod's are 37 cm apart, one side's within 1-2 cm)
const SIDES_APART: f64 = 0.1;

/// A band and the lift-off (W, xy) of the foot whose line made it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Seen {
    band: EdgeBand,
    from_W: [f64; 2],
}

impl Seen {
    /// m: how far `p` (W, xy) lies across this band's normal from the line that made it
    fn across(&self, p: [f64; 2]) -> f64 {
        let [nx, ny] = self.band.normal_W;
        (nx * (p[1] - self.from_W[1]) - ny * (p[0] - self.from_W[0])).abs()
    }
}

/// The latest band, and beside it an older one of the same face seen from the other side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct EdgeBands {
    latest: Option<Seen>,
    beside: Option<Seen>,
}

impl EdgeBands {
    pub(super) const NONE: EdgeBands = EdgeBands { latest: None, beside: None };

    /// the latest band (an edge stepped off is narrowed from it)
    pub(super) fn latest(&self) -> Option<EdgeBand> {
        self.latest.map(|s| s.band)
    }

    /// The band for a foothold at or a lift-off from `p` (W): of the two, the one whose line
    /// lies nearer it across the normal (the latest on a tie); the latest when there is one only.
    pub(super) fn near(&self, p: &Vec3) -> Option<EdgeBand> {
        match (self.latest, self.beside) {
            (Some(latest), Some(beside)) if beside.across([p.x, p.y]) < latest.across([p.x, p.y]) => Some(beside.band),
            (latest, _) => latest.map(|s| s.band),
        }
    }

    /// `band` seen by a foot that lifted off at `from` (W): the latest. A face climbed keeps
    /// beside it the band of the same face seen from the other side (the latest till now, or
    /// the one kept beside that); an edge stepped off keeps none (it is narrowed along one line
    /// instead, `Controller::note_edge`).
    pub(super) fn note(&mut self, band: EdgeBand, from: &Vec3) {
        let new = Seen { band, from_W: [from.x, from.y] };
        let other_side = |old: &Seen| {
            let [a, b] = old.band.normal_W;
            let [c, d] = band.normal_W;
            old.band.rises() && a * c + b * d >= SAME_EDGE_COS && new.across(old.from_W) >= SIDES_APART
        };
        self.beside = if band.rises() {
            match (self.latest, self.beside) {
                (Some(old), _) if other_side(&old) => Some(old),
                (_, Some(old)) if other_side(&old) => Some(old),
                _ => None,
            }
        } else {
            None
        };
        self.latest = Some(new);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::edges::EDGE_MARGIN;

    /// m: a 1 cm foot
    const R: f64 = 0.01;

    /// the wave's climbs up the 4 cm step with the hardware-like sensor (W, the face at x =
    /// 0.35 in the world, W within a few mm of it), each its lift-off, the point it met the
    /// face at and its landing: the right front foot's, then the left front foot's
    const CLIMBS: [[[f64; 3]; 3]; 2] = [
        [[0.3117, -0.1856, 0.0005], [0.3486, -0.1855, 0.0309], [0.3671, -0.1814, 0.0384]],
        [[0.3358, 0.1858, -0.0014], [0.3727, 0.1898, 0.0375], [0.3945, 0.1893, 0.0370]],
    ];

    /// climb `k`'s band, the body walking along `walked`, and its lift-off
    fn climb(k: usize, walked: Option<[f64; 2]>) -> (EdgeBand, Vec3) {
        let [from, met, to] = CLIMBS[k].map(|[x, y, z]| Vec3::new(x, y, z));
        (EdgeBand::climbed(&from, Some(&met), &to, R, walked).unwrap(), from)
    }

    /// both climbs noted in turn, their normals their lines', and their two bands
    fn both_noted() -> (EdgeBands, (EdgeBand, Vec3), (EdgeBand, Vec3)) {
        let (right, left) = (climb(0, None), climb(1, None));
        let mut bands = EdgeBands::NONE;
        bands.note(right.0, &right.1);
        bands.note(left.0, &left.1);
        (bands, right, left)
    }

    /// the right middle foot's foothold 2 mm short of the face, where it landed on the corner
    const CORNER: Vec3 = Vec3::new(0.348, -0.1831, 0.0);

    /// `p` keeps the foot (radius `R`) clear of the face at x = 0.35 and of its top's edge
    fn clear_of_the_face(p: &Vec3) -> bool {
        p.x < 0.35 - R || p.x > 0.35 + R
    }

    #[test]
    fn a_foothold_takes_the_band_a_foot_on_its_own_side_saw_and_is_kept_off_the_real_face() {
        let (bands, (right, _), (left, left_from)) = both_noted();
        assert_eq!(bands.latest(), Some(left));
        // the left foot's band, slanted 3.4 deg, put the face 2 cm further at the right middle
        // foot and left its foothold on the corner; the right foot's band (the one nearer it)
        // keeps it off the real face
        let keep = R + EDGE_MARGIN;
        assert_eq!(left.kept_off_beside(CORNER, keep, None), CORNER);
        let near = bands.near(&CORNER).unwrap();
        assert_eq!(near, right);
        let p = near.kept_off_beside(CORNER, keep, None);
        assert!(clear_of_the_face(&p), "{p:?}");
        // the left side takes the left foot's band; with one band only, every foot takes it
        assert_eq!(bands.near(&Vec3::new(0.34, 0.1871, 0.0)), Some(left));
        let mut one = EdgeBands::NONE;
        one.note(left, &left_from);
        assert_eq!(one.near(&CORNER), Some(left));
        assert_eq!(EdgeBands::NONE.near(&CORNER), None);
        // a point that is not a number is nearer neither line: the latest band, as before
        assert_eq!(bands.near(&Vec3::new(f64::NAN, -0.1831, 0.0)), Some(left));
    }

    #[test]
    fn a_face_climbed_while_walking_is_square_to_the_way_and_both_sides_bands_then_hold_the_real_face() {
        // the same climbs, the body walking along W's x: each band's normal is the way, and
        // each band, the left's too, has the face (x = 0.35, to the servos' few mm) within it
        // on the right side as on the left
        let way = Some([1.0, 0.0]);
        for k in 0..2 {
            let ((square, _), (own, _)) = (climb(k, way), climb(k, None));
            assert_eq!(square.normal_W, [1.0, 0.0]);
            assert!(square.top <= 0.35 && 0.3486 <= square.below, "{square:?}");
            assert_eq!((square.rise, square.drop), (own.rise, own.drop));
            // its own line slanted: the left's put the face 2 cm beyond it on the right side
            assert!(own.normal_W[1].abs() > 0.05);
        }
        let (left_square, _) = climb(1, way);
        let p = left_square.kept_off_beside(CORNER, R + EDGE_MARGIN, None);
        assert!(clear_of_the_face(&p), "{p:?}");
        // a way more than acos(WALKED_COS) off the line (a foot stepping across while the body
        // turns), or against it: the line's own normal
        for off in [[0.0, 1.0], [-1.0, 0.0]] {
            assert_eq!(climb(1, Some(off)), climb(1, None));
        }
    }

    #[test]
    fn a_climb_on_the_same_side_replaces_its_band_and_an_edge_stepped_off_keeps_none_beside() {
        let (mut bands, (right, right_from), (left, _)) = both_noted();
        // the right middle foot climbs next: its band is the latest, the left's stays beside it,
        // the right front's is gone
        let middle_from = Vec3::new(0.3367, -0.1827, -0.0014);
        let middle = EdgeBand::climbed(&middle_from, None, &Vec3::new(0.4155, -0.1816, 0.0405), R, None).unwrap();
        bands.note(middle, &middle_from);
        assert_eq!(bands.near(&Vec3::new(0.30, -0.18, 0.0)), Some(middle));
        assert_eq!(bands.near(&Vec3::new(0.30, 0.18, 0.0)), Some(left));
        // a foot right behind the latest, on its side: the older band of that side goes
        let rear_from = Vec3::new(0.3377, -0.1822, -0.0010);
        let rear = EdgeBand::climbed(&rear_from, None, &Vec3::new(0.4193, -0.1819, 0.0410), R, None).unwrap();
        let mut same = EdgeBands::NONE;
        same.note(middle, &middle_from);
        same.note(rear, &rear_from);
        assert_eq!(same.near(&Vec3::new(0.30, 0.18, 0.0)), Some(rear));
        // an edge stepped off: the latest, nothing beside it
        let off = EdgeBand::seen(&Vec3::new(0.45, 0.18, 0.04), &Vec3::new(0.52, 0.18, 0.0), R, None).unwrap();
        bands.note(off, &Vec3::new(0.45, 0.18, 0.04));
        assert_eq!(bands.near(&Vec3::new(0.30, -0.18, 0.0)), Some(off));
        // a face of another direction (walking sideways onto it) is not kept beside either
        let side_from = Vec3::new(0.0, 0.30, 0.0);
        let side = EdgeBand::climbed(&side_from, None, &Vec3::new(0.0, 0.35, 0.04), R, None).unwrap();
        let mut turned = EdgeBands::NONE;
        turned.note(right, &right_from);
        turned.note(side, &side_from);
        assert_eq!(turned.near(&right_from), Some(side));
    }
}
