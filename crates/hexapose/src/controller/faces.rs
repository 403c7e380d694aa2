//! A step's face a swing has met, with the feet's loads: a swing that is loaded on its way
//! before its peak, or higher than it lifted off by more than the landing's band, has met a
//! face (`Controller::touchdowns`) and rises again from where it met it (`Controller::raise`).
//! The risen swing goes back from the face as it rises and comes forward over it as it descends
//! (`face_swing_point`): its path is the landing swing's (`swing::swing_point_landing`) less
//! `FACE_BACK` times a bump along its line,
//!
//! ```text
//! p(tau) = landing(tau) - FACE_BACK b(tau) n,   b(tau) = 16 tau^2 (1 - tau)^2,
//! ```
//!
//! n the unit horizontal from its start to its foothold: b is 0 with zero slope at both ends
//! (the same start and landing, no jump in position or speed), 1 at the peak, and
//! `FACE_BACK` b outruns the swing's own way along, (to - from) . n s(tau), over its rise, so
//! the foot goes no nearer the face than where it met it until it is well up.
//!
//! Why: on the 4 cm step up the ripple's left rear foot stood 1.1 cm short of the face (its
//! contact x 0.329, the face at 0.350, the foot 1 cm in radius). Lifting off at 16.35 s it met
//! the face 2.4 cm up (16.52 s) and rose again from there along the usual swing path, which
//! goes along as it rises: its target went 7 mm further into the face while it climbed 2 cm,
//! the foot pushed on the face at 22-42 N for 0.16 s, the body was pushed 2.8 cm back and
//! 1.7 cm up off its other feet (pitch 3.9 deg, roll 2.1 deg) and the supervisor stopped it
//! `unloaded` at 16.92 s.

use crate::rotation::Vec3;
use crate::swing::swing_point_landing;

/// m: the bump's height, how far a risen swing is set back from its usual path at its peak.
/// Less the swing's own way along, the ripple's rear foot on the 4 cm step (3.7 cm to go) goes
/// back about 4 mm (its target was 3.5 mm into the face when the load was seen); 1 cm would
/// take it back about 2 mm, less than that (both from the path, not measured on a walk)
pub(super) const FACE_BACK: f64 = 0.015;

/// The path of a swing that rose from a face it met (module doc): `swing_point_landing` from
/// `from` to `to` less `back` m times the bump 16 tau^2 (1 - tau)^2 along the unit horizontal
/// from `from` to `to` (none for a line shorter than 1 mm).
pub(super) fn face_swing_point(from: &Vec3, to: &Vec3, height: f64, tau: f64, band: f64, back: f64) -> Vec3 {
    let p = swing_point_landing(from, to, height, tau, band);
    let along = (to - from).xy();
    let norm = along.norm();
    if !(norm > 1e-3) {
        return p;
    }
    let t = tau.clamp(0.0, 1.0);
    let b = 16.0 * t * t * (1.0 - t) * (1.0 - t);
    let d = along * (back * b / norm);
    Vec3::new(p.x - d.x, p.y - d.y, p.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::swing::swing_profile::PEAK;

    #[test]
    fn a_swing_risen_from_a_face_goes_back_from_it_while_it_rises_and_lands_where_the_usual_one_does() {
        // the ripple's left rear foot: met the face 2.4 cm up with its target 3.5 mm in, its
        // foothold on the top 3.7 cm further on
        let (h, band) = (0.03, 0.012);
        let from = Vec3::new(0.3435, 0.19, 0.024);
        let to = Vec3::new(0.380, 0.19, 0.04);
        let usual = |tau| swing_point_landing(&from, &to, h, tau, band);
        let face = |tau| face_swing_point(&from, &to, h, tau, band, FACE_BACK);
        let mut went_back = false;
        for k in 0..=1000 {
            let tau = k as f64 / 1000.0;
            let (p, q) = (face(tau), usual(tau));
            // the same height all the way, never further along than the usual path
            assert!((p.z - q.z).abs() < 1e-15 && p.x <= q.x + 1e-15 && p.y == q.y, "at tau {tau}");
            // no nearer the face than where it met it until it has risen two thirds of `height`
            if p.z - from.z < 2.0 / 3.0 * h && tau <= PEAK {
                assert!(p.x <= from.x + 1e-12, "into the face at tau {tau}: x {} z {}", p.x, p.z);
            }
            went_back |= p.x < from.x - 0.2 * FACE_BACK;
        }
        assert!(went_back);
        // and the usual path from there goes on into it while it is that low
        assert!(usual(0.2).x > from.x + 1e-3 && usual(0.2).z - from.z < 2.0 / 3.0 * h);
        // the same start and landing, with no jump on the way
        assert_eq!(face(0.0), usual(0.0));
        assert_eq!(face(1.0), usual(1.0));
        for k in 0..1000 {
            let tau = k as f64 / 1000.0;
            assert!((face(tau + 1e-6) - face(tau)).norm() < 1e-6, "a jump at tau {tau}");
        }
        // a line too short to say which way is back, or not a number: the landing path
        assert_eq!(face_swing_point(&from, &from, h, 0.3, band, FACE_BACK), swing_point_landing(&from, &from, h, 0.3, band));
        let nan = Vec3::new(f64::NAN, 0.19, 0.04);
        let p = face_swing_point(&from, &nan, h, 0.3, band, FACE_BACK);
        assert!(p.x.is_nan() == swing_point_landing(&from, &nan, h, 0.3, band).x.is_nan());
    }
}
