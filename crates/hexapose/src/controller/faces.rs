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
//! the foot goes no nearer the face than where it met it until it is well up. A line shorter
//! than `FACE_BACK` (a face met just short of the foothold) sets the swing back by its own
//! length, `(to - from)_xy b(tau)`: the set-back then shrinks to nothing with the line
//! instead of pointing along a direction that a tenth of a millimetre of the foothold's
//! retarget turns round, so that the swing's point never moves faster than its foothold does.
//!
//! Why that bound: on a 10 deg ramp with the served loop's late ticks a swing that met the
//! ramp 1.0-1.5 mm short of its foothold rose as from a face; the foothold's retarget turned
//! the short line's direction (and, past 1 mm, switched the set-back of 1.5 cm off), so that its
//! target jumped by centimetres at every phase the back-off tried: every share of the step
//! was too fast for the coxa (9-34 rad/s against 6), the back-off held the robot still on
//! three to five feet, and the clock that waited for that swing to land never ran again
//! (docs/controller.md, "The gait that stalled").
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
/// `from` to `to` less the bump 16 tau^2 (1 - tau)^2 times `back` m along the unit horizontal
/// from `from` to `to`, or times the line itself where it is shorter than `back` (the set-back
/// moves no faster than `to` does, and is none for a line of no length).
pub(super) fn face_swing_point(from: &Vec3, to: &Vec3, height: f64, tau: f64, band: f64, back: f64) -> Vec3 {
    let p = swing_point_landing(from, to, height, tau, band);
    let along = (to - from).xy();
    let t = tau.clamp(0.0, 1.0);
    let b = 16.0 * t * t * (1.0 - t) * (1.0 - t);
    // (f64::max: a NaN line gives a NaN point, as the landing path's)
    let d = along * (back * b / along.norm().max(back));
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
        // a line of no length: the landing path; not a number: not a number
        assert_eq!(face_swing_point(&from, &from, h, 0.3, band, FACE_BACK), swing_point_landing(&from, &from, h, 0.3, band));
        let nan = Vec3::new(f64::NAN, 0.19, 0.04);
        let p = face_swing_point(&from, &nan, h, 0.3, band, FACE_BACK);
        assert!(p.x.is_nan() == swing_point_landing(&from, &nan, h, 0.3, band).x.is_nan());
    }

    #[test]
    fn a_face_swings_point_moves_no_faster_than_its_foothold_however_short_its_line() {
        // the stalled swings on the 10 deg ramp: met 1.0-1.5 mm short of the foothold; the
        // foothold retargeted by up to 0.3 mm a tick, round the start and across 1 mm
        let (h, band) = (0.03, 0.012);
        let from = Vec3::new(1.1108552723825342, 0.18053958231927084, -0.04488724434521941);
        let mut worst: f64 = 0.0;
        for k in 0..4000 {
            // to on a circle of 0.2-3 mm round `from`, stepped by 0.05 mm along and across
            let a = k as f64 * 0.013;
            let r = 2e-4 + 2.8e-3 * (k as f64 / 4000.0);
            let to = from + Vec3::new(r * libm::cos(a), r * libm::sin(a), -4e-5);
            let step = Vec3::new(-5e-5 * libm::sin(a) + 3e-5, 5e-5 * libm::cos(a), 0.0);
            for tau in [0.1, 0.3, 0.5286, 0.7, 0.9] {
                let moved = (face_swing_point(&from, &(to + step), h, tau, band, FACE_BACK)
                    - face_swing_point(&from, &to, h, tau, band, FACE_BACK)).norm();
                worst = worst.max(moved / step.norm());
            }
        }
        // the landing path moves with its foothold at most one for one, the set-back at most
        // as much again
        assert!(worst <= 2.0 + 1e-9, "the point moved {worst} times as far as the foothold");
        // the old set-back (the unit direction, off below 1 mm) moved it 1.5 cm for 0.05 mm
        let to = from + Vec3::new(1.0e-3 + 2e-5, 0.0, 0.0);
        let jump = (face_swing_point(&from, &to, h, 0.5, band, FACE_BACK)
            - face_swing_point(&from, &(to - Vec3::new(4e-5, 0.0, 0.0)), h, 0.5, band, FACE_BACK)).norm();
        assert!(jump < 1e-4, "{jump}");
    }
}
