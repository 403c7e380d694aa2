//! How the robot's weight is shared by its feet (docs/controller.md, "Sag compensation"): the
//! static ground reactions of the stance feet (`stance_forces`), the same with each foot's
//! share of the load between 0 and 1 (`stance_forces_shared`), and the shares over a
//! hand-over, when a foot lands or lifts off (`handover_share`, from `stance_margins`).
//!
//! No allocation: every output goes into the caller's slices.

use crate::body::MAX_LEGS;
use crate::rotation::{Mat3, Vec3};

/// The ground reactions (N, W) that carry `weight` (N) at the COG `c_W` on the stance feet's
/// contact points `p_WA` (`stance[i]`), all along `up_W` (unit): f_i = lambda_i up with
/// lambda the minimum-norm solution of
///   sum lambda_i = weight,  sum lambda_i d_i = 0  (d_i: p_i - c projected on the plane
///   normal to up, in two axes of it: the moments about the COG),
/// lambda = A^T (A A^T)^-1 b, rows of A (1, d_i). It is the share of equal vertical springs
/// under a rigid body (each foot's load linear in its position), the load of equally stiff
/// legs. With fewer than three stance feet, or all on a line, the moments cannot be balanced
/// in every direction: the weight is then shared equally. A foot may come out with a negative
/// load (a pull) when the COG is near the support polygon's edge: kept, so that the balance
/// holds (the controller keeps the COG inside by its margin). Swinging feet get zero.
/// `stance_forces_shared` with every share 1 (stance) or 0, to the bit.
pub fn stance_forces(p_WA: &[Vec3], stance: &[bool], c_W: &Vec3, up_W: &Vec3, weight: f64, f_W_out: &mut [Vec3]) {
    let mut share = [0.0; MAX_LEGS];
    for (s, &down) in share.iter_mut().zip(stance) {
        *s = if down { 1.0 } else { 0.0 };
    }
    let n = stance.len().min(MAX_LEGS);
    stance_forces_shared(p_WA, &share[..n], c_W, up_W, weight, f_W_out);
}

/// `stance_forces` with each foot's spring scaled by its share `share[i]` in [0, 1] (0: not
/// carrying, 1: a stance foot; between: a foot taking or giving up its load, a hand-over):
/// lambda the minimum of sum lambda_i^2 / s_i under the same balances,
///   lambda = S A^T (A S A^T)^-1 b,   S = diag(s),
/// the load of vertical springs of stiffness s_i under a rigid body. A foot with share 0
/// carries nothing, so a foot whose share ramps up from 0 takes its load continuously rather
/// than at one instant. With fewer than three feet of share > 0, or all on a line, the weight is
/// shared in proportion to the shares. A share outside [0, 1] or not finite is taken as 0 (no
/// load on a foot that may not be on the ground).
pub fn stance_forces_shared(p_WA: &[Vec3], share: &[f64], c_W: &Vec3, up_W: &Vec3, weight: f64, f_W_out: &mut [Vec3]) {
    let n = p_WA.len().min(share.len()).min(f_W_out.len()).min(MAX_LEGS);
    let up = up_W / up_W.norm();
    // two unit axes normal to up
    let helper = if up.x.abs() < 0.9 { Vec3::x() } else { Vec3::y() };
    let e1 = up.cross(&helper).normalize();
    let e2 = up.cross(&e1);
    let mut rows = [[0.0f64; 3]; MAX_LEGS];
    let mut weights = [0.0f64; MAX_LEGS];
    let mut gram = Mat3::zeros();
    let mut n_stance = 0usize;
    let mut total_share = 0.0;
    for i in 0..n {
        f_W_out[i] = Vec3::zeros();
        let s = share[i];
        if s > 0.0 && s <= 1.0 {
            let d = p_WA[i] - c_W;
            let row = [1.0, d.dot(&e1), d.dot(&e2)];
            for a in 0..3 {
                for b in 0..3 {
                    gram[(a, b)] += s * row[a] * row[b];
                }
            }
            rows[i] = row;
            weights[i] = s;
            n_stance += 1;
            total_share += s;
        }
    }
    if n_stance == 0 {
        return;
    }
    // the Gram matrix's determinant against its scale (m^4 per foot^3): below, the feet are
    // (nearly) on a line
    let scale = gram[(1, 1)] + gram[(2, 2)];
    let inverse = if n_stance >= 3 && gram.determinant() > 1e-9 * total_share * scale * scale {
        gram.try_inverse()
    } else {
        None
    };
    for i in 0..n {
        let s = weights[i];
        if s == 0.0 {
            continue;
        }
        let lambda = match inverse {
            // y = (A S A^T)^-1 (weight, 0, 0): the first column times the weight
            Some(inv) => s * weight * (rows[i][0] * inv[(0, 0)] + rows[i][1] * inv[(1, 0)] + rows[i][2] * inv[(2, 0)]),
            None => weight * s / total_share,
        };
        f_W_out[i] = up * lambda;
    }
}

/// A foot's share of the load (`stance_forces_shared`) over a hand-over of `ramp_s` seconds,
/// centred on its touchdown and on its lift-off: `margin_s` is the signed time from the
/// nearest of them (> 0 in stance, < 0 in swing), and the share rises from 0 at `-ramp_s / 2`
/// to 1 at `+ramp_s / 2` on a smoothstep (3 x^2 - 2 x^3: the load's rate without a jump at
/// either end), x = 1/2 + margin / ramp. So a landing foot takes its load, and the foot that
/// lifts off gives it up, over `ramp_s` rather than at one instant (a tripod's hand-over: the
/// two tripods share the weight for `ramp_s`). `ramp_s` 0 (or not > 0): 1 in stance, 0 in
/// swing, the static model's hand-over at one instant.
pub fn handover_share(margin_s: f64, ramp_s: f64) -> f64 {
    if !(ramp_s > 0.0) {
        return if margin_s > 0.0 { 1.0 } else { 0.0 };
    }
    let x = (0.5 + margin_s / ramp_s).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The signed margin (s) of each sample of one foot's stance flags `stance` at `times_s`
/// (increasing): the time to the nearest change of the flag (a touchdown or a lift-off, each
/// half-way between the two samples it falls between), positive where the foot is in stance
/// and negative in swing; infinite (signed) for a foot that never changes. Into `out`
/// (`stance.len()`), for `handover_share`.
pub fn stance_margins(times_s: &[f64], stance: &[bool], out: &mut [f64]) {
    let n = times_s.len().min(stance.len()).min(out.len());
    // forward: the time since the last change
    let mut last = f64::NEG_INFINITY;
    for k in 0..n {
        if k > 0 && stance[k] != stance[k - 1] {
            last = 0.5 * (times_s[k - 1] + times_s[k]);
        }
        out[k] = times_s[k] - last;
    }
    // backward: the time to the next change, the nearer of the two, signed
    let mut next = f64::INFINITY;
    for k in (0..n).rev() {
        if k + 1 < n && stance[k] != stance[k + 1] {
            next = 0.5 * (times_s[k] + times_s[k + 1]);
        }
        let d = out[k].min(next - times_s[k]);
        out[k] = if stance[k] { d } else { -d };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// six feet of a hexapod's stance, not quite level nor symmetric (m, H)
    fn uneven_six_feet() -> [Vec3; 6] {
        [
            Vec3::new(0.3, 0.2, 0.0),
            Vec3::new(0.0, 0.25, 0.01),
            Vec3::new(-0.3, 0.2, 0.0),
            Vec3::new(0.3, -0.2, -0.02),
            Vec3::new(0.02, -0.25, 0.0),
            Vec3::new(-0.3, -0.2, 0.0),
        ]
    }

    #[test]
    fn stance_forces_carry_the_weight_and_balance_the_moments_about_the_cog() {
        let feet = uneven_six_feet();
        let c = Vec3::new(0.05, -0.03, 0.2);
        for (stance, up) in [
            ([true; 6], Vec3::z()),
            ([true, false, true, false, true, false], Vec3::z()),
            ([true, true, false, true, true, true], Vec3::new(0.1, -0.05, 1.0).normalize()),
        ] {
            let mut f = [Vec3::zeros(); 6];
            stance_forces(&feet, &stance, &c, &up, 30.0, &mut f);
            let total: Vec3 = f.iter().sum();
            assert!((total - up * 30.0).norm() < 1e-9, "{total:?}");
            let moment: Vec3 = feet.iter().zip(f.iter()).map(|(p, f)| (p - c).cross(f)).sum();
            assert!(moment.norm() < 1e-9, "{moment:?}");
            for i in 0..6 {
                if !stance[i] {
                    assert_eq!(f[i], Vec3::zeros());
                }
            }
        }
    }

    #[test]
    fn stance_forces_share_equally_on_a_symmetric_stance_and_more_on_the_nearer_feet() {
        let feet = [Vec3::new(0.2, 0.2, 0.0), Vec3::new(-0.2, 0.2, 0.0), Vec3::new(-0.2, -0.2, 0.0), Vec3::new(0.2, -0.2, 0.0)];
        let mut f = [Vec3::zeros(); 4];
        stance_forces(&feet, &[true; 4], &Vec3::new(0.0, 0.0, 0.3), &Vec3::z(), 40.0, &mut f);
        for fi in f {
            assert!((fi.z - 10.0).abs() < 1e-9);
        }
        stance_forces(&feet, &[true; 4], &Vec3::new(0.1, 0.0, 0.3), &Vec3::z(), 40.0, &mut f);
        // linear in x: 15 N at the front, 5 N at the back
        assert!((f[0].z - 15.0).abs() < 1e-9 && (f[1].z - 5.0).abs() < 1e-9, "{f:?}");
    }

    #[test]
    fn shares_of_one_and_zero_are_the_stance_flags_to_the_bit() {
        let feet = uneven_six_feet();
        let c = Vec3::new(0.05, -0.03, 0.2);
        let up = Vec3::new(0.1, -0.05, 1.0).normalize();
        // six, a tripod, and two feet (the equal-share fallback)
        for stance in [[true; 6], [true, false, true, false, true, false], [false, true, false, false, true, false]] {
            let share: Vec<f64> = stance.iter().map(|&s| if s { 1.0 } else { 0.0 }).collect();
            let (mut a, mut b) = ([Vec3::zeros(); 6], [Vec3::zeros(); 6]);
            stance_forces(&feet, &stance, &c, &up, 27.9, &mut a);
            stance_forces_shared(&feet, &share, &c, &up, 27.9, &mut b);
            assert_eq!(a, b);
        }
    }

    #[test]
    fn a_half_share_foot_moves_load_to_its_neighbours_as_springs_derived_by_hand() {
        // four feet at a square's corners around the COG, foot 4 with half the stiffness: the
        // balanced loads are W/4 + t (1, -1, 1, -1) (the alternating sum is the only free
        // direction); minimising sum lambda^2 / s gives 2 (W/4 + t) = 3 (W/4 - t), t = W/20:
        // (0.3, 0.2, 0.3, 0.2) W, foot 4's diagonal partner unloaded as much as foot 4
        let a = 0.2;
        let feet = [Vec3::new(a, a, 0.0), Vec3::new(-a, a, 0.0), Vec3::new(-a, -a, 0.0), Vec3::new(a, -a, 0.0)];
        let mut f = [Vec3::zeros(); 4];
        stance_forces_shared(&feet, &[1.0, 1.0, 1.0, 0.5], &Vec3::new(0.0, 0.0, 0.3), &Vec3::z(), 40.0, &mut f);
        for (fi, want) in f.iter().zip([12.0, 8.0, 12.0, 8.0]) {
            assert!((fi.z - want).abs() < 1e-9 && fi.x == 0.0 && fi.y == 0.0, "{f:?}");
        }
    }

    #[test]
    fn a_share_going_to_zero_hands_the_load_over_continuously() {
        // a tripod's hand-over: one tripod's share falling as the other's rises; the loads
        // always carry the weight without moment, and a share near 0 carries nearly nothing
        let feet = [
            Vec3::new(0.3, 0.2, 0.0),
            Vec3::new(0.0, 0.25, 0.0),
            Vec3::new(-0.3, 0.2, 0.0),
            Vec3::new(0.3, -0.2, 0.0),
            Vec3::new(0.0, -0.25, 0.0),
            Vec3::new(-0.3, -0.2, 0.0),
        ];
        let c = Vec3::new(0.01, 0.02, 0.15);
        let (tripod_a, tripod_b) = ([0usize, 4, 2], [3usize, 1, 5]);
        let mut only_a = [Vec3::zeros(); 6];
        stance_forces(&feet, &[true, false, true, false, true, false], &c, &Vec3::z(), 30.0, &mut only_a);
        let mut last_a = f64::INFINITY;
        for k in 0..=100 {
            let x = k as f64 / 100.0;
            let mut share = [0.0; 6];
            for &i in &tripod_a {
                share[i] = 1.0 - x;
            }
            for &i in &tripod_b {
                share[i] = x;
            }
            let mut f = [Vec3::zeros(); 6];
            stance_forces_shared(&feet, &share, &c, &Vec3::z(), 30.0, &mut f);
            let total: f64 = f.iter().map(|f| f.z).sum();
            let moment: Vec3 = feet.iter().zip(f.iter()).map(|(p, f)| (p - c).cross(f)).sum();
            assert!((total - 30.0).abs() < 1e-9 && moment.norm() < 1e-9, "x {x}: {total} N, {moment:?}");
            let on_a: f64 = tripod_a.iter().map(|&i| f[i].z).sum();
            assert!(on_a <= last_a + 1e-9, "tripod A's load must fall as its share does: {on_a} after {last_a}");
            last_a = on_a;
            if k == 0 {
                assert_eq!(f, only_a);
            }
        }
        assert!(last_a.abs() < 1e-9);
        // a share of 1e-9: within a micronewton of the foot in swing
        let mut share = [1.0, 0.0, 1.0, 0.0, 1.0, 0.0];
        share[1] = 1e-9;
        let mut f = [Vec3::zeros(); 6];
        stance_forces_shared(&feet, &share, &c, &Vec3::z(), 30.0, &mut f);
        for i in 0..6 {
            assert!((f[i] - only_a[i]).norm() < 1e-6, "foot {i}: {:?} against {:?}", f[i], only_a[i]);
        }
    }

    #[test]
    fn the_handover_share_is_a_smoothstep_centred_on_the_change_and_a_flag_without_ramp() {
        assert_eq!(handover_share(0.0, 0.04), 0.5);
        assert_eq!(handover_share(0.02, 0.04), 1.0);
        assert_eq!(handover_share(-0.02, 0.04), 0.0);
        assert_eq!(handover_share(0.5, 0.04), 1.0);
        // x = 0.75: 3 x^2 - 2 x^3 = 0.84375; symmetric about the change
        assert!((handover_share(0.01, 0.04) - 0.84375).abs() < 1e-15);
        assert!((handover_share(-0.01, 0.04) - 0.15625).abs() < 1e-15);
        for ramp in [0.0, -1.0, f64::NAN] {
            assert_eq!(handover_share(1e-12, ramp), 1.0);
            assert_eq!(handover_share(-1e-12, ramp), 0.0);
            assert_eq!(handover_share(f64::INFINITY, ramp), 1.0);
        }
    }

    #[test]
    fn stance_margins_count_from_the_midpoint_of_each_change() {
        let times = [0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06];
        let stance = [true, true, false, false, false, true, true];
        let mut m = [0.0; 7];
        stance_margins(&times, &stance, &mut m);
        // lift-off at 0.015, touchdown at 0.045
        let want = [0.015, 0.005, -0.005, -0.015, -0.005, 0.005, 0.015];
        for (got, want) in m.iter().zip(want) {
            assert!((got - want).abs() < 1e-15, "{m:?}");
        }
        stance_margins(&times, &[true; 7], &mut m);
        assert!(m.iter().all(|&x| x == f64::INFINITY));
        stance_margins(&times, &[false; 7], &mut m);
        assert!(m.iter().all(|&x| x == f64::NEG_INFINITY));
    }
}
