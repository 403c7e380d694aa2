//! Criterion benchmarks of the per-step path on the paper's hexapod (the robot of
//! tests/common/mod.rs, 10 mm spherical feet), at the middle of the paper's path.
//!
//! - `solve_6legs/{none,paper,holonomic}`: one `Robot::solve` of all six legs at t = 2 s;
//! - `rolling_step_6legs`: one `RollingState::step` along the paper path at 1 kHz, in steady
//!   state: consecutive poses 1 ms apart, forwards then backwards so the cycle never jumps;
//! - `pose_path_at`: one `PosePath::at` (paper Euler interpolation);
//! - `leg_inverse`: one `Leg::inverse` of a foot target alone.
//!
//! Run with `cargo bench -p hexapose`; docs/performance.md has the figures and targets.
#![allow(non_snake_case)]

use criterion::{criterion_group, criterion_main, Criterion};
use hexapose::rotation::from_euler;
use hexapose::*;
use std::hint::black_box;

const DEG: f64 = core::f64::consts::PI / 180.0;

/// Legs 1-3 right side rear to front, 4-6 left side rear to front (as tests/common/mod.rs).
fn paper_legs() -> Vec<Leg> {
    let xs = [-0.2635, -0.0135, 0.2635];
    let mut legs = Vec::new();
    for (y, yaw) in [(-0.100, -90.0 * DEG), (0.100, 90.0 * DEG)] {
        for x in xs {
            legs.push(
                Leg::new(
                    Vec3::new(x, y, 0.0),
                    yaw,
                    [0.04, 0.12, 0.28],
                    KneeBranch::Up,
                    [[-60.0 * DEG, 60.0 * DEG], [-90.0 * DEG, 90.0 * DEG], [-170.0 * DEG, 0.0]],
                )
                .unwrap(),
            );
        }
    }
    legs
}

/// Stance footholds under each root joint's x, y = -/+0.1855, z = 0 (W, m).
fn paper_footholds() -> Vec<Vec3> {
    let mut p = Vec::new();
    for y in [-0.1855, 0.1855] {
        for x in [-0.2635, -0.0135, 0.2635] {
            p.push(Vec3::new(x, y, 0.0));
        }
    }
    p
}

/// The paper's move: COG 0.29 -> 0.22 m, heading 5, roll 8, pitch 5 deg, linear, 4 s.
fn paper_path() -> PosePath {
    let start = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.29));
    let goal = Pose::new(
        from_euler(EulerConvention::Paper, [5.0 * DEG, 8.0 * DEG, 5.0 * DEG]),
        Vec3::new(0.0, 0.0, 0.22),
    );
    PosePath::new(start, goal, 4.0, Profile::Linear, RotationInterp::PaperEuler).unwrap()
}

fn benches(c: &mut Criterion) {
    let robot = Robot::new(&paper_legs(), FootShape::Sphere { radius: 0.010 }).unwrap();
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

criterion_group! {
    name = solve;
    // 3 s per bench keeps the whole run short on a shared machine; medians are stable at that
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3));
    targets = benches
}
criterion_main!(solve);
