//! The edge bands the controller keeps (`edges`): the latest foot's, and, where that was a
//! climb of a step's face, the band a foot on the robot's other side saw of the same face
//! (its line at least `SIDES_APART` across from the latest's). A foothold takes the band whose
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

use super::edges::EdgeBand;

/// m: the least distance across the normal between two climbing feet's lines for the older
/// band to be kept beside the newer (feet of the robot's two sides, not one foot after another
/// along one side: the paper's hexapod's are 37 cm apart, one side's within 1-2 cm)
const SIDES_APART: f64 = 0.1;

/// the least cosine between two climbs' normals for them to be of one face (as
/// `edges::SAME_EDGE_COS` for two feet's lines narrowing one band)
const SAME_FACE_COS: f64 = 0.94;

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
#[derive(Clone, Copy, Debug, Default, PartialEq)]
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
            old.band.rises() && a * c + b * d >= SAME_FACE_COS && new.across(old.from_W) >= SIDES_APART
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

    /// the wave's climbs up the 4 cm step with the hardware-like sensor (W, the face at x =
    /// 0.35 in the world, W within a few mm of it; a 1 cm foot): the right front foot's, then
    /// the left front foot's
    fn two_sides() -> (EdgeBand, Vec3, EdgeBand, Vec3) {
        let r = 0.01;
        let right_from = Vec3::new(0.3117, -0.1856, 0.0005);
        let right = EdgeBand::climbed(&right_from, Some(&Vec3::new(0.3486, -0.1855, 0.0309)), &Vec3::new(0.3671, -0.1814, 0.0384), r, None).unwrap();
        let left_from = Vec3::new(0.3358, 0.1858, -0.0014);
        let left = EdgeBand::climbed(&left_from, Some(&Vec3::new(0.3727, 0.1898, 0.0375)), &Vec3::new(0.3945, 0.1893, 0.0370), r, None).unwrap();
        (right, right_from, left, left_from)
    }

    #[test]
    fn a_foothold_takes_the_band_a_foot_on_its_own_side_saw_and_is_kept_off_the_real_face() {
        let (right, right_from, left, left_from) = two_sides();
        let mut bands = EdgeBands::NONE;
        bands.note(right, &right_from);
        bands.note(left, &left_from);
        assert_eq!(bands.latest(), Some(left));
        // the right middle foot's foothold 2 mm short of the face, where it landed on the corner:
        // the left foot's band, slanted 3.4 deg, put the face 2 cm further there and left it
        // where it was; the right foot's band (the one nearer it) keeps it off the real face
        let keep = 0.01 + EDGE_MARGIN;
        let corner = Vec3::new(0.348, -0.1831, 0.0);
        assert_eq!(left.kept_off_beside(corner, keep, None), corner);
        let near = bands.near(&corner).unwrap();
        assert_eq!(near, right);
        let p = near.kept_off_beside(corner, keep, None);
        // the foot (radius 1 cm) clear of the face at 0.35 and of its top's edge
        assert!(p.x < 0.35 - 0.01 || p.x > 0.35 + 0.01, "{p:?}");
        // the left side takes the left foot's band; with one band only, every foot takes it
        assert_eq!(bands.near(&Vec3::new(0.34, 0.1871, 0.0)), Some(left));
        let mut one = EdgeBands::NONE;
        one.note(left, &left_from);
        assert_eq!(one.near(&corner), Some(left));
        assert_eq!(EdgeBands::NONE.near(&corner), None);
    }

    #[test]
    fn a_face_climbed_while_walking_is_square_to_the_way_and_both_sides_bands_then_hold_the_real_face() {
        // the same climbs, the body walking along W's x: each band's normal is the way, and
        // each band, the left's too, has the face (x = 0.35, to the servos' few mm) within it
        // on the right side as on the left
        let r = 0.01;
        let way = Some([1.0, 0.0]);
        let (right, right_from, left, left_from) = two_sides();
        let lines = [(right_from, Vec3::new(0.3486, -0.1855, 0.0309), Vec3::new(0.3671, -0.1814, 0.0384)),
                     (left_from, Vec3::new(0.3727, 0.1898, 0.0375), Vec3::new(0.3945, 0.1893, 0.0370))];
        for ((from, met, to), own) in lines.iter().zip([right, left]) {
            let square = EdgeBand::climbed(from, Some(met), to, r, way).unwrap();
            assert_eq!(square.normal_W, [1.0, 0.0]);
            assert!(square.top <= 0.35 && 0.3486 <= square.below, "{square:?}");
            assert_eq!((square.rise, square.drop), (own.rise, own.drop));
            // its own line slanted: the left's put the face 2 cm beyond it on the right side
            assert!(own.normal_W[1].abs() > 0.05);
        }
        let left_square = EdgeBand::climbed(&lines[1].0, Some(&lines[1].1), &lines[1].2, r, way).unwrap();
        let corner = Vec3::new(0.348, -0.1831, 0.0);
        let p = left_square.kept_off_beside(corner, r + EDGE_MARGIN, None);
        assert!(p.x < 0.35 - r || p.x > 0.35 + r, "{p:?}");
        // a way more than acos(WALKED_COS) off the line (a foot stepping across while the body
        // turns), or against it: the line's own normal
        let turned = Some([0.0, 1.0]);
        assert_eq!(EdgeBand::climbed(&lines[1].0, Some(&lines[1].1), &lines[1].2, r, turned), Some(left));
        assert_eq!(EdgeBand::climbed(&lines[1].0, Some(&lines[1].1), &lines[1].2, r, Some([-1.0, 0.0])), Some(left));
    }

    #[test]
    fn a_climb_on_the_same_side_replaces_its_band_and_an_edge_stepped_off_keeps_none_beside() {
        let (right, right_from, left, left_from) = two_sides();
        let mut bands = EdgeBands::NONE;
        bands.note(right, &right_from);
        bands.note(left, &left_from);
        // the right middle foot climbs next: its band is the latest, the left's stays beside it,
        // the right front's is gone
        let middle_from = Vec3::new(0.3367, -0.1827, -0.0014);
        let middle = EdgeBand::climbed(&middle_from, None, &Vec3::new(0.4155, -0.1816, 0.0405), 0.01, None).unwrap();
        bands.note(middle, &middle_from);
        assert_eq!(bands.near(&Vec3::new(0.30, -0.18, 0.0)), Some(middle));
        assert_eq!(bands.near(&Vec3::new(0.30, 0.18, 0.0)), Some(left));
        // a foot right behind the latest, on its side: the older band of that side goes
        let rear_from = Vec3::new(0.3377, -0.1822, -0.0010);
        let rear = EdgeBand::climbed(&rear_from, None, &Vec3::new(0.4193, -0.1819, 0.0410), 0.01, None).unwrap();
        let mut same = EdgeBands::NONE;
        same.note(middle, &middle_from);
        same.note(rear, &rear_from);
        assert_eq!(same.near(&Vec3::new(0.30, 0.18, 0.0)), Some(rear));
        // an edge stepped off: the latest, nothing beside it
        let off = EdgeBand::seen(&Vec3::new(0.45, 0.18, 0.04), &Vec3::new(0.52, 0.18, 0.0), 0.01, None).unwrap();
        bands.note(off, &Vec3::new(0.45, 0.18, 0.04));
        assert_eq!(bands.near(&Vec3::new(0.30, -0.18, 0.0)), Some(off));
        // a face of another direction (walking sideways onto it) is not kept beside either
        let side_from = Vec3::new(0.0, 0.30, 0.0);
        let side = EdgeBand::climbed(&side_from, None, &Vec3::new(0.0, 0.35, 0.04), 0.01, None).unwrap();
        let mut turned = EdgeBands::NONE;
        turned.note(right, &right_from);
        turned.note(side, &side_from);
        assert_eq!(turned.near(&right_from), Some(side));
    }
}
