//! The online controller (docs/controller.md): continuity under any command, exact stance
//! feet, standing, clamps instead of errors, repeatability, sway on four legs, speed tracking.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::controller::Clamps;
use hexapose::*;
use nalgebra::Rotation3;

const RATE: f64 = 1000.0;
const R: f64 = 0.010;

fn config_for(robot: Robot, feet: &[Vec3], correction: Correction, gait: GaitPattern) -> ControllerConfig {
    ControllerConfig::new(robot, correction, gait, RATE, 1.0, 0.03, 0.29, feet).unwrap()
}

fn hexapod(correction: Correction, kind: GaitKind) -> ControllerConfig {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, kind, None).unwrap();
    config_for(robot, &paper_footholds(), correction, gait)
}

fn walking(config: &ControllerConfig, forward: f64, sideways: f64, turn: f64) -> Command {
    let mut c = config.standing_command();
    c.twist = Twist { forward, sideways, turn };
    c
}

fn zero_fk() -> FootKinematics {
    FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() }
}

fn forward(config: &ControllerConfig, state: &State) -> Vec<FootKinematics> {
    let n = config.robot.n_legs();
    let mut fk = vec![zero_fk(); n];
    config.robot.forward(&state.X_WB, state.joints(), &flat(n), &mut fk).unwrap();
    fk
}

/// A deterministic pseudo-random sequence in [0, 1) (a 64-bit LCG), for command scripts.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn between(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// A script of random commands, each held for 0.1 to 1.5 s: speeds up to 1.5 times the
/// limits (so some are clamped), postures across the bounds, the gait changed now and then.
fn random_script(config: &ControllerConfig, seed: u64, steps: usize) -> Vec<Command> {
    let mut rng = Lcg(seed);
    let l = config.limits;
    let gaits: Vec<GaitPattern> =
        GaitKind::ALL.iter().map(|k| GaitPattern::standard(&config.robot, *k, None).unwrap()).collect();
    let mut script = Vec::with_capacity(steps);
    let mut command = config.standing_command();
    let mut hold = 0;
    for _ in 0..steps {
        if hold == 0 {
            hold = (rng.between(0.1, 1.5) * RATE) as usize;
            if rng.next() < 0.2 {
                command = config.standing_command();
            } else {
                command.twist = Twist {
                    forward: rng.between(-1.5, 1.5) * l.max_forward,
                    sideways: rng.between(-1.0, 1.0) * l.max_sideways,
                    turn: rng.between(-1.0, 1.0) * l.max_turn,
                };
            }
            if rng.next() < 0.5 {
                command.posture = BodyPosture {
                    height: rng.between(0.22, 0.33),
                    roll: rng.between(-0.15, 0.15),
                    pitch: rng.between(-0.15, 0.15),
                    yaw: rng.between(-0.1, 0.1),
                    x: rng.between(-0.03, 0.03),
                    y: rng.between(-0.03, 0.03),
                };
            }
            if rng.next() < 0.3 {
                command.gait = gaits[(rng.next() * 3.0) as usize];
                command.step_height = rng.between(0.01, 0.05);
                command.cycle_time = rng.between(0.8, 1.5);
            }
        }
        hold -= 1;
        script.push(command);
    }
    script
}

/// The joints of every step of `script` (n_legs per step) and the states.
fn run(config: &ControllerConfig, script: &[Command]) -> (Vec<JointAngles>, Vec<State>) {
    let mut controller = Controller::new(config).unwrap();
    let mut q = controller.state().joints().to_vec();
    let mut states = vec![*controller.state()];
    for command in script {
        let state = controller.step(command, None);
        q.extend_from_slice(state.joints());
        states.push(*state);
    }
    (q, states)
}

#[test]
fn random_command_changes_give_joints_within_the_joint_speed_and_the_margin_at_or_above_its_minimum() {
    for (correction, seed) in [(Correction::Rolling, 1), (Correction::None, 2), (Correction::Holonomic, 3), (Correction::Paper, 4)] {
        let config = hexapod(correction, GaitKind::Tripod);
        let steps = 30_000;
        let script = random_script(&config, seed, steps);
        let (q, states) = run(&config, &script);
        let n = 6;
        let bound = config.limits.max_joint_speed / RATE;
        let mut worst = 0.0f64;
        for k in 1..=steps {
            for j in 0..n {
                for a in 0..3 {
                    worst = worst.max((q[k * n + j][a] - q[(k - 1) * n + j][a]).abs());
                }
            }
        }
        assert!(worst <= bound * (1.0 + 1e-9), "{}: a joint moved {worst} rad in one step (bound {bound})", correction.name());
        let min_margin = states.iter().map(|s| s.margin).fold(f64::INFINITY, f64::min);
        assert!(min_margin >= config.limits.min_margin, "{}: margin {min_margin}", correction.name());
        // it did walk, and held still nowhere
        let travelled: f64 = states.windows(2).map(|w| (w[1].X_WB.position - w[0].X_WB.position).norm()).sum();
        println!("{}: travelled {travelled} m", correction.name());
        assert!(states.iter().all(|s| !s.clamps.contains(Clamps::HOLD)));
        let clamped = states.iter().filter(|s| !s.clamps.is_empty()).count();
        let mut histogram = std::collections::BTreeMap::new();
        for s in &states {
            for name in s.clamps.names() {
                *histogram.entry(name).or_insert(0usize) += 1;
            }
        }
        println!("{}: clamps {histogram:?}", correction.name());
        assert!(travelled > 0.3, "{}: travelled only {travelled} m", correction.name());
        println!("{}: largest joint step {worst:.2e} rad, least margin {min_margin:.4} m, {clamped} clamped steps, {travelled:.2} m", correction.name());
    }
}

#[test]
fn stance_tips_stay_fixed_with_none() {
    let config = hexapod(Correction::None, GaitKind::Ripple);
    let script = random_script(&config, 7, 10_000);
    let (_, states) = run(&config, &script);
    let mut worst = 0.0f64;
    let mut checked = 0;
    for w in states.windows(2) {
        let (a, b) = (forward(&config, &w[0]), forward(&config, &w[1]));
        for i in 0..6 {
            if w[0].stance[i] && w[1].stance[i] {
                worst = worst.max((b[i].p_WT - a[i].p_WT).norm());
                checked += 1;
            }
        }
    }
    assert!(checked > 30_000);
    assert!(worst < 1e-12, "a stance tip moved {worst:e} m");
}

#[test]
fn rolling_stance_feet_roll_without_slip() {
    // the check of tests/suite/rolling.rs: forward kinematics of the returned angles, and the
    // no-slip step C_k = C_{k-1} + R (rotvec(R_k R_{k-1}^T) x n) with nalgebra's own log
    let config = hexapod(Correction::Rolling, GaitKind::Tripod);
    let script = random_script(&config, 11, 10_000);
    let (_, states) = run(&config, &script);
    let (mut worst_step, mut worst_height, mut rolled) = (0.0f64, 0.0f64, 0.0f64);
    for w in states.windows(2) {
        let (a, b) = (forward(&config, &w[0]), forward(&config, &w[1]));
        for i in 0..6 {
            if w[0].stance[i] && w[1].stance[i] {
                let rotvec = Rotation3::from_matrix_unchecked(b[i].R_WT * a[i].R_WT.transpose()).scaled_axis();
                let predicted = a[i].p_WC + rotvec.cross(&Vec3::z()) * R;
                worst_step = worst_step.max((b[i].p_WC - predicted).norm());
                worst_height = worst_height.max((b[i].p_WC.z - R).abs());
                rolled = rolled.max((b[i].p_WA - a[i].p_WA).norm());
                // the state's contact is the foot's lowest point
                assert!((w[1].contacts[i] - b[i].p_WA).norm() < 1e-12);
            }
        }
    }
    assert!(worst_step < 1e-9, "no-slip residual {worst_step:e} m");
    assert!(worst_height < 1e-12, "centre height error {worst_height:e} m");
    assert!(rolled > 1e-6, "the contacts did not roll ({rolled:e} m per step at most)");
}

#[test]
fn a_zero_command_brings_the_feet_back_under_the_body_and_the_robot_stands() {
    for kind in GaitKind::ALL {
        let config = hexapod(Correction::Rolling, kind);
        let mut controller = Controller::new(&config).unwrap();
        let go = walking(&config, 0.06, 0.01, 0.1);
        for _ in 0..3000 {
            controller.step(&go, None);
        }
        assert!(controller.state().walking);
        let stop = config.standing_command();
        let mut stood_at = None;
        for k in 0..4000 {
            let s = controller.step(&stop, None);
            if !s.walking && stood_at.is_none() {
                stood_at = Some(k);
            }
        }
        let s = *controller.state();
        assert!(stood_at.is_some(), "{}: never stood", kind.name());
        assert!(!s.walking && s.stance[..6].iter().all(|d| *d), "{}: not all feet down", kind.name());
        // every foot at its nominal place under the heading frame
        let (c, sn) = (s.heading[2].cos(), s.heading[2].sin());
        for (i, p) in paper_footholds().iter().enumerate() {
            let home = Vec3::new(s.heading[0] + c * p.x - sn * p.y, s.heading[1] + sn * p.x + c * p.y, 0.0);
            assert!((s.contacts[i] - home).xy().norm() < 2e-3, "{}: foot {i} {:?} vs {:?}", kind.name(), s.contacts[i], home);
        }
        // standing still: the phase and the joints stay
        let q = s.q;
        let phase = s.phase;
        for _ in 0..100 {
            controller.step(&stop, None);
        }
        assert_eq!(controller.state().phase, phase);
        assert_eq!(controller.state().q, q);
    }
}

#[test]
fn an_absurd_speed_is_clamped_and_reported_never_an_error() {
    let config = hexapod(Correction::Rolling, GaitKind::Tripod);
    let mut controller = Controller::new(&config).unwrap();
    let absurd = walking(&config, 100.0, -50.0, 30.0);
    let mut fastest = 0.0f64;
    for _ in 0..5000 {
        let s = controller.step(&absurd, None);
        assert!(s.clamps.contains(Clamps::SPEED));
        fastest = fastest.max(s.twist.forward.abs());
        assert!(!s.clamps.contains(Clamps::HOLD));
    }
    assert!(fastest <= config.limits.max_forward);
    // the clamp comes from the command alone: no step failed, so no refusal; the speed share
    // of the per-axis limits is what the legs allow (1 at the derived forward limit)
    assert_eq!(controller.refusal(), None);
    let at_limit = Twist { forward: config.limits.max_forward, sideways: 0.0, turn: 0.0 };
    assert!((config.speed_share(&at_limit) - 1.0).abs() < 1e-9);
    let twice = Twist { forward: 2.0 * config.limits.max_forward, sideways: 0.0, turn: 0.0 };
    assert!((config.speed_share(&twice) - 0.5).abs() < 0.05, "{}", config.speed_share(&twice));
    assert!(controller.state().X_WB.position.xy().norm() > 0.1);
    // and a command of NaNs keeps the last one
    let mut nan = absurd;
    nan.twist.forward = f64::NAN;
    nan.posture.height = f64::INFINITY;
    let s = controller.step(&nan, None);
    assert!(s.clamps.contains(Clamps::COMMAND));
    assert!(s.X_WB.is_finite());
}

#[test]
fn an_unreachable_posture_is_clamped_at_the_edge_of_the_reach() {
    let mut config = hexapod(Correction::Rolling, GaitKind::Tripod);
    // beyond the posture bounds: clamped to them
    let mut controller = Controller::new(&config).unwrap();
    let mut high = config.standing_command();
    high.posture.height = 5.0;
    let s = controller.step(&high, None);
    assert!(s.clamps.contains(Clamps::POSTURE));
    // within wide bounds but out of the legs' reach: the body rises to the reach and stops
    config.limits.height_range = [0.05, 0.8];
    let mut controller = Controller::new(&config).unwrap();
    high.posture.height = 0.6;
    let mut reach_clamps = 0;
    for _ in 0..6000 {
        let clamps = controller.step(&high, None).clamps;
        let clamped = clamps.contains(Clamps::REACH);
        reach_clamps += clamped as usize;
        // a clamped step says why in the core's words, a step done in full says nothing
        match controller.refusal() {
            Some(Error::Unreachable { excess_m, .. }) => assert!(clamped && excess_m > 0.0),
            // near the edge the straightening knee turns fastest
            Some(Error::JointSpeed { speed_rad_s, max_rad_s, .. }) => {
                assert!(clamps.contains(Clamps::JOINT_SPEED) && speed_rad_s > max_rad_s)
            }
            Some(other) => panic!("unexpected refusal {other:?}"),
            None => assert!(clamps.is_empty()),
        }
    }
    let s = controller.state();
    assert!(reach_clamps > 100, "{reach_clamps} reach clamps");
    let top = s.X_WB.position.z;
    assert!(top > 0.33 && top < 0.6, "body at {top} m");
    // the legs are then nearly straight: 1 mm higher is out of reach for some leg
    let mut higher = s.X_WB;
    higher.position.z += 1e-3;
    let mut q = [[0.0; 3]; 6];
    assert!(config.robot.solve(&higher, &s.contacts[..6], &flat(6), Correction::None, &mut q).is_err());
    assert!(s.stance[..6].iter().all(|d| *d));
}

#[test]
fn the_same_command_script_twice_gives_bit_identical_joints() {
    let config = hexapod(Correction::Rolling, GaitKind::Ripple);
    let script = random_script(&config, 5, 8000);
    let (a, _) = run(&config, &script);
    let (b, _) = run(&config, &script);
    assert!(a.iter().flatten().zip(b.iter().flatten()).all(|(x, y)| x.to_bits() == y.to_bits()));
}

/// The back-off bisects a step over candidates whose legs are built in buffers that change
/// roles: what it commits must be one candidate whole. Every step's joints, at its body pose,
/// put each foot on the point the state gives for it (the tip with `none`, the contact point of
/// the rolling sphere), backed-off steps included.
#[test]
fn a_backed_off_step_commits_the_body_joints_and_feet_of_one_candidate() {
    for correction in [Correction::None, Correction::Rolling] {
        let config = hexapod(correction, GaitKind::Tripod);
        let mut controller = Controller::new(&config).unwrap();
        let (mut bisected, mut worst) = (0, 0.0f64);
        for k in 0..8000 {
            // postures and turns beyond what the legs can follow at once: reach, joint-speed and
            // margin clamps, each step backed off to the most of it that is feasible
            let t = k as f64 / RATE;
            let mut command = walking(&config, 0.2 * (0.9 * t).sin(), 0.1 * (0.5 * t).cos(), 0.6 * (0.4 * t).sin());
            command.posture.x = 0.08 * (1.1 * t).sin();
            command.posture.y = 0.06 * (0.8 * t).cos();
            command.posture.roll = 0.25 * (1.3 * t).sin();
            command.posture.pitch = 0.2 * (0.7 * t).cos();
            command.posture.height += 0.08 * (0.6 * t).sin();
            let state = *controller.step(&command, None);
            // a share strictly between none and all of one of the three: a bisection's result
            bisected += state.progress.iter().any(|p| *p > 0.0 && *p < 1.0) as usize;
            let fk = forward(&config, &state);
            for i in 0..6 {
                let foot = if correction == Correction::None { fk[i].p_WT } else { fk[i].p_WA };
                worst = worst.max((foot - state.contacts[i]).norm());
            }
        }
        println!("{}: {bisected} bisected steps, feet within {worst:.1e} m", correction.name());
        assert!(worst < 1e-9, "{}: a foot is {worst:e} m off the point its joints put it on", correction.name());
        assert!(bisected > 300, "{}: only {bisected} bisected steps", correction.name());
    }
}

#[test]
fn the_commanded_forward_speed_is_reached_and_the_body_moves_at_it() {
    let config = hexapod(Correction::Rolling, GaitKind::Tripod);
    let mut controller = Controller::new(&config).unwrap();
    let go = walking(&config, 0.05, 0.0, 0.0);
    for _ in 0..2000 {
        controller.step(&go, None);
    }
    let s = *controller.state();
    assert_eq!(s.twist.forward, 0.05);
    assert!(s.clamps.is_empty());
    // over five whole cycles the body moves 0.25 m forward, none sideways
    let x0 = s.X_WB.position;
    for _ in 0..5000 {
        let s = controller.step(&go, None);
        assert!(s.clamps.is_empty(), "clamped: {:?}", s.clamps.names().collect::<Vec<_>>());
    }
    let d = controller.state().X_WB.position - x0;
    assert!((d.x / 5.0 - 0.05).abs() < 1e-9, "average speed {}", d.x / 5.0);
    assert!(d.y.abs() < 1e-9);
}

#[test]
fn a_gait_change_waits_for_the_next_cycle_start() {
    let config = hexapod(Correction::Rolling, GaitKind::Tripod);
    let wave = GaitPattern::standard(&config.robot, GaitKind::Wave, None).unwrap();
    let mut controller = Controller::new(&config).unwrap();
    let mut go = walking(&config, 0.04, 0.0, 0.0);
    for _ in 0..1300 {
        controller.step(&go, None);
    }
    go.gait = wave;
    let mut previous_phase = controller.state().phase;
    let mut switched = false;
    for _ in 0..3000 {
        let s = controller.step(&go, None);
        if s.gait == wave && !switched {
            switched = true;
            // at a cycle start: the phase wrapped round in this step
            assert!(s.phase < previous_phase, "switched at phase {} (from {previous_phase})", s.phase);
        }
        if !switched {
            assert!(s.gait_pending);
        }
        previous_phase = s.phase;
    }
    assert!(switched);
    assert!(!controller.state().gait_pending);
    // a gait of the wrong number of legs is refused and reported, the walk goes on
    let (quadruped, _) = legged_robot(2);
    go.gait = GaitPattern::standard(&quadruped, GaitKind::Wave, None).unwrap();
    let s = controller.step(&go, None);
    assert!(s.clamps.contains(Clamps::GAIT));
    assert_eq!(s.gait, wave);
}

#[test]
fn a_posture_change_while_standing_keeps_every_foot_down() {
    let config = hexapod(Correction::Rolling, GaitKind::Tripod);
    let mut controller = Controller::new(&config).unwrap();
    let mut lean = config.standing_command();
    lean.posture = BodyPosture { height: 0.24, roll: 0.12, pitch: -0.08, yaw: 0.1, x: 0.02, y: -0.02 };
    for _ in 0..3000 {
        let s = controller.step(&lean, None);
        assert!(!s.walking && s.stance[..6].iter().all(|d| *d));
        assert!(s.clamps.is_empty());
    }
    let s = controller.state();
    assert!((s.X_WB.position.z - 0.24).abs() < 1e-12);
    assert_eq!(s.posture.roll, 0.12);
    // the feet rolled to new contacts, all still on the ground
    for i in 0..6 {
        assert!(s.contacts[i].z.abs() < 1e-12);
    }
}

#[test]
fn a_four_legged_robot_walks_with_body_sway() {
    let (robot, feet) = legged_robot(2);
    // the two-group gaits hold a quadruped on two feet: refused when the controller is built
    for kind in [GaitKind::Tripod, GaitKind::Ripple] {
        let gait = GaitPattern::standard(&robot, kind, None).unwrap();
        let config = config_for(robot, &feet, Correction::Rolling, gait);
        assert!(matches!(Controller::new(&config), Err(Error::InvalidGait { .. })), "{}", kind.name());
    }
    // the wave (crawl) walks, swaying (the offline walk, now this controller, walks it too:
    // tests/suite/walk.rs)
    for duty in [0.75, 0.85] {
        let gait = GaitPattern::standard(&robot, GaitKind::Wave, Some(duty)).unwrap();
        let config = config_for(robot, &feet, Correction::Rolling, gait);
        let mut controller = Controller::new(&config).unwrap();
        let go = walking(&config, 0.03, 0.0, 0.0);
        let (mut least, mut largest_sway, mut margin_clamps) = (f64::INFINITY, 0.0f64, 0);
        let steps = 20_000;
        for _ in 0..steps {
            let s = controller.step(&go, None);
            least = least.min(s.margin);
            largest_sway = largest_sway.max(s.sway[1].abs());
            margin_clamps += s.clamps.contains(Clamps::MARGIN) as usize;
            assert!(!s.clamps.contains(Clamps::HOLD));
        }
        let x = controller.state().X_WB.position.x;
        println!("quadruped crawl, duty {duty}: {x:.3} m in 20 s, least margin {least:.4} m, sway up to {largest_sway:.3} m, {margin_clamps} steps slowed for the margin");
        assert!(least >= config.limits.min_margin, "margin {least}");
        assert!(largest_sway > 0.01, "no sway");
        assert!(x > 0.3, "walked only {x} m");
    }
}

#[test]
fn bad_configurations_are_refused_with_typed_errors() {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let feet = paper_footholds();
    assert!(matches!(
        ControllerConfig::new(robot, Correction::Rolling, gait, 1000.0, 1.0, 0.03, 0.29, &feet[..5]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        ControllerConfig::new(robot, Correction::Rolling, gait, 0.0, 1.0, 0.03, 0.29, &feet),
        Err(Error::InvalidController { .. })
    ));
    assert!(matches!(
        ControllerConfig::new(robot, Correction::Rolling, gait, f64::NAN, 1.0, 0.03, 0.29, &feet),
        Err(Error::NonFinite { .. })
    ));
    let good = config_for(robot, &feet, Correction::Rolling, gait);
    let mut c = good;
    c.limits.max_joint_speed = 0.0;
    assert!(matches!(Controller::new(&c), Err(Error::InvalidController { .. })));
    let mut c = good;
    c.cycle_time = 0.003;
    assert!(matches!(Controller::new(&c), Err(Error::InvalidController { .. })));
    let mut c = good;
    c.stance_height = 0.45;
    c.limits.height_range = [0.1, 0.5];
    assert!(matches!(Controller::new(&c), Err(Error::Unreachable { .. })));
    let mut c = good;
    c.limits.min_margin = 0.3;
    assert!(matches!(Controller::new(&c), Err(Error::InvalidGait { .. }) | Err(Error::Unstable { .. })));
    // the defaults derived from the geometry are sensible for the paper's hexapod
    let l = good.limits;
    assert!(l.max_stride > 0.03 && l.max_stride < 0.3, "stride {}", l.max_stride);
    assert!(l.max_forward > 0.1 && l.max_forward < 1.0, "speed {}", l.max_forward);
}

#[test]
fn walking_forward_or_turning_at_the_derived_speed_limits_is_never_clamped() {
    // the defaults come from the stride and the swing's coxa speed (docs/controller.md): at
    // them, nothing else may stop the walk
    for kind in GaitKind::ALL {
        let config = hexapod(Correction::Rolling, kind);
        let l = config.limits;
        for (forward, turn) in [(l.max_forward, 0.0), (0.0, l.max_turn)] {
            let mut controller = Controller::new(&config).unwrap();
            let go = walking(&config, forward, 0.0, turn);
            for _ in 0..6000 {
                let s = controller.step(&go, None);
                assert!(s.clamps.is_empty(), "{} at ({forward}, {turn}): {:?}", kind.name(), s.clamps.names().collect::<Vec<_>>());
            }
            let s = controller.state();
            assert_eq!((s.twist.forward, s.twist.turn), (forward, turn));
        }
    }
}

fn paper_sag() -> SagModel {
    // the packaged robot file's masses and [servo] kp
    SagModel::new(2.0, [0.03, 0.05, 0.05, 0.01], [200.0; 3], STANDARD_GRAVITY).unwrap()
}

#[test]
fn sag_compensation_off_sends_the_joints_to_the_bit_and_on_leaves_the_kinematics_unchanged() {
    let off = hexapod(Correction::Rolling, GaitKind::Tripod);
    let mut on = off;
    on.sag = Some(paper_sag());
    let (mut a, mut b) = (Controller::new(&off).unwrap(), Controller::new(&on).unwrap());
    let command = walking(&off, 0.05, 0.0, 0.1);
    let mut largest = 0.0f64;
    for _ in 0..1500 {
        let (sa, sb) = (*a.step(&command, None), *b.step(&command, None));
        // off: the command is the joints, bit for bit
        for (c, q) in sa.joint_commands().iter().zip(sa.joints()) {
            assert_eq!(c.map(f64::to_bits), q.map(f64::to_bits));
        }
        // on: the controller's own joints are those of the controller without it, bit for bit
        for (qa, qb) in sa.joints().iter().zip(sb.joints()) {
            assert_eq!(qa.map(f64::to_bits), qb.map(f64::to_bits));
        }
        for i in 0..6 {
            let d = [0, 1, 2].map(|j| sb.joint_commands()[i][j] - sb.joints()[i][j]);
            largest = largest.max(d[1].abs());
            if sb.stance[i] {
                // a stance femur is commanded below: the load lifts the knee
                assert!(d[1] < 0.0, "leg {i}: {d:?}");
            }
        }
    }
    // the weight of 2.84 kg on three feet (9.3 N each) at some 6 cm of reach from the femur
    // joint, at 200 N m/rad: about 3 mrad
    assert!(largest > 0.001 && largest < 0.01, "{largest}");
}

#[test]
fn a_sag_model_without_stiffness_is_refused_by_the_controller() {
    let mut config = hexapod(Correction::Rolling, GaitKind::Tripod);
    let mut sag = paper_sag();
    sag.stiffness[2] = 0.0;
    config.sag = Some(sag);
    assert!(Controller::new(&config).is_err());
}

#[test]
fn a_controller_that_can_do_none_of_its_step_counts_the_stall_and_says_why_and_one_that_moves_never_does() {
    // the joints' speed checked far below what the walk is planned at (set after the
    // configuration: the walk's speed is the default's): once walking, no share of a step is
    // within it, and every step is held whole
    let mut config = hexapod(Correction::Rolling, GaitKind::Tripod);
    let walk = walking(&config, 0.1, 0.0, 0.0);
    let mut free = Controller::new(&config).unwrap();
    config.limits.max_joint_speed = 1e-3;
    let mut slow = Controller::new(&config).unwrap();
    let dt = 1.0 / RATE;
    let (mut held, mut last_moving) = (0, 0);
    for k in 1..=2000 {
        let s = slow.step(&walk, None);
        if s.walking && s.progress[0] == 0.0 && s.progress[1] == 0.0 {
            held += 1;
            // the stall's length is the steps held in a row, and its reason the joint's speed
            assert!((s.stalled_s - (k - last_moving) as f64 * dt).abs() < 1e-12, "step {k}: {}", s.stalled_s);
            assert!(matches!(s.stalled_by, Some(Error::JointSpeed { max_rad_s, .. }) if max_rad_s == 1e-3), "{:?}", s.stalled_by);
        } else {
            last_moving = k;
            assert!(s.stalled_s == 0.0 && s.stalled_by.is_none());
        }
        let f = free.step(&walk, None);
        assert!(f.stalled_s == 0.0 && f.stalled_by.is_none(), "the free walk held at step {k}");
    }
    assert!(held > 1000 && slow.state().stalled_s > 1.0, "held {held} steps, stalled {} s", slow.state().stalled_s);
    assert!(free.state().walking && free.state().X_WB.position.x > 0.1);
}
