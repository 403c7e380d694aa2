//! `ControllerState` and `LevellingState`: the core's `State` after a step, behind
//! `hexapose.ControllerState` (`Controller.state`), copied whole from the core's fixed-size
//! state; its arrays and plain values are built only when Python reads them.

use hexapose::{AttitudeRejection, LevellingState, LoadRejection, State, StepRefusalReason, ATTITUDE_MARGIN, ATTITUDE_TOLERANCE};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::pose::{angles_array, PyPose};

/// The controller's state at one step (see hexapose.ControllerState).
#[pyclass(frozen, module = "hexapose._core", name = "ControllerState")]
pub struct PyControllerState {
    pub(crate) state: State,
}

fn rows<'py>(py: Python<'py>, r: impl ExactSizeIterator<Item = [f64; 3]>) -> Bound<'py, PyArray2<f64>> {
    let v: Vec<[f64; 3]> = r.collect();
    angles_array(py, &v)
}

#[pymethods]
impl PyControllerState {
    /// s since the start
    #[getter]
    fn time(&self) -> f64 {
        self.state.time
    }

    /// the body in W
    #[getter]
    fn pose(&self) -> PyPose {
        PyPose::new(self.state.X_WB)
    }

    /// (n_legs,) bool: the leg is on the ground
    #[getter]
    fn in_stance<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_slice(py, &self.state.stance[..self.state.n_legs()])
    }

    /// (n_legs, 3) m, W: each foot's reference point (the contact on the ground; in the air
    /// the swing path's point)
    #[getter]
    fn contacts<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows(py, self.state.contacts[..self.state.n_legs()].iter().map(|c| [c.x, c.y, c.z]))
    }

    /// m: the COG's ground projection inside the support polygon (negative: outside)
    #[getter]
    fn margin(&self) -> f64 {
        self.state.margin
    }

    /// what was clamped at the step, by name (empty when the command was feasible)
    #[getter]
    fn clamped<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.state.clamps.names())
    }

    /// the clamp flags as a bit set (bit order: `CLAMP_NAMES`)
    #[getter]
    fn clamp_bits(&self) -> u16 {
        self.state.clamps.0
    }

    /// (n_legs, 3) rad: the joint angles of the step
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        angles_array(py, self.state.joints())
    }

    /// (n_legs, 3) rad: the joint targets sent (`step`'s result): `joints`, plus the sag
    /// feed-forward when it is on
    #[getter]
    fn joint_commands<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        angles_array(py, self.state.joint_commands())
    }

    /// the body velocity in H after the filter and the clamps: (forward m/s, sideways m/s, turn rad/s)
    #[getter]
    fn velocity(&self) -> (f64, f64, f64) {
        let t = self.state.twist;
        (t.forward, t.sideways, t.turn)
    }

    /// the body in H, sway included: (x m, y m, height m, roll, pitch, yaw rad)
    #[getter]
    fn posture(&self) -> (f64, f64, f64, f64, f64, f64) {
        let p = self.state.posture;
        (p.x, p.y, p.height, p.roll, p.pitch, p.yaw)
    }

    /// the heading frame in W: (x m, y m, heading rad)
    #[getter]
    fn heading(&self) -> (f64, f64, f64) {
        let h = self.state.heading;
        (h[0], h[1], h[2])
    }

    /// the gait cycle fraction in [0, 1)
    #[getter]
    fn phase(&self) -> f64 {
        self.state.phase
    }

    /// the phase clock runs (false: standing, every foot down)
    #[getter]
    fn walking(&self) -> bool {
        self.state.walking
    }

    /// s, the cycle in use
    #[getter]
    fn cycle_time(&self) -> f64 {
        self.state.cycle_time
    }

    /// the share of the step done: (body motion, phase, posture), 1 unless clamped
    #[getter]
    fn progress(&self) -> (f64, f64, f64) {
        let p = self.state.progress;
        (p[0], p[1], p[2])
    }

    /// (n_support, 2) m, W: the support polygon, counter-clockwise
    #[getter]
    fn support<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let s = self.state.support_polygon();
        let a = PyArray2::<f64>::zeros(py, [s.len(), 2], false);
        {
            let mut w = a.readwrite();
            let mut v = w.as_array_mut();
            for (k, p) in s.iter().enumerate() {
                v[[k, 0]] = p[0];
                v[[k, 1]] = p[1];
            }
        }
        a
    }

    /// the controller has been given the feet's contact signal (touchdowns found from it,
    /// per-foot ground heights)
    #[getter]
    fn sensing(&self) -> bool {
        self.state.sensing
    }

    /// (n_legs,) bool: a foot past its planned touchdown searching down for the ground
    #[getter]
    fn searching<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_slice(py, &self.state.searching[..self.state.n_legs()])
    }

    /// m, W's z of the ground under the body (0 without the contact signal)
    #[getter]
    fn ground_height(&self) -> f64 {
        self.state.ground_height
    }

    /// what the levelling law did at the step (see hexapose.LevellingState)
    #[getter]
    fn levelling(&self) -> PyLevellingState {
        PyLevellingState { state: self.state.levelling }
    }

    /// why the step's measured attitude was not acted on, by name ("not_finite",
    /// "not_rotation", "mirror", "implausible"), or None (none came, or it passed)
    #[getter]
    fn attitude_rejected(&self) -> Option<&'static str> {
        self.state.attitude_rejected.map(|r| r.name())
    }

    /// the same in words, with the numbers, or None
    #[getter]
    fn attitude_rejected_reason(&self) -> Option<String> {
        self.state.attitude_rejected.map(|r| match r {
            AttitudeRejection::NotFinite => "a NaN or infinite entry".to_string(),
            AttitudeRejection::NotRotation { deviation } => format!(
                "not a rotation: |R^T R - I| reaches {deviation:.3e}, above the tolerance {ATTITUDE_TOLERANCE:e}"
            ),
            AttitudeRejection::Mirror { det } => format!("a mirror: det R = {det:.4}, a rotation's is +1"),
            AttitudeRejection::Implausible { tilt_rad, bound_rad } => format!(
                "the body tilted {:.1} deg from up, beyond the {:.1} deg it can be at standing on its feet (the commanded tilt + the levelling's bound + {:.0} deg)",
                tilt_rad.to_degrees(),
                bound_rad.to_degrees(),
                ATTITUDE_MARGIN.to_degrees()
            ),
        })
    }

    /// the controller has been given the feet's loads (hand-overs by force)
    #[getter]
    fn weighing(&self) -> bool {
        self.state.weighing
    }

    /// (n_legs,) N: each foot's load as used at the step (a refused reading: the last accepted)
    #[getter]
    fn loads<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.state.loads[..self.state.n_legs()])
    }

    /// (n_legs,) N: each stance foot's share of the weight the feet carry (0 in the air)
    #[getter]
    fn load_shares<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.state.load_shares[..self.state.n_legs()])
    }

    /// (n_legs,) bool: a foot that landed and has yet to take its hand-over load
    #[getter]
    fn handover<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_slice(py, &self.state.handover[..self.state.n_legs()])
    }

    /// with the loads: no foot has carried a load for `LIFTED_S` (0.25 s): the robot is off
    /// the ground, and the ground its feet found and the edge it saw are forgotten
    #[getter]
    fn lifted(&self) -> bool {
        self.state.lifted
    }

    /// why the step's first refused load reading was refused, by name ("not_finite",
    /// "negative", "too_large"), or None (none came, or all passed)
    #[getter]
    fn load_rejected(&self) -> Option<&'static str> {
        self.state.load_rejected.map(|(_, r)| r.name())
    }

    /// the same in words, with the leg and the numbers, or None
    #[getter]
    fn load_rejected_reason(&self) -> Option<String> {
        self.state.load_rejected.map(|(i, r)| match r {
            LoadRejection::NotFinite => format!("leg {i}: a NaN or infinite load"),
            LoadRejection::Negative { load_n, slack_n } => format!("leg {i}: a load of {load_n:.3} N, a pull (accepted from -{slack_n} N)"),
            LoadRejection::TooLarge { load_n, max_n } => format!("leg {i}: a load of {load_n:.1} N, above the {max_n:.1} N bound (max_foot_load)"),
        })
    }

    /// how many load readings were refused since the start
    #[getter]
    fn loads_rejected(&self) -> u64 {
        self.state.loads_rejected
    }

    /// rad: with the contact signal and a measured attitude, the body's measured heading less
    /// the commanded one, which the walk's turn takes back (docs/controller.md, "The heading
    /// held"); 0 before
    #[getter]
    fn heading_error(&self) -> f64 {
        self.state.heading_error
    }

    /// with the contact signal, why the walk was stopped before a step the legs cannot take,
    /// by name ("too_high": ground met above what the swing can rise to, "too_deep": no ground
    /// within the search's reach), or None; held until the command walks away from it
    #[getter]
    fn step_refused(&self) -> Option<&'static str> {
        self.state.step_refused.map(|r| r.reason.name())
    }

    /// the same in words, with the leg, the time and the numbers, or None
    #[getter]
    fn step_refused_reason(&self) -> Option<String> {
        self.state.step_refused.map(|r| {
            let what = match r.reason {
                StepRefusalReason::TooHigh { height_m, limit_m } => format!(
                    "met ground it cannot step onto: its swing would rise {:.1} cm above where it lifted off, above the {:.1} cm it may (max_step_height)",
                    100.0 * height_m,
                    100.0 * limit_m
                ),
                StepRefusalReason::NoFooting { load_n, needed_n, pressed_m } => format!(
                    "landed and was pressed {:.1} cm (max_search_depth) carrying {load_n:.1} N, short of its {needed_n:.1} N hand-over load: no ground it can stand on",
                    100.0 * pressed_m
                ),
                StepRefusalReason::TooDeep { depth_m, limit_m } => format!(
                    "found no ground within the search's {:.1} cm (max_search_depth) below its foothold ({:.1} cm {} where it lifted off)",
                    100.0 * limit_m,
                    100.0 * depth_m.abs(),
                    if depth_m >= 0.0 { "below" } else { "above" }
                ),
            };
            format!("leg {} at {:.2} s {what}: the walk towards it is refused until the command walks away from it", r.leg, r.time_s)
        })
    }

    /// the refused step as (leg, x, y, z in W where the foot met it, refused direction x, y in
    /// W), or None
    #[getter]
    fn step_refused_at(&self) -> Option<(usize, f64, f64, f64, f64, f64)> {
        self.state.step_refused.map(|r| (r.leg, r.at_W.x, r.at_W.y, r.at_W.z, r.direction_W[0], r.direction_W[1]))
    }

    /// s: how long in a row the steps of a walk have done none of it (the body's motion and
    /// the phase both held by the back-off); 0: this step walked, or the robot stands. Longer
    /// than a tick or two: the controller cannot go on (a drive's `stalled` stop)
    #[getter]
    fn stalled_s(&self) -> f64 {
        self.state.stalled_s
    }

    /// why, while `stalled_s` > 0: the first failure of the step held, in words (a joint's
    /// speed, a leg's reach, ...), or None
    #[getter]
    fn stalled_reason(&self) -> Option<String> {
        self.state.stalled_by.map(|e| e.to_string())
    }

    /// how many measured attitudes were not acted on since the start
    #[getter]
    fn attitudes_rejected(&self) -> u64 {
        self.state.attitudes_rejected
    }

    /// the measured attitude given to the step (3, 3) R_WB, or None
    #[getter]
    fn measured_attitude<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        self.state.measured_attitude.map(|m| {
            let rows: Vec<[f64; 3]> = (0..3).map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]]).collect();
            angles_array(py, &rows)
        })
    }
}

/// The levelling law's state at one step (`hexapose::LevellingState`, docs/controller.md):
/// plain Python values, angles in rad, axes (roll, pitch, yaw).
#[pyclass(frozen, module = "hexapose._core", name = "LevellingState")]
pub struct PyLevellingState {
    pub(crate) state: LevellingState,
}

#[pymethods]
impl PyLevellingState {
    /// the law runs (the controller levels)
    #[getter]
    fn enabled(&self) -> bool {
        self.state.enabled
    }

    /// a measured attitude came with this step (false: the last correction is held)
    #[getter]
    fn measured(&self) -> bool {
        self.state.measured
    }

    /// rad (roll, pitch, yaw): the commanded attitude with respect to gravity less the
    /// measured one, at the last measurement (yaw 0 unless the heading is levelled)
    #[getter]
    fn error(&self) -> (f64, f64, f64) {
        let e = self.state.error;
        (e[0], e[1], e[2])
    }

    /// rad (roll, pitch, yaw): the integrator
    #[getter]
    fn integral(&self) -> (f64, f64, f64) {
        let i = self.state.integral;
        (i[0], i[1], i[2])
    }

    /// rad (roll, pitch, yaw) added to the commanded attitude before the posture filter
    #[getter]
    fn correction(&self) -> (f64, f64, f64) {
        let c = self.state.correction;
        (c[0], c[1], c[2])
    }

    /// (roll, pitch, yaw): the correction was held at a bound or the posture did not follow
    /// it (the integrator stood still)
    #[getter]
    fn limited(&self) -> (bool, bool, bool) {
        let l = self.state.limited;
        (l[0], l[1], l[2])
    }

    /// the estimated up (against gravity) in W, a unit (x, y, z): (0, 0, 1) on level ground
    #[getter]
    fn up(&self) -> (f64, f64, f64) {
        let u = self.state.up;
        (u.x, u.y, u.z)
    }

    /// rad (roll, pitch, yaw 0): the plane fitted to the feet's last contacts relative to the
    /// heading frame (with the contact signal; else zeros): the correction's bounds hold about it
    #[getter]
    fn anchor(&self) -> (f64, f64, f64) {
        let a = self.state.anchor;
        (a[0], a[1], a[2])
    }

    /// rad (roll, pitch, yaw): the correction less the anchor, the body's tilt relative to the
    /// ground its feet stand on (on a ramp about its slope); its size bound is max_correction
    #[getter]
    fn relative(&self) -> (f64, f64, f64) {
        let r = self.state.relative();
        (r[0], r[1], r[2])
    }

    fn __repr__(&self) -> String {
        let s = &self.state;
        let py = |b: bool| if b { "True" } else { "False" };
        format!(
            "LevellingState(enabled={}, measured={}, error=({:.4}, {:.4}, {:.4}) rad, correction=({:.4}, {:.4}, {:.4}) rad, limited=({}, {}, {}))",
            py(s.enabled),
            py(s.measured),
            s.error[0], s.error[1], s.error[2], s.correction[0], s.correction[1], s.correction[2],
            py(s.limited[0]), py(s.limited[1]), py(s.limited[2]),
        )
    }
}
