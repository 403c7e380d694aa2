//! A 60 s tripod walk at 1 kHz run through the controller with one correction (default rolling):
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
    let w = common::PlannedWalk::with(&robot, &spec, correction).unwrap();
    let checksum: f64 = (0..w.len()).map(|k| w.q(k)[0][1]).sum();
    println!("{} steps, checksum {checksum:.6}", w.len());
}
