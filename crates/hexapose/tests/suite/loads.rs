//! The feet's loads in newtons as the controller's contact input (`Controller::step_loaded`,
//! docs/controller.md "Loads and hand-over by force"): readings that cannot be loads are
//! refused and held; a landed foot takes its hand-over load before the next lift-off; a stance
//! foot that carries less than its share is pressed down; without loads the controller is
//! `step`'s to the bit.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::*;

const RATE: f64 = 1000.0;
/// N, the test robot's weight
const WEIGHT: f64 = 60.0;
/// N/m, each foot's ground spring (1 mm of compression per 60 N)
const STIFFNESS: f64 = 6.0e4;

fn config(kind: GaitKind) -> ControllerConfig {
    sphere_gait_config(kind)
}

fn walking(config: &ControllerConfig, forward: f64) -> Command {
    walking_forward(config, forward)
}

/// The loads a ground of height `ground(x, y)` gives the feet at `state`'s points: each foot a
/// spring into the ground, the body settling by the one vertical offset `d` at which the
/// springs carry the weight (a rigid body on six springs, its tilt left out):
/// load_i = k max(0, ground(p_i) - p_i.z + d), sum = WEIGHT.
fn spring_loads(state: &State, ground: &dyn Fn(f64, f64) -> f64) -> Vec<f64> {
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
fn run_on(controller: &mut Controller, command: &Command, ground: &dyn Fn(f64, f64) -> f64, steps: usize) -> Vec<State> {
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
    assert_eq!(check_load(f64::NAN, 500.0), Err(LoadRejection::NotFinite));
    assert_eq!(check_load(f64::INFINITY, 500.0), Err(LoadRejection::NotFinite));
    assert_eq!(check_load(-3.0, 500.0), Err(LoadRejection::Negative { load_n: -3.0 }));
    assert_eq!(check_load(501.0, 500.0), Err(LoadRejection::TooLarge { load_n: 501.0, max_n: 500.0 }));
    assert_eq!(check_load(-0.5, 500.0), Ok(0.0));
    assert_eq!(check_load(3.25, 500.0), Ok(3.25));
    assert_eq!(check_load(500.0, 500.0), Ok(500.0));
}

#[test]
fn a_refused_load_is_held_at_the_foots_last_load_and_reported() {
    // two controllers on flat ground: one given a glitching reading on leg 2 at some steps,
    // the other given leg 2's last good reading there instead: the same joints at every step
    let cfg = config(GaitKind::Tripod);
    let go = walking(&cfg, 0.05);
    let flat = |_x: f64, _y: f64| 0.0;
    let mut glitching = Controller::new(&cfg).unwrap();
    let mut held = Controller::new(&cfg).unwrap();
    let bad = [f64::NAN, -40.0, 1e6, f64::NEG_INFINITY];
    let mut last_good = 0.0;
    let mut refused = 0u64;
    for k in 0..3000 {
        let f = spring_loads(glitching.state(), &flat);
        let mut g = f.clone();
        let mut h = f.clone();
        let glitch = k % 7 == 3;
        if glitch {
            g[2] = bad[(k / 7) % bad.len()];
            h[2] = last_good;
            refused += 1;
        } else {
            last_good = f[2];
        }
        let qg = glitching.step_loaded(&go, None, Some(&g)).joints().to_vec();
        let qh = held.step_loaded(&go, None, Some(&h)).joints().to_vec();
        assert_eq!(qg, qh, "step {k}");
        let s = glitching.state();
        assert_eq!(s.loads_rejected, refused);
        if glitch {
            let (leg, why) = s.load_rejected.expect("a refused reading is reported");
            assert_eq!(leg, 2);
            assert_eq!(why.name(), ["not_finite", "negative", "too_large", "not_finite"][(k / 7) % bad.len()]);
            assert_eq!(s.loads[2], last_good);
        } else {
            assert!(s.load_rejected.is_none());
        }
    }
    // and it walked
    assert!(glitching.state().X_WB.position.x > 0.1);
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
fn face_loads(state: &State, ground: &dyn Fn(f64, f64) -> f64) -> Vec<f64> {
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
    // heights 4.53-4.55 cm up; the feet's heights are the controller's, all shifted alike),
    // and all six at one height
    let start = &states[500];
    let last = states.last().unwrap();
    let tops: Vec<f64> = (0..6).map(|i| last.contacts[i].z).collect();
    for i in 0..6 {
        let p = last.contacts[i];
        assert!(last.stance[i] && p.x > EDGE + 0.01, "leg {i} at x {} m (stance {}): not over the edge", p.x, last.stance[i]);
        let climbed = p.z - start.contacts[i].z;
        assert!(climbed > 0.025 && climbed < 0.05, "leg {i} climbed {climbed} m of the {TOP} m step");
    }
    let spread = tops.iter().cloned().fold(f64::MIN, f64::max) - tops.iter().cloned().fold(f64::MAX, f64::min);
    assert!(spread < 0.005, "the feet on the top {tops:?}");
    // the body climbed with its feet
    let mean = tops.iter().sum::<f64>() / 6.0;
    assert!((last.ground_height - mean).abs() < 0.005, "ground under the body {} m, the feet at {mean} m", last.ground_height);
}

/// How many steps of `states` (from `from` on) had a swinging foot (`radius` m, its point the
/// lowest, the reference point) more than 2 mm into a step's face at `edge` and more than 2 mm
/// below its `top`: a swing inside the face, on its way to the top (the kinematic ground does
/// not stop it). A foot landing on the lower ground against the face, or on the top, is none.
fn swings_into_the_face(states: &[State], from: usize, edge: f64, radius: f64, top: f64) -> usize {
    states[from..]
        .iter()
        .map(|s| (0..6).filter(|&i| !s.stance[i] && s.contacts[i].x + radius > edge + 0.002 && s.contacts[i].z < top - 0.002).count())
        .sum()
}

#[test]
fn with_a_landing_share_no_swing_goes_along_into_a_climbed_faces_step_and_every_foot_climbs_it() {
    // the 4 cm step of the test above, `landing_share` 1/2: the vertical landing goes along in
    // the first half of the swing while it rises, and a foot whose foothold is on the top ran
    // into the step's edge below its top (125 N on the simulated step). Once a foot has climbed
    // the face (the band it leaves, `controller::edges`), a swing to the top goes up above it
    // first (`swing_point_climbing`), one short of the face lands on the default path: none is
    // against the face below its top (the first feet, which meet a face no foot has climbed
    // yet, rise from it: not counted)
    const EDGE: f64 = 0.32;
    const TOP: f64 = 0.04;
    let step = |x: f64, _y: f64| if x > EDGE { TOP } else { 0.0 };
    let mut cfg = config(GaitKind::Tripod);
    cfg.limits.landing_share = 0.5;
    let radius = cfg.robot.foot().radius();
    let mut controller = Controller::new(&cfg).unwrap();
    let go = walking(&cfg, 0.05);
    let stand = cfg.standing_command();
    let mut states: Vec<State> = Vec::new();
    // the step at which a foot first stands on the top
    let mut climbed = None;
    for k in 0..24000 {
        let f = face_loads(controller.state(), &step);
        let s = *controller.step_loaded(if k < 22000 { &go } else { &stand }, None, Some(&f));
        if climbed.is_none() && (0..6).any(|i| s.stance[i] && s.contacts[i].x > EDGE && s.contacts[i].z > TOP - 0.005) {
            climbed = Some(k);
        }
        states.push(s);
    }
    let climbed = climbed.expect("no foot climbed the step");
    // (from one second on after the first foot climbed: the swings lifted off since)
    let into = swings_into_the_face(&states, climbed + 1000, EDGE, radius, TOP);
    assert_eq!(into, 0, "{into} steps of a swing against the face below the top");
    let last = states.last().unwrap();
    for i in 0..6 {
        let p = last.contacts[i];
        assert!(last.stance[i] && p.x > EDGE + 0.01 && p.z > TOP - 0.01, "leg {i} at {p:?} (stance {}): not on the top", last.stance[i]);
    }
}

/// The longest and shortest swing (s) any leg made in `states` (whole swings only: from a
/// lift-off to the next touchdown).
fn swing_lengths(states: &[State]) -> (f64, f64, usize) {
    let (mut shortest, mut longest, mut count) = (f64::INFINITY, 0.0f64, 0);
    for i in 0..6 {
        let mut lifted = None;
        for k in 1..states.len() {
            if states[k - 1].stance[i] && !states[k].stance[i] {
                lifted = Some(k);
            } else if !states[k - 1].stance[i] && states[k].stance[i] {
                if let Some(a) = lifted.take() {
                    let s = (k - a) as f64 / RATE;
                    shortest = shortest.min(s);
                    longest = longest.max(s);
                    count += 1;
                }
            }
        }
    }
    (shortest, longest, count)
}

#[test]
fn with_the_contact_signal_no_swing_is_shorter_than_min_sensed_swing_and_without_it_the_cycle_is_as_commanded() {
    // the wave commanded at a 1 s cycle swings in a sixth of it, 167 ms: with the contact signal
    // its cycle is lengthened so that a swing lasts `min_sensed_swing` (0.5 s: 3 s), the ripple's
    // to 1.5 s, the tripod's (a half) stays 1 s; none of it is a clamp of the command
    for (kind, cycle) in [(GaitKind::Wave, 3.0), (GaitKind::Ripple, 1.5), (GaitKind::Tripod, 1.0)] {
        let cfg = config(kind);
        assert_eq!(cfg.limits.min_sensed_swing, 0.5);
        let go = walking(&cfg, 0.03);
        let mut sensed = Controller::new(&cfg).unwrap();
        let states = run_on(&mut sensed, &go, &|_x, _y| 0.0, 9000);
        assert!(states.iter().all(|s| (s.cycle_time - cycle).abs() < 1e-9), "{kind:?}: cycle {} s, not {cycle}", states[10].cycle_time);
        assert!(states.iter().all(|s| !s.clamps.contains(Clamps::GAIT)), "{kind:?}: the lengthened cycle reported as a clamp");
        let (shortest, _, count) = swing_lengths(&states);
        assert!(count >= 6, "{kind:?}: {count} swings");
        // a swing lands when it is loaded past its peak, a little before its planned end
        assert!(shortest > 0.4, "{kind:?}: a swing of {shortest} s");
        // without the signal the commanded cycle, as before
        let mut blind = Controller::new(&cfg).unwrap();
        let mut last = *blind.state();
        for _ in 0..3000 {
            last = *blind.step(&go, None);
        }
        assert_eq!(last.cycle_time, 1.0, "{kind:?}");
        let mut refused = cfg;
        refused.limits.min_sensed_swing = -0.1;
        assert!(Controller::new(&refused).is_err(), "{kind:?}: a negative shortest swing accepted");
    }
}

/// A walk of `steps` steps of `command` on `ground` whose feet lag their targets in the air, as
/// a servo's tracking does: each foot's height follows its target's at the rate 1 / `lag_s`
/// (a first-order lag) and stops at the ground; a foot that has reached the ground presses on
/// it as `spring_loads` does with its target (a servo's force follows its target at once),
/// a foot still above it carries nothing. The states.
fn lagging_spring_walk(controller: &mut Controller, command: &Command, ground: &dyn Fn(f64, f64) -> f64, lag_s: f64, steps: usize) -> Vec<State> {
    let mut feet: Vec<f64> = (0..6).map(|i| controller.state().contacts[i].z).collect();
    let mut states = Vec::with_capacity(steps);
    for _ in 0..steps {
        let mut touching = *controller.state();
        for i in 0..6 {
            let target = touching.contacts[i];
            let floor = ground(target.x, target.y);
            feet[i] = (feet[i] + (target.z - feet[i]) / (lag_s * RATE)).max(floor);
            if feet[i] > floor + 1e-9 {
                // in the air: no spring
                touching.contacts[i].z = f64::INFINITY;
            }
        }
        let f: Vec<f64> = spring_loads(&touching, ground).iter().map(|x| if x.is_finite() { *x } else { 0.0 }).collect();
        states.push(*controller.step_loaded(command, None, Some(&f)));
    }
    states
}

/// Each touchdown in `states` (a foot's swing turning to stance at step k): the leg, how far
/// its stance target rose in its first `within` steps above the target it had when its contact
/// was seen (k - 1), and how far its target had come down in the `lag` steps before that.
fn touchdown_rises(states: &[State], lag: usize, within: usize) -> Vec<(usize, f64, f64)> {
    let mut rises = Vec::new();
    for k in lag + 1..states.len().saturating_sub(within) {
        for i in 0..6 {
            if states[k - 1].stance[i] || !states[k].stance[i] {
                continue;
            }
            let seen = states[k - 1].contacts[i].z;
            let top = (k..k + within).take_while(|&j| states[j].stance[i]).map(|j| states[j].contacts[i].z).fold(f64::MIN, f64::max);
            rises.push((i, top - seen, states[k - 1 - lag].contacts[i].z - seen));
        }
    }
    rises
}

#[test]
fn with_loads_a_foot_that_lands_early_rises_back_by_its_lag_within_the_joints_speed() {
    // a 6 mm plateau beyond x = 0.285 m: the front feet meet it in their slow landing, above the
    // ground they planned for; the feet lag their targets by 20 ms in the air, so when a contact
    // is seen the target is already below where the foot met the ground
    const LAG: f64 = 0.02;
    let plateau = |x: f64, _y: f64| if x > 0.285 { 0.006 } else { 0.0 };
    let run = |landing_lag: f64| {
        let mut cfg = sphere_gait_config(GaitKind::Tripod);
        cfg.limits.landing_lag = landing_lag;
        let mut controller = Controller::new(&cfg).unwrap();
        let go = walking(&cfg, 0.05);
        lagging_spring_walk(&mut controller, &go, &plateau, LAG, 5000)
    };
    let lag_steps = (LAG * RATE) as usize;
    for landing_lag in [LAG, 0.0] {
        let states = run(landing_lag);
        // at 1 kHz the rise takes several steps and no step is backed off for the joints' speed
        assert!(states.iter().all(|s| !s.clamps.contains(Clamps::JOINT_SPEED)), "landing lag {landing_lag}: the joints' speed bound a step");
        assert!(states.last().unwrap().X_WB.position.x > 0.15, "landing lag {landing_lag}: walked {} m", states.last().unwrap().X_WB.position.x);
        // (over 10 steps: a foot carrying more than its share may also rise at `press_speed`,
        // 0.2 mm in them)
        let rises = touchdown_rises(&states, lag_steps, 10);
        let slack = 10.0 * 0.02 / RATE;
        let early: Vec<_> = rises.iter().filter(|r| r.2 > 5e-4).collect();
        assert!(early.len() >= 2, "landing lag {landing_lag}: touchdowns {rises:?}");
        for &&(i, rise, came_down) in &early {
            if landing_lag > 0.0 {
                // back up by most of what its target came down in the lag (it stops once its load
                // is its hand-over load), never above it
                assert!(rise > 0.5 * came_down && rise <= came_down + slack, "leg {i} rose {rise} m, its target came down {came_down} m in the lag");
            } else {
                assert!(rise <= slack, "leg {i} rose {rise} m at landing lag 0 (its target came down {came_down} m)");
            }
        }
    }
}

#[test]
fn the_landing_lag_is_off_by_default_and_a_negative_or_non_finite_one_is_refused() {
    let mut cfg = config(GaitKind::Tripod);
    assert_eq!(cfg.limits.landing_lag, 0.0);
    for bad in [-0.001, f64::NAN, f64::INFINITY] {
        cfg.limits.landing_lag = bad;
        assert!(Controller::new(&cfg).is_err(), "landing lag {bad} accepted");
    }
}

/// At each touchdown in `states` (a foot's swing turning to stance at step k), the fastest its
/// target descended (m/s) over the `lag` steps before its contact was seen (k - 1): the speed at
/// which the lagging foot met the ground, which the servo's lag presses into it.
fn landing_speeds(states: &[State], lag: usize) -> Vec<f64> {
    let mut speeds = Vec::new();
    for k in lag + 2..states.len() {
        for i in 0..6 {
            if !states[k - 1].stance[i] && states[k].stance[i] {
                let v = (k - 1 - lag..k - 1).map(|j| (states[j].contacts[i].z - states[j + 1].contacts[i].z) * RATE).fold(0.0, f64::max);
                speeds.push(v);
            }
        }
    }
    speeds
}

#[test]
fn a_longer_sensed_swing_lands_every_foot_slower_whatever_the_ground() {
    // a landing foot meets the ground at its target's descent speed, and the servo's lag presses
    // it in by that speed times the lag before its stop takes effect, lifting the feet beside
    // it (docs/controller.md, "A slower landing"). The landing band's speed is 4 LANDING_BAND /
    // swing: 0.096 m/s at the default 0.5 s, 0.048 at 1 s (`min_sensed_swing`, the tripod's
    // cycle then 2 s), on the flat and where a 6 mm plateau is met early in the band
    const LAG: f64 = 0.02;
    let plateau = |x: f64, _y: f64| if x > 0.285 { 0.006 } else { 0.0 };
    let run = |swing: f64| {
        let mut cfg = sphere_gait_config(GaitKind::Tripod);
        cfg.limits.min_sensed_swing = swing;
        let mut controller = Controller::new(&cfg).unwrap();
        let go = walking(&cfg, 0.05);
        lagging_spring_walk(&mut controller, &go, &plateau, LAG, 12000)
    };
    let lag_steps = (LAG * RATE) as usize;
    for (swing, cycle) in [(0.5, 1.0), (1.0, 2.0)] {
        let states = run(swing);
        assert!(states[100..].iter().all(|s| (s.cycle_time - cycle).abs() < 1e-9), "swing {swing} s: cycle {}", states[100].cycle_time);
        assert!(states.iter().all(|s| !s.clamps.contains(Clamps::JOINT_SPEED)), "swing {swing} s: the joints' speed bound a step");
        assert!(states.last().unwrap().X_WB.position.x > 0.3, "swing {swing} s: walked {} m", states.last().unwrap().X_WB.position.x);
        let speeds = landing_speeds(&states, lag_steps);
        assert!(speeds.len() >= 12, "swing {swing} s: {} touchdowns", speeds.len());
        let band_speed = 4.0 * 0.012 / swing;
        // (a swing that starts late, after a wait, is shorter by a step or two)
        let worst = speeds.iter().cloned().fold(0.0, f64::max);
        assert!(worst <= 1.05 * band_speed, "swing {swing} s: a foot met the ground at {worst} m/s, its band's {band_speed}");
        // and the band's speed it is: most touchdowns meet the ground within it
        let within = speeds.iter().filter(|v| **v > 0.8 * band_speed).count();
        assert!(within * 2 > speeds.len(), "swing {swing} s: {within} of {} touchdowns at the band's speed", speeds.len());
    }
}

#[test]
fn with_loads_and_a_landing_share_every_foot_lands_straight_down_slowest_where_the_ground_is_expected() {
    // `landing_share` 1/2: the last LANDING_BAND over half the swing, straight down, its speed
    // falling with the height left (`swing_point_vertical`: ln r (h + band / (r - 1)) / (share
    // swing), 0.022 m/s at the foothold at the tripod's 0.5 s swing, against one speed of 0.096
    // with the default path), and the search's first SLOW_SEARCH below it no faster: on the flat
    // most feet meet the ground at under 0.6 of the 0.048 m/s a band at one speed would have;
    // where the 6 mm plateau is met early in the band, at no more than the band's speed 6 mm up
    // (and what the target comes down in the lag); the cycle as before, no step bound by the
    // joints' speed; 0 is the default and a share above MAX_LANDING_SHARE or not a number is
    // refused
    const LAG: f64 = 0.02;
    let plateau = |x: f64, _y: f64| if x > 0.285 { 0.006 } else { 0.0 };
    let lag_steps = (LAG * RATE) as usize;
    assert_eq!(config(GaitKind::Tripod).limits.landing_share, 0.0);
    let r = hexapose::swing::swing_profile::LANDING_SLOWDOWN;
    for share in [0.0, 0.5] {
        let mut cfg = sphere_gait_config(GaitKind::Tripod);
        cfg.limits.landing_share = share;
        let mut controller = Controller::new(&cfg).unwrap();
        let go = walking(&cfg, 0.05);
        let states = lagging_spring_walk(&mut controller, &go, &plateau, LAG, 8000);
        assert!(states[100..].iter().all(|s| (s.cycle_time - 1.0).abs() < 1e-9), "share {share}: cycle {}", states[100].cycle_time);
        assert!(states.iter().all(|s| !s.clamps.contains(Clamps::JOINT_SPEED)), "share {share}: the joints' speed bound a step");
        assert!(states.last().unwrap().X_WB.position.x > 0.25, "share {share}: walked {} m", states.last().unwrap().X_WB.position.x);
        let speeds = landing_speeds(&states, lag_steps);
        assert!(speeds.len() >= 12, "share {share}: {} touchdowns", speeds.len());
        let worst = speeds.iter().cloned().fold(0.0, f64::max);
        if share == 0.0 {
            // the default path: one speed, 4 LANDING_BAND / swing
            let band_speed = 0.096;
            assert!(worst <= 1.05 * band_speed, "share 0: a foot met the ground at {worst} m/s, its band's {band_speed}");
            let within = speeds.iter().filter(|v| **v > 0.8 * band_speed).count();
            assert!(within * 2 > speeds.len(), "share 0: {within} of {} touchdowns at the band's speed", speeds.len());
            continue;
        }
        let band_at = |h: f64| r.ln() * (h + 0.012 / (r - 1.0)) / (share * 0.5);
        let mut sorted = speeds.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted[sorted.len() / 2];
        assert!(median < 0.6 * 0.048, "share {share}: the median touchdown at {median} m/s ({sorted:?})");
        assert!(median < 1.05 * band_at(0.001), "share {share}: the median touchdown at {median} m/s, the band's 1 mm up {}", band_at(0.001));
        let plateau_most = band_at(0.006 + band_at(0.006) * LAG);
        assert!(worst <= plateau_most, "share {share}: a foot met the ground at {worst} m/s, the band's where the plateau is {plateau_most}");
        // straight down: over the lag before each touchdown the target stays over its foothold
        for k in lag_steps + 2..states.len() {
            for i in 0..6 {
                if !states[k - 1].stance[i] && states[k].stance[i] && states[k - 1].contacts[i].x < 0.28 {
                    let moved = (states[k - 1 - lag_steps].contacts[i] - states[k - 1].contacts[i]).xy().norm();
                    assert!(moved < 1e-4 + 0.05 * LAG, "leg {i} moved {moved} m along in the lag before its touchdown");
                }
            }
        }
    }
    for bad in [MAX_LANDING_SHARE + 0.01, -0.1, f64::NAN] {
        let mut cfg = config(GaitKind::Tripod);
        cfg.limits.landing_share = bad;
        assert!(Controller::new(&cfg).is_err(), "landing share {bad} accepted");
    }
}

#[test]
fn with_a_landing_share_the_shaping_slows_a_fast_gait_so_that_its_swings_going_along_first_are_not_backed_off_for_the_joints_speed() {
    // the vertical landing goes along in 1 - `landing_share` of the swing (`swing_point_vertical`),
    // so the move along is that much faster: the wave's 0.035 m/s at its 3 s sensed cycle covers
    // 10.5 cm in a quarter of a second at share 1/2. The command's speed share counts it
    // (`speed_share`'s `along`): the wave is slowed by the shaping (`SPEED`), ahead of its swings,
    // and the back-off for a joint's speed is left the lift's few steps, which the share leaves
    // out (31 of 12,000 here; 596 when the share did not count the landing, the body held at
    // each); with share 0 the same command is not slowed and never backed off
    for share in [0.0, 0.5] {
        let mut cfg = config(GaitKind::Wave);
        cfg.limits.landing_share = share;
        let mut controller = Controller::new(&cfg).unwrap();
        let go = walking(&cfg, 0.035);
        let states = run_on(&mut controller, &go, &|_, _| 0.0, 12000);
        let joint_bound = states.iter().filter(|s| s.clamps.contains(Clamps::JOINT_SPEED)).count();
        let slowed = states[1..].iter().filter(|s| s.clamps.contains(Clamps::SPEED)).count();
        let walked = states.last().unwrap().X_WB.position.x;
        if share == 0.0 {
            assert_eq!((joint_bound, slowed), (0, 0), "share 0: backed off at {joint_bound} steps, slowed at {slowed}");
        } else {
            assert!(joint_bound * 200 < states.len(), "share {share}: {joint_bound} steps backed off for the joints' speed");
            assert_eq!(slowed, states.len() - 1, "share {share}: the command slowed at only {slowed} steps");
        }
        assert!(walked > 0.15, "share {share}: walked {walked} m");
    }
}
