//! Criterion benchmarks of the per-step path on the paper's hexapod (the robot of
//! tests/common/mod.rs, 10 mm spherical feet), at the middle of the paper's path.
//!
//! - `solve_6legs/{none,paper,holonomic}`: one `Robot::solve` of all six legs at t = 2 s;
//! - `rolling_step_6legs`: one `RollingState::step` along the paper path at 1 kHz, in steady
//!   state: consecutive poses 1 ms apart, forwards then backwards so the cycle never jumps;
//! - `pose_path_at`: one `PosePath::at` (paper Euler interpolation);
//! - `leg_inverse`: one `Leg::inverse` of a foot target alone;
//! - `walk_60s_1khz/{none,rolling}`: planning and solving a 60 s tripod walk at 1 kHz;
//! - `controller_step_6legs_rolling`: one online `Controller::step`, walking, with `rolling`.
//! - `controller_step_6legs_rolling_levelling`: the same with levelling on a 5 deg slope.
//!
//! Run with `cargo bench -p hexapose-bench` (`make bench`); docs/performance.md has the figures and targets.
#![allow(non_snake_case)]

use criterion::{criterion_group, criterion_main, Criterion};
use hexapose::*;
use std::hint::black_box;

// the same robot, footholds and path as the tests
#[path = "../../hexapose/tests/common/mod.rs"]
mod common;
use common::{paper_footholds, paper_path, sphere_robot};

fn benches(c: &mut Criterion) {
    let robot = sphere_robot();
    let p_WF = paper_footholds();
    let planes = [GroundPlane::FLAT; 6];
    let path = paper_path();
    let X_WB = path.at(2.0);

    let mut group = c.benchmark_group("solve_6legs");
    for correction in [Correction::None, Correction::Paper, Correction::Holonomic] {
        let mut q = [[0.0; 3]; 6];
        group.bench_function(correction.name(), |b| {
            b.iter(|| {
                robot
                    .solve(black_box(&X_WB), black_box(&p_WF), black_box(&planes), black_box(correction), &mut q)
                    .unwrap();
                black_box(&q);
            })
        });
    }
    group.finish();

    // steady-state rolling: 1 kHz poses of the whole path, there and back, so that every
    // step moves the body by one control period and the cycle has no jump
    let times = path.times(1000.0).unwrap();
    let forward: Vec<Pose> = times.iter().map(|t| path.at(t)).collect();
    let mut poses = forward.clone();
    poses.extend(forward.iter().rev().skip(1).take(forward.len() - 2));
    let mut state = RollingState::new(&robot, &poses[0], &p_WF, &planes).unwrap();
    let mut q = [[0.0; 3]; 6];
    // one full cycle first, so the measured steps start from a rolled, not a fresh, state
    for pose in &poses[1..] {
        state.step(&robot, pose, &mut q).unwrap();
    }
    // the state is at poses[last]; the next step goes to poses[0]
    let mut k = poses.len() - 1;
    c.bench_function("rolling_step_6legs", |b| {
        b.iter(|| {
            k = (k + 1) % poses.len();
            state.step(&robot, black_box(&poses[k]), &mut q).unwrap();
            black_box(&q);
        })
    });

    c.bench_function("pose_path_at", |b| b.iter(|| black_box(path.at(black_box(2.0)))));

    // leg 0's foot target at the middle pose, its tip on the foothold
    let leg = robot.legs()[0];
    let mut p_LF = [Vec3::zeros(); 6];
    robot.leg_targets(&X_WB, &p_WF, &mut p_LF).unwrap();
    c.bench_function("leg_inverse", |b| {
        b.iter(|| black_box(leg.inverse(0, black_box(&p_LF[0]), black_box(leg.tibia_length)).unwrap()))
    });
}

/// A 60 s tripod walk at 1 kHz through the controller (the offline walk: its script stepped,
/// every state collected), with `none` (the plan) and `rolling`.
fn walk_benches(c: &mut Criterion) {
    let robot = sphere_robot();
    let p_WF = paper_footholds();
    let commands = common::forward_walk();
    let spec = common::walk_spec(&robot, GaitKind::Tripod, &commands, &p_WF, 60.0, 1000.0, 1.0);
    let mut w = common::PlannedWalk::storage(&robot, &spec).unwrap();
    let mut group = c.benchmark_group("walk_60s_1khz");
    group.sample_size(10);
    for correction in [Correction::None, Correction::Rolling] {
        group.bench_function(correction.name(), |b| {
            b.iter(|| {
                w.run(&robot, black_box(&spec), correction).unwrap();
                black_box(&w.joints);
            })
        });
    }
    group.finish();
}

/// One `Controller::step` of the paper's hexapod with `rolling`, walking a tripod at
/// 0.05 m/s forward and 5 deg/s turning, 1 kHz, in steady state (filters settled, legs
/// stepping): the live-control target is 3 us.
fn controller_benches(c: &mut Criterion) {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let config = ControllerConfig::new(robot, Correction::Rolling, gait, 1000.0, 1.0, 0.03, 0.29, &paper_footholds()).unwrap();
    let mut controller = Controller::new(&config).unwrap();
    let mut command = config.standing_command();
    command.twist = Twist { forward: 0.05, sideways: 0.0, turn: 5f64.to_radians() };
    for _ in 0..3000 {
        controller.step(&command, None);
    }
    c.bench_function("controller_step_6legs_rolling", |b| {
        b.iter(|| {
            let state = controller.step(black_box(&command), None);
            black_box(state.joints());
        })
    });
    // the same with levelling on, on a 5 deg slope, a measurement at every step (the
    // correction settled, so nonzero: the up estimate and the ground fit are computed)
    let mut config = config;
    config.levelling = Levelling::on();
    let mut controller = Controller::new(&config).unwrap();
    let tilt = hexapose::rotation::exp_so3(&Vec3::new(0.06, 0.06, 0.0));
    for _ in 0..3000 {
        let measured = tilt * controller.state().X_WB.rotation;
        controller.step(&command, Some(&measured));
    }
    c.bench_function("controller_step_6legs_rolling_levelling", |b| {
        b.iter(|| {
            let measured = tilt * controller.state().X_WB.rotation;
            let state = controller.step(black_box(&command), Some(&measured));
            black_box(state.joints());
        })
    });
}

criterion_group! {
    name = solve;
    // 3 s per bench keeps the whole run short on a shared machine; medians are stable at that
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3));
    targets = benches, walk_benches, controller_benches
}
criterion_main!(solve);
