//! The swing path: how a foot's reference point travels through the air from lift-off to
//! touchdown (docs/math.md section 6). The controller carries every swinging foot on it.

use crate::math::bisect_highest;
use crate::rotation::Vec3;
use crate::trajectory::Profile;

/// The shape of the swing path `swing_point`, in shares of the swing (tau in [0, 1]).
pub mod swing_profile {
    /// where the foot is highest: it rises over the first half and descends over the second
    pub const PEAK: f64 = 0.5;
    /// `swing_point_landing`: the share of the descent after which the foot goes slowly
    pub const LANDING_FROM: f64 = 0.5;
    /// `swing_point_vertical`: how many times faster its band begins than it ends, at the
    /// expected ground (the foothold's height): its speed falls with the height left, so that
    /// the foot meets the ground slowly where it is expected (on the tripod's ramps within 1 mm
    /// of it) in the same time as a band at one speed. 4: the tripod's 5 and 10 deg ramps meet
    /// the 25 ms hand-over on all 8 cells of the terrain table (8: on 4, the ground met early
    /// in the band, at its faster top, pressed harder; docs/controller.md, "The band slowest
    /// where the ground is expected")
    pub const LANDING_SLOWDOWN: f64 = 4.0;
    /// `swing_point_back`: it rises over the first third, goes along at its peak over the
    /// second and descends from here
    pub const BACK_DESCENT: f64 = 2.0 / 3.0;
}

/// The share of the band's mean speed that `swing_point_vertical` keeps at the expected
/// ground, ln r / (r - 1) with r = `swing_profile::LANDING_SLOWDOWN` (0.462 at 4), and the
/// share it begins with, r ln r / (r - 1) (1.85).
fn band_speed_shares() -> (f64, f64) {
    let r = swing_profile::LANDING_SLOWDOWN;
    let k = libm::log(r) / (r - 1.0);
    (k, r * k)
}

/// m/s: the speed at which `swing_point_vertical` reaches its foothold, the band `band` m over
/// the last `share` of a swing of `swing_s` s: (band / (share swing_s)) ln r / (r - 1). The
/// controller's search below the foothold goes on at no more than it for its first
/// `SLOW_SEARCH` (controller/touchdown.rs): a foot that meets the ground just below where it
/// was expected meets it as slowly.
pub fn vertical_landing_end_speed(band: f64, share: f64, swing_s: f64) -> f64 {
    let share = share.clamp(0.05, 0.8);
    if !(swing_s > 0.0) {
        return 0.0;
    }
    band / (share * swing_s) * band_speed_shares().0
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
        rise(tau / PEAK)
    } else {
        let u = (tau - PEAK) / (1.0 - PEAK);
        1.0 - 3.0 * u * u + 2.0 * u * u * u
    };
    from + (to - from) * Profile::MinJerk.s(tau) + Vec3::z() * (height * lift)
}


/// The swing path of a foot landing where the ground is not known exactly (with the contact
/// signal: a foothold's height is a guess from the foot's last contacts, and the foot meets
/// the ground up to a centimetre early or late). The path of `swing_point` to its peak; then
/// down to `band` (m) above the foothold by `swing_profile::LANDING_FROM` of the descent
/// (from the peak at rest, a cubic Hermite), and the last `band` at a constant, slow vertical
/// speed, band / (1 - LANDING_FROM) per unit of the descent's share, the speed at which it
/// meets the ground wherever in the band the ground is. `swing_point`'s descent meets ground
/// 9 mm above the plan at 0.1-0.16 m/s on the default walk, and the servos' lag (about
/// 20 ms) presses the foot 2-3 mm in before its stop takes effect, lifting the stance feet
/// beside it; this one meets it at 0.57 of that speed (a 12 mm band over half the descent of
/// a 3 cm swing), and every ground in the band at that one speed. It reaches the foothold still descending
/// at that speed, where the controller's search goes on at its own. Position and velocity
/// are continuous; the band is at most half the height.
pub fn swing_point_landing(from: &Vec3, to: &Vec3, height: f64, tau: f64, band: f64) -> Vec3 {
    use swing_profile::{LANDING_FROM, PEAK};
    let tau = tau.clamp(0.0, 1.0);
    if tau <= PEAK || height <= 0.0 {
        return swing_point(from, to, height, tau);
    }
    let b = (band / height).clamp(0.0, 0.5);
    let u = (tau - PEAK) / (1.0 - PEAK);
    let lift = if u >= LANDING_FROM {
        b * (1.0 - u) / (1.0 - LANDING_FROM)
    } else {
        // on [0, LANDING_FROM] in t = u / LANDING_FROM: 1 at rest, then b with the band's slope
        let t = u / LANDING_FROM;
        let slope = -b / (1.0 - LANDING_FROM) * LANDING_FROM;
        let (t2, t3) = (t * t, t * t * t);
        (2.0 * t3 - 3.0 * t2 + 1.0) + (-2.0 * t3 + 3.0 * t2) * b + (t3 - t2) * slope
    };
    from + (to - from) * Profile::MinJerk.s(tau) + Vec3::z() * (height * lift)
}

/// The swing path of a foot that lands vertically and slowly (with the feet's loads and
/// `Limits::landing_share` = `share` > 0): its move along done by 1 - `share` of the swing
/// (minimum jerk over it), its height rising to its peak over 0.6 of that (the rise of
/// `swing_point`, compressed) and down to `band` above the foothold over the rest of it (a
/// cubic Hermite from rest), then the last `band` straight down over the swing's last `share`,
/// ever slower: h(u) = band (r^(1 - u) - 1) / (r - 1) above the foothold at u in [0, 1] of the
/// band's time (r = `swing_profile::LANDING_SLOWDOWN`), whose speed, ln r (h + band / (r - 1))
/// per unit of u, falls with the height left, from r ln r / (r - 1) (1.85 at r = 4) times the
/// mean speed band / share per unit of tau at its top to ln r / (r - 1) (0.462) of it at the
/// foothold, with nothing left to go along. A landing foot meets the ground at its target's
/// speed v and the servos' lag L has its target v L below it then: the stiff leg (about
/// 14 N/mm on the simulated servos) is first read with K v L, 21 N median on the tripod's
/// ramps with `swing_point_landing` (its band over a quarter of the swing, 0.096 m/s in a
/// 0.5 s swing), the whole weight lifted off the feet beside it. With `share` 1/2 the band is
/// half as fast in the same swing (0.048 m/s at one speed: 14 N median), the rise and the move
/// along faster instead; and as the tripod's feet meet its ramps within 1 mm of the foothold
/// (the foothold's height from the last contacts' gradient), the band's speed is spent above:
/// 0.022 m/s at the foothold, 0.028 m/s 1 mm above it, 0.089 m/s at the band's top (r = 4, the
/// 12 mm band of the time; with the controller's 15 mm since session 17, `SLOW_LANDING_BAND`:
/// 0.028, 0.033 and 0.111 m/s). Position and velocity are continuous; the band is at most half
/// the height.
pub fn swing_point_vertical(from: &Vec3, to: &Vec3, height: f64, tau: f64, band: f64, share: f64) -> Vec3 {
    let tau = tau.clamp(0.0, 1.0);
    let share = share.clamp(0.05, 0.8);
    let moved = 1.0 - share;
    let peak = 0.6 * moved;
    let b = if height > 0.0 { (band / height).clamp(0.0, 0.5) } else { 0.0 };
    let lift = if height <= 0.0 {
        0.0
    } else if tau <= peak {
        rise(tau / peak)
    } else if tau < moved {
        // from 1 at rest to b with the band's slope at its top (-b top / share per unit of tau)
        let (_, top) = band_speed_shares();
        let w = moved - peak;
        let t = (tau - peak) / w;
        let slope = -b * top / share * w;
        hermite_descent(t, 1.0, b, slope)
    } else {
        band_height(b, ((tau - moved) / share).min(1.0))
    };
    from + (to - from) * Profile::MinJerk.s((tau / moved).min(1.0)) + Vec3::z() * (height * lift)
}

/// The swings' rise to their peak, in the share `u` of it done: z(0) = 0, z'(0) = 1, z(1) = 1,
/// z'(1) = 0, 3u^2 - 2u^3 + u (1 - u)^2; increasing on [0, 1].
#[inline]
fn rise(u: f64) -> f64 {
    u + u * u - u * u * u
}

/// The cubic from `a` at rest (t = 0) to `b` with slope `slope` (per unit of t) at t = 1: the
/// descent of the vertical and climbing landings onto their band's top.
fn hermite_descent(t: f64, a: f64, b: f64, slope: f64) -> f64 {
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * a + (-2.0 * t3 + 3.0 * t2) * b + (t3 - t2) * slope
}

/// The height above the foothold in a landing band `b` high, `u` of it done: b (r^(1 - u) - 1)
/// / (r - 1), r = `LANDING_SLOWDOWN` (slowest at the foothold).
fn band_height(b: f64, u: f64) -> f64 {
    let r = swing_profile::LANDING_SLOWDOWN;
    b * (libm::exp((1.0 - u) * libm::log(r)) - 1.0) / (r - 1.0)
}

/// The swing path of a foot that climbs a step and lands slowly (with the feet's loads, a
/// `landing_share` = `share` > 0 and its foothold `to` planned on a step's top, above the
/// ground its gradient expected: `Controller::climbs`): straight up until its lowest point is
/// `band` above the foothold (the top, with the band's margin), only then along (minimum jerk,
/// done by 1 - `share` of the swing) while it rises on to its peak, `height` above the higher of
/// lift-off and foothold, and down to the band's top over the foothold; then the last `band`
/// straight down as `swing_point_vertical`'s, ever slower (the same heights and speeds at the
/// same shares of the band). Why: the vertical landing goes along while it rises, and on the
/// 4 cm step up reached its foothold's x by a quarter of the swing still below the step's top:
/// its foot ran into the edge at 125 N (the default path, 49 N). Position and velocity are
/// continuous (the move along starts and ends at rest; the descent meets the band with its
/// slope). A `height` no more than `band` above the foothold has nothing to clear first: it
/// goes along from lift-off.
pub fn swing_point_climbing(from: &Vec3, to: &Vec3, height: f64, tau: f64, band: f64, share: f64) -> Vec3 {
    let tau = tau.clamp(0.0, 1.0);
    let share = share.clamp(0.05, 0.8);
    let moved = 1.0 - share;
    let peak_t = 0.6 * moved;
    let band = band.max(0.0);
    let top = to.z + band;
    let peak_z = from.z.max(to.z) + height.max(band);
    let z = if tau <= peak_t {
        from.z + (peak_z - from.z) * rise(tau / peak_t)
    } else if tau < moved {
        // from the peak at rest to the band's top with the band's slope there, per unit of tau
        let (_, top_share) = band_speed_shares();
        let w = moved - peak_t;
        let t = (tau - peak_t) / w;
        let slope = -band * top_share / share * w;
        hermite_descent(t, peak_z, top, slope)
    } else {
        to.z + band_height(band, ((tau - moved) / share).min(1.0))
    };
    // the share of the rise at which its lowest point is the band's top (the ends: none to
    // clear, or the peak itself), to 2^-40 of it
    let f = if peak_z > from.z { ((top - from.z) / (peak_z - from.z)).clamp(0.0, 1.0) } else { 0.0 };
    let t_up = bisect_highest(0.0, 1.0, 40, |u| rise(u) < f) * peak_t;
    let along = Profile::MinJerk.s(((tau - t_up) / (moved - t_up)).clamp(0.0, 1.0));
    let p = from + (to - from) * along;
    Vec3::new(p.x, p.y, z)
}

/// The path of a swing whose leg was caught on an edge (with the feet's loads, `caught`: its
/// foot searched below its foothold while its shin rested on a step's edge just ahead;
/// `Controller::raise` starts it again from where the foot is): straight up to its peak,
/// `height` above `from`, and only then along the ground to `to` beyond the edge, descending
/// as `swing_point_landing` does after its peak. Going along while it rose (the path of
/// `swing_point`) would drag the shin over the edge it rests on. Position and velocity are
/// continuous (the along-ground part starts and ends at rest).
pub fn swing_point_over(from: &Vec3, to: &Vec3, height: f64, tau: f64, band: f64) -> Vec3 {
    use swing_profile::PEAK;
    let tau = tau.clamp(0.0, 1.0);
    // the along-ground share: none while rising, minimum jerk over the descent
    let along = if tau <= PEAK { 0.0 } else { Profile::MinJerk.s((tau - PEAK) / (1.0 - PEAK)) };
    // the height part of `swing_point_landing` (its along-ground part taken out)
    let up = swing_point_landing(from, to, height, tau, band) - (to - from) * Profile::MinJerk.s(tau);
    up + (to - from) * along
}

/// The path of a swing back from a refused step (`Controller::swing_back`): straight up from
/// `from` to its peak, `height` above it (and no lower than `to`), over the first third of the
/// swing; along at that height to above `to` over the second; straight down onto `to` over the
/// last; each part minimum jerk, at rest where it meets the next (position and velocity
/// continuous). Why: the foot comes back from below the edge of a step it searched down past,
/// a few mm beyond its face, to a place `RETREAT` back from that edge. Going along while it
/// rose (the path of `swing_point_vertical`) drove it into the face 4 cm below the top, and
/// the leg levered the body up off every foot; going along while it descended
/// (`swing_point_over`) set it down on the edge's corner at 98 N (the ripple walking back off
/// the 7 cm step, docs/controller.md "A step the legs cannot take").
pub fn swing_point_back(from: &Vec3, to: &Vec3, height: f64, tau: f64) -> Vec3 {
    const THIRD: f64 = 1.0 - swing_profile::BACK_DESCENT;
    let tau = tau.clamp(0.0, 1.0);
    let peak = (from.z + height).max(to.z);
    let part = |start: f64| Profile::MinJerk.s(((tau - start) / THIRD).clamp(0.0, 1.0));
    let z = if tau <= THIRD {
        from.z + (peak - from.z) * part(0.0)
    } else if tau < swing_profile::BACK_DESCENT {
        peak
    } else {
        peak + (to.z - peak) * part(swing_profile::BACK_DESCENT)
    };
    let p = from + (to - from) * part(THIRD);
    Vec3::new(p.x, p.y, z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_caught_swing_goes_straight_up_to_its_peak_then_over_continuously() {
        // caught 7 mm up, its foothold 7 cm further on: it must not move towards the edge
        // while it rises
        let (from, to, h, band) = (Vec3::new(0.36, -0.18, 0.007), Vec3::new(0.43, -0.18, 0.007), 0.03, 0.012);
        for k in 0..=500 {
            let tau = k as f64 / 1000.0;
            let p = swing_point_over(&from, &to, h, tau, band);
            assert_eq!((p.x, p.y), (from.x, from.y), "moved along at tau {tau}");
            assert!((p.z - swing_point(&from, &to, h, tau).z).abs() < 1e-15, "not the swing's rise at tau {tau}");
        }
        assert!((swing_point_over(&from, &to, h, 0.5, band).z - (from.z + h)).abs() < 1e-15);
        let d = 1e-6;
        for k in 0..1000 {
            let tau = k as f64 / 1000.0;
            let (a, b) = (swing_point_over(&from, &to, h, tau, band), swing_point_over(&from, &to, h, tau + d, band));
            assert!((b - a).norm() < 1e-6, "a jump at tau {tau}");
        }
        assert!((swing_point_over(&from, &to, h, 1.0, band) - to).norm() < 1e-12);
    }

    #[test]
    fn the_landing_path_is_the_swing_to_its_peak_and_continuous_after() {
        let (from, to) = (Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.05, 0.0, 0.01));
        for k in 0..=500 {
            let tau = k as f64 / 1000.0;
            assert_eq!(swing_point_landing(&from, &to, 0.03, tau, 0.012), swing_point(&from, &to, 0.03, tau));
        }
        let d = 1e-6;
        for k in 500..1000 {
            let tau = k as f64 / 1000.0;
            let (a, b) = (swing_point_landing(&from, &to, 0.03, tau, 0.012), swing_point_landing(&from, &to, 0.03, tau + d, 0.012));
            assert!((b - a).norm() < 1e-6, "a jump at tau {tau}");
        }
        assert!((swing_point_landing(&from, &to, 0.03, 1.0, 0.012) - to).norm() < 1e-12);
    }

    #[test]
    fn a_landing_foot_meets_ground_9_mm_early_at_under_six_tenths_of_the_swings_speed() {
        // the fastest descent (per unit of tau) within 9 mm of the foothold (where a first
        // step onto a 10 deg ramp meets it): constant on the landing path
        let (from, to, h, band) = (Vec3::zeros(), Vec3::new(0.05, 0.0, 0.0), 0.03, 0.012);
        let d = 1e-6;
        let mut worst_landing: f64 = 0.0;
        let mut worst_swing: f64 = 0.0;
        for k in 0..2000 {
            let tau = 0.5 + 0.5 * k as f64 / 2000.0;
            let z = swing_point_landing(&from, &to, h, tau, band).z;
            if z <= band * 0.75 {
                let v = (swing_point_landing(&from, &to, h, tau + d, band).z - z) / d;
                worst_landing = worst_landing.max(-v);
            }
            let zs = swing_point(&from, &to, h, tau).z;
            if zs <= band * 0.75 && zs > 0.0 {
                worst_swing = worst_swing.max(-(swing_point(&from, &to, h, tau + d).z - zs) / d);
            }
        }
        // the band at a constant speed over half the descent: band / 0.25 per unit of tau
        assert!((worst_landing - band / 0.25).abs() < 1e-3 * band / 0.25, "{worst_landing}");
        assert!(worst_landing < 0.6 * worst_swing, "{worst_landing} against {worst_swing}");
    }

    #[test]
    fn the_vertical_landing_goes_along_first_then_straight_down_its_band_ever_slower_to_the_foothold() {
        // (a 5 cm step onto ground 1 cm higher, the 3 cm swing, the 12 mm band, share 1/2)
        let (from, to, h, band, share) = (Vec3::new(0.1, -0.2, 0.0), Vec3::new(0.15, -0.2, 0.01), 0.03, 0.012, 0.5);
        let d = 1e-6;
        let r = swing_profile::LANDING_SLOWDOWN;
        let mean = band / share;
        let (mut at_top, mut at_foothold) = (0.0, 0.0);
        let mut last_v = f64::INFINITY;
        for k in 0..=1000 {
            let tau = k as f64 / 1000.0;
            let p = swing_point_vertical(&from, &to, h, tau, band, share);
            // continuous
            if k < 1000 {
                assert!((swing_point_vertical(&from, &to, h, tau + d, band, share) - p).norm() < 1e-6, "a jump at tau {tau}");
            }
            // never below the line from lift-off to foothold, at most the height above it
            let s = Profile::MinJerk.s((tau / (1.0 - share)).min(1.0));
            let above = p.z - (from.z + (to.z - from.z) * s);
            assert!(above >= -1e-12 && above <= h + 1e-12, "{above} m above the line at tau {tau}");
            if tau >= 1.0 - share {
                // over the foothold, straight down, ever slower: its speed falls with the height
                // left, ln r (height + band / (r - 1)) per unit of the band's share
                assert!((p.x - to.x).abs() < 1e-12 && (p.y - to.y).abs() < 1e-12, "moving along at tau {tau}");
                if tau < 1.0 {
                    let v = -(swing_point_vertical(&from, &to, h, tau + d, band, share).z - p.z) / d;
                    let left = p.z - to.z;
                    let expected = libm::log(r) * (left + band / (r - 1.0)) / share;
                    assert!((v - expected).abs() < 1e-4 * mean, "{v} at {left} m above, expected {expected}");
                    assert!(v <= last_v + 1e-9, "faster at tau {tau}");
                    last_v = v;
                    if k == 500 {
                        at_top = v;
                    }
                    at_foothold = v;
                }
            }
        }
        // r ln r / (r - 1) times the mean speed band / share at the band's top (where the Hermite
        // above meets it with that slope), ln r / (r - 1) of it at the foothold (under half of
        // a band at one speed: r > 1)
        let k = libm::log(r) / (r - 1.0);
        assert!(r > 1.0 && k < 0.5);
        assert!((at_top / mean - r * k).abs() < 1e-3, "{at_top}");
        assert!((at_foothold / mean - k).abs() < 0.01 * k, "{at_foothold}");
        // the band's end speed in m/s in a 0.5 s swing: ln r / (r - 1) of 0.048 m/s
        let v_end = vertical_landing_end_speed(band, share, 0.5);
        assert!((v_end - 0.048 * k).abs() < 1e-12 && (v_end - at_foothold / 0.5).abs() < 0.01 * v_end, "{v_end}");
        assert!((swing_point_vertical(&from, &to, h, 0.3, band, share).z - (from.z + (to.z - from.z) * Profile::MinJerk.s(0.6) + h)).abs() < 1e-12, "not at its peak");
        assert!((swing_point_vertical(&from, &to, h, 1.0, band, share) - to).norm() < 1e-12);
        assert!((swing_point_vertical(&from, &to, h, 0.0, band, share) - from).norm() < 1e-12);
        assert!((swing_point_vertical(&from, &to, h, 1.0 - share, band, share).z - (to.z + band)).abs() < 1e-12, "the band's top");
    }
    #[test]
    fn a_climbing_landing_goes_straight_up_above_the_top_before_it_goes_along_then_down_its_band_as_the_vertical_one() {
        // the tripod's middle foot 1 cm short of the 4 cm step's face (its front touches it),
        // its foothold 5 cm on, on the top: the 3 cm swing, the 12 mm band, share 1/2
        let (from, to, h, band, share) = (Vec3::new(0.30, 0.2, 0.0), Vec3::new(0.35, 0.2, 0.04), 0.03, 0.012, 0.5);
        let d = 1e-6;
        let moved = 1.0 - share;
        let mut went_along = false;
        for k in 0..=1000 {
            let tau = k as f64 / 1000.0;
            let p = swing_point_climbing(&from, &to, h, tau, band, share);
            if k < 1000 {
                assert!((swing_point_climbing(&from, &to, h, tau + d, band, share) - p).norm() < 1e-6, "a jump at tau {tau}");
            }
            // not a millimetre along until its lowest point is over the top by the band, and
            // no lower until it is over its foothold: the face is never met on the way,
            // wherever it stands between lift-off and foothold
            if (p.xy() - from.xy()).norm() > 1e-9 && tau < moved {
                went_along = true;
                assert!(p.z >= to.z + band - 1e-9, "{} m along at {} m, under the top's band at tau {tau}", (p.xy() - from.xy()).norm(), p.z);
            }
            // never higher than its peak, the height above the higher end
            assert!(p.z <= to.z + h + 1e-12, "{} at tau {tau}", p.z);
            // over the foothold from 1 - share on: the vertical landing's band, to the bit's
            // tolerance (the same heights at the same shares, hence the same speeds)
            if tau >= moved {
                assert!((p.x - to.x).abs() < 1e-12 && (p.y - to.y).abs() < 1e-12, "moving along at tau {tau}");
                let v = swing_point_vertical(&from, &to, h, tau, band, share);
                assert!((p.z - v.z).abs() < 1e-12, "{} against the vertical band's {} at tau {tau}", p.z, v.z);
            }
        }
        assert!(went_along);
        assert!((swing_point_climbing(&from, &to, h, 0.0, band, share) - from).norm() < 1e-12);
        assert!((swing_point_climbing(&from, &to, h, 1.0, band, share) - to).norm() < 1e-12);
        // the vertical landing, by contrast, is along the way while still under the top: what ran
        // the foot into the edge
        let p = swing_point_vertical(&from, &to, h, 0.1, band, share);
        assert!((p.x - from.x) > 0.002 && p.z < to.z, "{p:?}");
        // and the ground: a step down (the foothold below) has nothing to clear, along from the start
        let low = Vec3::new(0.35, 0.2, -0.04);
        assert!(swing_point_climbing(&from, &low, h, 0.05, band, share).x > from.x);
    }

    #[test]
    fn a_swing_back_goes_straight_up_then_along_at_its_peak_then_straight_down() {
        // from 4.7 cm below a step's top and 1 mm short of its face (x = -0.345 - 0.01 foot
        // radius) back to 2 cm onto the top: no move along below the peak, none above `to`'s
        // column but straight down, continuous, and at `to` at the end
        let (from, to, h) = (Vec3::new(-0.356, -0.18, -0.047), Vec3::new(-0.33, -0.18, 0.0), 0.077);
        let peak = from.z + h;
        let d = 1e-6;
        for k in 0..=1000 {
            let tau = k as f64 / 1000.0;
            let p = swing_point_back(&from, &to, h, tau);
            if p.z < peak - 1e-12 && tau < 0.5 {
                assert_eq!((p.x, p.y), (from.x, from.y), "moved along below its peak at tau {tau}");
            }
            if p.z < peak - 1e-12 && tau > 0.5 {
                assert!((p.x - to.x).abs() < 1e-15 && (p.y - to.y).abs() < 1e-15, "not above its foothold descending at tau {tau}");
            }
            assert!(p.z >= from.z - 1e-15 && p.z <= peak + 1e-15);
            let q = swing_point_back(&from, &to, h, (tau + d).min(1.0));
            assert!((q - p).norm() < 1e-6 * 3.0, "a jump at tau {tau}");
        }
        assert!((swing_point_back(&from, &to, h, 0.0) - from).norm() < 1e-15);
        assert!((swing_point_back(&from, &to, h, 1.0) - to).norm() < 1e-15);
        // at rest where the parts meet: the speed there is far below the parts' mean
        for t in [1.0 / 3.0, 2.0 / 3.0] {
            let v = (swing_point_back(&from, &to, h, t + d) - swing_point_back(&from, &to, h, t - d)).norm() / (2.0 * d);
            assert!(v < 1e-3, "moving {v} per unit of tau at tau {t}");
        }
    }
}
