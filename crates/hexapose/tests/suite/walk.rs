//! Walking: gait phase tables, the support margin, the swing path, and the offline walk (the
//! controller fed a scripted command sequence): what it walks, that it is the controller, that
//! it does exactly what was asked or is refused at the instant it cannot, and its joint angles
//! with each correction (continuity, swing clearance, stance feet exact).
#![allow(non_snake_case)]

use approx::assert_relative_eq;
use crate::common::*;
use hexapose::support::support_margin;
use hexapose::swing::{swing_point, swing_profile};
use hexapose::*;

fn spec<'a>(robot: &Robot, kind: GaitKind, commands: &'a [VelocityChange], footholds: &'a [Vec3], duration: f64) -> WalkSpec<'a> {
    walk_spec(robot, kind, commands, footholds, duration, 500.0, 0.5)
}

fn run_plan(robot: &Robot, s: &WalkSpec<'_>) -> PlannedWalk {
    PlannedWalk::new(robot, s).unwrap()
}

fn solve(robot: &Robot, s: &WalkSpec<'_>, correction: Correction) -> PlannedWalk {
    PlannedWalk::with(robot, s, correction).unwrap()
}

#[test]
fn phase_tables_give_the_duty_factor_and_the_feet_down_each_gait_promises() {
    let robot = sphere_robot();
    // (gait, groups, smallest number of feet down)
    for (kind, groups, feet_down) in [(GaitKind::Tripod, 2, 3), (GaitKind::Ripple, 3, 4), (GaitKind::Wave, 6, 5)] {
        let gait = GaitPattern::standard(&robot, kind, None).unwrap();
        assert_eq!(gait.n_groups(), groups);
        assert_relative_eq!(gait.duty(), 1.0 - 1.0 / groups as f64, epsilon = 1e-15);
        let samples = 6000;
        let mut down_share = [0usize; 6];
        for k in 0..samples {
            let phase = k as f64 / samples as f64;
            let down: Vec<bool> = (0..6).map(|i| gait.in_stance(i, phase)).collect();
            assert!(down.iter().filter(|d| **d).count() >= feet_down, "{}: {down:?} at {phase}", kind.name());
            for i in 0..6 {
                down_share[i] += down[i] as usize;
            }
        }
        for share in down_share {
            assert_relative_eq!(share as f64 / samples as f64, gait.duty(), epsilon = 2e-3);
        }
    }
    // tripod: legs 1, 3, 5 (right rear, right front, left middle) swing together
    let tripod = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    assert_eq!(tripod.groups(), &[0, 1, 0, 1, 0, 1]);
    // wave: one leg at a time, right side rear to front, then the left
    assert_eq!(GaitPattern::standard(&robot, GaitKind::Wave, None).unwrap().groups(), &[0, 1, 2, 3, 4, 5]);
}

#[test]
fn invalid_gaits_are_refused() {
    assert!(matches!(GaitPattern::from_groups(&[0, 1, 0, 1], 0.4), Err(Error::InvalidGait { .. })));
    assert!(matches!(GaitPattern::from_groups(&[0, 2], 0.7), Err(Error::InvalidGait { .. })));
    assert!(matches!(GaitPattern::from_groups(&[0, 0], 0.7), Err(Error::InvalidGait { .. })));
    assert!(GaitPattern::from_groups(&[0, 1, 1, 0], 0.75).is_ok());
}

#[test]
fn support_margin_is_the_signed_distance_to_the_polygon() {
    let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.5]];
    assert_relative_eq!(support_margin(&square, [0.5, 0.5]), 0.5, epsilon = 1e-15);
    assert_relative_eq!(support_margin(&square, [0.9, 0.5]), 0.1, epsilon = 1e-15);
    assert_relative_eq!(support_margin(&square, [1.3, 0.5]), -0.3, epsilon = 1e-15);
    assert_relative_eq!(support_margin(&square, [2.0, 2.0]), -(2f64).sqrt(), epsilon = 1e-15);
    assert_relative_eq!(support_margin(&[[0.0, 0.0], [2.0, 0.0]], [1.0, 1.0]), -1.0, epsilon = 1e-15);
    assert_eq!(support_margin(&[], [0.0, 0.0]), f64::NEG_INFINITY);
}

#[test]
fn swing_path_ends_on_its_endpoints_and_peaks_at_the_step_height() {
    let (a, b) = swing_ab();
    assert_relative_eq!(swing_point(&a, &b, 0.03, 0.0), a, epsilon = 1e-15);
    assert_relative_eq!(swing_point(&a, &b, 0.03, 1.0), b, epsilon = 1e-15);
    assert_relative_eq!(swing_point(&a, &b, 0.03, swing_profile::PEAK).z, 0.03, epsilon = 1e-15);
    let highest = (0..=10_000).map(|k| swing_point(&a, &b, 0.03, k as f64 / 1e4).z).fold(0.0, f64::max);
    assert_relative_eq!(highest, 0.03, epsilon = 1e-12);
}

#[test]
fn swing_path_lifts_off_vertically_with_a_finite_speed_and_lands_vertically_at_rest() {
    let (a, b) = swing_ab();
    let h = 1e-7;
    let v0 = (swing_point(&a, &b, 0.03, h) - a) / h;
    let v1 = (b - swing_point(&a, &b, 0.03, 1.0 - h)) / h;
    // no horizontal speed at either end
    assert!(v0.xy().norm() < 1e-9 && v1.xy().norm() < 1e-9, "{v0} {v1}");
    // up at height / PEAK per unit of swing at lift-off (a sagging foot unloads at once), at rest at touchdown
    assert_relative_eq!(v0.z, 0.03 / swing_profile::PEAK, max_relative = 1e-5);
    assert!(v1.z.abs() < 1e-5, "{v1}");
}

#[test]
fn swing_foot_lifts_and_lands_without_moving_along_the_ground() {
    // a foot that is lower than planned by the servos' sag (2 % of the step height: 0.3 mm of
    // 15 mm) touches the ground wherever the path is below that: there it has moved less than
    // 0.1 % of its step from lift-off, or has less than that left to go, and it is there for
    // less than 1 % of the swing after lift-off and 5 % before touchdown
    let (a, b) = swing_ab();
    let step = (b - a).norm();
    let sag = 0.02 * 0.03;
    let (mut last_low_rising, mut first_low_falling) = (0.0f64, 1.0f64);
    for k in 0..=100_000 {
        let tau = k as f64 / 1e5;
        let p = swing_point(&a, &b, 0.03, tau);
        if p.z < sag {
            let along = (p.xy() - a.xy()).norm().min((p.xy() - b.xy()).norm());
            assert!(along < 1e-3 * step, "tau {tau}: {along} m along the ground at height {}", p.z);
            if tau < swing_profile::PEAK {
                last_low_rising = last_low_rising.max(tau);
            } else {
                first_low_falling = first_low_falling.min(tau);
            }
        }
    }
    assert!(last_low_rising < 0.01, "still within the sag at tau {last_low_rising}");
    assert!(first_low_falling > 0.95, "within the sag from tau {first_low_falling}");
}

#[test]
fn swing_height_rises_then_falls_monotonically() {
    let (a, b) = swing_ab();
    let z = |tau: f64| swing_point(&a, &b, 0.03, tau).z;
    for k in 0..10_000 {
        let (t0, t1) = (k as f64 / 1e4, (k + 1) as f64 / 1e4);
        if t1 <= swing_profile::PEAK {
            assert!(z(t1) > z(t0), "not rising at {t0}");
        } else if t0 >= swing_profile::PEAK {
            assert!(z(t1) < z(t0), "not falling at {t0}");
        }
    }
}

#[test]
fn swing_path_is_continuous_in_position_and_velocity() {
    let (a, b) = swing_ab();
    let p = |tau: f64| swing_point(&a, &b, 0.03, tau);
    let h = 1e-6;
    // at the joins of its pieces and everywhere on a grid: one-sided velocities agree
    let joins = [swing_profile::PEAK];
    for tau in joins.into_iter().chain((1..1000).map(|k| k as f64 / 1000.0)) {
        assert!((p(tau + h) - p(tau - h)).norm() < 2.0 * h, "position jumps at {tau}");
        let left = (p(tau) - p(tau - h)) / h;
        let right = (p(tau + h) - p(tau)) / h;
        assert!((left - right).norm() < 1e-3, "velocity jumps at {tau}: {left} {right}");
    }
}

#[test]
fn the_margin_message_says_outside_for_a_negative_margin() {
    let outside = Error::Unstable { time_s: 1.0, margin_m: -0.0335, required_m: 0.02 }.to_string();
    assert!(outside.contains("33.5 mm outside") && !outside.contains("-33.5"), "{outside}");
    let inside = Error::Unstable { time_s: 1.0, margin_m: 0.0101, required_m: 0.02 }.to_string();
    assert!(inside.contains("only 10.1 mm inside"), "{inside}");
    let none = Error::Unstable { time_s: 1.0, margin_m: f64::NEG_INFINITY, required_m: 0.02 }.to_string();
    assert!(none.contains("no foot"), "{none}");
}


fn swing_ab() -> (Vec3, Vec3) {
    (Vec3::new(0.01, -0.02, 0.0), Vec3::new(0.11, 0.0, 0.0))
}

#[test]
fn the_offline_walk_is_the_controller_stepped_with_the_scripted_commands() {
    // one implementation of walking: a controller built from the spec's configuration and
    // stepped by hand with the script's commands gives the walk's joints and poses to the bit
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = [
        VelocityChange { time: 0.0, twist: Twist { forward: 0.04, sideways: 0.0, turn: 0.0 } },
        VelocityChange { time: 1.5, twist: Twist { forward: 0.02, sideways: 0.01, turn: 0.1 } },
    ];
    let s = spec(&robot, GaitKind::Ripple, &cmd, &feet, 3.5);
    let w = solve(&robot, &s, Correction::Rolling);
    let config = s.controller_config(&robot, Correction::Rolling).unwrap();
    let mut controller = Controller::new(&config).unwrap();
    let mut command = config.standing_command();
    assert_eq!(controller.state().joints(), w.q(0));
    for k in 1..w.len() {
        command.twist = s.velocity_at((k - 1) as f64 / s.rate);
        let state = controller.step(&command, None);
        assert!(state.clamps.is_empty());
        assert_eq!(state.joints(), w.q(k), "step {k}");
        assert_eq!(state.X_WB, w.poses[k], "step {k}");
    }
    assert!(!controller.state().walking, "the walk ends standing");
}

#[test]
fn the_body_path_stance_and_footholds_are_the_same_with_every_correction() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = [VelocityChange { time: 0.0, twist: Twist { forward: 0.04, sideways: 0.0, turn: 0.08 } }];
    let s = spec(&robot, GaitKind::Tripod, &cmd, &feet, 3.0);
    let plan = run_plan(&robot, &s);
    for correction in Correction::ALL {
        let w = solve(&robot, &s, correction);
        assert_eq!(w.poses, plan.poses, "{}", correction.name());
        assert_eq!(w.stance, plan.stance, "{}", correction.name());
        let p_WF = |w: &PlannedWalk| w.phases().iter().map(|p| (p.leg, p.touchdown, p.lift_off)).collect::<Vec<_>>();
        assert_eq!(p_WF(&w), p_WF(&plan), "{}", correction.name());
    }
}

#[test]
fn the_body_walks_the_commanded_distance_and_every_foot_returns_to_its_place() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = forward_walk();
    let s = spec(&robot, GaitKind::Tripod, &cmd, &feet, 4.0);
    let w = run_plan(&robot, &s);
    // the ramps in and out are S-curves of 0.5 s, symmetric: each loses half of it
    let end = w.poses.last().unwrap().position;
    assert_relative_eq!(end.x, 0.05 * (4.0 - 0.5), max_relative = 1e-3);
    assert_relative_eq!(end.y, 0.0, epsilon = 1e-12);
    assert_relative_eq!(end.z, 0.29, epsilon = 1e-12);
    // the velocity reaches the command within the ramp and is at rest by the duration
    let speed = |k: usize| (w.poses[k].position.x - w.poses[k - 1].position.x) * s.rate;
    assert_relative_eq!(speed((0.5 * s.rate) as usize + 2), 0.05, max_relative = 1e-3);
    assert!(speed((4.0 * s.rate) as usize + 2).abs() < 1e-6);
    // the robot stands at the end with every foot at its stance place under the final body
    for i in 0..6 {
        let last = w.phases().iter().filter(|p| p.leg == i).last().unwrap();
        assert!(last.lift_off.is_infinite());
        assert_relative_eq!(last.p_WF, feet[i] + Vec3::new(end.x, 0.0, 0.0), epsilon = 1e-3);
    }
    assert!((0..6).all(|i| w.stance[(w.len() - 1) * 6 + i]));
    assert!(w.margins.iter().all(|m| *m >= 0.02));
}

#[test]
fn turning_while_walking_turns_the_heading_by_the_integral_of_the_turn_rate() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let turn = 10f64.to_radians();
    let cmd = [VelocityChange { time: 0.0, twist: Twist { forward: 0.03, sideways: 0.01, turn } }];
    let s = spec(&robot, GaitKind::Ripple, &cmd, &feet, 4.0);
    let w = run_plan(&robot, &s);
    assert_relative_eq!(w.heading.last().unwrap()[2], turn * 3.5, max_relative = 1e-3);
    let R_end = w.poses.last().unwrap().rotation;
    assert_relative_eq!(R_end[(1, 0)].atan2(R_end[(0, 0)]), w.heading.last().unwrap()[2], epsilon = 1e-12);
}

#[test]
fn an_unstable_plan_is_refused_with_the_time_and_the_margin() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = forward_walk();
    let mut s = spec(&robot, GaitKind::Tripod, &cmd, &feet, 2.0);
    // a tripod's triangle holds the COG ~0.09 m inside; asking for 0.12 m must fail when the
    // first tripod would lift (six feet hold it 0.13 m inside)
    s.min_margin = 0.12;
    match PlannedWalk::new(&robot, &s) {
        Err(StepError { step, error: Error::Unstable { time_s, margin_m, required_m } }) => {
            assert!(step >= 1 && margin_m < 0.12 && required_m == 0.12, "{step} {margin_m}");
            assert_relative_eq!(time_s, step as f64 / s.rate, epsilon = 1e-12);
        }
        other => panic!("expected Unstable, got {:?}", other.err()),
    }
    // more than six feet hold: refused before the first step
    s.min_margin = 0.5;
    let err = PlannedWalk::new(&robot, &s).err();
    assert!(matches!(err, Some(StepError { step: 0, error: Error::Unstable { .. } })), "{err:?}");
}

#[test]
fn joint_trajectories_are_continuous_across_phase_changes_for_every_correction() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = forward_walk();
    for kind in GaitKind::ALL {
        // a fine step makes a jump stand out: it grows as 1/dt^2 in the second difference
        let mut s = spec(&robot, kind, &cmd, &feet, 3.0);
        s.rate = 2000.0;
        let plan = run_plan(&robot, &s);
        for correction in Correction::ALL {
            let w = solve(&robot, &s, correction);
            let q = |k: usize| w.q(k);
            let dt = 1.0 / s.rate;
            let (mut fastest, mut sharpest, mut lift_off_kick) = (0.0f64, 0.0f64, 0.0f64);
            for k in 1..w.len() - 1 {
                for i in 0..6 {
                    // the swing leaves the ground with a finite vertical speed: at a lift-off
                    // the joint velocity steps, once, by less than a position jump would make it
                    let lifting = (k - 1..=k + 1).any(|m| m > 0 && plan.stance[(m - 1) * 6 + i] && !plan.stance[m * 6 + i]);
                    for j in 0..3 {
                        fastest = fastest.max((q(k)[i][j] - q(k - 1)[i][j]).abs() / dt);
                        let second = (q(k + 1)[i][j] - 2.0 * q(k)[i][j] + q(k - 1)[i][j]).abs() / (dt * dt);
                        if lifting {
                            lift_off_kick = lift_off_kick.max(second * dt);
                        } else {
                            sharpest = sharpest.max(second);
                        }
                    }
                }
            }
            // a jump of a millimetre at the foot in one 0.5 ms step would show as ~13,000
            // rad/s^2 (and a velocity spike of ~16 rad/s); the smooth swings peak near 40
            // (tripod) to 1100 rad/s^2 (ripple: a foothold following the prediction while the
            // velocity ramps)
            assert!(sharpest < 2500.0, "{} / {}: sharpest joint {sharpest} rad/s^2", kind.name(), correction.name());
            assert!(lift_off_kick < 5.0, "{} / {}: lift-off velocity step {lift_off_kick} rad/s", kind.name(), correction.name());
            assert!(fastest < 10.0, "{} / {}: fastest joint {fastest} rad/s", kind.name(), correction.name());
        }
    }
}

#[test]
fn swinging_feet_clear_the_ground_by_the_step_height_and_stance_feet_are_exact() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = [VelocityChange { time: 0.0, twist: Twist { forward: 0.05, sideways: 0.0, turn: 0.07 } }];
    let s = spec(&robot, GaitKind::Tripod, &cmd, &feet, 3.0);
    let planes = flat(6);
    for correction in [Correction::None, Correction::Rolling, Correction::Holonomic] {
        let w = solve(&robot, &s, correction);
        let mut highest = [0.0f64; 6];
        let mut previous: Option<[FootKinematics; 6]> = None;
        let mut most_slip = 0.0f64;
        for k in 0..w.len() {
            let mut fk = [FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() }; 6];
            robot.forward(&w.poses[k], w.q(k), &planes, &mut fk).unwrap();
            for i in 0..6 {
                // the lowest point of the sphere (its centre minus R), whatever the tibia's tilt
                let lowest = fk[i].p_WC.z - 0.010;
                assert!(lowest > -1e-9 || correction == Correction::None, "{}: leg {i} below ground", correction.name());
                highest[i] = highest[i].max(if correction == Correction::None { fk[i].p_WT.z } else { lowest });
                let stays = k > 0 && w.stance[k * 6 + i] && w.stance[(k - 1) * 6 + i];
                if w.stance[k * 6 + i] && correction != Correction::None {
                    assert!(lowest.abs() < 1e-9, "{}: stance foot {i} off the ground by {lowest}", correction.name());
                }
                if let (true, Some(p)) = (stays, &previous) {
                    // the sphere's material point that touched the ground at k - 1, carried
                    // with the tibia to k: rolling without slip leaves it where it was, to the
                    // second order of the step (a cycloid: R theta^2 / 2, below 1e-9 m here)
                    let carried = fk[i].p_WC + fk[i].R_WT * p[i].R_WT.transpose() * (p[i].p_WA - p[i].p_WC);
                    let slip = (carried - p[i].p_WA).norm();
                    match correction {
                        // the tip stays where it is, and the round foot turns on it: it slips
                        Correction::None => {
                            assert!((fk[i].p_WT - p[i].p_WT).norm() < 1e-9, "leg {i} tip moved at {k}");
                            most_slip = most_slip.max(slip);
                        }
                        Correction::Rolling => assert!(slip < 1e-8, "leg {i} slips {slip} m at {k}"),
                        _ => {}
                    }
                }
            }
            previous = Some(fk);
        }
        for h in highest {
            assert!(h > 0.03 - 1e-3, "{}: clearance {h}", correction.name());
        }
        if correction == Correction::None {
            // the check above sees slip where there is some: a fixed tip rolls the sphere
            assert!(most_slip > 1e-7, "none: {most_slip}");
        }
    }
}

#[test]
fn rolling_stance_legs_start_each_contact_at_their_foothold() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = forward_walk();
    let s = spec(&robot, GaitKind::Tripod, &cmd, &feet, 3.0);
    let plan = run_plan(&robot, &s);
    let w = solve(&robot, &s, Correction::Rolling);
    let planes = flat(6);
    let mut checked = 0;
    for p in plan.phases().iter().filter(|p| p.touchdown > 0.0) {
        // the first instant of the stance phase: the contact is the foothold (the tip of `none`)
        let k = (p.touchdown * s.rate).round() as usize;
        let mut fk = [FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() }; 6];
        robot.forward(&w.poses[k], w.q(k), &planes, &mut fk).unwrap();
        assert_relative_eq!(fk[p.leg].p_WA, p.p_WF, epsilon = 1e-9);
        checked += 1;
    }
    assert!(checked >= 6);
}

#[test]
fn point_feet_walk_identically_with_every_correction() {
    let robot = paper_robot(FootShape::Point);
    let feet = paper_footholds();
    let cmd = forward_walk();
    let s = spec(&robot, GaitKind::Ripple, &cmd, &feet, 2.0);
    let q_none = solve(&robot, &s, Correction::None).joints;
    for correction in [Correction::Paper, Correction::Holonomic, Correction::Rolling] {
        assert_eq!(solve(&robot, &s, correction).joints, q_none, "{}", correction.name());
    }
}

#[test]
fn four_and_eight_legs_use_the_same_machinery() {
    let cmd = forward_walk();
    // eight legs: the tripod's alternating groups hold four feet down, well inside
    let (octopod, feet8) = legged_robot(4);
    let tripod8 = GaitPattern::standard(&octopod, GaitKind::Tripod, None).unwrap();
    assert_eq!(tripod8.groups(), &[0, 1, 0, 1, 1, 0, 1, 0]);
    let s = spec(&octopod, GaitKind::Ripple, &cmd, &feet8, 2.0);
    assert_eq!(s.gait.n_groups(), 4);
    let w = solve(&octopod, &s, Correction::Rolling);
    assert!((0..w.len()).all(|k| (0..8).filter(|i| w.stance[k * 8 + i]).count() >= 6));
    // four legs: trot and crawl phase tables; the trot leaves two feet down, refused at its
    // first lift-off; the
    // crawl's lift-offs wait for the sway to bring the COG over (the online controller walks
    // it so, slowing: tests/suite/controller.rs), which is not the walk asked for: refused, naming
    // the margin the feet that stay down would leave
    let (quadruped, feet4) = legged_robot(2);
    assert_eq!(GaitPattern::standard(&quadruped, GaitKind::Tripod, None).unwrap().groups(), &[0, 1, 1, 0]);
    let trot = spec(&quadruped, GaitKind::Tripod, &cmd, &feet4, 2.0);
    assert!(matches!(PlannedWalk::new(&quadruped, &trot), Err(StepError { step: 1, error: Error::Unstable { .. } })));
    let crawl = spec(&quadruped, GaitKind::Wave, &cmd, &feet4, 4.0);
    assert_eq!(crawl.gait.duty(), 0.75);
    match PlannedWalk::new(&quadruped, &crawl) {
        Err(StepError { step: 1, error: Error::Unstable { margin_m, required_m, .. } }) => {
            assert!(margin_m < required_m && margin_m.abs() < 0.02, "{margin_m}");
        }
        other => panic!("expected Unstable at the first lift-off, got {:?}", other.err()),
    }
}

#[test]
fn a_touchdown_and_the_next_lift_off_on_the_same_instant_never_leave_the_body_without_feet() {
    // duty 1/2 tripod, cycle 0.8 s at 1 kHz: one group lands as the other lifts
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = forward_walk();
    let mut s = walk_spec(&robot, GaitKind::Tripod, &cmd, &feet, 8.0, 1000.0, 0.8);
    s.cycle_time = 0.8;
    let w = solve(&robot, &s, Correction::Rolling);
    for k in 0..w.len() {
        let down = w.stance[k * 6..(k + 1) * 6].iter().filter(|d| **d).count();
        assert!(down >= 3, "step {k}: {down} feet down");
    }
    assert!(w.margins.iter().all(|m| *m >= s.min_margin));
}

#[test]
fn a_joint_faster_than_the_limit_is_refused_at_its_step() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    // a wave's 1/6-cycle swings are its fastest joints; the limit above them passes
    let cmd = [VelocityChange { time: 0.0, twist: Twist { forward: 0.02, sideways: 0.0, turn: 0.0 } }];
    let mut s = spec(&robot, GaitKind::Wave, &cmd, &feet, 3.0);
    let w = solve(&robot, &s, Correction::Holonomic);
    let mut fastest = (0.0, 0);
    for k in 1..w.len() {
        for i in 0..6 {
            for j in 0..3 {
                let v = (w.q(k)[i][j] - w.q(k - 1)[i][j]).abs() * s.rate;
                if v > fastest.0 {
                    fastest = (v, k);
                }
            }
        }
    }
    // the lift, not the stride, makes the fastest joint: below it the legs' speed limit (which
    // leaves the lift out) still lets the velocity through, and the step itself is refused
    s.max_joint_speed = fastest.0 * 0.98;
    match PlannedWalk::with(&robot, &s, Correction::Holonomic) {
        Err(StepError { step, error: Error::JointSpeed { speed_rad_s, max_rad_s, .. } }) => {
            assert!(step <= fastest.1 && speed_rad_s > max_rad_s, "{step} {speed_rad_s} {max_rad_s}");
        }
        other => panic!("expected JointSpeed, got {:?}", other.err()),
    }
    s.max_joint_speed = fastest.0 * 1.001;
    assert!(PlannedWalk::with(&robot, &s, Correction::Holonomic).is_ok());
    s.max_joint_speed = 0.0;
    assert!(PlannedWalk::with(&robot, &s, Correction::Holonomic).is_err());
}

#[test]
fn a_velocity_beyond_what_the_legs_allow_is_refused_with_the_share_that_passes() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = [VelocityChange { time: 0.0, twist: Twist { forward: 0.2, sideways: 0.0, turn: 0.0 } }];
    let mut s = spec(&robot, GaitKind::Wave, &cmd, &feet, 3.0);
    s.max_joint_speed = 6.0;
    let share = match PlannedWalk::new(&robot, &s) {
        Err(StepError { step: 1, error: Error::SpeedLimit { share } }) => share,
        other => panic!("expected SpeedLimit at the first step, got {:?}", other.err()),
    };
    // the controller's derived wave limit at 6 rad/s: 0.040 m/s (docs/controller.md)
    assert_relative_eq!(share * 0.2, 0.040, epsilon = 1e-3);
    let slower = [VelocityChange { time: 0.0, twist: Twist { forward: 0.2 * share * 0.999, sideways: 0.0, turn: 0.0 } }];
    let s = WalkSpec { commands: &slower, ..s };
    assert!(PlannedWalk::new(&robot, &s).is_ok());
}

#[test]
fn a_walk_out_of_reach_is_refused_at_the_step_where_it_leaves_the_reach() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = forward_walk();
    let mut s = spec(&robot, GaitKind::Tripod, &cmd, &feet, 3.0);
    // the body raised to 0.42 m: beyond the legs' reach (0.40 m of femur and tibia)
    s.posture = Some(walk::Posture {
        goal: Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.42)),
        start_time: 0.0,
        duration: 2.0,
        profile: Profile::MinJerk,
        rotation: RotationInterp::Slerp,
    });
    let err = PlannedWalk::new(&robot, &s).err().unwrap();
    assert!(matches!(err.error, Error::Unreachable { .. } | Error::JointLimit { .. }), "{err:?}");
    assert!(err.step > 1);
    // the same walk with the posture change ending just below where it failed walks
    let reached = 0.29 + (0.42 - 0.29) * 0.9 * Profile::MinJerk.s(err.step as f64 / s.rate / 2.0);
    s.posture.as_mut().unwrap().goal = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, reached));
    assert!(PlannedWalk::new(&robot, &s).is_ok(), "{reached}");
}

#[test]
fn a_posture_change_is_followed_exactly_while_walking() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    let cmd = forward_walk();
    let mut s = spec(&robot, GaitKind::Tripod, &cmd, &feet, 5.0);
    let path = PosePath::new(
        Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.29)),
        goal_pose(),
        4.0,
        Profile::Linear,
        RotationInterp::PaperEuler,
    )
    .unwrap();
    s.posture = Some(walk::Posture { goal: goal_pose(), start_time: 0.5, duration: 4.0, profile: Profile::Linear, rotation: RotationInterp::PaperEuler });
    s.step_height = 0.015;
    let w = solve(&robot, &s, Correction::Rolling);
    for k in (0..w.len()).step_by(97) {
        let t = k as f64 / s.rate;
        let h = w.heading[k];
        let X_HB = path.at((t - 0.5).max(0.0));
        let R_WH = rotation::rot_z(h[2]);
        assert_relative_eq!(w.poses[k].rotation, R_WH * X_HB.rotation, epsilon = 1e-12);
        assert_relative_eq!(w.poses[k].position, Vec3::new(h[0], h[1], 0.0) + R_WH * X_HB.position, epsilon = 1e-12);
    }
}

#[test]
fn a_rolling_walk_sampled_too_coarsely_for_the_rolling_step_is_refused_at_its_first_long_step() {
    let robot = sphere_robot();
    let feet = paper_footholds();
    // 0.1 m/s at 8 Hz: 12.5 mm per control step at full speed
    let cmd = [VelocityChange { time: 0.0, twist: Twist { forward: 0.1, sideways: 0.0, turn: 0.0 } }];
    let s = walk_spec(&robot, GaitKind::Tripod, &cmd, &feet, 4.0, 8.0, 1.0);
    let err = PlannedWalk::with(&robot, &s, Correction::Rolling).err().unwrap();
    match err.error {
        Error::StepTooLarge { translation_m, max_translation_m, .. } => {
            assert!(translation_m > max_translation_m);
            let plan = run_plan(&robot, &s);
            let moved = (plan.poses[err.step].position - plan.poses[err.step - 1].position).norm();
            assert_relative_eq!(moved, translation_m, epsilon = 1e-15);
            let before = (plan.poses[err.step - 1].position - plan.poses[err.step - 2].position).norm();
            assert!(before <= max_translation_m, "the step before is within the bound");
        }
        other => panic!("expected StepTooLarge, got {other:?}"),
    }
}
