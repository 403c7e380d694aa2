//! `WalkPlan`: a walk planned by the core (`hexapose::walk`), its arrays for numpy, and its
//! joint angles with a correction.

use hexapose::walk::{plan, solve_checked, Posture, StancePhase, Twist, VelocityChange, WalkPlanOut, WalkSpec};
use hexapose::{GaitKind, GaitPattern, Pose, Profile, RotationInterp, Vec3};
use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::convert;
use crate::errors::{to_py, to_py_at, value_error};
use crate::robot::{correction, PyRobot};

/// A planned walk (see hexapose.walk.plan_walk).
#[pyclass(frozen, module = "hexapose._core", name = "WalkPlan")]
pub struct PyWalkPlan {
    robot: hexapose::Robot,
    leg_names: Vec<String>,
    gait: GaitPattern,
    cycle_time: f64,
    step_height: f64,
    rate: f64,
    duration: f64,
    ramp: f64,
    start: Pose,
    footholds: Vec<Vec3>,
    commands: Vec<VelocityChange>,
    posture: Option<Posture>,
    min_margin: f64,
    max_joint_speed: f64,
    poses: Vec<Pose>,
    heading: Vec<[f64; 3]>,
    stance: Vec<bool>,
    phases: Vec<StancePhase>,
    margins: Vec<f64>,
}

impl PyWalkPlan {
    fn spec(&self) -> WalkSpec<'_> {
        WalkSpec {
            gait: self.gait,
            cycle_time: self.cycle_time,
            step_height: self.step_height,
            rate: self.rate,
            duration: self.duration,
            commands: &self.commands,
            ramp: self.ramp,
            start: self.start,
            footholds: &self.footholds,
            posture: self.posture,
            min_margin: self.min_margin,
        }
    }

    /// `solve_checked` with `correction` into `q_out` (or only checked); an error names its
    /// time, from the plan's sample times, and the body pose there.
    fn solve_into(&self, correction: hexapose::Correction, q_out: Option<&mut [[f64; 3]]>) -> PyResult<()> {
        let spec = self.spec();
        solve_checked(&self.robot, &spec, &self.poses, &self.phases, correction, self.max_joint_speed, q_out).map_err(|e| {
            let k = e.step.min(self.poses.len().saturating_sub(1));
            let time = spec.times().ok().map(|t| t.get(k));
            to_py_at(e.error, &self.leg_names, e.step, time, &self.poses[k])
        })
    }
}

fn gait_kind(name: &str) -> PyResult<GaitKind> {
    GaitKind::ALL
        .into_iter()
        .find(|g| g.name() == name)
        .ok_or_else(|| value_error(format!("unknown gait {name:?}; expected tripod, ripple or wave")))
}

type PostureArgs<'py> = (PyReadonlyArray1<'py, f64>, PyReadonlyArray2<'py, f64>, f64, f64, String, String);

/// Plans a walk. commands: (K, 4) rows (time s, forward m/s, sideways m/s, turn rad/s);
/// posture: None or (goal position (3,), goal rotation (3, 3) in the heading frame, start
/// time s, duration s, profile, rotation interpolation). Then solves it with each correction
/// of `check` (reach, joint limits, and joint speed against `max_joint_speed` rad/s, the
/// check `solve` repeats) and refuses it, naming the time, if one fails.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (robot, gait, duty, cycle_time, step_height, rate, duration, commands, ramp, start_position, start_rotation, footholds, posture, min_margin, max_joint_speed=f64::INFINITY, check=Vec::new()))]
pub fn plan_walk(
    robot: &PyRobot,
    gait: &str,
    duty: Option<f64>,
    cycle_time: f64,
    step_height: f64,
    rate: f64,
    duration: f64,
    commands: PyReadonlyArray2<'_, f64>,
    ramp: f64,
    start_position: PyReadonlyArray1<'_, f64>,
    start_rotation: PyReadonlyArray2<'_, f64>,
    footholds: PyReadonlyArray2<'_, f64>,
    posture: Option<PostureArgs<'_>>,
    min_margin: f64,
    max_joint_speed: f64,
    check: Vec<String>,
) -> PyResult<PyWalkPlan> {
    let check: Vec<hexapose::Correction> = check.iter().map(|c| correction(c)).collect::<PyResult<_>>()?;
    let core = &robot.inner;
    let names = &robot.leg_names;
    let n = core.n_legs();
    let gait = GaitPattern::standard(core, gait_kind(gait)?, duty).map_err(|e| to_py(e, names))?;
    let c = commands.as_array();
    if c.ndim() != 2 || c.shape()[1] != 4 {
        return Err(crate::errors::shape_error(format!("commands must have shape (K, 4), got {:?}", c.shape())));
    }
    let commands: Vec<VelocityChange> = c
        .rows()
        .into_iter()
        .map(|r| VelocityChange { time: r[0], twist: Twist { forward: r[1], sideways: r[2], turn: r[3] } })
        .collect();
    let posture = match posture {
        None => None,
        Some((position, rotation, start_time, posture_duration, profile, interp)) => Some(Posture {
            goal: convert::pose(&position, &rotation)?,
            start_time,
            duration: posture_duration,
            profile: match profile.as_str() {
                "linear" => Profile::Linear,
                "min_jerk" => Profile::MinJerk,
                other => return Err(value_error(format!("unknown profile {other:?}"))),
            },
            rotation: match interp.as_str() {
                "paper_euler" => RotationInterp::PaperEuler,
                "slerp" => RotationInterp::Slerp,
                other => return Err(value_error(format!("unknown rotation interpolation {other:?}"))),
            },
        }),
    };
    let mut plan_data = PyWalkPlan {
        robot: *core,
        leg_names: names.clone(),
        gait,
        cycle_time,
        step_height,
        rate,
        duration,
        ramp,
        start: convert::pose(&start_position, &start_rotation)?,
        footholds: convert::points("footholds", &footholds, Some(n))?,
        commands,
        posture,
        min_margin,
        max_joint_speed,
        poses: Vec::new(),
        heading: Vec::new(),
        stance: Vec::new(),
        phases: Vec::new(),
        margins: Vec::new(),
    };
    let spec = plan_data.spec();
    let n_steps = spec.sample_count().map_err(|e| to_py(e, names))?;
    let mut poses = vec![Pose::identity(); n_steps];
    let mut heading = vec![[0.0; 3]; n_steps];
    let mut stance = vec![false; n_steps * n];
    let blank = StancePhase { leg: 0, touchdown: 0.0, lift_off: 0.0, p_WF: Vec3::zeros() };
    let mut phases = vec![blank; spec.phase_capacity(n)];
    let mut margins = vec![0.0; n_steps];
    let used = plan(
        core,
        &spec,
        WalkPlanOut {
            poses: &mut poses,
            heading_frames: &mut heading,
            stance: &mut stance,
            phases: &mut phases,
            margins: &mut margins,
        },
    )
    .map_err(|e| to_py(e, names))?;
    phases.truncate(used);
    plan_data.poses = poses;
    plan_data.heading = heading;
    plan_data.stance = stance;
    plan_data.phases = phases;
    plan_data.margins = margins;
    for c in check {
        plan_data.solve_into(c, None)?;
    }
    Ok(plan_data)
}

#[pymethods]
impl PyWalkPlan {
    #[getter]
    fn duty(&self) -> f64 {
        self.gait.duty()
    }

    /// (n_legs,) each leg's swing group
    #[getter]
    fn groups<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        Array1::from(self.gait.groups().iter().map(|g| *g as i64).collect::<Vec<_>>()).into_pyarray(py)
    }

    /// (N,) s
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let times = self.spec().times().map_err(|e| to_py(e, &self.leg_names))?;
        Ok(Array1::from(times.iter().collect::<Vec<_>>()).into_pyarray(py))
    }

    /// (N, 3) m, body origin in W
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        Array2::from_shape_fn((self.poses.len(), 3), |(k, j)| self.poses[k].position[j]).into_pyarray(py)
    }

    /// (N, 3, 3) R_WB
    #[getter]
    fn rotations<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        Array3::from_shape_fn((self.poses.len(), 3, 3), |(k, r, c)| self.poses[k].rotation[(r, c)]).into_pyarray(py)
    }

    /// (N, 3): the heading frame's x, y (m) and heading (rad)
    #[getter]
    fn heading_frames<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        Array2::from_shape_fn((self.heading.len(), 3), |(k, j)| self.heading[k][j]).into_pyarray(py)
    }

    /// (N, n_legs) bool
    #[getter]
    fn stance<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<bool>> {
        let n = self.robot.n_legs();
        Array2::from_shape_fn((self.stance.len() / n, n), |(k, i)| self.stance[k * n + i]).into_pyarray(py)
    }

    /// (M, 5): leg, touchdown s, lift-off s (inf for the last), foothold x, y m
    #[getter]
    fn phases<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        Array2::from_shape_fn((self.phases.len(), 5), |(m, j)| {
            let p = &self.phases[m];
            [p.leg as f64, p.touchdown, p.lift_off, p.p_WF.x, p.p_WF.y][j]
        })
        .into_pyarray(py)
    }

    /// (N,) m
    #[getter]
    fn margins<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from(self.margins.clone()).into_pyarray(py)
    }

    /// rad/s, the joint speed limit the plan is checked against (inf: none)
    #[getter]
    fn max_joint_speed(&self) -> f64 {
        self.max_joint_speed
    }

    /// Joint angles (N, n_legs, 3) rad with `correction`; the loop runs in Rust. Refuses, as
    /// the plan's check does, a step out of reach or limits or faster than the speed limit.
    fn solve<'py>(&self, py: Python<'py>, correction: &str) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let correction = self::correction(correction)?;
        let n = self.robot.n_legs();
        let n_steps = self.poses.len();
        let mut q = vec![[0.0; 3]; n_steps * n];
        py.detach(|| self.solve_into(correction, Some(&mut q)))?;
        let flat: Vec<f64> = q.iter().flatten().copied().collect();
        Ok(Array3::from_shape_vec((n_steps, n, 3), flat).expect("shape matches the walk").into_pyarray(py))
    }
}
