//! Landing with the feet's loads (`Controller::step_loaded`, docs/controller.md "Loads and
//! hand-over by force", "A slower landing"): the servos' lag undone at a touchdown
//! (`landing_lag`), the longer swing on sensed ground (`min_sensed_swing`), the slow vertical
//! landing (`landing_share`) kept off a climbed face, and the command's speed share that counts
//! its faster move along.
#![allow(non_snake_case)]

use crate::common::*;
use super::loads::{config, face_loads, run_on, spring_loads, walking, RATE};
use hexapose::*;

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

/// s: the feet's lag behind their targets in the air (`lagging_spring_walk`), the simulated
/// servos'
const LAG: f64 = 0.02;

/// a 6 mm plateau beyond x = 0.285 m: the front feet meet it in their landing band, above the
/// ground they planned for
fn plateau(x: f64, _y: f64) -> f64 {
    if x > 0.285 {
        0.006
    } else {
        0.0
    }
}

/// The tripod on sphere feet walking at 0.05 m/s over `ground` for `steps` steps of
/// `lagging_spring_walk` (the feet `LAG` behind), its limits as `limits` leaves them.
fn tripod_walk(ground: &dyn Fn(f64, f64) -> f64, limits: impl FnOnce(&mut Limits), steps: usize) -> Vec<State> {
    let mut cfg = sphere_gait_config(GaitKind::Tripod);
    limits(&mut cfg.limits);
    let mut controller = Controller::new(&cfg).unwrap();
    let go = walking(&cfg, 0.05);
    lagging_spring_walk(&mut controller, &go, ground, LAG, steps)
}

/// Each touchdown in `states` at a step k in `steps` (leg i's swing turning to stance at k), as
/// (k, i), in the order of k and then i.
fn touchdowns(states: &[State], steps: core::ops::Range<usize>) -> impl Iterator<Item = (usize, usize)> + '_ {
    steps.flat_map(move |k| (0..6).filter(move |&i| !states[k - 1].stance[i] && states[k].stance[i]).map(move |i| (k, i)))
}

/// Each touchdown in `states` (a foot's swing turning to stance at step k): the leg, how far
/// its stance target rose in its first `within` steps above the target it had when its contact
/// was seen (k - 1), and how far its target had come down in the `lag` steps before that.
fn touchdown_rises(states: &[State], lag: usize, within: usize) -> Vec<(usize, f64, f64)> {
    touchdowns(states, lag + 1..states.len().saturating_sub(within))
        .map(|(k, i)| {
            let seen = states[k - 1].contacts[i].z;
            let top = (k..k + within).take_while(|&j| states[j].stance[i]).map(|j| states[j].contacts[i].z).fold(f64::MIN, f64::max);
            (i, top - seen, states[k - 1 - lag].contacts[i].z - seen)
        })
        .collect()
}

#[test]
fn with_loads_a_foot_that_lands_early_rises_back_by_its_lag_within_the_joints_speed() {
    // the 6 mm plateau (`plateau`): the front feet meet it in their slow landing, above the
    // ground they planned for; the feet lag their targets by 20 ms in the air, so when a contact
    // is seen the target is already below where the foot met the ground
    let run = |landing_lag: f64| tripod_walk(&plateau, |l| l.landing_lag = landing_lag, 5000);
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
fn the_landing_lag_is_the_simulated_servos_20_ms_by_default_and_a_negative_or_non_finite_one_is_refused() {
    let mut cfg = config(GaitKind::Tripod);
    assert_eq!(cfg.limits.landing_lag, 0.02);
    for bad in [-0.001, f64::NAN, f64::INFINITY] {
        cfg.limits.landing_lag = bad;
        assert!(Controller::new(&cfg).is_err(), "landing lag {bad} accepted");
    }
}

/// At leg `i`'s touchdown at step `k` of `states`, the fastest its target descended (m/s) over
/// the `lag` steps before its contact was seen (k - 1): the speed at which the lagging foot met
/// the ground, which the servo's lag presses into it.
fn landing_speed(states: &[State], k: usize, i: usize, lag: usize) -> f64 {
    (k - 1 - lag..k - 1).map(|j| (states[j].contacts[i].z - states[j + 1].contacts[i].z) * RATE).fold(0.0, f64::max)
}

/// `landing_speed` at each touchdown in `states`.
fn landing_speeds(states: &[State], lag: usize) -> Vec<f64> {
    touchdowns(states, lag + 2..states.len()).map(|(k, i)| landing_speed(states, k, i, lag)).collect()
}

#[test]
fn a_longer_sensed_swing_lands_every_foot_slower_whatever_the_ground() {
    // a landing foot meets the ground at its target's descent speed, and the servo's lag presses
    // it in by that speed times the lag before its stop takes effect, lifting the feet beside
    // it (docs/controller.md, "A slower landing"). The landing band's speed is 4 LANDING_BAND /
    // swing: 0.096 m/s at the default 0.5 s, 0.048 at 1 s (`min_sensed_swing`, the tripod's
    // cycle then 2 s), on the flat and where a 6 mm plateau is met early in the band (the band
    // of `swing_point_landing`: `landing_share` 0)
    let run = |swing: f64| {
        tripod_walk(&plateau, |l| {
            l.min_sensed_swing = swing;
            // (and no lag undone: the touchdowns as the path brings them, the lag's own test above)
            l.landing_share = 0.0;
            l.landing_lag = 0.0;
        }, 12000)
    };
    let lag_steps = (LAG * RATE) as usize;
    for (swing, cycle) in [(0.5, 1.0), (1.0, 2.0)] {
        let states = run(swing);
        assert!(states[100..].iter().all(|s| (s.cycle_time - cycle).abs() < 1e-9), "swing {swing} s: cycle {}", states[100].cycle_time);
        assert!(states.iter().all(|s| !s.clamps.contains(Clamps::JOINT_SPEED)), "swing {swing} s: the joints' speed bound a step");
        assert!(states.last().unwrap().X_WB.position.x > 0.3, "swing {swing} s: walked {} m", states.last().unwrap().X_WB.position.x);
        let speeds = landing_speeds(&states, lag_steps);
        assert!(speeds.len() >= 12, "swing {swing} s: {} touchdowns", speeds.len());
        let band_speed = 4.0 * LANDING_BAND / swing;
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
    // `landing_share` 1/2: the last SLOW_LANDING_BAND over half the swing, straight down, its speed
    // falling with the height left (`swing_point_vertical`: ln r (h + band / (r - 1)) / (share
    // swing), 0.028 m/s at the foothold at the tripod's 0.5 s swing, against one speed of 0.096
    // with the default path and its 12 mm LANDING_BAND), and the search's first SLOW_SEARCH
    // below it no faster: on the flat most feet meet the ground at under 0.6 of the 0.06 m/s a
    // band at one speed would have;
    // where the 6 mm plateau is met early in the band, at no more than the band's speed 6 mm up
    // (and what the target comes down in the lag); the cycle as before, no step bound by the
    // joints' speed; 1/2 is the default and a share above MAX_LANDING_SHARE or not a number is
    // refused
    let lag_steps = (LAG * RATE) as usize;
    assert_eq!(config(GaitKind::Tripod).limits.landing_share, 0.5);
    let r = hexapose::swing::swing_profile::LANDING_SLOWDOWN;
    for share in [0.0, 0.5] {
        // (no lag undone: the touchdowns as the path brings them)
        let states = tripod_walk(&plateau, |l| {
            l.landing_share = share;
            l.landing_lag = 0.0;
        }, 8000);
        assert!(states[100..].iter().all(|s| (s.cycle_time - 1.0).abs() < 1e-9), "share {share}: cycle {}", states[100].cycle_time);
        assert!(states.iter().all(|s| !s.clamps.contains(Clamps::JOINT_SPEED)), "share {share}: the joints' speed bound a step");
        assert!(states.last().unwrap().X_WB.position.x > 0.25, "share {share}: walked {} m", states.last().unwrap().X_WB.position.x);
        let speeds = landing_speeds(&states, lag_steps);
        assert!(speeds.len() >= 12, "share {share}: {} touchdowns", speeds.len());
        let worst = speeds.iter().cloned().fold(0.0, f64::max);
        if share == 0.0 {
            // the default path: one speed, 4 LANDING_BAND / swing
            let band_speed = 4.0 * LANDING_BAND / 0.5;
            assert!(worst <= 1.05 * band_speed, "share 0: a foot met the ground at {worst} m/s, its band's {band_speed}");
            let within = speeds.iter().filter(|v| **v > 0.8 * band_speed).count();
            assert!(within * 2 > speeds.len(), "share 0: {within} of {} touchdowns at the band's speed", speeds.len());
            continue;
        }
        let band_at = |h: f64| r.ln() * (h + SLOW_LANDING_BAND / (r - 1.0)) / (share * 0.5);
        let mut sorted = speeds.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted[sorted.len() / 2];
        assert!(median < 0.6 * SLOW_LANDING_BAND / (share * 0.5), "share {share}: the median touchdown at {median} m/s ({sorted:?})");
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

#[test]
fn onto_a_15_deg_ramp_the_feet_behind_the_front_ones_meet_it_slowly_at_the_ground_those_found() {
    // a 15 deg ramp from x = 0.285 m: a foot's own gradient is the flat's, so a middle or rear
    // foot whose foothold is past the bend met the ramp above its foothold, above the slow
    // landing's band, in the swing's fast descent; they land near where the front feet did
    // (`found`), and their footholds are the ground found there: each meets the ramp in the
    // slow part of its band
    let t15 = libm::tan(15f64.to_radians());
    let ramp = move |x: f64, _y: f64| if x > 0.285 { (x - 0.285) * t15 } else { 0.0 };
    let lag_steps = (LAG * RATE) as usize;
    let standing = Controller::new(&sphere_gait_config(GaitKind::Tripod)).unwrap();
    let x0: Vec<f64> = (0..6).map(|i| standing.state().contacts[i].x).collect();
    let states = tripod_walk(&ramp, |_| {}, 14000);
    assert!(states.last().unwrap().X_WB.position.x > 0.5, "walked {} m", states.last().unwrap().X_WB.position.x);
    // the middle and rear feet (behind the front pair) touching down on the ramp
    let behind_front = |i: usize| x0.iter().any(|&x| x > x0[i] + 0.05);
    let behind: Vec<f64> = touchdowns(&states, lag_steps + 2..states.len())
        .filter(|&(k, i)| behind_front(i) && states[k].contacts[i].x > 0.30)
        .map(|(k, i)| landing_speed(&states, k, i, lag_steps))
        .collect();
    assert!(behind.len() >= 8, "{} touchdowns of the feet behind on the ramp", behind.len());
    // none faster than 0.07 m/s (0.060 at the bend's first; the band's top is 0.089): without
    // the ground found, 0.142 m/s, and five over 0.05
    let worst = behind.iter().cloned().fold(0.0, f64::max);
    assert!(worst < 0.07, "a foot behind met the ramp at {worst} m/s: {behind:?}");
}
