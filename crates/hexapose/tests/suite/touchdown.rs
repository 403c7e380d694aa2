//! Touchdown sensing and per-foot ground heights (`Controller::step_sensed`,
//! docs/controller.md "Touchdown sensing"): a foot that meets the ground early ends its swing
//! there, one that finds no ground at its planned touchdown searches down and the next
//! lift-off waits for it, each foot keeps its own height; without a signal the controller is
//! the one of a flat plane to the bit.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::controller::Clamps;
use hexapose::*;

const RATE: f64 = 1000.0;

fn config(correction: Correction) -> ControllerConfig {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    ControllerConfig::new(robot, correction, gait, RATE, 1.0, 0.03, 0.29, &paper_footholds()).unwrap()
}

fn walking(config: &ControllerConfig, forward: f64) -> Command {
    let mut c = config.standing_command();
    c.twist = Twist { forward, sideways: 0.0, turn: 0.0 };
    c
}

/// The contact signal a ground of height `ground(x, y)` gives: a foot is loaded when its
/// reference point (the contact point, or the tip with `none`) is on or below it.
fn signal(state: &State, ground: &dyn Fn(f64, f64) -> f64) -> Vec<bool> {
    state.contacts[..state.n_legs()].iter().map(|p| p.z <= ground(p.x, p.y) + 1e-12).collect()
}

/// `steps` steps of `command` with the contact signal of `ground`; the states.
fn run_on(controller: &mut Controller, command: &Command, ground: &dyn Fn(f64, f64) -> f64, steps: usize) -> Vec<State> {
    let mut states = Vec::with_capacity(steps);
    for _ in 0..steps {
        let c = signal(controller.state(), ground);
        states.push(*controller.step_sensed(command, None, Some(&c)));
    }
    states
}

#[test]
fn an_early_touchdown_ends_the_swing_at_the_contact_and_the_foot_keeps_its_height() {
    // a 12 mm step up at x = 0.28 m: the front feet (x 0.2635 m at the stance, about 0.3 m
    // after a step) land on it before their planned touchdown, which is on W's z = 0
    let ledge = |x: f64, _y: f64| if x > 0.28 { 0.012 } else { 0.0 };
    for correction in [Correction::None, Correction::Rolling] {
        let cfg = config(correction);
        let front: Vec<usize> = (0..6).filter(|i| cfg.footholds[*i].x > 0.1).collect();
        let mut controller = Controller::new(&cfg).unwrap();
        let go = walking(&cfg, 0.05);
        let states = run_on(&mut controller, &go, &ledge, 4000);
        let mut early = 0;
        for k in 1..states.len() {
            let (before, now) = (&states[k - 1], &states[k]);
            for &i in &front {
                if !before.stance[i] && now.stance[i] && before.contacts[i].x > 0.28 + 0.002 {
                    // the stance begins where the last step put the foot: on the ledge
                    let p = now.contacts[i];
                    assert!((p - before.contacts[i]).norm() < 2e-3, "{correction:?} leg {i} at step {k}: jumped");
                    assert!(p.z > 0.011 && p.z < 0.0125, "{correction:?} leg {i} landed at z = {}", p.z);
                    // the foot stays at that height while it is down
                    let mut j = k;
                    while j < states.len() && states[j].stance[i] {
                        assert!((states[j].contacts[i].z - p.z).abs() < 1e-9, "{correction:?} leg {i}: height not kept");
                        j += 1;
                    }
                    early += 1;
                }
            }
        }
        assert!(early >= 4, "{correction:?}: only {early} front touchdowns on the ledge");
        // early: the legs were down before their swing's share was done (the phase was short
        // of the group's touchdown when they landed), and no swing was ever searching on the
        // flat part or the ledge
        assert!(states.iter().all(|s| !s.clamps.contains(Clamps::GROUND) && !s.clamps.contains(Clamps::HOLD)));
    }
}

#[test]
fn a_missing_ground_makes_the_foot_search_and_the_next_lift_off_wait() {
    // the ground drops by 8 mm beyond x = 0.285 m: the front feet's next footholds are there
    let drop = |x: f64, _y: f64| if x > 0.285 { -0.008 } else { 0.0 };
    let cfg = config(Correction::Rolling);
    let speed = cfg.limits.search_speed;
    let front: Vec<usize> = (0..6).filter(|i| cfg.footholds[*i].x > 0.1).collect();
    let mut controller = Controller::new(&cfg).unwrap();
    let go = walking(&cfg, 0.05);
    let states = run_on(&mut controller, &go, &drop, 4000);
    let mut searches = 0;
    for k in 1..states.len() {
        for &i in &front {
            if states[k].searching[i] && !states[k - 1].searching[i] {
                // the search: down at the search speed, every other leg's state as it was
                // (no lift-off while it searches), the phase clock stopped after a step
                let phase = states[k].phase;
                let mut j = k + 1;
                while states[j].searching[i] {
                    let dz = states[j - 1].contacts[i].z - states[j].contacts[i].z;
                    assert!(dz > 0.0 && dz <= speed / RATE * (1.0 + 1e-9), "leg {i} step {j}: descended {dz} m");
                    for m in 0..6 {
                        assert!(!states[j - 1].stance[m] || states[j].stance[m], "leg {m} lifted during leg {i}'s search (step {j})");
                    }
                    assert!(states[j].phase == phase || j == k + 1, "the clock ran during the search");
                    j += 1;
                }
                // it lands on the lower ground, within one step's search, and stays there
                assert!(states[j].stance[i], "leg {i}: the search ended in the air");
                let z = states[j].contacts[i].z;
                assert!(z <= -0.008 + 1e-12 && z > -0.008 - speed / RATE - 1e-12, "leg {i} landed at {z}");
                // then the next group lifts: the clock runs again
                assert!(states[j + 50].phase != phase, "the walk did not go on after the search");
                searches += 1;
            }
        }
    }
    assert!(searches >= 2, "only {searches} searches");
    assert!(states.iter().all(|s| !s.clamps.contains(Clamps::GROUND) && !s.clamps.contains(Clamps::HOLD)));
    // the body's height is held above the ground its feet found: the front two of six on
    // the lower part by now, the plane through them 2-3 mm lower under the body
    let last = states.last().unwrap();
    assert!(last.ground_height < -0.002 && last.ground_height > -0.008, "ground under the body {} m", last.ground_height);
    let z = last.X_WB.position.z - last.ground_height;
    assert!((z - cfg.stance_height).abs() < 1e-9, "body {z} m above the ground under it");
}

#[test]
fn a_search_that_reaches_its_depth_bound_refuses_the_step_and_puts_the_foot_back_where_it_lifted_off() {
    // a pit below the search's reach: the foot is not taken as down at the bound (it used to
    // be, in the air, and the walk went on over it): the step is refused (`TooDeep`), the
    // foot swings back to where it lifted off, the walk stops with every foot on the ground
    let pit = |x: f64, _y: f64| if x > 0.285 { -1.0 } else { 0.0 };
    let cfg = config(Correction::None);
    let depth = cfg.limits.max_search_depth;
    let mut controller = Controller::new(&cfg).unwrap();
    let states = run_on(&mut controller, &walking(&cfg, 0.05), &pit, 6000);
    let k = states.iter().position(|s| s.clamps.contains(Clamps::GROUND)).expect("no GROUND clamp");
    let s = &states[k];
    let r = s.step_refused.expect("the step was not refused");
    let i = r.leg;
    assert!(states[k - 1].searching[i] && !s.stance[i], "leg {i} did not end its search in the air");
    match r.reason {
        StepRefusalReason::TooDeep { depth_m, limit_m } => {
            assert_eq!(limit_m, depth);
            assert!(depth_m > depth - 1e-3, "{depth_m} m below its lift-off");
        }
        other => panic!("refused as {other:?}"),
    }
    assert!((r.at_W.z + depth).abs() < cfg.limits.search_speed / RATE + 1e-9, "searched to {}", r.at_W.z);
    assert!(!s.clamps.contains(Clamps::HOLD));
    // back on the ground it had, every foot down, the body stopped before the pit
    let last = states.last().unwrap();
    assert!(last.stance[..6].iter().all(|s| *s), "a foot in the air at the end");
    for j in 0..6 {
        assert!(last.contacts[j].x < 0.285 && last.contacts[j].z.abs() < 1e-3, "leg {j} at {:?}", last.contacts[j]);
    }
    assert!(last.twist.forward == 0.0 && last.step_refused.is_some());
}

#[test]
fn with_a_touchdown_lag_a_landed_foot_rises_back_to_where_its_contact_began() {
    // the ledge of the first test, the feet lagging their targets by 5 ms: the contact signal
    // of a foot is that of its target 5 steps before, so a contact is seen when the target is
    // already 5 steps deeper; the controller told so takes the stance back up to the ledge
    let ledge = |x: f64, _y: f64| if x > 0.28 { 0.012 } else { 0.0 };
    let lag = 5;
    let mut cfg = config(Correction::None);
    cfg.limits.touchdown_lag = lag as f64 / RATE;
    let rise_step = cfg.limits.press_speed / RATE;
    let mut controller = Controller::new(&cfg).unwrap();
    let go = walking(&cfg, 0.05);
    let mut states = vec![*controller.state(); lag];
    for _ in 0..3000 {
        let c = signal(&states[states.len() - lag], &ledge);
        states.push(*controller.step_sensed(&go, None, Some(&c)));
    }
    let mut rises = 0;
    for k in lag + 1..states.len() - 200 {
        for i in 0..6 {
            if !states[k - 1].stance[i] && states[k].stance[i] && states[k - 1].contacts[i].x > 0.282 {
                // the stance begins where the last step put the foot (no jump), below the ledge
                let z0 = states[k].contacts[i].z;
                assert!((z0 - states[k - 1].contacts[i].z).abs() < 1e-9, "leg {i}: jumped at touchdown");
                assert!(z0 < 0.012 - 1e-4, "leg {i}: landed at {z0}, not below the ledge");
                // then rises at the press speed to where its lagging foot met the ledge
                let mut j = k + 1;
                while states[j].contacts[i].z > states[j - 1].contacts[i].z {
                    assert!(states[j].contacts[i].z - states[j - 1].contacts[i].z <= rise_step * (1.0 + 1e-9));
                    j += 1;
                }
                let z = states[j].contacts[i].z;
                assert!(z > 0.012 - 2e-4 && z < 0.012 + 2e-4, "leg {i}: rose to {z}, not to the ledge");
                rises += 1;
            }
        }
    }
    assert!(rises >= 2, "only {rises} landings on the ledge");
}

/// A 64-bit FNV-1a digest of the bits of every step's joints and body position.
fn digest(controller: &mut Controller, script: &[Command], sensed: bool) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for command in script {
        let s = if sensed { controller.step_sensed(command, None, None) } else { controller.step(command, None) };
        for x in s.joints().iter().flatten().chain(s.X_WB.position.iter()) {
            for b in x.to_bits().to_le_bytes() {
                h = (h ^ b as u64).wrapping_mul(0x100000001b3);
            }
        }
    }
    h
}

#[test]
fn without_a_contact_signal_the_controller_is_the_one_before_it_to_the_bit() {
    // the digest of this script's output from the controller before touchdown sensing (the
    // commit before it: every foothold on W's z = 0, landing on time), every correction
    let expected: [(Correction, u64); 2] = [(Correction::None, EXPECTED_NONE), (Correction::Rolling, EXPECTED_ROLLING)];
    for (correction, pinned) in expected {
        let cfg = config(correction);
        let mut script = Vec::new();
        let mut command = cfg.standing_command();
        for k in 0..5000 {
            command.twist = Twist { forward: if k < 3500 { 0.05 } else { 0.0 }, sideways: 0.01, turn: 0.1 };
            command.posture.roll = if k > 2000 { 0.05 } else { 0.0 };
            command.posture.height = if k > 3000 { 0.27 } else { 0.29 };
            script.push(command);
        }
        let a = digest(&mut Controller::new(&cfg).unwrap(), &script, false);
        let b = digest(&mut Controller::new(&cfg).unwrap(), &script, true);
        assert_eq!(a, b, "{correction:?}: step and step_sensed(None) differ");
        assert_eq!(a, pinned, "{correction:?}: the output changed from the controller before touchdown sensing");
        // and a signal changes it (the test can fail the other way)
        let mut c = Controller::new(&cfg).unwrap();
        let flat = |_x: f64, _y: f64| 0.0;
        let states = run_on(&mut c, &script[0], &flat, 10);
        assert!(states.iter().all(|s| s.sensing));
    }
}

// computed by this test's `digest` with `step` on the controller of commit f025c3e (before
// touchdown sensing), release build
const EXPECTED_NONE: u64 = 0xd26b0db4e24ba5ae;
const EXPECTED_ROLLING: u64 = 0x0b08bb0a8c30a9f0;

#[test]
fn with_the_contact_signal_on_uneven_ground_joints_stay_within_their_speed_and_the_margin_holds() {
    // steps up and down across the walk, and a bump under the left side
    let ground = |x: f64, y: f64| {
        let mut z = 0.0;
        if x > 0.3 {
            z += 0.01;
        }
        if x > 0.42 {
            z -= 0.015;
        }
        if y > 0.1 && (x - 0.2).abs() < 0.05 {
            z += 0.006;
        }
        z
    };
    for correction in [Correction::None, Correction::Rolling, Correction::Paper] {
        let cfg = config(correction);
        let l = cfg.limits;
        let mut controller = Controller::new(&cfg).unwrap();
        let mut last = *controller.state();
        let commands = [walking(&cfg, 0.08), {
            let mut c = walking(&cfg, 0.04);
            c.twist.turn = 0.2;
            c
        }];
        let mut k = 0;
        for command in commands.iter().cycle().take(4) {
            for s in run_on(&mut controller, command, &ground, 3000) {
                for (a, b) in s.joints().iter().zip(last.joints()) {
                    for j in 0..3 {
                        assert!((a[j] - b[j]).abs() <= l.max_joint_speed / RATE * (1.0 + 1e-9), "{correction:?} step {k}: joint speed");
                    }
                }
                assert!(s.margin >= l.min_margin - 1e-12 || s.margin >= last.margin - 1e-12, "{correction:?} step {k}: margin {}", s.margin);
                assert!(!s.clamps.contains(Clamps::HOLD), "{correction:?} step {k}: held");
                // no stance foot below the ground it stands on
                for i in 0..6 {
                    if s.stance[i] {
                        let p = s.contacts[i];
                        assert!(p.z >= ground(p.x, p.y) - l.max_search_depth - 1e-9);
                    }
                }
                last = s;
                k += 1;
            }
        }
        assert!(last.X_WB.position.x > 0.3, "{correction:?}: walked only to {}", last.X_WB.position.x);
    }
}

/// Standing on a cross slope with the contact signal: the feet downhill are pressed down to the
/// ground and the plane of the contacts tilts in W. Levelling off, the body's attitude in W
/// follows that plane (its z axis along the plane's normal), for it is the ground the feet
/// stand on, whatever W has drifted to. Before, the body stayed level in W whatever the
/// contacts' plane did (the ripple on flat ground rolled 3.8 deg so, its W drifting).
#[test]
fn with_the_contact_signal_and_levelling_off_the_body_follows_the_plane_of_the_contacts() {
    let slope = |_x: f64, y: f64| 0.1 * y;
    for correction in [Correction::None, Correction::Rolling] {
        let cfg = config(correction);
        let mut controller = Controller::new(&cfg).unwrap();
        let stand = cfg.standing_command();
        let states = run_on(&mut controller, &stand, &slope, 3000);
        let last = states.last().unwrap();
        let n = last.n_legs();
        let plane = GroundPlane::fit(&last.contacts[..n]).unwrap();
        let normal = plane.normal / plane.normal.norm();
        let z_B = last.X_WB.rotation * Vec3::z();
        // the contacts' plane has tilted (the feet at y < 0 pressed down towards 0.1 y)
        assert!(normal.z < 0.02f64.cos(), "{correction:?}: plane normal {normal:?}");
        let angle = z_B.dot(&normal).clamp(-1.0, 1.0).acos();
        assert!(angle < 1e-3, "{correction:?}: body z {z_B:?} is {angle} rad from the contacts' plane normal {normal:?}");
    }
}

#[test]
fn after_a_step_down_is_refused_no_foot_is_left_within_a_foots_radius_of_its_edge() {
    // pits below the search's reach at seven places: the edge the refused foot searched past
    // is noted (beyond where it lifted off), a foot in the air lands kept off it, and once the
    // refused foot is back and every foot is down, a foot standing within a foot's radius and
    // `EDGE_MARGIN` (5 mm) of it steps back from it (one at each place here): at the end no
    // foot is nearer the edge than that. Before, the other front foot stood 2.7 cm past the
    // refused one's lift-off (the pit at 0.30: 9 mm from its edge); without the step back, at
    // 0.31, it stands where it landed, 2.7 cm past
    let cfg = config(Correction::None);
    let keep = cfg.robot.foot().radius() + 0.005;
    for edge in [0.30, 0.31, 0.32, 0.33, 0.34, 0.35, 0.36] {
        let pit = move |x: f64, _y: f64| if x > edge { -1.0 } else { 0.0 };
        let mut controller = Controller::new(&cfg).unwrap();
        let states = run_on(&mut controller, &walking(&cfg, 0.05), &pit, 8000);
        let k = states.iter().position(|s| s.step_refused.is_some()).expect("no refusal");
        let r = states[k].step_refused.unwrap();
        // where the refused foot lifted off: 2 cm (`RETREAT`) beyond where it was put back
        assert!(r.direction_W[0] > 0.999, "refused {:?}", r.direction_W);
        let lifted = r.back_to_W + Vec3::new(0.02, 0.0, 0.0);
        // the lift-offs after the refusal (the refused foot's swing back is no lift-off: it
        // was in the air): each a foot stepping off the edge
        let lifts = (k + 1..states.len()).filter(|&j| (0..6).any(|l| states[j - 1].stance[l] && !states[j].stance[l])).count();
        assert!(lifts >= 1, "edge {edge}: no foot stepped off it");
        let last = states.last().unwrap();
        assert!(last.stance[..6].iter().all(|s| *s), "edge {edge}: a foot in the air at the end");
        for l in 0..6 {
            let x = last.contacts[l].x;
            assert!(x <= lifted.x - keep + 1e-6, "edge {edge}: leg {l} at x {x:.4}, within {keep} m of the edge beyond {:.4}", lifted.x);
        }
    }
}
