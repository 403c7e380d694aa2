//! Euler conventions, rotation vectors and slerp against hand-built matrices.
#![allow(non_snake_case)]

use approx::assert_relative_eq;
use crate::common::DEG;
use hexapose::rotation::*;
use proptest::prelude::*;

fn is_rotation(r: &Mat3) -> bool {
    (r.transpose() * r - Mat3::identity()).abs().max() < 1e-12 && (r.determinant() - 1.0).abs() < 1e-12
}

#[test]
fn paper_convention_equals_paper_eq20_in_paper_axes_converted_to_ours() {
    // Paper eq. 20 as meant: R_p = Rz(alpha) Ry(beta) Rx(gamma) in the paper's axes
    // (x right, y forward, z up). Our axes: x = paper y, y = -paper x, z = z, so
    // v_ours = P v_paper with P below, and the same physical rotation is P R_p P^T.
    let P = Mat3::new(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    for &(a, b, g) in &[(5.0, 8.0, 5.0), (-30.0, 20.0, -10.0), (170.0, -45.0, 60.0)] {
        let (a, b, g) = (a * DEG, b * DEG, g * DEG);
        let R_paper_axes = rot_z(a) * rot_y(b) * rot_x(g);
        let expected = P * R_paper_axes * P.transpose();
        assert_relative_eq!(from_euler(EulerConvention::Paper, [a, b, g]), expected, epsilon = 1e-14);
    }
}

#[test]
fn paper_angles_have_the_paper_physical_meaning() {
    // positive heading turns the nose (x) to the left (+y)
    let r = from_euler(EulerConvention::Paper, [90.0 * DEG, 0.0, 0.0]);
    assert_relative_eq!(r * Vec3::x(), Vec3::y(), epsilon = 1e-15);
    // positive roll about the forward axis lowers the right side: the left axis (+y) goes up
    let r = from_euler(EulerConvention::Paper, [0.0, 90.0 * DEG, 0.0]);
    assert_relative_eq!(r * Vec3::y(), Vec3::z(), epsilon = 1e-15);
    // positive pitch about the paper's right axis raises the nose
    let r = from_euler(EulerConvention::Paper, [0.0, 0.0, 90.0 * DEG]);
    assert_relative_eq!(r * Vec3::x(), Vec3::z(), epsilon = 1e-15);
}

#[test]
fn ypr_is_z_then_y_then_x_hand_built() {
    let (y, p, r): (f64, f64, f64) = (0.3, -0.2, 0.7);
    let (cy, sy, cp, sp, cr, sr) = (y.cos(), y.sin(), p.cos(), p.sin(), r.cos(), r.sin());
    let expected = Mat3::new(
        cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
        -sp, cp * sr, cp * cr,
    );
    assert_relative_eq!(from_euler(EulerConvention::Ypr, [y, p, r]), expected, epsilon = 1e-15);
}

#[test]
fn the_two_conventions_differ_for_the_same_numbers() {
    let angles = [5.0 * DEG, 8.0 * DEG, 5.0 * DEG];
    let a = from_euler(EulerConvention::Paper, angles);
    let b = from_euler(EulerConvention::Ypr, angles);
    assert!((a - b).abs().max() > 1e-3);
}

#[test]
fn euler_at_gimbal_lock_still_reproduces_the_rotation() {
    for conv in [EulerConvention::Ypr, EulerConvention::Paper] {
        let r = from_euler(conv, [0.4, 90.0 * DEG, 0.3]);
        let back = from_euler(conv, to_euler(conv, &r));
        assert_relative_eq!(back, r, epsilon = 1e-9);
    }
}

#[test]
fn log_is_accurate_for_tiny_and_near_pi_angles() {
    for &angle in &[1e-12, 1e-7, 1e-4, 0.5, 3.0, std::f64::consts::PI - 1e-8] {
        let axis = Vec3::new(0.2, -0.5, 0.84).normalize();
        let v = axis * angle;
        let back = log_so3(&exp_so3(&v));
        assert_relative_eq!(back, v, epsilon = 1e-12 * angle.max(1e-3), max_relative = 1e-9);
    }
}

#[test]
fn slerp_moves_at_constant_angular_speed_along_the_geodesic() {
    let r0 = from_euler(EulerConvention::Ypr, [0.1, 0.2, 0.3]);
    let r1 = from_euler(EulerConvention::Ypr, [1.0, -0.4, 0.9]);
    let total = angle_between(&r0, &r1);
    assert_relative_eq!(slerp(&r0, &r1, 0.0), r0, epsilon = 1e-14);
    assert_relative_eq!(slerp(&r0, &r1, 1.0), r1, epsilon = 1e-13);
    for &s in &[0.25, 0.5, 0.8] {
        let rs = slerp(&r0, &r1, s);
        assert_relative_eq!(angle_between(&r0, &rs), s * total, epsilon = 1e-12);
        assert_relative_eq!(angle_between(&rs, &r1), (1.0 - s) * total, epsilon = 1e-12);
    }
}

proptest! {
    #[test]
    fn euler_round_trip_both_conventions(a in -3.1f64..3.1, b in -1.55f64..1.55, c in -3.1f64..3.1) {
        for conv in [EulerConvention::Ypr, EulerConvention::Paper] {
            let r = from_euler(conv, [a, b, c]);
            prop_assert!(is_rotation(&r));
            let back = to_euler(conv, &r);
            prop_assert!((back[0] - a).abs() < 1e-9 && (back[1] - b).abs() < 1e-9 && (back[2] - c).abs() < 1e-9,
                "{:?}: {:?} -> {:?}", conv, [a, b, c], back);
        }
    }

    #[test]
    fn exp_log_round_trip(x in -3.0f64..3.0, y in -3.0f64..3.0, z in -3.0f64..3.0) {
        let v = Vec3::new(x, y, z);
        prop_assume!(v.norm() < std::f64::consts::PI - 1e-3);
        let r = exp_so3(&v);
        prop_assert!(is_rotation(&r));
        prop_assert!((log_so3(&r) - v).norm() < 1e-12);
        // exp agrees with the rotation nalgebra builds from the same axis-angle
        let reference = nalgebra::Rotation3::from_scaled_axis(v);
        prop_assert!((reference.matrix() - r).abs().max() < 1e-14);
    }
}
