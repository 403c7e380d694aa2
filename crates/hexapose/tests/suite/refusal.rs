//! A step the legs cannot take is refused, never walked into (issue 17 item 1,
//! docs/controller.md "A step the legs cannot take"): with the feet's loads, a swing that
//! meets a kerb higher than `max_step_height` swings back to where it lifted off, the body
//! stops with every foot on the ground it had, and walking on towards the kerb is refused
//! until the command walks away from it. The ground is kinematic: each foot a spring into
//! it, a foot inside the kerb's face pushing against the face lightly.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::*;

const RATE: f64 = 1000.0;
/// N, the test robot's weight
const WEIGHT: f64 = 60.0;
/// N/m, each foot's ground spring
const STIFFNESS: f64 = 6.0e4;
/// m, the kerb's edge along W's x (8 cm ahead of the front feet)
const EDGE: f64 = 0.32;

fn config(kind: GaitKind) -> ControllerConfig {
    sphere_gait_config(kind)
}

fn walking(config: &ControllerConfig, forward: f64) -> Command {
    walking_forward(config, forward)
}

/// N: what a foot in the kerb's face pushes against it with (a face carries no weight)
const FACE_LOAD: f64 = 5.0;

/// The feet's loads on a kerb `top` m high at `EDGE`: a foot more than 2 mm below the kerb's
/// top past its edge is in its face and pushes against it with `FACE_LOAD`; the others are
/// springs into the ground, the body settling by the one vertical offset at which they carry
/// `WEIGHT` (a rigid body on springs, its tilt left out).
fn kerb_loads(state: &State, top: f64) -> Vec<f64> {
    let n = state.n_legs();
    let ground = |x: f64| if x > EDGE { top } else { 0.0 };
    let gap: Vec<f64> = state.contacts[..n].iter().map(|p| ground(p.x) - p.z).collect();
    let load = |g: f64, d: f64| if g > 0.002 { 0.0 } else { STIFFNESS * (g + d).max(0.0) };
    let (mut lo, mut hi) = (-1.0, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if gap.iter().map(|g| load(*g, mid)).sum::<f64>() < WEIGHT {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let d = 0.5 * (lo + hi);
    gap.iter().map(|g| if *g > 0.002 { FACE_LOAD } else { load(*g, d) }).collect()
}

fn run(controller: &mut Controller, command: &Command, top: f64, steps: usize, states: &mut Vec<State>) {
    for _ in 0..steps {
        let f = kerb_loads(controller.state(), top);
        states.push(*controller.step_loaded(command, None, Some(&f)));
    }
}

/// how far a foot's contact point is in the kerb (below its top, past its edge): 0 on it or
/// before it
fn into_kerb(p: &Vector3, top: f64) -> f64 {
    if p.x > EDGE + 1e-3 {
        (top - p.z).max(0.0)
    } else {
        0.0
    }
}

type Vector3 = hexapose::rotation::Vec3;

#[test]
fn a_kerb_above_the_step_height_is_refused_the_body_stops_with_every_foot_on_its_ground() {
    for kind in [GaitKind::Tripod, GaitKind::Ripple] {
        let cfg = config(kind);
        let top = cfg.limits.max_step_height + 0.01;
        let mut controller = Controller::new(&cfg).unwrap();
        let go = walking(&cfg, 0.05);
        let mut states = Vec::new();
        run(&mut controller, &go, top, 12000, &mut states);
        let k = states.iter().position(|s| s.step_refused.is_some()).unwrap_or_else(|| panic!("{kind:?}: never refused"));
        let r = states[k].step_refused.unwrap();
        match r.reason {
            StepRefusalReason::TooHigh { height_m, limit_m } => {
                assert!(height_m > 0.0, "{kind:?}: {height_m} m against {limit_m} m");
                assert_eq!(limit_m, cfg.limits.max_step_height);
            }
            // risen along the face to its end and stopped against it: pressed its whole
            // search depth there with only the face's push
            StepRefusalReason::NoFooting { load_n, needed_n, pressed_m } => {
                assert!(load_n <= needed_n && pressed_m >= cfg.limits.max_search_depth, "{kind:?}: {load_n} N of {needed_n} N, pressed {pressed_m} m");
            }
            other => panic!("{kind:?}: refused as {other:?}"),
        }
        assert!(r.direction_W[0] > 0.9, "{kind:?}: the refused direction {:?} is not the walk's", r.direction_W);
        // the refusal holds while the command still walks on: the body stops within the
        // twist filter's stopping distance (5 mm at 0.05 m/s), no foot lifts once every foot
        // is down, and no foot stands in the kerb
        let last = states.last().unwrap();
        assert!(last.step_refused.is_some(), "{kind:?}: the refusal was lifted while walking on");
        let moved = last.X_WB.position.x - states[k].X_WB.position.x;
        assert!(moved < 0.005, "{kind:?}: the body went on {moved} m after the refusal");
        assert!(last.twist.forward == 0.0, "{kind:?}: still walking at {} m/s", last.twist.forward);
        // (each foot that met the kerb is put back: the last refusal, then every foot down)
        let k_last = (k..states.len()).rev().find(|j| states[*j].step_refused != states[*j - 1].step_refused).unwrap();
        let all_down = (k_last..states.len()).find(|j| states[*j].stance[..6].iter().all(|s| *s)).expect("every foot down");
        for s in &states[all_down..] {
            assert!(s.stance[..6].iter().all(|s| *s), "{kind:?}: a foot lifted at {} s while refused", s.time);
        }
        assert!(all_down - k_last < (0.6 * RATE) as usize, "{kind:?}: the feet down {} s after the refusal", (all_down - k_last) as f64 / RATE);
        assert!(states.len() - all_down > (2.0 * RATE) as usize, "{kind:?}: the last refusal {} s before the end", (states.len() - k_last) as f64 / RATE);
        let f = kerb_loads(last, top);
        for i in 0..6 {
            assert!(into_kerb(&last.contacts[i], top) == 0.0, "{kind:?}: leg {i} stands in the kerb at {:?}", last.contacts[i]);
            assert!(f[i] > CONTACT_LOAD, "{kind:?}: leg {i} carries {} N at the end", f[i]);
        }
        // the body level over the ground it had (the plane of the feet)
        assert!(last.ground_height.abs() < 0.01, "{kind:?}: ground under the body {} m", last.ground_height);
    }
}

#[test]
fn a_refused_kerb_lets_the_robot_walk_along_or_back_off_and_backing_off_lifts_the_refusal() {
    let cfg = config(GaitKind::Tripod);
    let top = cfg.limits.max_step_height + 0.02;
    let mut controller = Controller::new(&cfg).unwrap();
    let mut states = Vec::new();
    run(&mut controller, &walking(&cfg, 0.05), top, 10000, &mut states);
    let stopped = *states.last().unwrap();
    assert!(stopped.step_refused.is_some());
    // forward and to the left: the part towards the kerb refused, the sideways part walked
    let mut diagonal = walking(&cfg, 0.04);
    diagonal.twist.sideways = 0.03;
    run(&mut controller, &diagonal, top, 3000, &mut states);
    let along = *states.last().unwrap();
    let dx = along.X_WB.position.x - stopped.X_WB.position.x;
    let dy = along.X_WB.position.y - stopped.X_WB.position.y;
    // (towards it: the sway's few mm; along: slowed by the feet that meet the kerb again)
    assert!(dx < 0.01 && dy > 0.01, "walking along the kerb moved the body {dx} m towards it, {dy} m along it");
    assert!(along.step_refused.is_some(), "walking along the kerb lifted the refusal");
    // no foot set down in the kerb along it: the footholds are kept short of where the
    // refused foot was put back
    for s in &states[10000..] {
        for i in 0..6 {
            assert!(!s.stance[i] || into_kerb(&s.contacts[i], top) == 0.0, "leg {i} stands in the kerb at {:?} at {} s", s.contacts[i], s.time);
        }
    }
    // along it and a little away from it (0.5 mm/s, under `REFUSED_SPEED`: a walk along the
    // kerb whose line is a fraction of a degree off the refused direction's normal): still
    // refused, so that the footholds stay short of it (the ripple walking along the 7 cm step
    // down it had been refused at lifted the refusal so and was refused again,
    // tests/test_step_refused.py)
    let mut along_away = walking(&cfg, -0.0005);
    along_away.twist.sideways = 0.03;
    run(&mut controller, &along_away, top, 1000, &mut states);
    assert!(states.last().unwrap().step_refused.is_some(), "walking along the kerb, 0.5 mm/s away from it, lifted the refusal");
    // backing off: the refusal lifted at once, the robot walks back
    run(&mut controller, &walking(&cfg, -0.05), top, 4000, &mut states);
    let back = *states.last().unwrap();
    assert!(back.step_refused.is_none(), "backing off did not lift the refusal");
    assert!(back.X_WB.position.x < along.X_WB.position.x - 0.05, "the robot did not walk back: {} m to {} m", along.X_WB.position.x, back.X_WB.position.x);
}

#[test]
fn a_kerb_within_the_step_height_is_climbed_not_refused() {
    // the same kerb 1 cm lower than the step height's reach: climbed as before
    let cfg = config(GaitKind::Tripod);
    let mut controller = Controller::new(&cfg).unwrap();
    let mut states = Vec::new();
    run(&mut controller, &walking(&cfg, 0.05), 0.04, 16000, &mut states);
    assert!(states.iter().all(|s| s.step_refused.is_none()), "a 4 cm kerb was refused");
    let last = states.last().unwrap();
    assert!((0..6).filter(|i| last.contacts[*i].x > EDGE + 0.01).count() >= 2, "no foot on the kerb");
}
