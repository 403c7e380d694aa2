//! A step's face a swing has met, with the feet's loads: a swing that is loaded on its way
//! before its peak, or higher than it lifted off by more than the landing's band, has met a
//! face (`Controller::touchdowns`) and rises again from where it met it (`Controller::raise`).
//! The risen swing goes back from the face at once, rises only as it goes back, and comes
//! forward over the face as it descends (`face_swing_point`): its path is the landing swing's
//! (`swing::swing_point_landing`) less `FACE_BACK` times a bump along its line, with the
//! landing swing's height at a share that waits for the set-back,
//!
//! ```text
//! p_xy(tau) = landing_xy(tau) - FACE_BACK b(tau) n,   b(tau) = 27/4 tau (1 - tau)^2,
//! p_z(tau)  = landing_z(waited(tau)),  waited(tau) = 9 tau^2 (2/3 - tau) below 1/3, tau above,
//! ```
//!
//! n the unit horizontal from its start to its foothold: b is 0 at both ends with zero slope at
//! the landing (the same start and landing, no jump in position), 1 at tau = 1/3
//! (`SET_BACK_PEAK`), and its slope at the start, 27/4, takes the foot back from the face from
//! the first step; `waited` starts at rest and is tau from 1/3 on (the same height to the bit
//! from there), so the foot does not climb the face while it is still pressed on it.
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
//!
//! Why the set-back at once and the rise that waits: up the 4 cm step the ripple's left front
//! foot, the first onto it, met the face 3.6 cm up (its foot 5 mm short of clearing the top)
//! with its target 8 mm in (the servos' lag). The bump of 16 tau^2 (1 - tau)^2 (zero slope at
//! the start) left the target there while the landing path rose: for 55 ms the foot slid up the
//! face pressed on it at 25-38 N, the face's friction pulled the body's left front down at up to
//! 23 N, and the body pivoted on the right front and left middle feet: both rear feet carried
//! nothing for 80-120 ms. Set back at once with its rise waiting, the foot left the face 20 ms
//! after the strike (was 55 ms) and the rear feet carried load again 40 ms after it, unloaded
//! by the strike itself (188 N in one reading, the step's face unknown until then).

use crate::rotation::Vec3;
use crate::swing::swing_point_landing;

/// m: the bump's height, how far a risen swing is set back from its usual path at its peak.
/// Less the swing's own way along, the ripple's left front foot on the 4 cm step (2.9 cm to go)
/// goes back up to 11 mm, a fifth of the way through its risen swing (its target was 8 mm into
/// the face when the load was seen; from the path, not measured on a walk)
pub(super) const FACE_BACK: f64 = 0.015;

/// The share of a risen swing at which its set-back is largest (the bump's peak,
/// `face_swing_point`): its rise waits until then.
pub(super) const SET_BACK_PEAK: f64 = 1.0 / 3.0;

/// The path of a swing that rose from a face it met (module doc): `swing_point_landing` from
/// `from` to `to` less the bump 27/4 tau (1 - tau)^2 times `back` m along the unit horizontal
/// from `from` to `to`, or times the line itself where it is shorter than `back` (the set-back
/// moves no faster than `to` does, and is none for a line of no length); its height the landing
/// path's at the share `waited(tau)`, which starts at rest and is tau from `SET_BACK_PEAK` on
/// (for a line shorter than `back`, that share moved towards tau as the set-back shrinks).
pub(super) fn face_swing_point(from: &Vec3, to: &Vec3, height: f64, tau: f64, band: f64, back: f64) -> Vec3 {
    let t = tau.clamp(0.0, 1.0);
    let p = swing_point_landing(from, to, height, t, band);
    let along = (to - from).xy();
    let norm = along.norm();
    let z = if t < SET_BACK_PEAK {
        // a line shorter than `back` waits as much less: none for a line of no length (a swing
        // that met the ground over its foothold, coming down onto a step's top, rises at once)
        let share = (norm / back).min(1.0);
        swing_point_landing(from, to, height, t + (waited(t) - t) * share, band).z
    } else {
        p.z
    };
    let b = 6.75 * t * (1.0 - t) * (1.0 - t);
    // (f64::max: a NaN line gives a NaN point, as the landing path's)
    let d = along * (back * b / norm.max(back));
    Vec3::new(p.x - d.x, p.y - d.y, z)
}

/// The share of the landing path's height a risen swing is at, `t` of it done: a cubic from 0
/// at rest to `SET_BACK_PEAK` with speed 1 there, t^2 (2 w - t) / w^2 (w = `SET_BACK_PEAK`), then
/// `t` itself; increasing, never ahead of `t`.
fn waited(t: f64) -> f64 {
    let w = SET_BACK_PEAK;
    if t < w { t * t * (2.0 * w - t) / (w * w) } else { t }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::swing::swing_profile::PEAK;

    #[test]
    fn a_swing_risen_from_a_face_leaves_it_at_once_rises_only_as_it_goes_back_and_lands_where_the_usual_one_does() {
        // the ripple's left front foot up the 4 cm step: met the face 3.6 cm up (its reference
        // point 2.95 cm) with its target 8 mm in, its foothold 2.9 cm on (raised to the face's
        // height, `Controller::raise`)
        let (h, band) = (0.03, 0.015);
        let from = Vec3::new(0.348, 0.186, 0.0295);
        let to = Vec3::new(0.377, 0.186, 0.0296);
        let usual = |tau| swing_point_landing(&from, &to, h, tau, band);
        let face = |tau| face_swing_point(&from, &to, h, tau, band, FACE_BACK);
        let mut went_back = false;
        for k in 0..=1000 {
            let tau = k as f64 / 1000.0;
            let (p, q) = (face(tau), usual(tau));
            // never higher nor further along than the usual path, on its line; from the
            // set-back's peak on, its height to the bit
            assert!(p.z <= q.z + 1e-15 && p.x <= q.x + 1e-15 && p.y == q.y, "at tau {tau}");
            if tau >= SET_BACK_PEAK {
                assert_eq!(p.z, q.z, "at tau {tau}");
            }
            // behind where it met the face from the first step until it has risen two thirds
            // of `height`
            if tau > 0.0 && tau <= PEAK && p.z - from.z < 2.0 / 3.0 * h {
                assert!(p.x < from.x, "into the face at tau {tau}: x {} z {}", p.x, p.z);
            }
            // not up the face while it is still on it: on its way back, less than 5 mm back (its
            // target was 8 mm in), risen less than 2 mm, where the usual path rises 5 mm by the
            // time it has gone 0.1 mm on
            if tau <= SET_BACK_PEAK && from.x - p.x < 0.005 {
                assert!(p.z - from.z < 0.002, "risen {} at {} mm back, tau {tau}", p.z - from.z, 1e3 * (from.x - p.x));
            }
            went_back |= p.x < from.x - 0.7 * FACE_BACK;
        }
        assert!(went_back);
        assert!(usual(0.08).x > from.x + 1e-4 && usual(0.08).z - from.z > 0.005);
        // the same start and landing, with no jump on the way; its height starts at rest
        assert_eq!(face(0.0), usual(0.0));
        assert_eq!(face(1.0), usual(1.0));
        for k in 0..1000 {
            let tau = k as f64 / 1000.0;
            assert!((face(tau + 1e-6) - face(tau)).norm() < 1e-6, "a jump at tau {tau}");
        }
        assert!(face(1e-4).z - from.z < 1e-7 && from.x - face(1e-4).x > 5e-6);
        // the share the height waits at: at rest at the start, tau with speed 1 from 1/3 on,
        // never ahead of tau
        assert_eq!(waited(0.0), 0.0);
        assert!((waited(SET_BACK_PEAK - 1e-9) - SET_BACK_PEAK).abs() < 1e-8 && waited(0.5) == 0.5);
        assert!((waited(SET_BACK_PEAK) - waited(SET_BACK_PEAK - 1e-7)) / 1e-7 > 1.0 - 1e-6);
        assert!((1..1000).all(|k| { let t = k as f64 / 1000.0; waited(t) <= t && waited(t) >= waited(t - 1e-3) }));
        // a line of no length: no set-back and no wait, the landing path itself; not a
        // number: not a number
        for tau in [0.1, 0.2, 0.5] {
            let still = face_swing_point(&from, &from, h, tau, band, FACE_BACK);
            assert_eq!(still, swing_point_landing(&from, &from, h, tau, band), "at tau {tau}");
        }
        let nan = Vec3::new(f64::NAN, 0.186, 0.04);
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
