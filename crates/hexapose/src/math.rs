//! Scalar float functions that work with and without `std`.
//!
//! With `std` they are the platform's; without it, libm's. Keeping the switch in one place
//! lets every other module write `math::sin(x)` and build for a microcontroller unchanged.

macro_rules! unary {
    ($($name:ident),*) => {$(
        #[inline(always)]
        pub fn $name(x: f64) -> f64 {
            #[cfg(feature = "std")]
            { x.$name() }
            #[cfg(not(feature = "std"))]
            { libm::$name(x) }
        }
    )*};
}
unary!(sin, cos, acos, atan, sqrt, ceil);

#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        y.atan2(x)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::atan2(y, x)
    }
}

/// (sin x, cos x) from one argument reduction. Always libm's: std's `f64::sin_cos` calls
/// sin and cos one after the other, and libm's `sincos` measured about 30 % faster than that
/// (docs/performance.md).
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// atan2(y, x), taken as atan(y / x) in the right half-plane (x > 0), where the two are equal
/// and the platform's atan costs about half its atan2 (docs/performance.md); elsewhere atan2.
/// Joint angles are nearly always in the right half-plane.
#[inline(always)]
pub fn atan2_fast(y: f64, x: f64) -> f64 {
    if x > 0.0 {
        atan(y / x)
    } else {
        atan2(y, x)
    }
}

/// The largest |x| for `asin_small`.
pub const ASIN_SMALL_MAX: f64 = 1e-2;

/// asin(x) for |x| <= `ASIN_SMALL_MAX` by its series x (1 + x^2/6 + 3 x^4/40 + 5 x^6/112): the
/// next term, 35 x^9/1152, is below 3.1e-18 |x| there, a thirtieth of the last bit, so this is
/// exact to round-off without an angle function. Used for the small angle differences of the
/// roll angle of `holonomic`.
#[inline(always)]
pub fn asin_small(x: f64) -> f64 {
    debug_assert!(x.abs() <= ASIN_SMALL_MAX);
    let x2 = x * x;
    x * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0))))
}

#[inline(always)]
pub fn hypot(x: f64, y: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.hypot(y)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::hypot(x, y)
    }
}

/// The largest x in [lo, hi] that `passes` found by `iterations` halvings, given that `lo`
/// passes and that passing is monotone (all below a threshold pass): the last passing midpoint,
/// or `lo`. Within (hi - lo) / 2^iterations of the threshold, below it.
pub fn bisect_highest(mut lo: f64, mut hi: f64, iterations: u32, mut passes: impl FnMut(f64) -> bool) -> f64 {
    for _ in 0..iterations {
        let mid = 0.5 * (lo + hi);
        if passes(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Wraps an angle into (-pi, pi].
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    use core::f64::consts::PI;
    if a > -PI && a <= PI {
        return a;
    }
    let two_pi = 2.0 * PI;
    let mut w = a - two_pi * libm::floor((a + PI) / two_pi);
    if w <= -PI {
        w += two_pi;
    }
    w
}
