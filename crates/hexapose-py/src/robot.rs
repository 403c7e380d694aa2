//! `Robot` and `RollingTracker`: the core's robot and rolling state behind numpy arrays.

use hexapose::{Correction, FootKinematics, FootShape, GroundPlane, KneeBranch, Leg, Mat3, Pose, RollingState, Vec3};
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;

use crate::convert;
use crate::errors::{to_py, to_py_at, value_error};
use crate::pose::{angles_array, PyPose};

pub fn correction(name: &str) -> PyResult<Correction> {
    Correction::ALL
        .into_iter()
        .find(|c| c.name() == name)
        .ok_or_else(|| value_error(format!("unknown correction {name:?}; expected one of none, paper, holonomic, rolling")))
}

/// (n, 3) array from rows of three.
fn rows_to_array(rows: impl ExactSizeIterator<Item = [f64; 3]>) -> Array2<f64> {
    let n = rows.len();
    let mut out = Array2::<f64>::zeros((n, 3));
    for (i, r) in rows.enumerate() {
        out[[i, 0]] = r[0];
        out[[i, 1]] = r[1];
        out[[i, 2]] = r[2];
    }
    out
}

fn vec_row(v: &Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// A robot: legs and one foot shape (see hexapose.Robot for the user-facing class).
#[pyclass(frozen, module = "hexapose._core", name = "Robot")]
pub struct PyRobot {
    pub inner: hexapose::Robot,
    pub leg_names: Vec<String>,
    /// what `solve_pose` solves for: the stance footholds (W), when given
    stance_footholds: Option<Vec<Vec3>>,
}

#[pymethods]
impl PyRobot {
    /// legs: list of (name, p_BO (3,) m, mount_yaw rad, (L1, L2, L3) m, knee "up"|"down",
    /// limits ((min, max) x 3) rad); foot_shape "point"|"sphere"|"cylinder"; foot_radius m;
    /// stance_footholds (n_legs, 3) m, W, the footholds of `solve_pose`.
    #[new]
    #[pyo3(signature = (legs, foot_shape, foot_radius, stance_footholds=None))]
    #[allow(clippy::type_complexity)]
    fn new(
        legs: Vec<(String, [f64; 3], f64, [f64; 3], String, [[f64; 2]; 3])>,
        foot_shape: &str,
        foot_radius: f64,
        stance_footholds: Option<PyReadonlyArray2<'_, f64>>,
    ) -> PyResult<Self> {
        let names: Vec<String> = legs.iter().map(|l| l.0.clone()).collect();
        let mut core_legs = Vec::with_capacity(legs.len());
        for (name, p_BO, yaw, lengths, knee, limits) in legs {
            let knee = match knee.as_str() {
                "up" => KneeBranch::Up,
                "down" => KneeBranch::Down,
                other => return Err(value_error(format!("leg {name}: knee must be \"up\" or \"down\", got {other:?}"))),
            };
            let leg = Leg::new(Vec3::from(p_BO), yaw, lengths, knee, limits).map_err(|e| to_py(e, &names))?;
            core_legs.push(leg);
        }
        let foot = match foot_shape {
            "point" => FootShape::Point,
            "sphere" => FootShape::Sphere { radius: foot_radius },
            "cylinder" => FootShape::Cylinder { radius: foot_radius },
            other => return Err(value_error(format!("unknown foot shape {other:?}; expected point, sphere or cylinder"))),
        };
        let inner = hexapose::Robot::new(&core_legs, foot).map_err(|e| to_py(e, &names))?;
        let stance_footholds =
            stance_footholds.map(|p| convert::points("stance_footholds", &p, Some(inner.n_legs()))).transpose()?;
        Ok(PyRobot { inner, leg_names: names, stance_footholds })
    }

    #[getter]
    fn n_legs(&self) -> usize {
        self.inner.n_legs()
    }

    #[getter]
    fn foot_radius(&self) -> f64 {
        self.inner.foot().radius()
    }

    /// Foothold targets in each leg frame, (n_legs, 3) m (paper eqs. 20-23).
    fn leg_targets<'py>(
        &self,
        py: Python<'py>,
        position: PyReadonlyArray1<'py, f64>,
        rotation: PyReadonlyArray2<'py, f64>,
        footholds: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.inner.n_legs();
        let X_WB = convert::pose(&position, &rotation)?;
        let p_WF = convert::points("footholds", &footholds, Some(n))?;
        let mut out = vec![Vec3::zeros(); n];
        self.inner.leg_targets(&X_WB, &p_WF, &mut out).map_err(|e| to_py(e, &self.leg_names))?;
        Ok(rows_to_array(out.iter().map(vec_row)).into_pyarray(py))
    }

    /// Joint angles (n_legs, 3) rad at one pose, stateless corrections only.
    #[allow(clippy::too_many_arguments)]
    fn solve<'py>(
        &self,
        py: Python<'py>,
        position: PyReadonlyArray1<'py, f64>,
        rotation: PyReadonlyArray2<'py, f64>,
        footholds: PyReadonlyArray2<'py, f64>,
        plane_points: PyReadonlyArray2<'py, f64>,
        plane_normals: PyReadonlyArray2<'py, f64>,
        correction: &str,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.inner.n_legs();
        let X_WB = convert::pose(&position, &rotation)?;
        let p_WF = convert::points("footholds", &footholds, Some(n))?;
        let planes = convert::planes(&plane_points, &plane_normals, n, &self.leg_names)?;
        let mut q = [[0.0; 3]; hexapose::MAX_LEGS];
        self.inner
            .solve(&X_WB, &p_WF, &planes, self::correction(correction)?, &mut q[..n])
            .map_err(|e| to_py(e, &self.leg_names))?;
        Ok(rows_to_array(q[..n].iter().copied()).into_pyarray(py))
    }

    /// Joint angles (n_legs, 3) rad at one `Pose`, on the stance footholds and flat ground
    /// z = 0 under every foot, stateless corrections only: `solve` without the conversions
    /// of its arguments, for a call per control step.
    fn solve_pose<'py>(&self, py: Python<'py>, pose: &PyPose, correction: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.inner.n_legs();
        let p_WF = self
            .stance_footholds
            .as_deref()
            .ok_or_else(|| value_error("solve_pose needs the robot's stance_footholds".to_string()))?;
        let planes = [GroundPlane::FLAT; hexapose::MAX_LEGS];
        let mut q = [[0.0; 3]; hexapose::MAX_LEGS];
        self.inner
            .solve(&pose.pose, p_WF, &planes[..n], self::correction(correction)?, &mut q[..n])
            .map_err(|e| to_py(e, &self.leg_names))?;
        Ok(angles_array(py, &q[..n]))
    }

    /// Joint angles (N, n_legs, 3) rad along poses (N, 3) + (N, 3, 3), any correction; the loop
    /// runs in Rust without the GIL. With "rolling" the feet touch the footholds at pose 0.
    /// times: (N,) s of the poses, or None; an error names the pose it happened at, and its
    /// time when given.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (positions, rotations, footholds, plane_points, plane_normals, correction, times=None))]
    fn solve_path<'py>(
        &self,
        py: Python<'py>,
        positions: PyReadonlyArray2<'py, f64>,
        rotations: PyReadonlyArray3<'py, f64>,
        footholds: PyReadonlyArray2<'py, f64>,
        plane_points: PyReadonlyArray2<'py, f64>,
        plane_normals: PyReadonlyArray2<'py, f64>,
        correction: &str,
        times: Option<PyReadonlyArray1<'py, f64>>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let n = self.inner.n_legs();
        let poses = convert::poses(positions.as_array(), rotations.as_array())?;
        let times: Option<Vec<f64>> = times.map(|t| t.as_array().to_vec());
        if let Some(t) = &times {
            if t.len() != poses.len() {
                return Err(crate::errors::shape_error(format!(
                    "times must have shape ({},), one per pose, got ({},)",
                    poses.len(),
                    t.len()
                )));
            }
        }
        let p_WF = convert::points("footholds", &footholds, Some(n))?;
        let planes = convert::planes(&plane_points, &plane_normals, n, &self.leg_names)?;
        let correction = self::correction(correction)?;
        let robot = &self.inner;
        let mut q = vec![[0.0; 3]; poses.len() * n];
        py.detach(|| robot.solve_path_steps(poses.iter().copied(), &p_WF, &planes, correction, &mut q)).map_err(|e| {
            let k = e.step.min(poses.len().saturating_sub(1));
            match poses.get(k) {
                Some(pose) => to_py_at(e.error, &self.leg_names, e.step, times.as_ref().map(|t| t[k]), pose),
                None => to_py(e.error, &self.leg_names),
            }
        })?;
        let flat: Vec<f64> = q.iter().flatten().copied().collect();
        let out = Array3::from_shape_vec((poses.len(), n, 3), flat).expect("shape matches the solve output");
        Ok(out.into_pyarray(py))
    }

    /// The sag feed-forward of a joint path (docs/controller.md, "Sag compensation"): for each
    /// sample, the deflection (rad) the servos will sag by under the robot's weight on the
    /// stance feet, on flat ground z = 0 with gravity along -z (`SagModel::deflections`; each
    /// stance foot's contact is its foot's lowest point). positions (N, 3) m, rotations
    /// (N, 3, 3), q (N, n_legs, 3) rad, stance (N, n_legs) bool; sag: (body kg, (coxa, femur,
    /// tibia, foot) kg, (coxa, femur, tibia) N m/rad, gravity m/s^2). Returns (N, n_legs, 3).
    /// handover (s, with times (N,) s increasing): each foot's share of the load ramps over
    /// that time centred on its touchdowns and lift-offs (`load_share::handover_share`,
    /// `SagModel::deflections_shared`); 0: the stance flags as they are, to the bit.
    #[pyo3(signature = (positions, rotations, q, stance, sag, times=None, handover=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn sag_deflections<'py>(
        &self,
        py: Python<'py>,
        positions: PyReadonlyArray2<'py, f64>,
        rotations: PyReadonlyArray3<'py, f64>,
        q: PyReadonlyArray3<'py, f64>,
        stance: PyReadonlyArray2<'py, bool>,
        sag: (f64, [f64; 4], [f64; 3], f64),
        times: Option<PyReadonlyArray1<'py, f64>>,
        handover: f64,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let n = self.inner.n_legs();
        let model = hexapose::SagModel::new(sag.0, sag.1, sag.2, sag.3).map_err(|e| to_py(e, &self.leg_names))?;
        let (p, r, q, st) = (positions.as_array(), rotations.as_array(), q.as_array(), stance.as_array());
        let samples = p.shape()[0];
        if p.shape() != [samples, 3] || r.shape() != [samples, 3, 3] || q.shape() != [samples, n, 3] || st.shape() != [samples, n] {
            return Err(value_error(format!(
                "sag_deflections takes positions (N, 3), rotations (N, 3, 3), q (N, {n}, 3), stance (N, {n}); got {:?}, {:?}, {:?}, {:?}",
                p.shape(),
                r.shape(),
                q.shape(),
                st.shape()
            )));
        }
        if !(handover.is_finite() && handover >= 0.0) {
            return Err(value_error(format!("sag_deflections: handover {handover} s must be finite and >= 0")));
        }
        // each foot's signed margin from its nearest touchdown or lift-off, for the shares
        let margins = if handover > 0.0 {
            let t = times.ok_or_else(|| value_error("sag_deflections: a handover needs the samples' times".to_string()))?;
            let t = t.as_array();
            let t: Vec<f64> = t.iter().copied().collect();
            if t.len() != samples || t.iter().any(|x| !x.is_finite()) || t.windows(2).any(|w| !(w[1] > w[0])) {
                return Err(value_error(format!(
                    "sag_deflections: times must be ({samples},), finite and increasing; got {} values",
                    t.len()
                )));
            }
            let mut m = vec![0.0; samples * n];
            let mut column = vec![false; samples];
            let mut out_column = vec![0.0; samples];
            for i in 0..n {
                for k in 0..samples {
                    column[k] = st[[k, i]];
                }
                hexapose::load_share::stance_margins(&t, &column, &mut out_column);
                for k in 0..samples {
                    m[k * n + i] = out_column[k];
                }
            }
            Some(m)
        } else {
            None
        };
        let mut share = [0.0; hexapose::MAX_LEGS];
        let radius = self.inner.foot().radius();
        let mut out = Array3::<f64>::zeros((samples, n, 3));
        let mut qk = [[0.0; 3]; hexapose::MAX_LEGS];
        let mut contacts = [Vec3::zeros(); hexapose::MAX_LEGS];
        let mut down = [false; hexapose::MAX_LEGS];
        let mut f = [Vec3::zeros(); hexapose::MAX_LEGS];
        let mut dq = [[0.0; 3]; hexapose::MAX_LEGS];
        for k in 0..samples {
            let rotation = Mat3::from_fn(|a, b| r[[k, a, b]]);
            let X_WB = Pose::new(rotation, Vec3::new(p[[k, 0]], p[[k, 1]], p[[k, 2]]));
            if !X_WB.is_finite() {
                return Err(value_error(format!("sag_deflections: the pose of sample {k} is not finite")));
            }
            for (i, leg) in self.inner.legs().iter().enumerate() {
                qk[i] = [q[[k, i, 0]], q[[k, i, 1]], q[[k, i, 2]]];
                down[i] = st[[k, i]];
                let centre = X_WB.transform_point(&(leg.R_BL * leg.point_on_tibia(&qk[i], leg.tibia_length - radius) + leg.p_BO));
                contacts[i] = centre - Vec3::z() * radius;
            }
            match &margins {
                Some(m) => {
                    for i in 0..n {
                        share[i] = hexapose::load_share::handover_share(m[k * n + i], handover);
                    }
                    model.deflections_shared(&self.inner, &X_WB, &qk[..n], &contacts[..n], &share[..n], &Vec3::z(), &mut f[..n], &mut dq[..n]);
                }
                None => model.deflections(&self.inner, &X_WB, &qk[..n], &contacts[..n], &down[..n], &Vec3::z(), &mut f[..n], &mut dq[..n]),
            }
            for i in 0..n {
                for j in 0..3 {
                    out[[k, i, j]] = dq[i][j];
                }
            }
        }
        Ok(out.into_pyarray(py))
    }

    /// The ground's force on each foot (N, W) read back from its servos' torques
    /// (`SagModel::contact_force`, the inverse of the sag model's torques): rotation (3, 3) the
    /// body's attitude R_WB (gravity along -z of W), q (n_legs, 3) rad, tau (n_legs, 3) N m the
    /// torque each servo exerts; sag as `sag_deflections`' (the masses, the gravity). Returns
    /// (n_legs, 3); a leg at a singularity, or with a torque or angle not finite, reads NaN.
    /// With qdd (n_legs, 3) rad/s^2, the joints' accelerations, each torque is first taken less
    /// its rotor's, `armature` (kg m^2) times qdd (`hexapose::rotor_torques_removed`); a NaN
    /// acceleration reads NaN too.
    #[pyo3(signature = (rotation, q, tau, sag, qdd=None, armature=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn foot_forces<'py>(
        &self,
        py: Python<'py>,
        rotation: PyReadonlyArray2<'py, f64>,
        q: PyReadonlyArray2<'py, f64>,
        tau: PyReadonlyArray2<'py, f64>,
        sag: (f64, [f64; 4], [f64; 3], f64),
        qdd: Option<PyReadonlyArray2<'py, f64>>,
        armature: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.inner.n_legs();
        let model = hexapose::SagModel::new(sag.0, sag.1, sag.2, sag.3).map_err(|e| to_py(e, &self.leg_names))?;
        let (r, q, tau) = (rotation.as_array(), q.as_array(), tau.as_array());
        if r.shape() != [3, 3] || q.shape() != [n, 3] || tau.shape() != [n, 3] {
            return Err(value_error(format!(
                "foot_forces takes rotation (3, 3), q ({n}, 3), tau ({n}, 3); got {:?}, {:?}, {:?}",
                r.shape(),
                q.shape(),
                tau.shape()
            )));
        }
        let R_WB = Mat3::from_fn(|a, b| r[[a, b]]);
        if !R_WB.iter().all(|x| x.is_finite()) {
            return Err(value_error("foot_forces: the attitude is not finite".to_string()));
        }
        let qdd = qdd.as_ref().map(|a| a.as_array());
        if let Some(a) = &qdd {
            if a.shape() != [n, 3] {
                return Err(value_error(format!("foot_forces takes qdd ({n}, 3); got {:?}", a.shape())));
            }
        }
        if !(armature.is_finite() && armature >= 0.0) {
            return Err(value_error(format!("foot_forces: armature must be >= 0 kg m^2, got {armature}")));
        }
        let radius = self.inner.foot().radius();
        let mut out = Array2::<f64>::from_elem((n, 3), f64::NAN);
        for (i, leg) in self.inner.legs().iter().enumerate() {
            let qi = [q[[i, 0]], q[[i, 1]], q[[i, 2]]];
            let mut ti = [tau[[i, 0]], tau[[i, 1]], tau[[i, 2]]];
            if let Some(a) = &qdd {
                ti = hexapose::rotor_torques_removed(&ti, &[a[[i, 0]], a[[i, 1]], a[[i, 2]]], armature);
            }
            if !qi.iter().chain(ti.iter()).all(|x| x.is_finite()) {
                continue;
            }
            if let Some(f) = model.contact_force(leg, &R_WB, &qi, &ti, &Vec3::z(), radius) {
                for c in 0..3 {
                    out[[i, c]] = f[c];
                }
            }
        }
        Ok(out.into_pyarray(py))
    }

    /// Forward kinematics at a pose: (tips, centres, contacts) (n_legs, 3) m and tibia
    /// rotations (n_legs, 3, 3), all in W.
    #[allow(clippy::type_complexity)]
    fn forward<'py>(
        &self,
        py: Python<'py>,
        position: PyReadonlyArray1<'py, f64>,
        rotation: PyReadonlyArray2<'py, f64>,
        q: PyReadonlyArray2<'py, f64>,
        plane_points: PyReadonlyArray2<'py, f64>,
        plane_normals: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>, Bound<'py, PyArray3<f64>>)> {
        let n = self.inner.n_legs();
        let X_WB = convert::pose(&position, &rotation)?;
        let q = convert::joint_angles("q", &q, n)?;
        let planes = convert::planes(&plane_points, &plane_normals, n, &self.leg_names)?;
        let blank = FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() };
        let mut fk = vec![blank; n];
        self.inner.forward(&X_WB, &q, &planes, &mut fk).map_err(|e| to_py(e, &self.leg_names))?;
        let mut rotations = Array3::<f64>::zeros((n, 3, 3));
        for (i, f) in fk.iter().enumerate() {
            for r in 0..3 {
                for c in 0..3 {
                    rotations[[i, r, c]] = f.R_WT[(r, c)];
                }
            }
        }
        Ok((
            rows_to_array(fk.iter().map(|f| vec_row(&f.p_WT))).into_pyarray(py),
            rows_to_array(fk.iter().map(|f| vec_row(&f.p_WC))).into_pyarray(py),
            rows_to_array(fk.iter().map(|f| vec_row(&f.p_WA))).into_pyarray(py),
            rotations.into_pyarray(py),
        ))
    }
}

/// The rolling correction's state, stepped once per control step.
#[pyclass(module = "hexapose._core", name = "RollingTracker")]
pub struct PyRollingTracker {
    robot: hexapose::Robot,
    leg_names: Vec<String>,
    state: RollingState,
}

#[pymethods]
impl PyRollingTracker {
    #[new]
    fn new(
        robot: &PyRobot,
        position: PyReadonlyArray1<'_, f64>,
        rotation: PyReadonlyArray2<'_, f64>,
        footholds: PyReadonlyArray2<'_, f64>,
        plane_points: PyReadonlyArray2<'_, f64>,
        plane_normals: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Self> {
        let n = robot.inner.n_legs();
        let X_WB = convert::pose(&position, &rotation)?;
        let p_WF = convert::points("footholds", &footholds, Some(n))?;
        let planes = convert::planes(&plane_points, &plane_normals, n, &robot.leg_names)?;
        let state = RollingState::new(&robot.inner, &X_WB, &p_WF, &planes).map_err(|e| to_py(e, &robot.leg_names))?;
        Ok(PyRollingTracker { robot: robot.inner, leg_names: robot.leg_names.clone(), state })
    }

    /// Advance to the pose; joint angles (n_legs, 3) rad. On error the state is unchanged.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        position: PyReadonlyArray1<'py, f64>,
        rotation: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let X_WB: Pose = convert::pose(&position, &rotation)?;
        let n = self.robot.n_legs();
        let mut q = [[0.0; 3]; hexapose::MAX_LEGS];
        self.state.step(&self.robot, &X_WB, &mut q[..n]).map_err(|e| to_py(e, &self.leg_names))?;
        Ok(rows_to_array(q[..n].iter().copied()).into_pyarray(py))
    }

    /// `step` at a `Pose`, without converting arrays.
    fn step_pose<'py>(&mut self, py: Python<'py>, pose: &PyPose) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.robot.n_legs();
        let mut q = [[0.0; 3]; hexapose::MAX_LEGS];
        self.state.step(&self.robot, &pose.pose, &mut q[..n]).map_err(|e| to_py(e, &self.leg_names))?;
        Ok(angles_array(py, &q[..n]))
    }

    /// Current contact points (n_legs, 3) m, W.
    #[getter]
    fn contacts<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows_to_array(self.state.contacts().iter().map(|c| vec_row(&c.p_WA))).into_pyarray(py)
    }

    /// Current foot centres (n_legs, 3) m, W.
    #[getter]
    fn centres<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows_to_array(self.state.contacts().iter().map(|c| vec_row(&c.p_WC))).into_pyarray(py)
    }

    /// Joint angles of the last step (n_legs, 3) rad.
    #[getter]
    fn joint_angles<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows_to_array(self.state.contacts().iter().map(|c| c.q)).into_pyarray(py)
    }
}
