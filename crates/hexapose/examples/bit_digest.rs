//! Writes the f64 bits of every joint angle and contact of the core's per-step paths to stdout,
//! for comparing two builds of the core bit for bit (`| sha256sum` on both): a change meant to
//! be structural only must give the same bytes. Covered: the 1 kHz `RollingState` path (5 cycles
//! of the paper's move, there and back), the 60 s tripod walk with each correction, and drives
//! through the controller with every correction and gait, the command changing at every step
//! (including commands beyond the limits, so that the back-off bisects), a gait change, levelling
//! on a slope, a contact signal and the feet's loads.
//!
//!     cargo run --release -p hexapose --example bit_digest | sha256sum
#![allow(non_snake_case)]

#[path = "../tests/common/mod.rs"]
mod common;
use hexapose::rotation::exp_so3;
use hexapose::*;
use std::io::{BufWriter, Write};

struct Out<W: Write>(W);

impl<W: Write> Out<W> {
    fn f(&mut self, x: f64) {
        self.0.write_all(&x.to_bits().to_le_bytes()).unwrap();
    }
    fn v(&mut self, p: &Vec3) {
        self.f(p.x);
        self.f(p.y);
        self.f(p.z);
    }
    fn q(&mut self, q: &[JointAngles]) {
        for a in q.iter().flatten() {
            self.f(*a);
        }
    }
    fn u(&mut self, x: u64) {
        self.0.write_all(&x.to_le_bytes()).unwrap();
    }
    fn state(&mut self, s: &State) {
        let n = s.n_legs();
        self.q(s.joints());
        self.q(&s.command[..n]);
        for p in &s.contacts[..n] {
            self.v(p);
        }
        self.v(&s.X_WB.position);
        for x in s.X_WB.rotation.iter() {
            self.f(*x);
        }
        for x in s.heading.iter().chain(&s.progress).chain(&s.sway) {
            self.f(*x);
        }
        self.f(s.margin);
        self.f(s.phase);
        self.f(s.ground_height);
        self.u(s.clamps.0 as u64);
        self.u(s.stance[..n].iter().enumerate().map(|(i, b)| (*b as u64) << i).sum());
    }
}

/// The ground of the contact and load drives: a 2 cm step up at x = 0.12 m (W).
fn ground(x: f64, _y: f64) -> f64 {
    if x > 0.12 {
        0.02
    } else {
        0.0
    }
}

fn main() {
    let stdout = std::io::stdout();
    let mut out = Out(BufWriter::with_capacity(1 << 20, stdout.lock()));
    let robot = common::sphere_robot();
    let p_WF = common::paper_footholds();

    // the 1 kHz rolling path, 5 cycles there and back
    let path = common::paper_path();
    let forward: Vec<Pose> = path.times(1000.0).unwrap().iter().map(|t| path.at(t)).collect();
    let mut poses = forward.clone();
    poses.extend(forward.iter().rev().skip(1).take(forward.len() - 2));
    let planes = common::flat(6);
    let mut rolling = RollingState::new(&robot, &poses[0], &p_WF, &planes).unwrap();
    let mut q = [[0.0; 3]; 6];
    for k in 1..5 * poses.len() {
        rolling.step(&robot, &poses[k % poses.len()], &mut q).unwrap();
        out.q(&q);
        for c in rolling.contacts() {
            out.v(&c.p_WC);
            out.v(&c.p_WA);
        }
    }

    // the 60 s walk with each correction
    let commands = common::forward_walk();
    let spec = common::walk_spec(&robot, GaitKind::Tripod, &commands, &p_WF, 60.0, 1000.0, 1.0);
    for correction in [Correction::None, Correction::Paper, Correction::Holonomic, Correction::Rolling] {
        let w = common::PlannedWalk::with(&robot, &spec, correction).unwrap();
        out.u(w.len() as u64);
        for k in 0..w.len() {
            out.q(w.q(k));
            out.v(&w.poses[k].position);
            out.f(w.margins[k]);
        }
        for p in &w.contacts {
            out.v(p);
        }
    }

    // drives: every correction and gait, 20 s at 1 kHz each, in four sensing modes
    for correction in [Correction::None, Correction::Paper, Correction::Holonomic, Correction::Rolling] {
        for kind in GaitKind::ALL {
            for mode in 0..4 {
                drive(&mut out, &robot, &p_WF, correction, kind, mode);
            }
        }
    }
    out.0.flush().unwrap();
}

/// mode 0: plain; 1: levelling on a 6 deg slope (the measured attitude 10 steps late);
/// 2: the contact signal on a step; 3: the feet's loads on the step
fn drive<W: Write>(out: &mut Out<W>, robot: &Robot, p_WF: &[Vec3], correction: Correction, kind: GaitKind, mode: u32) {
    let gait = GaitPattern::standard(robot, kind, None).unwrap();
    let mut config = ControllerConfig::new(*robot, correction, gait, 1000.0, 1.0, 0.03, 0.29, p_WF).unwrap();
    if mode == 1 {
        config.levelling = Levelling::on();
    }
    let mut controller = Controller::new(&config).unwrap();
    let other = GaitPattern::standard(robot, if kind == GaitKind::Tripod { GaitKind::Wave } else { GaitKind::Tripod }, None).unwrap();
    let slope = exp_so3(&(Vec3::new(0.3f64.cos(), 0.3f64.sin(), 0.0) * 6f64.to_radians()));
    let mut late = std::collections::VecDeque::new();
    let steps = 20_000;
    // on stderr, so that the digest shows what it covered: steps backed off, and clamped
    let (mut backed_off, mut clamped) = (0, 0);
    for k in 0..steps {
        let t = k as f64 / 1000.0;
        let mut command = config.standing_command();
        // changing at every step; past 12 s beyond the limits (speed, posture), so that the
        // back-off bisects
        let big = if t > 12.0 { 4.0 } else { 1.0 };
        command.twist = Twist {
            forward: big * 0.06 * (0.3 * t).sin(),
            sideways: big * 0.03 * (0.17 * t).cos(),
            turn: big * 0.15 * (0.11 * t).sin(),
        };
        command.posture.x = big * 0.02 * (0.5 * t).sin();
        command.posture.y = big * 0.015 * (0.4 * t).cos();
        command.posture.height += big * 0.02 * (0.23 * t).sin();
        command.posture.roll = big * 0.06 * (0.7 * t).sin();
        command.posture.pitch = big * 0.05 * (0.6 * t).cos() - 0.05;
        command.posture.yaw = big * 0.05 * (0.35 * t).sin();
        if t > 7.0 {
            command.gait = other;
            command.cycle_time = 1.2;
        }
        let state = *controller.state();
        let truth = slope * state.X_WB.rotation;
        late.push_back(truth);
        let measured = if late.len() > 10 { late.pop_front() } else { None };
        let s = match mode {
            1 => *controller.step(&command, measured.as_ref()),
            2 => {
                let n = state.n_legs();
                let mut flags = [false; 8];
                for i in 0..n {
                    let p = state.contacts[i];
                    flags[i] = p.z <= ground(p.x, p.y) + 1e-3;
                }
                *controller.step_sensed(&command, None, Some(&flags[..n]))
            }
            3 => {
                let n = state.n_legs();
                let mut loads = [0.0; 8];
                let mut total = 0.0;
                for i in 0..n {
                    let p = state.contacts[i];
                    loads[i] = (6.0e4 * (ground(p.x, p.y) - p.z + 1e-3)).max(0.0);
                    total += loads[i];
                }
                if total > 0.0 {
                    for x in loads[..n].iter_mut() {
                        *x *= 60.0 / total;
                    }
                }
                *controller.step_loaded(&command, None, Some(&loads[..n]))
            }
            _ => *controller.step(&command, None),
        };
        backed_off += (s.progress != [1.0; 3]) as u32;
        clamped += (s.clamps.0 != 0) as u32;
        out.state(&s);
    }
    eprintln!("drive {correction:?} {kind:?} mode {mode}: {backed_off} of {steps} steps backed off, {clamped} clamped");
}
