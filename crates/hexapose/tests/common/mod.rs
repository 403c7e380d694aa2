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

/// A walk of `robot` from the paper's stance: cycle 1 s, step height 0.03 m, margin 0.02 m.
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
    }
}

/// A walk plan with its own storage (the core's `walk::plan` fills caller slices).
pub struct PlannedWalk {
    pub poses: Vec<Pose>,
    pub heading: Vec<[f64; 3]>,
    pub stance: Vec<bool>,
    pub margins: Vec<f64>,
    phase_storage: Vec<StancePhase>,
    n_phases: usize,
}

impl PlannedWalk {
    /// Storage sized for `spec`, not yet planned.
    pub fn storage(robot: &Robot, spec: &WalkSpec<'_>) -> Result<PlannedWalk> {
        let (n_steps, n) = (spec.sample_count()?, robot.n_legs());
        let blank = StancePhase { leg: 0, touchdown: 0.0, lift_off: 0.0, p_WF: Vec3::zeros() };
        Ok(PlannedWalk {
            poses: vec![Pose::identity(); n_steps],
            heading: vec![[0.0; 3]; n_steps],
            stance: vec![false; n_steps * n],
            margins: vec![0.0; n_steps],
            phase_storage: vec![blank; spec.phase_capacity(n)],
            n_phases: 0,
        })
    }

    /// `walk::plan` into this storage.
    pub fn plan(&mut self, robot: &Robot, spec: &WalkSpec<'_>) -> Result<()> {
        self.n_phases = walk::plan(
            robot,
            spec,
            WalkPlanOut {
                poses: &mut self.poses,
                heading_frames: &mut self.heading,
                stance: &mut self.stance,
                phases: &mut self.phase_storage,
                margins: &mut self.margins,
            },
        )?;
        Ok(())
    }

    /// The plan of `spec`.
    pub fn new(robot: &Robot, spec: &WalkSpec<'_>) -> Result<PlannedWalk> {
        let mut w = PlannedWalk::storage(robot, spec)?;
        w.plan(robot, spec)?;
        Ok(w)
    }

    /// The stance phases written by the last `plan`.
    pub fn phases(&self) -> &[StancePhase] {
        &self.phase_storage[..self.n_phases]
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
