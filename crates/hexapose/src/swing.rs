//! The swing path: how a foot's reference point travels through the air from lift-off to
//! touchdown (docs/math.md section 6). The controller carries every swinging foot on it.

use crate::rotation::Vec3;
use crate::trajectory::Profile;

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

