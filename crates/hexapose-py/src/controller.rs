//! `Controller`, `Command` and `ControllerState`: the core's online controller
//! (`hexapose::Controller`, docs/controller.md) behind `hexapose.Controller`.
//!
//! Thin and per-step cheap: a `Command` holds the core's numbers (made once from Python
//! numbers, no numpy), `step` passes it and the measured attitude to the core and returns the
//! joint angles as one new (n_legs, 3) array, and `state` copies the core's fixed-size state
//! into a small object whose arrays are built only when Python reads them.
//!
//! A command's optional fields (pose, gait, step height, cycle time) left as None keep what
//! was last commanded (at the start: the configuration's), so a teleop loop sends velocities
//! only; the core clamps everything infeasible and says so in `state.clamped`.

use hexapose::rotation::{to_euler, EulerConvention};
use hexapose::{AttitudeRejection, BodyPosture, Clamps, ATTITUDE_MARGIN, ATTITUDE_TOLERANCE, DEFAULT_MAX_CYCLE_TIME, Command, Controller, ControllerConfig, GaitKind, GaitPattern, Levelling, Limits, Mat3, Twist, DEFAULT_MAX_JOINT_SPEED};
use numpy::{PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::controller_state::{PyControllerState, PyLevellingState};
use crate::convert;
use crate::errors::{flag_error, shape_error, to_py, value_error};
use crate::pose::{angles_array, floats3, floats3x3, PyPose};
use crate::robot::{correction, PyRobot};

fn gait_kind(name: &str) -> PyResult<GaitKind> {
    GaitKind::ALL
        .into_iter()
        .find(|g| g.name() == name)
        .ok_or_else(|| value_error(format!("unknown gait {name:?}; expected tripod, ripple or wave")))
}

/// The native pose behind `obj`: a `_core.Pose`, or a `hexapose.Pose` (its `_native`).
fn native_pose<'py>(obj: &Bound<'py, PyAny>) -> Option<Bound<'py, PyPose>> {
    if let Ok(p) = obj.cast::<PyPose>() {
        return Some(p.clone());
    }
    obj.getattr("_native").ok()?.cast_into::<PyPose>().ok()
}

/// One command of the controller (see hexapose.Command).
#[pyclass(frozen, module = "hexapose._core", name = "Command")]
pub struct PyCommand {
    twist: Twist,
    posture: Option<BodyPosture>,
    gait: Option<GaitKind>,
    step_height: Option<f64>,
    cycle_time: Option<f64>,
}

#[pymethods]
impl PyCommand {
    /// velocity: (forward m/s, sideways m/s, turn rad/s) in the heading frame H; pose: the
    /// body in H (position: x and y offset and COG height, m; rotation: R_HB), None: keep the
    /// last; gait "tripod" | "ripple" | "wave", None: keep; step_height m, cycle_time s, None:
    /// keep. Non-finite numbers are accepted: the controller keeps the field's last value and
    /// reports the clamp "command".
    #[new]
    #[pyo3(signature = (velocity=None, pose=None, gait=None, step_height=None, cycle_time=None))]
    fn new(
        velocity: Option<&Bound<'_, PyAny>>,
        pose: Option<&Bound<'_, PyAny>>,
        gait: Option<&str>,
        step_height: Option<f64>,
        cycle_time: Option<f64>,
    ) -> PyResult<Self> {
        let v = match velocity {
            None => [0.0; 3],
            Some(v) => match floats3(v) {
                Some(v) => v,
                None => {
                    let v: Vec<f64> = v.extract().map_err(|_| {
                        shape_error("velocity must be three numbers (forward m/s, sideways m/s, turn rad/s)".to_string())
                    })?;
                    <[f64; 3]>::try_from(v.as_slice()).map_err(|_| {
                        shape_error(format!(
                            "velocity must be three numbers (forward m/s, sideways m/s, turn rad/s), got {}",
                            v.len()
                        ))
                    })?
                }
            },
        };
        let posture = match pose {
            None => None,
            Some(obj) => {
                let p = native_pose(obj)
                    .ok_or_else(|| value_error("pose must be a hexapose.Pose (the body in the heading frame) or None".to_string()))?;
                let pose = p.get().pose;
                let [yaw, pitch, roll] = to_euler(EulerConvention::Ypr, &pose.rotation);
                let q = pose.position;
                Some(BodyPosture { height: q.z, roll, pitch, yaw, x: q.x, y: q.y })
            }
        };
        let gait = gait.map(gait_kind).transpose()?;
        Ok(PyCommand { twist: Twist { forward: v[0], sideways: v[1], turn: v[2] }, posture, gait, step_height, cycle_time })
    }

    /// (forward m/s, sideways m/s, turn rad/s)
    #[getter]
    fn velocity(&self) -> (f64, f64, f64) {
        (self.twist.forward, self.twist.sideways, self.twist.turn)
    }

    /// the commanded posture in H as (x m, y m, height m, roll, pitch, yaw rad), or None
    #[getter]
    fn posture(&self) -> Option<(f64, f64, f64, f64, f64, f64)> {
        self.posture.map(|p| (p.x, p.y, p.height, p.roll, p.pitch, p.yaw))
    }

    #[getter]
    fn gait(&self) -> Option<&'static str> {
        self.gait.map(|g| g.name())
    }

    #[getter]
    fn step_height(&self) -> Option<f64> {
        self.step_height
    }

    #[getter]
    fn cycle_time(&self) -> Option<f64> {
        self.cycle_time
    }

    fn __repr__(&self) -> String {
        let t = self.twist;
        let mut s = format!("Command(velocity=({}, {}, {})", t.forward, t.sideways, t.turn);
        if let Some(p) = self.posture {
            s += &format!(", posture=(x {} m, y {} m, height {} m, roll {} pitch {} yaw {} rad)", p.x, p.y, p.height, p.roll, p.pitch, p.yaw);
        }
        if let Some(g) = self.gait {
            s += &format!(", gait={:?}", g.name());
        }
        if let Some(h) = self.step_height {
            s += &format!(", step_height={h}");
        }
        if let Some(c) = self.cycle_time {
            s += &format!(", cycle_time={c}");
        }
        s + ")"
    }
}

/// The limit fields of `Limits` by name (height_range is a pair, taken apart).
const LIMIT_NAMES: [&str; 37] = [
    "max_forward", "max_sideways", "max_turn", "max_stride", "max_linear_accel", "max_angular_accel",
    "max_linear_jerk", "max_angular_jerk", "max_height_rate", "max_offset_rate", "max_attitude_rate",
    "max_height_accel", "max_offset_accel", "max_attitude_accel", "height_range", "max_tilt", "max_offset",
    "max_sway", "sway_buffer", "max_step_height", "max_joint_speed", "min_margin", "search_speed",
    "max_search_depth", "touchdown_lag", "press_speed", "max_cycle_time", "min_coxa_clearance",
    "max_foot_load", "handover_share", "press_share", "min_sensed_swing", "max_heading_hold_rate", "landing_lag",
    "landing_share", "handover_hold", "contact_load",
];

fn limit_mut<'a>(l: &'a mut Limits, name: &str) -> Option<&'a mut f64> {
    Some(match name {
        "max_forward" => &mut l.max_forward,
        "max_sideways" => &mut l.max_sideways,
        "max_turn" => &mut l.max_turn,
        "max_stride" => &mut l.max_stride,
        "max_linear_accel" => &mut l.max_linear_accel,
        "max_angular_accel" => &mut l.max_angular_accel,
        "max_linear_jerk" => &mut l.max_linear_jerk,
        "max_angular_jerk" => &mut l.max_angular_jerk,
        "max_height_rate" => &mut l.max_height_rate,
        "max_offset_rate" => &mut l.max_offset_rate,
        "max_attitude_rate" => &mut l.max_attitude_rate,
        "max_height_accel" => &mut l.max_height_accel,
        "max_offset_accel" => &mut l.max_offset_accel,
        "max_attitude_accel" => &mut l.max_attitude_accel,
        "max_tilt" => &mut l.max_tilt,
        "max_offset" => &mut l.max_offset,
        "max_sway" => &mut l.max_sway,
        "sway_buffer" => &mut l.sway_buffer,
        "max_step_height" => &mut l.max_step_height,
        "max_joint_speed" => &mut l.max_joint_speed,
        "min_margin" => &mut l.min_margin,
        "search_speed" => &mut l.search_speed,
        "max_search_depth" => &mut l.max_search_depth,
        "touchdown_lag" => &mut l.touchdown_lag,
        "landing_lag" => &mut l.landing_lag,
        "landing_share" => &mut l.landing_share,
        "press_speed" => &mut l.press_speed,
        "max_cycle_time" => &mut l.max_cycle_time,
        "min_coxa_clearance" => &mut l.min_coxa_clearance,
        "max_foot_load" => &mut l.max_foot_load,
        "handover_share" => &mut l.handover_share,
        "handover_hold" => &mut l.handover_hold,
        "contact_load" => &mut l.contact_load,
        "press_share" => &mut l.press_share,
        "min_sensed_swing" => &mut l.min_sensed_swing,
        "max_heading_hold_rate" => &mut l.max_heading_hold_rate,
        _ => return None,
    })
}

fn limits_dict<'py>(py: Python<'py>, l: &Limits) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let mut copy = *l;
    for name in LIMIT_NAMES.iter().filter(|n| !n.is_empty()) {
        if *name == "height_range" {
            d.set_item(name, (l.height_range[0], l.height_range[1]))?;
        } else if let Some(v) = limit_mut(&mut copy, name) {
            d.set_item(name, *v)?;
        }
    }
    Ok(d)
}

/// The names `levelling_from` takes.
const LEVELLING_NAMES: [&str; 6] = ["kp", "ki", "max_integral", "max_correction", "max_rate", "heading"];

/// `l` with the settings of `d` (names as `LEVELLING_NAMES`); the core checks the values when
/// the controller is built.
fn levelling_from(l: &mut Levelling, d: &Bound<'_, PyDict>) -> PyResult<()> {
    for (key, value) in d.iter() {
        let key: String = key.extract().map_err(|_| value_error("levelling keys must be strings".to_string()))?;
        let bad = |why: &str| value_error(format!("levelling.{key}: {why}; the settings are {}", LEVELLING_NAMES.join(", ")));
        match key.as_str() {
            "kp" | "ki" => {
                let v: (f64, f64, f64) = value.extract().map_err(|_| bad("must be (roll, pitch, yaw) numbers"))?;
                let slot = if key == "kp" { &mut l.kp } else { &mut l.ki };
                *slot = [v.0, v.1, v.2];
            }
            "max_integral" | "max_correction" | "max_rate" => {
                let v: f64 = value.extract().map_err(|_| bad("must be a number"))?;
                match key.as_str() {
                    "max_integral" => l.max_integral = v,
                    "max_correction" => l.max_correction = v,
                    _ => l.max_rate = v,
                }
            }
            "heading" => l.heading = value.extract().map_err(|_| bad("must be True or False"))?,
            _ => return Err(bad("unknown setting")),
        }
    }
    Ok(())
}

/// The online controller (see hexapose.Controller).
#[pyclass(module = "hexapose._core", name = "Controller")]
pub struct PyController {
    inner: Controller,
    leg_names: Vec<String>,
    /// each standard gait of the robot (None: it does not fit the robot), by `GaitKind::ALL`
    gaits: [Option<GaitPattern>; 3],
    /// the last command as given, whose fields a command's None fields keep
    last: Command,
    /// `posture_ranges`, once computed
    ranges: Option<hexapose::reach::PostureRanges>,
}

#[pymethods]
impl PyController {
    /// robot; correction none | paper | holonomic | rolling; gait tripod | ripple | wave
    /// (duty None: the gait's default); rate Hz; cycle_time s; step_height m; stance_height m
    /// (the COG standing); footholds (n_legs, 3) m, the nominal feet in H on z = 0; limits: a
    /// dict of `Limits` fields to override (names as `limits` gives them); level: the core's
    /// levelling law on the measured attitude (`Levelling::on()`, its default gains);
    /// max_joint_speed rad/s: the joints' speed limit the speed, acceleration and jerk limits
    /// are derived from (None: `DEFAULT_MAX_JOINT_SPEED`), before `limits` is applied;
    /// levelling: a dict of `Levelling` settings to change (kp, ki: (roll, pitch, yaw);
    /// max_integral, max_correction rad; max_rate rad/s; heading bool). sag: the servos' sag
    /// compensated (`ControllerConfig::sag`), (body kg, (coxa, femur, tibia, foot) kg,
    /// (coxa, femur, tibia) stiffness N m/rad, gravity m/s^2); None: off.
    #[new]
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (robot, correction, gait, duty, rate, cycle_time, step_height, stance_height, footholds, limits=None, level=false, max_joint_speed=None, levelling=None, sag=None))]
    fn new(
        robot: &PyRobot,
        correction: &str,
        gait: &str,
        duty: Option<f64>,
        rate: f64,
        cycle_time: f64,
        step_height: f64,
        stance_height: f64,
        footholds: PyReadonlyArray2<'_, f64>,
        limits: Option<&Bound<'_, PyDict>>,
        level: bool,
        max_joint_speed: Option<f64>,
        levelling: Option<&Bound<'_, PyDict>>,
        sag: Option<(f64, [f64; 4], [f64; 3], f64)>,
    ) -> PyResult<Self> {
        let names = &robot.leg_names;
        let core = robot.inner;
        let correction = self::correction(correction)?;
        let kind = gait_kind(gait)?;
        let pattern = GaitPattern::standard(&core, kind, duty).map_err(|e| to_py(e, names))?;
        let feet = convert::points("footholds", &footholds, Some(core.n_legs()))?;
        let joint_speed = max_joint_speed.unwrap_or(DEFAULT_MAX_JOINT_SPEED);
        let mut config =
            ControllerConfig::with_joint_speed(core, correction, pattern, rate, cycle_time, step_height, stance_height, &feet, joint_speed)
                .map_err(|e| to_py(e, names))?;
        if let Some(d) = limits {
            for (key, value) in d.iter() {
                let key: String = key.extract().map_err(|_| value_error("limits keys must be strings".to_string()))?;
                let bad = |why: &str| {
                    let known: Vec<&str> = LIMIT_NAMES.iter().copied().filter(|n| !n.is_empty()).collect();
                    value_error(format!("limits.{key}: {why}; the limits are {}", known.join(", ")))
                };
                if key == "height_range" {
                    let r: (f64, f64) = value.extract().map_err(|_| bad("must be (min, max) m"))?;
                    config.limits.height_range = [r.0, r.1];
                    continue;
                }
                let v: f64 = value.extract().map_err(|_| bad("must be a number"))?;
                let slot = limit_mut(&mut config.limits, &key).ok_or_else(|| bad("unknown limit"))?;
                if !(v.is_finite() && v >= 0.0) {
                    return Err(value_error(format!(
                        "limits.{key} must be a finite number >= 0, got {v}; the default is {}",
                        *slot
                    )));
                }
                *slot = v;
            }
        }
        if let Some(d) = levelling {
            levelling_from(&mut config.levelling, d)?;
        }
        config.levelling.enabled = level;
        if let Some((body, links, stiffness, gravity)) = sag {
            config.sag = Some(hexapose::SagModel::new(body, links, stiffness, gravity).map_err(|e| to_py(e, names))?);
        }
        let inner = Controller::new(&config).map_err(|e| to_py(e, names))?;
        let mut gaits = [None; 3];
        for (slot, k) in gaits.iter_mut().zip(GaitKind::ALL) {
            *slot = if k == kind { Some(pattern) } else { GaitPattern::standard(&core, k, None).ok() };
        }
        Ok(PyController { inner, leg_names: names.clone(), gaits, last: config.standing_command(), ranges: None })
    }

    /// One control step: `command`, and optionally the measured attitude R_WB (a Pose, whose
    /// rotation is taken, or a (3, 3) array) and each foot's contact signal (n_legs bools:
    /// the foot is loaded; the core's `step_sensed`); the joint angles (n_legs, 3) rad. Never
    /// raises for an infeasible command: it is clamped (`state.clamped`).
    /// Or, instead of the contact signal, each foot's normal load (`loads`: n_legs numbers, N;
    /// the core's `step_loaded`): a reading that cannot be a load (NaN, a pull, above
    /// `limits["max_foot_load"]`) is held at the foot's last load and reported
    /// (`state.load_rejected`), the loop goes on.
    #[pyo3(signature = (command, attitude=None, contacts=None, loads=None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        command: &PyCommand,
        attitude: Option<&Bound<'py, PyAny>>,
        contacts: Option<&Bound<'py, PyAny>>,
        loads: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        if contacts.is_some() && loads.is_some() {
            return Err(value_error("give the contact signal or the loads, not both (the contacts are loads above 1 N)".to_string()));
        }
        let measured = match attitude {
            None => None,
            Some(a) => Some(attitude_matrix(a)?),
        };
        let n = self.leg_names.len();
        let mut flags = [false; hexapose::MAX_LEGS];
        let sensed = match contacts {
            None => false,
            Some(c) => {
                contact_flags(c, &mut flags[..n])?;
                true
            }
        };
        let mut newtons = [0.0f64; hexapose::MAX_LEGS];
        if let Some(f) = loads {
            load_values(f, &mut newtons[..n])?;
        }
        let mut c = self.last;
        c.twist = command.twist;
        if let Some(p) = command.posture {
            c.posture = p;
        }
        if let Some(k) = command.gait {
            let i = GaitKind::ALL.iter().position(|g| *g == k).expect("a gait kind");
            match self.gaits[i] {
                Some(g) => c.gait = g,
                None => {
                    return Err(value_error(format!(
                        "gait {:?} does not fit this robot (no standard phase table for its legs)",
                        k.name()
                    )))
                }
            }
        }
        if let Some(h) = command.step_height {
            c.step_height = h;
        }
        if let Some(t) = command.cycle_time {
            c.cycle_time = t;
        }
        self.last = c;
        let state = if loads.is_some() {
            self.inner.step_loaded(&c, measured.as_ref(), Some(&newtons[..n]))
        } else {
            self.inner.step_sensed(&c, measured.as_ref(), if sensed { Some(&flags[..n]) } else { None })
        };
        Ok(angles_array(py, state.joint_commands()))
    }

    /// The state after the last step (a copy; its arrays are made when read).
    #[getter]
    fn state(&self) -> PyControllerState {
        PyControllerState { state: *self.inner.state() }
    }

    /// the limits in force, by name
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        limits_dict(py, &self.inner.config().limits)
    }

    /// Each posture axis's reachable range from the stance (`hexapose::reach`): a dict
    /// {"x", "y", "height": (low, high) m; "roll", "pitch", "yaw": (low, high) rad}. Computed
    /// once, at the first call (about a second with `rolling`, a few ms otherwise), without
    /// the interpreter's lock: a control loop in another thread is not held up.
    fn posture_ranges<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let ranges = match self.ranges {
            Some(r) => r,
            None => {
                let config = *self.inner.config();
                let r = py.detach(|| hexapose::reach::posture_ranges(&config)).map_err(|e| to_py(e, &self.leg_names))?;
                self.ranges = Some(r);
                r
            }
        };
        let d = PyDict::new(py);
        for (name, [lo, hi]) in hexapose::reach::AXES.iter().zip(ranges) {
            d.set_item(name, (lo, hi))?;
        }
        Ok(d)
    }

    /// the levelling law's settings in force, by name (SI units; kp, ki per roll, pitch, yaw)
    #[getter]
    fn levelling<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let l = &self.inner.config().levelling;
        let d = PyDict::new(py);
        d.set_item("enabled", l.enabled)?;
        d.set_item("heading", l.heading)?;
        d.set_item("kp", (l.kp[0], l.kp[1], l.kp[2]))?;
        d.set_item("ki", (l.ki[0], l.ki[1], l.ki[2]))?;
        d.set_item("max_integral", l.max_integral)?;
        d.set_item("max_correction", l.max_correction)?;
        d.set_item("max_rate", l.max_rate)?;
        Ok(d)
    }

    #[getter]
    fn rate(&self) -> f64 {
        self.inner.config().rate
    }

    #[getter]
    fn n_legs(&self) -> usize {
        self.inner.config().robot.n_legs()
    }

    #[getter]
    fn leg_names(&self) -> Vec<String> {
        self.leg_names.clone()
    }
}

/// `contacts` as n_legs flags into `out`: a numpy bool array or a sequence of that length of
/// Python or numpy bools. Anything else is refused (`FlagError`), never taken by its truth
/// value: a string ("no" is truthy), a NaN (truthy: a foot whose load is unknown would count
/// as loaded), a number (a load in N, 0/1 included: say `loads > threshold`).
/// `f` as n_legs loads (N) into `out`: a numpy float array or a sequence of numbers (bools
/// and strings refused: a flag is not a load). Their values are the core's to check.
fn load_values(f: &Bound<'_, PyAny>, out: &mut [f64]) -> PyResult<()> {
    let n = out.len();
    let wrong = |got: String| shape_error(format!("loads must be {n} numbers (one per leg: its normal load, N), got {got}"));
    if let Ok(a) = f.extract::<numpy::PyReadonlyArray1<'_, f64>>() {
        let v = a.as_slice().map_err(|_| wrong("a non-contiguous array".to_string()))?;
        if v.len() != n {
            return Err(wrong(format!("{}", v.len())));
        }
        out.copy_from_slice(v);
        return Ok(());
    }
    if f.is_instance_of::<pyo3::types::PyString>() || f.is_instance_of::<pyo3::types::PyBytes>() {
        return Err(wrong(format!("the string {}", f.repr()?)));
    }
    let v: Vec<Bound<'_, PyAny>> = f.extract().map_err(|_| wrong("a non-sequence".to_string()))?;
    if v.len() != n {
        return Err(wrong(format!("{}", v.len())));
    }
    for (i, (o, x)) in out.iter_mut().zip(&v).enumerate() {
        let number = strict_bool(x).is_none();
        *o = if number { x.extract::<f64>().ok() } else { None }.ok_or_else(|| {
            let shown = x.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".to_string());
            wrong(format!("loads[{i}] = {shown}"))
        })?;
    }
    Ok(())
}

fn contact_flags(c: &Bound<'_, PyAny>, out: &mut [bool]) -> PyResult<()> {
    let n = out.len();
    let wrong = |got: String| shape_error(format!("contacts must be {n} bools (one per leg: the foot is loaded), got {got}"));
    if let Ok(a) = c.extract::<numpy::PyReadonlyArray1<'_, bool>>() {
        let v = a.as_slice().map_err(|_| wrong("a non-contiguous array".to_string()))?;
        if v.len() != n {
            return Err(wrong(format!("{}", v.len())));
        }
        out.copy_from_slice(v);
        return Ok(());
    }
    if c.is_instance_of::<pyo3::types::PyString>() || c.is_instance_of::<pyo3::types::PyBytes>() {
        return Err(flag_error("contacts", format!("contacts must be {n} bools (one per leg: the foot is loaded), got the string {}", c.repr()?)));
    }
    let v: Vec<Bound<'_, PyAny>> = c.extract().map_err(|_| wrong("a non-sequence".to_string()))?;
    if v.len() != n {
        return Err(wrong(format!("{}", v.len())));
    }
    for (i, (o, x)) in out.iter_mut().zip(&v).enumerate() {
        *o = strict_bool(x).ok_or_else(|| {
            let shown = x.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".to_string());
            let kind = x.get_type().name().map(|t| t.to_string()).unwrap_or_default();
            flag_error(
                "contacts",
                format!("contacts[{i}] must be True or False (the foot is loaded), got {shown} ({kind}); a load in N: pass loads > threshold"),
            )
        })?;
    }
    Ok(())
}

/// `x` as a bool when it is a Python bool or a numpy bool, else None.
pub(crate) fn strict_bool(x: &Bound<'_, PyAny>) -> Option<bool> {
    if let Ok(b) = x.cast::<pyo3::types::PyBool>() {
        return Some(b.is_true());
    }
    let t = x.get_type();
    let is_numpy_bool = t.module().map(|m| m.to_string() == "numpy").unwrap_or(false) && t.name().map(|n| n.to_string() == "bool" || n.to_string() == "bool_").unwrap_or(false);
    if is_numpy_bool {
        return x.is_truthy().ok();
    }
    None
}

fn attitude_matrix(a: &Bound<'_, PyAny>) -> PyResult<Mat3> {
    if let Some(p) = native_pose(a) {
        return Ok(p.get().pose.rotation);
    }
    if let Some(rows) = floats3x3(a) {
        return Ok(Mat3::from_fn(|i, j| rows[i][j]));
    }
    let m: PyReadonlyArray2<'_, f64> = a
        .extract()
        .map_err(|_| shape_error("attitude must be a Pose or a (3, 3) rotation matrix R_WB".to_string()))?;
    convert::mat3("attitude", &m)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyCommand>()?;
    m.add_class::<PyController>()?;
    m.add_class::<PyControllerState>()?;
    m.add_class::<PyLevellingState>()?;
    m.add("DEFAULT_MAX_JOINT_SPEED", DEFAULT_MAX_JOINT_SPEED)?;
    m.add("CLAMP_NAMES", Clamps::NAMES.to_vec())?;
    m.add("ATTITUDE_REJECTION_NAMES", AttitudeRejection::NAMES.to_vec())?;
    m.add("LOAD_REJECTION_NAMES", hexapose::LoadRejection::NAMES.to_vec())?;
    m.add("STEP_REFUSAL_NAMES", hexapose::StepRefusalReason::NAMES.to_vec())?;
    m.add("CONTACT_LOAD_N", hexapose::CONTACT_LOAD)?;
    m.add("LIFTED_S", hexapose::LIFTED_S)?;
    m.add("ATTITUDE_TOLERANCE", ATTITUDE_TOLERANCE)?;
    m.add("ATTITUDE_MARGIN", ATTITUDE_MARGIN)?;
    m.add("DEFAULT_MAX_CYCLE_TIME", DEFAULT_MAX_CYCLE_TIME)?;
    Ok(())
}
