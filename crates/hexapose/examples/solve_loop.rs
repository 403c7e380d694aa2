//! Runs N solves of one kind on the paper's hexapod, for instruction counting under
//! valgrind (benches/callgrind.sh runs it twice, with N and with 0, and divides the difference
//! by N). The same workloads as benches/solve.rs.
//!
//!     cargo run --release --example solve_loop -- <kind> <N>
//!
//! kind: none | paper | holonomic (one 6-leg `Robot::solve` at the middle of the paper path),
//! rolling (one 6-leg `RollingState::step` along the path at 1 kHz, there and back),
//! inverse (one `Leg::inverse`), path_at (one `PosePath::at`), controller (one `Controller::step`
//! with `rolling`, walking a tripod at 0.05 m/s and 5 deg/s at 1 kHz after 3000 steps, as the
//! bench `controller_step_6legs_rolling`).
#![allow(non_snake_case)]

use hexapose::rotation::from_euler;
use hexapose::*;
use std::hint::black_box;
use std::process::ExitCode;

const DEG: f64 = core::f64::consts::PI / 180.0;

/// the robot of tests/common/mod.rs: legs 1-3 right rear to front, 4-6 left, 10 mm spheres
fn paper_robot() -> Robot {
    let xs = [-0.2635, -0.0135, 0.2635];
    let mut legs = Vec::new();
    for (y, yaw) in [(-0.100, -90.0 * DEG), (0.100, 90.0 * DEG)] {
        for x in xs {
            let limits = [[-60.0 * DEG, 60.0 * DEG], [-90.0 * DEG, 90.0 * DEG], [-170.0 * DEG, 0.0]];
            legs.push(Leg::new(Vec3::new(x, y, 0.0), yaw, [0.04, 0.12, 0.28], KneeBranch::Up, limits).unwrap());
        }
    }
    Robot::new(&legs, FootShape::Sphere { radius: 0.010 }).unwrap()
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (Some(kind), Some(Ok(n))) = (args.get(1), args.get(2).map(|a| a.parse::<usize>())) else {
        eprintln!("usage: solve_loop <none|paper|holonomic|rolling|inverse|path_at|controller> <N>");
        return ExitCode::from(2);
    };
    let robot = paper_robot();
    let mut p_WF = Vec::new();
    for y in [-0.1855, 0.1855] {
        for x in [-0.2635, -0.0135, 0.2635] {
            p_WF.push(Vec3::new(x, y, 0.0));
        }
    }
    let planes = [GroundPlane::FLAT; 6];
    let start = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.29));
    let goal = Pose::new(from_euler(EulerConvention::Paper, [5.0 * DEG, 8.0 * DEG, 5.0 * DEG]), Vec3::new(0.0, 0.0, 0.22));
    let path = PosePath::new(start, goal, 4.0, Profile::Linear, RotationInterp::PaperEuler).unwrap();
    let X_WB = path.at(2.0);
    let mut q = [[0.0; 3]; 6];

    // set up the same way whatever N is, so that a run with N = 0 is the baseline
    let forward: Vec<Pose> = path.times(1000.0).unwrap().iter().map(|t| path.at(t)).collect();
    let mut poses = forward.clone();
    poses.extend(forward.iter().rev().skip(1).take(forward.len() - 2));
    let mut state = RollingState::new(&robot, &poses[0], &p_WF, &planes).unwrap();
    let mut p_LF = [Vec3::zeros(); 6];
    robot.leg_targets(&X_WB, &p_WF, &mut p_LF).unwrap();
    let leg = robot.legs()[0];
    let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
    let config = ControllerConfig::new(robot, Correction::Rolling, gait, 1000.0, 1.0, 0.03, 0.29, &p_WF).unwrap();
    let mut controller = Controller::new(&config).unwrap();
    let mut command = config.standing_command();
    command.twist = Twist { forward: 0.05, sideways: 0.0, turn: 5f64.to_radians() };
    for _ in 0..3000 {
        controller.step(&command, None);
    }

    let correction = match kind.as_str() {
        "none" => Some(Correction::None),
        "paper" => Some(Correction::Paper),
        "holonomic" => Some(Correction::Holonomic),
        _ => None,
    };
    match (kind.as_str(), correction) {
        (_, Some(c)) => {
            for _ in 0..n {
                robot.solve(black_box(&X_WB), &p_WF, &planes, black_box(c), &mut q).unwrap();
                black_box(&q);
            }
        }
        ("rolling", _) => {
            for k in 1..=n {
                state.step(&robot, black_box(&poses[k % poses.len()]), &mut q).unwrap();
                black_box(&q);
            }
        }
        ("controller", _) => {
            for _ in 0..n {
                black_box(controller.step(black_box(&command), None).joints());
            }
        }
        ("inverse", _) => {
            for _ in 0..n {
                black_box(leg.inverse(0, black_box(&p_LF[0]), leg.tibia_length).unwrap());
            }
        }
        ("path_at", _) => {
            for _ in 0..n {
                black_box(path.at(black_box(2.0)));
            }
        }
        _ => {
            eprintln!("unknown kind {kind}");
            return ExitCode::from(2);
        }
    }
    ExitCode::SUCCESS
}
