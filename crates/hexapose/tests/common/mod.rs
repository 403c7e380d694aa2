//! Shared test fixtures: the paper's hexapod (as in python/hexapose/robots/paper-hexapod.toml)
//! and its scenario, built directly from the numbers in the paper and docs/math.md.
#![allow(dead_code, non_snake_case)]

use hexapose::rotation::from_euler;
use hexapose::*;

pub const DEG: f64 = core::f64::consts::PI / 180.0;

/// Legs 1-3 right side rear to front, 4-6 left side rear to front.
pub fn paper_legs() -> Vec<Leg> {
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

pub fn paper_robot(foot: FootShape) -> Robot {
    Robot::new(&paper_legs(), foot).unwrap()
}

pub fn sphere_robot() -> Robot {
    paper_robot(FootShape::Sphere { radius: 0.010 })
}

/// Stance footholds: under each root joint's x, y = -/+0.1855, z = 0 (W, m).
pub fn paper_footholds() -> Vec<Vec3> {
    let xs = [-0.2635, -0.0135, 0.2635];
    let mut p = Vec::new();
    for y in [-0.1855, 0.1855] {
        for x in xs {
            p.push(Vec3::new(x, y, 0.0));
        }
    }
    p
}

pub fn flat(n: usize) -> Vec<GroundPlane> {
    vec![GroundPlane::FLAT; n]
}

pub fn stance_pose() -> Pose {
    Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.29))
}

/// The paper's goal: COG (0, 0, 0.22), heading 5, roll 8, pitch 5 deg (paper convention).
pub fn goal_pose() -> Pose {
    Pose::new(
        from_euler(EulerConvention::Paper, [5.0 * DEG, 8.0 * DEG, 5.0 * DEG]),
        Vec3::new(0.0, 0.0, 0.22),
    )
}

pub fn paper_path() -> PosePath {
    PosePath::new(stance_pose(), goal_pose(), 4.0, Profile::Linear, RotationInterp::PaperEuler).unwrap()
}

pub fn max_abs(a: &[JointAngles], b: &[JointAngles]) -> f64 {
    a.iter().flatten().zip(b.iter().flatten()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// 0.05 m/s straight ahead from t = 0.
pub fn forward_walk() -> [VelocityChange; 1] {
    [VelocityChange { time: 0.0, twist: Twist { forward: 0.05, sideways: 0.0, turn: 0.0 } }]
}

/// A walk of `robot` from the paper's stance: cycle 1 s, step height 0.03 m, margin 0.02 m,
/// no joint-speed limit.
pub fn walk_spec<'a>(
    robot: &Robot,
    kind: GaitKind,
    commands: &'a [VelocityChange],
    footholds: &'a [Vec3],
    duration: f64,
    rate: f64,
    ramp: f64,
) -> WalkSpec<'a> {
    WalkSpec {
        gait: GaitPattern::standard(robot, kind, None).unwrap(),
        cycle_time: 1.0,
        step_height: 0.03,
        rate,
        duration,
        commands,
        ramp,
        start: stance_pose(),
        footholds,
        posture: None,
        min_margin: 0.02,
        max_joint_speed: f64::INFINITY,
    }
}

/// A walk run through the controller with its own storage (the core's `walk::run` fills
/// caller slices), truncated to the samples written.
pub struct PlannedWalk {
    pub poses: Vec<Pose>,
    pub heading: Vec<[f64; 3]>,
    pub stance: Vec<bool>,
    pub contacts: Vec<Vec3>,
    pub margins: Vec<f64>,
    pub joints: Vec<JointAngles>,
    phase_storage: Vec<StancePhase>,
    n_samples: usize,
    n_phases: usize,
    n_legs: usize,
}

impl PlannedWalk {
    /// Storage sized for `spec`, not yet run.
    pub fn storage(robot: &Robot, spec: &WalkSpec<'_>) -> Result<PlannedWalk> {
        let (n_steps, n) = (spec.sample_capacity()?, robot.n_legs());
        let blank = StancePhase { leg: 0, touchdown: 0.0, lift_off: 0.0, p_WF: Vec3::zeros() };
        Ok(PlannedWalk {
            poses: vec![Pose::identity(); n_steps],
            heading: vec![[0.0; 3]; n_steps],
            stance: vec![false; n_steps * n],
            contacts: vec![Vec3::zeros(); n_steps * n],
            margins: vec![0.0; n_steps],
            joints: vec![[0.0; 3]; n_steps * n],
            phase_storage: vec![blank; n_steps * n],
            n_samples: 0,
            n_phases: 0,
            n_legs: n,
        })
    }

    /// `walk::run` with `correction` into this storage (not truncated), and its stance phases.
    pub fn run(&mut self, robot: &Robot, spec: &WalkSpec<'_>, correction: Correction) -> core::result::Result<(), StepError> {
        let n = robot.n_legs();
        self.n_samples = walk::run(
            robot,
            spec,
            correction,
            WalkOut {
                poses: &mut self.poses,
                heading_frames: &mut self.heading,
                stance: &mut self.stance,
                contacts: &mut self.contacts,
                margins: &mut self.margins,
                joints: Some(&mut self.joints),
            },
        )?;
        let used = self.n_samples * n;
        self.n_phases = walk::stance_phases(n, spec.rate, &self.stance[..used], &self.contacts[..used], &mut self.phase_storage)
            .map_err(|error| StepError { step: 0, error })?;
        Ok(())
    }

    /// The walk of `spec` with `correction`, truncated to its samples.
    pub fn with(robot: &Robot, spec: &WalkSpec<'_>, correction: Correction) -> core::result::Result<PlannedWalk, StepError> {
        let mut w = PlannedWalk::storage(robot, spec).map_err(|error| StepError { step: 0, error })?;
        w.run(robot, spec, correction)?;
        let (k, n) = (w.n_samples, w.n_legs);
        w.poses.truncate(k);
        w.heading.truncate(k);
        w.margins.truncate(k);
        w.stance.truncate(k * n);
        w.contacts.truncate(k * n);
        w.joints.truncate(k * n);
        Ok(w)
    }

    /// The plan of `spec`: its run with `none`.
    pub fn new(robot: &Robot, spec: &WalkSpec<'_>) -> core::result::Result<PlannedWalk, StepError> {
        PlannedWalk::with(robot, spec, Correction::None)
    }

    /// The samples written by the last run.
    pub fn len(&self) -> usize {
        self.n_samples
    }

    /// The stance phases of the last run.
    pub fn phases(&self) -> &[StancePhase] {
        &self.phase_storage[..self.n_phases]
    }

    /// The joint angles of sample k.
    pub fn q(&self, k: usize) -> &[JointAngles] {
        &self.joints[k * self.n_legs..(k + 1) * self.n_legs]
    }
}

/// A robot with `per_side` legs a side, roots spread along x over the paper's body, legs and
/// 10 mm spherical feet as the paper's; its feet under the roots, as far out as the paper's.
pub fn legged_robot(per_side: usize) -> (Robot, Vec<Vec3>) {
    let mut legs = Vec::new();
    let mut feet = Vec::new();
    for (y, yaw) in [(-0.100, -90.0 * DEG), (0.100, 90.0 * DEG)] {
        for k in 0..per_side {
            let x = -0.2635 + 0.527 * k as f64 / (per_side - 1) as f64;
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
            feet.push(Vec3::new(x, y * 1.855, 0.0));
        }
    }
    (Robot::new(&legs, FootShape::Sphere { radius: 0.010 }).unwrap(), feet)
}

/// The sphere-footed paper hexapod's controller in `kind`'s standard gait: `rolling`, 1 kHz,
/// 1 s cycle, 3 cm swing, 0.29 m high (the hand-over and refusal tests' robot).
pub fn sphere_gait_config(kind: GaitKind) -> ControllerConfig {
    let robot = sphere_robot();
    let gait = GaitPattern::standard(&robot, kind, None).unwrap();
    ControllerConfig::new(robot, Correction::Rolling, gait, 1000.0, 1.0, 0.03, 0.29, &paper_footholds()).unwrap()
}

/// `config`'s standing command walking `forward` m/s.
pub fn walking_forward(config: &ControllerConfig, forward: f64) -> Command {
    let mut c = config.standing_command();
    c.twist = Twist { forward, sideways: 0.0, turn: 0.0 };
    c
}
