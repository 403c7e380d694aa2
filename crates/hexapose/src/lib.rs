//! hexapose core: position-posture kinematics of multilegged robots whose round feet roll on
//! the ground.
//!
//! Body pose -> foothold targets in each leg frame (paper eqs. 20-23) -> joint angles by
//! inverse kinematics with a foot correction (`none`, `paper`, `holonomic`, `rolling`; paper
//! eqs. 1-19 and docs/math.md section 4). No I/O, no allocation in the per-step path, and
//! `no_std` without the default `std` feature (float functions then come from libm).
//!
//! Units are SI (m, rad, s). Frames: W world (z up), B body (x forward, y left, z up, origin at
//! the COG), L leg root frame, T tibia frame; names such as `p_WF` (point F in W) and `R_WB`
//! (rotation of B in W) follow docs/conventions.md.
#![cfg_attr(not(feature = "std"), no_std)]
#![allow(non_snake_case)] // frame names: p_WF, R_WB, X_WB

pub mod body;
pub mod controller;
pub mod error;
pub mod foot;
pub mod gait;
pub mod leg;
pub mod levelling;
mod math;
pub mod pose;
pub mod reach;
pub mod rotation;
pub mod load_share;
pub mod sag;
pub mod support;
pub mod swing;
pub mod trajectory;
pub mod walk;

pub use body::{FootKinematics, Robot, RollingState, MAX_LEGS, MAX_ROLLING_STEP_M, MAX_ROLLING_STEP_RAD};
pub use controller::{
    check_attitude, check_load, AttitudeRejection, BodyPosture, Clamps, Command, Controller, ControllerConfig, Limits, LoadRejection, State, StepRefusal, StepRefusalReason, Twist,
    ATTITUDE_MARGIN,
    CONTACT_LOAD, LANDING_BAND, LIFTED_S, LOST_LOAD_WAIT_S, SLOW_LANDING_BAND,
    ATTITUDE_TOLERANCE, DEFAULT_MAX_CYCLE_TIME, DEFAULT_MAX_HEADING_HOLD_RATE, DEFAULT_MAX_JOINT_SPEED, MAX_LANDING_SHARE, MIN_COXA_CLEARANCE,
};
pub use error::{Error, Joint, Result, StepError};
pub use gait::{GaitKind, GaitPattern};
pub use foot::{Convergence, Correction, FootContact, FootShape, GroundPlane, LegPlacement};
pub use leg::{JointAngles, KneeBranch, Leg};
pub use levelling::{Levelling, LevellingState};
pub use math::wrap_angle;
pub use pose::Pose;
pub use rotation::{EulerConvention, Mat3, Vec3};
pub use sag::{rotor_torques_removed, SagModel, STANDARD_GRAVITY};
pub use trajectory::{PosePath, Profile, RotationInterp, SampleTimes, MAX_SAMPLES};
pub use walk::{Posture, StancePhase, VelocityChange, WalkOut, WalkSpec};
