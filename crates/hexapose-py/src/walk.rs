//! `WalkPlan`: a walk run by the core (`hexapose::walk`: the controller fed the walk's
//! script), its arrays for numpy, and its joint angles with a correction.

use hexapose::walk::{self, Posture, StancePhase, VelocityChange, WalkOut, WalkSpec};
use hexapose::{Correction, GaitKind, GaitPattern, JointAngles, Pose, Profile, RotationInterp, StepError, Twist, Vec3};
use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::convert;
use crate::errors::{to_py, to_py_at, value_error};
use crate::robot::{correction, PyRobot};

/// A planned walk (see hexapose.walk.plan_walk): its spec and its run with `none`.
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
    plan: Run,
    phases: Vec<StancePhase>,
}

/// One run of the walk, truncated to its samples.
#[derive(Default)]
struct Run {
    poses: Vec<Pose>,
    heading: Vec<[f64; 3]>,
    stance: Vec<bool>,
    contacts: Vec<Vec3>,
    margins: Vec<f64>,
    joints: Vec<JointAngles>,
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
            max_joint_speed: self.max_joint_speed,
        }
    }

    /// The walk run with `correction`; an error names its time (k / rate) and the body pose
    /// there: the plan's, or (for the plan's own run) the last one reached.
    fn run(&self, correction: Correction) -> PyResult<Run> {
        let spec = self.spec();
        let n = self.robot.n_legs();
        let capacity = spec.sample_capacity().map_err(|e| to_py(e, &self.leg_names))?;
        let mut r = Run {
            poses: vec![Pose::identity(); capacity],
            heading: vec![[0.0; 3]; capacity],
            stance: vec![false; capacity * n],
            contacts: vec![Vec3::zeros(); capacity * n],
            margins: vec![0.0; capacity],
            joints: vec![[0.0; 3]; capacity * n],
        };
        let result = walk::run(
            &self.robot,
            &spec,
            correction,
            WalkOut {
                poses: &mut r.poses,
                heading_frames: &mut r.heading,
                stance: &mut r.stance,
                contacts: &mut r.contacts,
                margins: &mut r.margins,
                joints: Some(&mut r.joints),
            },
        );
        match result {
            Ok(k) => {
                r.poses.truncate(k);
                r.heading.truncate(k);
                r.margins.truncate(k);
                r.stance.truncate(k * n);
                r.contacts.truncate(k * n);
                r.joints.truncate(k * n);
                Ok(r)
            }
            Err(StepError { step, error }) => {
                let pose = self.plan.poses.get(step).or_else(|| r.poses.get(step.saturating_sub(1))).copied();
                let pose = pose.unwrap_or(self.start);
                Err(to_py_at(error, &self.leg_names, step, Some(step as f64 / self.rate), &pose))
            }
        }
    }
}

fn gait_kind(name: &str) -> PyResult<GaitKind> {
    GaitKind::ALL
        .into_iter()
        .find(|g| g.name() == name)
        .ok_or_else(|| value_error(format!("unknown gait {name:?}; expected tripod, ripple or wave")))
}

type PostureArgs<'py> = (PyReadonlyArray1<'py, f64>, PyReadonlyArray2<'py, f64>, f64, f64, String, String);

/// Plans a walk: runs the controller on its script with `none` (the plan), then with each
/// correction of `check`, and refuses it, naming the time, at the first instant one of them
/// cannot do what was asked. commands: (K, 4) rows (time s, forward m/s, sideways m/s, turn
/// rad/s); posture: None or (goal position (3,), goal rotation (3, 3) in the heading frame,
/// start time s, duration s, profile, rotation interpolation); `max_joint_speed` rad/s (inf:
/// none).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (robot, gait, duty, cycle_time, step_height, rate, duration, commands, ramp, start_position, start_rotation, footholds, posture, min_margin, max_joint_speed=f64::INFINITY, check=Vec::new()))]
pub fn plan_walk(
    py: Python<'_>,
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
        plan: Run::default(),
        phases: Vec::new(),
    };
    // the plan: the run with `none` (the body path, stance and footholds of every correction)
    plan_data.plan = py.detach(|| plan_data.run(Correction::None))?;
    let mut phases = vec![StancePhase { leg: 0, touchdown: 0.0, lift_off: 0.0, p_WF: Vec3::zeros() }; walk::count_stance_phases(n, &plan_data.plan.stance)];
    let used = walk::stance_phases(n, rate, &plan_data.plan.stance, &plan_data.plan.contacts, &mut phases).map_err(|e| to_py(e, names))?;
    phases.truncate(used);
    plan_data.phases = phases;
    for c in check.into_iter().filter(|c| *c != Correction::None) {
        py.detach(|| plan_data.run(c))?;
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

    /// (N,) s: k / rate
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from((0..self.plan.poses.len()).map(|k| k as f64 / self.rate).collect::<Vec<_>>()).into_pyarray(py)
    }

    /// (N, 3) m, body origin in W
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        Array2::from_shape_fn((self.plan.poses.len(), 3), |(k, j)| self.plan.poses[k].position[j]).into_pyarray(py)
    }

    /// (N, 3, 3) R_WB
    #[getter]
    fn rotations<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        Array3::from_shape_fn((self.plan.poses.len(), 3, 3), |(k, r, c)| self.plan.poses[k].rotation[(r, c)]).into_pyarray(py)
    }

    /// (N, 3): the heading frame's x, y (m) and heading (rad)
    #[getter]
    fn heading_frames<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        Array2::from_shape_fn((self.plan.heading.len(), 3), |(k, j)| self.plan.heading[k][j]).into_pyarray(py)
    }

    /// (N, n_legs) bool
    #[getter]
    fn stance<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<bool>> {
        let n = self.robot.n_legs();
        Array2::from_shape_fn((self.plan.stance.len() / n, n), |(k, i)| self.plan.stance[k * n + i]).into_pyarray(py)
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
        Array1::from(self.plan.margins.clone()).into_pyarray(py)
    }

    /// rad/s, the joint speed limit the plan is checked against (inf: none)
    #[getter]
    fn max_joint_speed(&self) -> f64 {
        self.max_joint_speed
    }

    /// Joint angles (N, n_legs, 3) rad with `correction`: the walk run through the controller
    /// with it. Refuses, as the plan's check does, an instant the controller cannot do as asked.
    fn solve<'py>(&self, py: Python<'py>, correction: &str) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let correction = self::correction(correction)?;
        let n = self.robot.n_legs();
        let r = py.detach(|| self.run(correction))?;
        if r.poses != self.plan.poses {
            // a run done in full moves the body by the command alone, whatever the correction
            return Err(value_error(format!("the walk with {} left its plan's body path", correction.name())));
        }
        let n_steps = r.poses.len();
        let flat: Vec<f64> = r.joints.iter().flatten().copied().collect();
        Ok(Array3::from_shape_vec((n_steps, n, 3), flat).expect("shape matches the walk").into_pyarray(py))
    }
}
