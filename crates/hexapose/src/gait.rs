//! Gaits as phase tables: the legs form groups that swing one after another.
//!
//! Group g of G starts its swing at the cycle fraction g / G and swings for (1 - duty) of the
//! cycle, so with duty = 1 - 1/G exactly one group is in the air at a time, and with a larger
//! duty the groups overlap on the ground. Feet on the ground at once: n_legs minus the legs of
//! at most one group.
//!
//! The standard gaits take their groups from the robot's geometry: the side of each leg is
//! the sign of its root's y, its place on that side the order of the roots' x (rear first).
//! - `tripod`: legs alternate along each side and across: 2 groups (duty 1/2);
//! - `ripple`: as many groups as legs per side; right leg k in group k, left leg k in group
//!   (k + ceil(m / 2)) mod m, so the two sides run half a cycle apart (duty 1 - 1/m);
//! - `wave`: one leg at a time, right side rear to front, then left (duty 1 - 1/n_legs).

use crate::body::{Robot, MAX_LEGS};
use crate::error::{Error, Result};

/// A standard gait.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GaitKind {
    Tripod,
    Ripple,
    Wave,
}

impl GaitKind {
    pub const ALL: [GaitKind; 3] = [GaitKind::Tripod, GaitKind::Ripple, GaitKind::Wave];

    pub fn name(self) -> &'static str {
        match self {
            GaitKind::Tripod => "tripod",
            GaitKind::Ripple => "ripple",
            GaitKind::Wave => "wave",
        }
    }
}

/// The phase table of a gait: each leg's swing group, and the duty factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitPattern {
    groups: [usize; MAX_LEGS],
    n_legs: usize,
    n_groups: usize,
    duty: f64,
}

impl GaitPattern {
    /// A phase table from each leg's group (0 .. G-1, every group used) and the duty factor,
    /// the share of the cycle a foot is on the ground: 1 - 1/G <= duty < 1.
    pub fn from_groups(groups: &[usize], duty: f64) -> Result<GaitPattern> {
        if groups.is_empty() || groups.len() > MAX_LEGS {
            return Err(Error::InvalidGait { what: "a gait has 1 to 8 legs" });
        }
        let n_groups = groups.iter().max().map_or(0, |g| g + 1);
        if (0..n_groups).any(|g| !groups.contains(&g)) {
            return Err(Error::InvalidGait { what: "swing groups must be numbered 0 .. G-1, each used" });
        }
        if n_groups < 2 {
            return Err(Error::InvalidGait { what: "a gait needs at least two swing groups" });
        }
        if !duty.is_finite() {
            return Err(Error::NonFinite { what: "duty factor" });
        }
        // below 1 - 1/G two groups would be in the air at once
        if !(duty >= 1.0 - 1.0 / n_groups as f64 - 1e-12 && duty < 1.0) {
            return Err(Error::InvalidGait { what: "duty factor must be in [1 - 1/groups, 1)" });
        }
        let mut table = [0; MAX_LEGS];
        table[..groups.len()].copy_from_slice(groups);
        Ok(GaitPattern { groups: table, n_legs: groups.len(), n_groups, duty })
    }

    /// A standard gait for `robot`, with its smallest duty factor unless `duty` is given.
    pub fn standard(robot: &Robot, kind: GaitKind, duty: Option<f64>) -> Result<GaitPattern> {
        let (right, left) = sides(robot)?;
        let m = right.len;
        let mut groups = [0usize; MAX_LEGS];
        let n_groups = match kind {
            GaitKind::Tripod => {
                for k in 0..m {
                    groups[right.legs[k]] = k % 2;
                    groups[left.legs[k]] = (k + 1) % 2;
                }
                2
            }
            GaitKind::Ripple => {
                if m < 2 {
                    return Err(Error::InvalidGait { what: "ripple needs two or more legs per side" });
                }
                for k in 0..m {
                    groups[right.legs[k]] = k;
                    groups[left.legs[k]] = (k + m.div_ceil(2)) % m;
                }
                m
            }
            GaitKind::Wave => {
                for k in 0..m {
                    groups[right.legs[k]] = k;
                    groups[left.legs[k]] = m + k;
                }
                2 * m
            }
        };
        let duty = duty.unwrap_or(1.0 - 1.0 / n_groups as f64);
        GaitPattern::from_groups(&groups[..robot.n_legs()], duty)
    }

    #[inline]
    pub fn duty(&self) -> f64 {
        self.duty
    }

    #[inline]
    pub fn n_groups(&self) -> usize {
        self.n_groups
    }

    /// Each leg's swing group (n_legs).
    #[inline]
    pub fn groups(&self) -> &[usize] {
        &self.groups[..self.n_legs]
    }

    /// The cycle fraction at which leg `i` lifts off: group / G.
    #[inline]
    pub fn swing_start(&self, i: usize) -> f64 {
        self.groups[i] as f64 / self.n_groups as f64
    }

    /// The share of the cycle a foot is in the air: 1 - duty.
    #[inline]
    pub fn swing_share(&self) -> f64 {
        1.0 - self.duty
    }

    /// Whether leg `i` is on the ground at cycle fraction `phase` of a gait that runs forever.
    pub fn in_stance(&self, i: usize, phase: f64) -> bool {
        let since_lift = phase - self.swing_start(i);
        since_lift - libm::floor(since_lift) >= self.swing_share()
    }
}

/// The legs of one side, rear to front.
struct Side {
    legs: [usize; MAX_LEGS],
    len: usize,
}

/// Right (y < 0) and left (y > 0) legs, each ordered by the root's x, rear first.
fn sides(robot: &Robot) -> Result<(Side, Side)> {
    let mut right = Side { legs: [0; MAX_LEGS], len: 0 };
    let mut left = Side { legs: [0; MAX_LEGS], len: 0 };
    for (i, leg) in robot.legs().iter().enumerate() {
        let side = if leg.p_BO.y < 0.0 {
            &mut right
        } else if leg.p_BO.y > 0.0 {
            &mut left
        } else {
            return Err(Error::InvalidGait { what: "a standard gait needs every leg root off the body's x axis" });
        };
        side.legs[side.len] = i;
        side.len += 1;
    }
    if right.len != left.len || right.len == 0 {
        return Err(Error::InvalidGait { what: "a standard gait needs as many legs on the left as on the right" });
    }
    for side in [&mut right, &mut left] {
        let x = |i: usize| robot.legs()[i].p_BO.x;
        side.legs[..side.len].sort_unstable_by(|a, b| x(*a).total_cmp(&x(*b)));
    }
    Ok((right, left))
}
