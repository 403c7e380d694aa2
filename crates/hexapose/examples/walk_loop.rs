//! A 60 s tripod walk at 1 kHz planned and solved with one correction (default rolling):
//! the workload of the `walk_60s_1khz` bench, for profilers (valgrind --tool=callgrind).
#![allow(non_snake_case)]

#[path = "../tests/common/mod.rs"]
mod common;
use hexapose::*;

fn main() {
    let correction = match std::env::args().nth(1).as_deref() {
        Some("none") => Correction::None,
        Some("paper") => Correction::Paper,
        Some("holonomic") => Correction::Holonomic,
        _ => Correction::Rolling,
    };
    let robot = common::sphere_robot();
    let p_WF = common::paper_footholds();
    let commands = common::forward_walk();
    let spec = common::walk_spec(&robot, GaitKind::Tripod, &commands, &p_WF, 60.0, 1000.0, 1.0);
    let w = common::PlannedWalk::new(&robot, &spec).unwrap();
    let n_steps = w.poses.len();
    let mut solver = WalkSolver::new(&robot, &spec, &w.poses, w.phases(), correction).unwrap();
    let mut q = [[0.0; 3]; 6];
    let mut checksum = 0.0;
    for _ in 0..n_steps {
        solver.step(&mut q).unwrap();
        checksum += q[0][1];
    }
    println!("{n_steps} steps, checksum {checksum:.6}");
}
