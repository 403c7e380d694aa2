//! The feet's loads in newtons as the controller's contact input (`Controller::step_loaded`,
//! docs/controller.md "Loads and hand-over by force"): readings that cannot be loads are
//! refused and held; a landed foot takes its hand-over load before the next lift-off; a stance
//! foot that carries less than its share is pressed down; without loads the controller is
//! `step`'s to the bit.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::*;

pub(super) const RATE: f64 = 1000.0;
/// N, the test robot's weight
const WEIGHT: f64 = 60.0;
/// N/m, each foot's ground spring (1 mm of compression per 60 N)
const STIFFNESS: f64 = 6.0e4;

pub(super) fn config(kind: GaitKind) -> ControllerConfig {
    sphere_gait_config(kind)
}

pub(super) fn walking(config: &ControllerConfig, forward: f64) -> Command {
    walking_forward(config, forward)
}

/// The loads a ground of height `ground(x, y)` gives the feet at `state`'s points: each foot a
/// spring into the ground, the body settling by the one vertical offset `d` at which the
/// springs carry the weight (a rigid body on six springs, its tilt left out):
/// load_i = k max(0, ground(p_i) - p_i.z + d), sum = WEIGHT.
pub(super) fn spring_loads(state: &State, ground: &dyn Fn(f64, f64) -> f64) -> Vec<f64> {
    let n = state.n_legs();
    let gap: Vec<f64> = state.contacts[..n].iter().map(|p| ground(p.x, p.y) - p.z).collect();
    let total = |d: f64| gap.iter().map(|g| STIFFNESS * (g + d).max(0.0)).sum::<f64>();
    let (mut lo, mut hi) = (-1.0, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if total(mid) < WEIGHT {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let d = 0.5 * (lo + hi);
    gap.iter().map(|g| STIFFNESS * (g + d).max(0.0)).collect()
}

/// `steps` steps of `command` with the loads of `ground`; the states.
pub(super) fn run_on(controller: &mut Controller, command: &Command, ground: &dyn Fn(f64, f64) -> f64, steps: usize) -> Vec<State> {
    let mut states = Vec::with_capacity(steps);
    for _ in 0..steps {
        let f = spring_loads(controller.state(), ground);
        states.push(*controller.step_loaded(command, None, Some(&f)));
    }
    states
}

#[test]
fn without_loads_step_loaded_is_step_to_the_bit() {
    let cfg = config(GaitKind::Tripod);
    let go = walking(&cfg, 0.05);
    let (mut a, mut b) = (Controller::new(&cfg).unwrap(), Controller::new(&cfg).unwrap());
    for k in 0..3000 {
        let qa = a.step(&go, None).joints().to_vec();
        let qb = b.step_loaded(&go, None, None).joints().to_vec();
        assert_eq!(qa, qb, "step {k}");
        // loads of the wrong length count as none given
        let _ = k;
    }
    let mut c = Controller::new(&cfg).unwrap();
    let mut d = Controller::new(&cfg).unwrap();
    for k in 0..500 {
        assert_eq!(c.step(&go, None).joints().to_vec(), d.step_loaded(&go, None, Some(&[1.0; 5])).joints().to_vec(), "step {k}");
    }
    assert!(!b.state().weighing && !d.state().weighing);
}

#[test]
fn check_load_refuses_what_cannot_be_a_load_and_zeroes_a_small_offset() {
    assert_eq!(check_load(f64::NAN, 1.0, 500.0), Err(LoadRejection::NotFinite));
    assert_eq!(check_load(f64::INFINITY, 1.0, 500.0), Err(LoadRejection::NotFinite));
    assert_eq!(check_load(-3.0, 1.0, 500.0), Err(LoadRejection::Negative { load_n: -3.0, slack_n: 1.0 }));
    assert_eq!(check_load(501.0, 1.0, 500.0), Err(LoadRejection::TooLarge { load_n: 501.0, max_n: 500.0 }));
    assert_eq!(check_load(-0.5, 1.0, 500.0), Ok(0.0));
    assert_eq!(check_load(3.25, 1.0, 500.0), Ok(3.25));
    assert_eq!(check_load(500.0, 1.0, 500.0), Ok(500.0));
    // a noisier load (`Limits::contact_load` 3 N, a servo's estimate): -3 N is its noise
    assert_eq!(check_load(-3.0, 3.0, 500.0), Ok(0.0));
    assert_eq!(check_load(-3.5, 3.0, 500.0), Err(LoadRejection::Negative { load_n: -3.5, slack_n: 3.0 }));
}

#[test]
fn a_refused_load_is_held_at_the_foots_last_load_reported_and_moves_no_foot() {
    // on flat ground, leg 2's reading glitches at some steps: the load held is its last good
    // one, the refusal is named, and at such a step leg 2's stance foot is neither pressed nor
    // risen (no reading, no move: a held load may be long out of date)
    let cfg = config(GaitKind::Tripod);
    let go = walking(&cfg, 0.05);
    let flat = |_x: f64, _y: f64| 0.0;
    let mut glitching = Controller::new(&cfg).unwrap();
    let bad = [f64::NAN, -40.0, 1e6, f64::NEG_INFINITY];
    let mut last_good = 0.0;
    let mut refused = 0u64;
    let mut held_in_stance = 0;
    for k in 0..3000 {
        let before = *glitching.state();
        let mut g = spring_loads(&before, &flat);
        let glitch = k % 7 == 3;
        if glitch {
            g[2] = bad[(k / 7) % bad.len()];
            refused += 1;
        } else {
            last_good = g[2];
        }
        let s = glitching.step_loaded(&go, None, Some(&g));
        assert_eq!(s.loads_rejected, refused);
        if glitch {
            let (leg, why) = s.load_rejected.expect("a refused reading is reported");
            assert_eq!(leg, 2);
            assert_eq!(why.name(), ["not_finite", "negative", "too_large", "not_finite"][(k / 7) % bad.len()]);
            assert_eq!(s.loads[2], last_good);
            if before.stance[2] && s.stance[2] {
                // (to the contact point's rounding as the body moves over it)
                let dz = s.contacts[2].z - before.contacts[2].z;
                assert!(dz.abs() < 1e-12, "step {k}: leg 2 moved {dz} m on a held load");
                held_in_stance += 1;
            }
        } else {
            assert!(s.load_rejected.is_none());
        }
    }
    assert!(held_in_stance > 100, "{held_in_stance} glitches in stance");
    // and it walked
    assert!(glitching.state().X_WB.position.x > 0.1);
}

#[test]
fn a_search_below_its_foothold_goes_no_deeper_on_a_refused_reading() {
    // the ground drops by 4 mm beyond x = 0.285 m: the front feet search for it below their
    // footholds; every 7th step every foot's reading is refused, and at such a step no search
    // goes deeper (nor lands: a held load may be long out of date); at the others it goes on
    let drop = |x: f64, _y: f64| if x > 0.285 { -0.004 } else { 0.0 };
    let cfg = config(GaitKind::Tripod);
    let go = walking(&cfg, 0.05);
    let mut controller = Controller::new(&cfg).unwrap();
    let (mut held, mut searched) = (0, 0);
    for k in 0..5000 {
        let before = *controller.state();
        let mut f = spring_loads(&before, &drop);
        let glitch = k % 7 == 3;
        if glitch {
            f.iter_mut().for_each(|x| *x = f64::NAN);
        }
        let s = controller.step_loaded(&go, None, Some(&f));
        for i in 0..6 {
            if before.searching[i] && !before.stance[i] {
                let dz = s.contacts[i].z - before.contacts[i].z;
                if glitch {
                    assert!(!s.stance[i], "step {k}: leg {i} landed on a refused reading");
                    assert!(dz.abs() < 1e-12, "step {k}: leg {i}'s search moved {dz} m on a refused reading");
                    held += 1;
                } else if dz < -1e-6 {
                    searched += 1;
                }
            }
        }
    }
    assert!(held >= 5 && searched >= 30, "{held} searching steps held, {searched} searched deeper");
    assert!(controller.state().X_WB.position.x > 0.15, "walked {} m", controller.state().X_WB.position.x);
}

#[test]
fn a_handover_is_released_only_on_a_reading_taken_at_that_step() {
    // with a hold of three readings: each landed foot reads well above its hand-over load once
    // after the reading it landed on, then its next reading is refused. On that held load its
    // hand-over must not be released (the feet that hand over to it would lift off onto a load
    // that may be out of date: a held reading counted towards the hold did release it, where
    // the landing's own reading was above); the readings taken after release it
    let mut cfg = config(GaitKind::Tripod);
    cfg.limits.handover_hold = 3.0 / RATE;
    let go = walking(&cfg, 0.05);
    let flat = |_x: f64, _y: f64| 0.0;
    let mut controller = Controller::new(&cfg).unwrap();
    let mut after_landing = [0u32; 6];
    let (mut held, mut released) = (0, 0);
    for k in 0..4000 {
        let before = *controller.state();
        let mut f = spring_loads(&before, &flat);
        for i in 0..6 {
            if !before.handover[i] {
                after_landing[i] = 0;
                continue;
            }
            after_landing[i] += 1;
            match after_landing[i] {
                1 => f[i] = WEIGHT / 2.0, // above any foot's hand-over load
                2 => f[i] = f64::NAN,
                _ => {}
            }
        }
        let s = controller.step_loaded(&go, None, Some(&f));
        for i in 0..6 {
            let freed = before.handover[i] && !s.handover[i] && s.stance[i];
            if after_landing[i] == 2 {
                assert!(!freed, "step {k}: leg {i}'s hand-over released on a refused reading");
                held += 1;
            } else if freed {
                released += 1;
            }
        }
    }
    assert!(held >= 12 && released >= 12, "{held} refused readings after a landing, {released} hand-overs released");
    assert!(controller.state().X_WB.position.x > 0.1, "walked {} m", controller.state().X_WB.position.x);
}

/// Over a walk on `ground`, at every lift-off (a foot's stance ending), every foot that stays
/// down and landed since the last lift-off carries its hand-over load: the loads given to that
/// step above 1 N and above `handover_share` of the foot's share. Returns how many lift-offs,
/// and at how many a landed foot had waited for its load (a hand-over checked).
fn assert_handovers(cfg: &ControllerConfig, states: &[State]) -> (usize, usize) {
    let share = cfg.limits.handover_share;
    let mut lift_offs = 0;
    let mut checked = 0;
    for k in 1..states.len() {
        let (before, now) = (&states[k - 1], &states[k]);
        let lifting: Vec<usize> = (0..6).filter(|&i| before.stance[i] && !now.stance[i]).collect();
        if lifting.is_empty() {
            continue;
        }
        lift_offs += 1;
        for j in (0..6).filter(|j| !lifting.contains(j) && now.stance[*j]) {
            assert!(!before.handover[j] || !now.handover[j], "step {k}: leg {j} still waits for its load at a lift-off");
            if before.handover[j] {
                checked += 1;
                let needed = CONTACT_LOAD.max(share * now.load_shares[j]);
                assert!(now.loads[j] > needed, "step {k}: leg {j} carries {} N at the lift-off, needs {needed} N", now.loads[j]);
            }
        }
    }
    (lift_offs, checked)
}

#[test]
fn on_flat_ground_every_landed_foot_takes_its_handover_load_before_the_next_lift_off() {
    for kind in [GaitKind::Tripod, GaitKind::Ripple, GaitKind::Wave] {
        let cfg = config(kind);
        let mut controller = Controller::new(&cfg).unwrap();
        let go = walking(&cfg, 0.03);
        let states = run_on(&mut controller, &go, &|_x, _y| 0.0, 6000);
        let (lift_offs, checked) = assert_handovers(&cfg, &states);
        assert!(lift_offs >= 6 && checked >= 1, "{kind:?}: {lift_offs} lift-offs, {checked} hand-overs waited for");
        let x = states.last().unwrap().X_WB.position.x;
        assert!(x > 0.1, "{kind:?}: walked {x} m in 6 s at 0.03 m/s");
    }
}

#[test]
fn a_landings_impact_and_bounce_is_no_handover_the_others_lift_once_its_load_is_held() {
    // each landing's first reading is an impact (three times the spring's load, at least 20 N)
    // and the next a bounce off the ground (0 N), as the simulated robot's feet read: with a
    // `handover_hold` a lift-off may come only once every foot handing over has carried its
    // hand-over load for it (on the impact alone, the default, the old feet lifted onto a foot
    // that read 0 next)
    let mut cfg = config(GaitKind::Tripod);
    cfg.limits.handover_hold = 0.015;
    let go = walking(&cfg, 0.05);
    let mut controller = Controller::new(&cfg).unwrap();
    let hold = (cfg.limits.handover_hold * RATE).round() as usize;
    let mut touching = [true; 6];
    let mut bounce = [false; 6];
    let mut states: Vec<State> = Vec::new();
    for _ in 0..6000 {
        let mut f = spring_loads(controller.state(), &|_x, _y| 0.0);
        for i in 0..6 {
            let landing = f[i] > 0.0 && !touching[i];
            touching[i] = f[i] > 0.0;
            if bounce[i] {
                f[i] = 0.0;
                bounce[i] = false;
            } else if landing {
                f[i] = (3.0 * f[i]).max(20.0);
                bounce[i] = true;
            }
        }
        states.push(*controller.step_loaded(&go, None, Some(&f)));
    }
    let share = cfg.limits.handover_share;
    let mut checked = 0;
    for k in hold..states.len() {
        let (before, now) = (&states[k - 1], &states[k]);
        let lifting: Vec<usize> = (0..6).filter(|&i| before.stance[i] && !now.stance[i]).collect();
        if lifting.is_empty() {
            continue;
        }
        for j in (0..6).filter(|j| !lifting.contains(j) && now.stance[*j] && before.handover[*j]) {
            checked += 1;
            for s in &states[k + 1 - hold..=k] {
                let needed = CONTACT_LOAD.max(share * s.load_shares[j]);
                assert!(s.loads[j] > needed, "step {k}: leg {j} handed over to with {} N within the hold, needs {needed} N", s.loads[j]);
            }
        }
    }
    assert!(checked >= 6, "{checked} hand-overs checked");
    let x = states.last().unwrap().X_WB.position.x;
    assert!(x > 0.1, "walked {x} m in 6 s at 0.05 m/s");
}

#[test]
fn a_robot_lifted_off_the_ground_forgets_the_ground_its_feet_found_and_their_lift_offs_and_a_jolt_does_not() {
    let cfg = config(GaitKind::Tripod);
    let go = walking(&cfg, 0.05);
    let mut controller = Controller::new(&cfg).unwrap();
    run_on(&mut controller, &go, &|_x, _y| 0.0, 3000);
    let known = controller.landings_known();
    assert!(known >= 6, "{known} landings after 3 s");
    assert_eq!(controller.lift_offs_known(), 6);
    let nothing = [0.0; 6];
    let steps = |s: f64| (s * RATE).round() as usize;
    // every foot unloaded for a jolt's while (and more): still on the ground
    for _ in 0..steps(0.8 * LIFTED_S) {
        assert!(!controller.step_loaded(&go, None, Some(&nothing)).lifted);
    }
    assert_eq!(controller.landings_known(), known);
    assert_eq!(controller.lift_offs_known(), 6);
    // a reading in between starts the count again
    run_on(&mut controller, &go, &|_x, _y| 0.0, 1);
    for _ in 0..steps(0.8 * LIFTED_S) {
        assert!(!controller.step_loaded(&go, None, Some(&nothing)).lifted);
    }
    // lifted: LIFTED_S with no foot loaded, and the landings forgotten
    for _ in 0..steps(0.2 * LIFTED_S) {
        controller.step_loaded(&go, None, Some(&nothing));
    }
    assert!(controller.state().lifted);
    assert_eq!(controller.landings_known(), 0);
    assert_eq!(controller.lift_offs_known(), 0);
    // put down, it walks on and finds the ground anew
    let states = run_on(&mut controller, &go, &|_x, _y| 0.0, 3000);
    assert!(!states.last().unwrap().lifted);
    assert!(controller.landings_known() >= 3, "{} landings after being put down", controller.landings_known());
}

#[test]
fn a_foot_landing_on_low_ground_is_pressed_until_it_carries_its_share_before_the_others_lift() {
    // the ground drops by 4 mm beyond x = 0.285 m: the front feet land there, the spring body
    // stays on the other feet, and the landed front feet are unloaded until pressed down
    let drop = |x: f64, _y: f64| if x > 0.285 { -0.004 } else { 0.0 };
    let cfg = config(GaitKind::Tripod);
    let front: Vec<usize> = (0..6).filter(|i| cfg.footholds[*i].x > 0.1).collect();
    let mut controller = Controller::new(&cfg).unwrap();
    let go = walking(&cfg, 0.05);
    let states = run_on(&mut controller, &go, &drop, 5000);
    let (lift_offs, checked) = assert_handovers(&cfg, &states);
    assert!(lift_offs >= 4 && checked >= 1, "{lift_offs} lift-offs, {checked} hand-overs waited for");
    // the front feet on the lower ground carry load in the end: none is left hanging
    let last = states.last().unwrap();
    for &i in &front {
        if last.stance[i] && last.contacts[i].x > 0.29 {
            assert!(last.loads[i] > 1.0, "front leg {i} carries {} N on the lower ground", last.loads[i]);
        }
    }
    // and every stance foot below its press share was pressed down at press_speed at most,
    // twice that when it carried nothing
    let step = 2.0 * cfg.limits.press_speed / RATE * (1.0 + 1e-9);
    for k in 1..states.len() {
        for i in 0..6 {
            if states[k - 1].stance[i] && states[k].stance[i] {
                let dz = states[k - 1].contacts[i].z - states[k].contacts[i].z;
                assert!(dz <= step + 1e-6, "step {k} leg {i}: pressed {dz} m in one step");
            }
        }
    }
    assert!(last.X_WB.position.x > 0.15, "walked {} m", last.X_WB.position.x);
}

#[test]
fn a_stance_foot_carrying_less_than_its_press_share_is_pressed_and_takes_load() {
    // standing on springs with a 2 mm dip under leg 0: with the contact flags it stays as it
    // is (it touches: > 1 N? no, it hangs: 0 N, pressed to contact only); with the loads it is
    // pressed until it carries its press share of its share of the weight
    let cfg = config(GaitKind::Tripod);
    let p0 = cfg.footholds[0];
    let dip = move |x: f64, y: f64| if (x - p0.x).abs() < 0.02 && (y - p0.y).abs() < 0.02 { -0.002 } else { 0.0 };
    let stand = cfg.standing_command();
    let mut controller = Controller::new(&cfg).unwrap();
    let states = run_on(&mut controller, &stand, &dip, 1000);
    let last = states.last().unwrap();
    let needed = cfg.limits.press_share * last.load_shares[0];
    assert!(needed > 1.0, "share {} N", last.load_shares[0]);
    assert!(last.loads[0] >= needed, "leg 0 carries {} N, its press share {needed} N", last.loads[0]);
    assert!(last.contacts[0].z < -0.001, "leg 0 at {} m", last.contacts[0].z);
    // with the flags alone it is pressed only until it touches: 1 N (5e-5 m) and no more
    let mut flags = Controller::new(&cfg).unwrap();
    for _ in 0..1000 {
        let f = spring_loads(flags.state(), &dip);
        let c: Vec<bool> = f.iter().map(|x| *x > CONTACT_LOAD).collect();
        flags.step_sensed(&stand, None, Some(&c));
    }
    let f = spring_loads(flags.state(), &dip);
    assert!(f[0] < needed, "with the flags leg 0 carries {} N", f[0]);
}

/// `spring_loads` where a foot more than 2 mm below the ground under it is in a step's face
/// (the kinematic ground has no face: a foot past the edge below the top is "in" it): it
/// pushes against the face lightly, at most 1 mm of the spring, and the body settles on the
/// others
pub(super) fn face_loads(state: &State, ground: &dyn Fn(f64, f64) -> f64) -> Vec<f64> {
    let n = state.n_legs();
    let gap: Vec<f64> = state.contacts[..n].iter().map(|p| ground(p.x, p.y) - p.z).collect();
    let load = |g: f64, d: f64| {
        let f = STIFFNESS * (g + d).max(0.0);
        if g > 0.002 {
            f.min(STIFFNESS * 0.001)
        } else {
            f
        }
    };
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
    gap.iter().map(|g| load(*g, d)).collect()
}

#[test]
fn with_loads_every_foot_climbs_a_4_cm_step_rising_where_it_meets_the_face() {
    const EDGE: f64 = 0.32;
    const TOP: f64 = 0.04;
    let step = |x: f64, _y: f64| if x > EDGE { TOP } else { 0.0 };
    let cfg = config(GaitKind::Tripod);
    let mut controller = Controller::new(&cfg).unwrap();
    let go = walking(&cfg, 0.05);
    let mut states = Vec::new();
    let stand = cfg.standing_command();
    for k in 0..24000 {
        let f = face_loads(controller.state(), &step);
        states.push(*controller.step_loaded(if k < 22000 { &go } else { &stand }, None, Some(&f)));
    }
    // every foot ends on the top (the rear ones started 0.58 m behind the edge): 4 cm above
    // where it stood before the walk, less what W's z drifted with the pressing or more by
    // what a foot lifting off a spring pressed in saw the step's rise to be (the feet beyond
    // the face are planned on the top from it, `controller::edges`: 4.5 cm here, the feet's
    // heights 4.53-4.55 cm up; the feet's heights are the controller's, all shifted alike;
    // 5.05-5.07 cm since session 21's risen swing, back from the face at once and its rise
    // waiting, all six alike, so W's heights shifted, not a foot too high: under 5.5 cm, where
    // a foot on the top raised by the rise again would be 8 cm up),
    // and all six at one height
    let start = &states[500];
    let last = states.last().unwrap();
    let tops: Vec<f64> = (0..6).map(|i| last.contacts[i].z).collect();
    for i in 0..6 {
        let p = last.contacts[i];
        assert!(last.stance[i] && p.x > EDGE + 0.01, "leg {i} at x {} m (stance {}): not over the edge", p.x, last.stance[i]);
        let climbed = p.z - start.contacts[i].z;
        assert!(climbed > 0.025 && climbed < 0.055, "leg {i} climbed {climbed} m of the {TOP} m step");
    }
    let spread = tops.iter().cloned().fold(f64::MIN, f64::max) - tops.iter().cloned().fold(f64::MAX, f64::min);
    assert!(spread < 0.005, "the feet on the top {tops:?}");
    // the body climbed with its feet
    let mean = tops.iter().sum::<f64>() / 6.0;
    assert!((last.ground_height - mean).abs() < 0.005, "ground under the body {} m, the feet at {mean} m", last.ground_height);
}

#[test]
fn up_a_2_cm_step_no_foot_lands_on_its_tops_edge_once_a_foot_has_climbed_it() {
    // the 2 cm step climbed (`EDGE_DROP` 1.5 cm: at 2.5 cm it was no edge, and a foot landed
    // on its corner and slid off it, the body rolling 1 deg in the terrain table): once a foot
    // has climbed its face, no swing that lifts off after it lands on the top's edge (its
    // contact on the top, or on the edge's line, less than the foot's radius from it: the
    // foot resting on the corner); at 2.5 cm a front foot landed with its contact on the
    // edge's line
    const EDGE: f64 = 0.32;
    const TOP: f64 = 0.02;
    let step = |x: f64, _y: f64| if x > EDGE { TOP } else { 0.0 };
    let cfg = config(GaitKind::Tripod);
    let radius = cfg.robot.foot().radius();
    let mut controller = Controller::new(&cfg).unwrap();
    let go = walking(&cfg, 0.05);
    let mut climbed = None;
    let mut lifted = [0usize; 6];
    let mut on_edge = Vec::new();
    let mut last = *controller.state();
    for k in 0..22000 {
        let f = face_loads(controller.state(), &step);
        let s = *controller.step_loaded(&go, None, Some(&f));
        for i in 0..6 {
            let p = s.contacts[i];
            if climbed.is_none() && s.stance[i] && p.x > EDGE && p.z > TOP - 0.005 {
                climbed = Some(k);
            }
            if last.stance[i] && !s.stance[i] {
                lifted[i] = k;
            }
            if climbed.is_some_and(|c| lifted[i] > c) && s.stance[i] && !last.stance[i] && p.x > EDGE - 1e-3 && p.x < EDGE + radius {
                on_edge.push((k, i, p.x));
            }
        }
        last = s;
    }
    assert!(climbed.is_some(), "no foot climbed the step");
    assert!(on_edge.is_empty(), "touchdowns on the top's edge (step, leg, contact x): {on_edge:?}");
    assert!((0..6).all(|i| last.contacts[i].x > EDGE + radius), "not every foot on the top: {:?}", last.contacts);
}

#[test]
fn a_lift_off_waits_for_a_foot_that_stays_down_and_has_lost_its_load() {
    // the right rear foot reads 0 N for 40 ms of every 250 (its hand-over long taken: the body
    // rocking off it as a landing's impulse lifted its side): no foot lifts off while a foot
    // that stays down carries nothing (it is pressed meanwhile, and the 40 ms are within
    // `LOST_LOAD_WAIT_S`); without the wait, 2 of 13 lift-offs went on over it
    let cfg = config(GaitKind::Tripod);
    let go = walking(&cfg, 0.05);
    let mut controller = Controller::new(&cfg).unwrap();
    let mut states: Vec<State> = Vec::with_capacity(12000);
    for k in 0..12000 {
        let mut f = spring_loads(controller.state(), &|_x, _y| 0.0);
        if k >= 500 && k % 250 < 40 {
            f[0] = 0.0;
        }
        states.push(*controller.step_loaded(&go, None, Some(&f)));
    }
    let mut lift_offs = 0;
    let mut lost_at_a_lift_off = 0;
    for k in 1..states.len() {
        let (before, now) = (&states[k - 1], &states[k]);
        if !(0..6).any(|i| before.stance[i] && !now.stance[i]) {
            continue;
        }
        lift_offs += 1;
        for j in (0..6).filter(|&j| before.stance[j] && now.stance[j]) {
            if now.loads[j] <= CONTACT_LOAD {
                lost_at_a_lift_off += 1;
            }
        }
    }
    assert!(lift_offs >= 8, "{lift_offs} lift-offs");
    assert_eq!(lost_at_a_lift_off, 0, "feet that stayed down carried nothing at a lift-off");
    let x = states.last().unwrap().X_WB.position.x;
    // (0.21 m either way: the waits are short)
    assert!(x > 0.15, "walked {x} m in 12 s at 0.05 m/s");
}
