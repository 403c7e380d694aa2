//! The feet's normal loads (N) as the controller's contact input (`Controller::step_loaded`):
//! each reading checked (untrusted: a NaN, a pull, a load no foot of a walking robot carries is
//! refused and the foot's last accepted load held), the contact flags made from them, and each
//! stance foot's share of the weight (`sag::stance_forces`), which a foot that has just landed
//! must carry before the feet that hand over to it lift off and below which a stance foot is
//! pressed down.

use crate::body::MAX_LEGS;
use crate::math::ceil;
use crate::rotation::{Mat3, Vec3};
use crate::sag::stance_forces;

use super::types::{Command, LegMode, State};
use super::Controller;

/// N: a foot whose load is above this is in contact: the "loaded" of the supervisor and of the
/// terrain table, and the default of `Limits::contact_load`, the controller's
pub const CONTACT_LOAD: f64 = 1.0;

/// s: a lift-off waits for a stance foot that has lost its load (it reads no more than
/// `contact_load`, its hand-over long taken) for at most this long. Why: a landing's impulse
/// lifts its side of the body for a tick or two, and the feet handing over to that foot would
/// lift off a stance with one foot fewer; a foot that stays unloaded longer is not coming back
/// at once (pressed past where its ground was, or out of its leg's reach), and the walk goes
/// on as without the wait, so that no stop is held by it for longer than this
pub const LOST_LOAD_WAIT_S: f64 = 0.05;

/// Why a foot's load reading was not used (`State::load_rejected`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadRejection {
    /// NaN or infinite
    NotFinite,
    /// below -`slack_n` N (`Limits::contact_load`): a pull
    Negative { load_n: f64, slack_n: f64 },
    /// above `Limits::max_foot_load`
    TooLarge { load_n: f64, max_n: f64 },
}

impl LoadRejection {
    /// every `name()`
    pub const NAMES: [&'static str; 3] = ["not_finite", "negative", "too_large"];

    pub fn name(&self) -> &'static str {
        match self {
            LoadRejection::NotFinite => Self::NAMES[0],
            LoadRejection::Negative { .. } => Self::NAMES[1],
            LoadRejection::TooLarge { .. } => Self::NAMES[2],
        }
    }
}

/// A foot's load reading as the controller uses it: in [0, `max_n`] (a reading in
/// [-`slack_n`, 0) is 0: a load cell's or a current sensor's offset around zero, as large as
/// the loads' noise, `Limits::contact_load`), or why not (below, a pull the ground cannot give).
pub fn check_load(load_n: f64, slack_n: f64, max_n: f64) -> core::result::Result<f64, LoadRejection> {
    if !load_n.is_finite() {
        return Err(LoadRejection::NotFinite);
    }
    if load_n < -slack_n {
        return Err(LoadRejection::Negative { load_n, slack_n });
    }
    if load_n > max_n {
        return Err(LoadRejection::TooLarge { load_n, max_n });
    }
    Ok(load_n.max(0.0))
}

impl Controller {
    /// One control step with, optionally, each foot's normal load (`loads[i]`, N, as measured
    /// after the last step's targets; n_legs entries, else taken as none given). A reading that
    /// cannot be a load (NaN, below -`Limits::contact_load`, above `Limits::max_foot_load`) is refused and
    /// the foot's last accepted load held (`State::load_rejected`, `loads_rejected`). The
    /// contact signal of `step_sensed` is then each load above `Limits::contact_load`, and from the
    /// first step given loads (`State::weighing`): a foot that lands must carry
    /// `Limits::handover_share` of its share of the weight (`State::load_shares`) before the
    /// next lift-off (meanwhile it is pressed down at `press_speed`, to `max_search_depth`),
    /// and a stance foot below `press_share` of its share is pressed down. With `None` at
    /// every step the controller is `step`'s, to the bit.
    pub fn step_loaded(&mut self, command: &Command, measured_attitude: Option<&Mat3>, loads: Option<&[f64]>) -> &State {
        let n = self.config.robot.n_legs();
        let Some(loads) = loads.filter(|f| f.len() == n) else {
            // no reading of any foot at this step (`load_fresh`)
            self.load_fresh = [false; MAX_LEGS];
            self.state.load_rejected = None;
            return self.step_sensed(command, measured_attitude, None);
        };
        let (rejected, count) = self.accept_loads(loads);
        self.weighing = true;
        self.forget_when_lifted();
        self.update_carried();
        self.update_shares();
        self.find_no_footing();
        self.release_handovers();
        self.count_lost_loads();
        let mut flags = [false; MAX_LEGS];
        let contact = self.config.limits.contact_load;
        for i in 0..n {
            flags[i] = self.loads[i] > contact;
        }
        self.step_sensed(command, measured_attitude, Some(&flags[..n]));
        let lifted = self.lifted();
        let st = &mut self.state;
        st.weighing = true;
        st.lifted = lifted;
        st.loads = self.loads;
        st.load_shares = self.shares;
        st.handover = self.handover;
        st.load_rejected = rejected;
        st.loads_rejected += count;
        &self.state
    }

    /// The readings `loads` (n_legs) checked into `self.loads` (a refused one leaves the
    /// foot's last accepted load, and the foot not `load_fresh`); the first refused (leg, why)
    /// and how many were refused.
    pub(super) fn accept_loads(&mut self, loads: &[f64]) -> (Option<(usize, LoadRejection)>, u64) {
        let (slack_n, max_n) = (self.config.limits.contact_load, self.config.limits.max_foot_load);
        let mut first = None;
        let mut count = 0;
        for (i, &f) in loads.iter().enumerate().take(MAX_LEGS) {
            let checked = check_load(f, slack_n, max_n);
            self.load_fresh[i] = checked.is_ok();
            match checked {
                Ok(v) => self.loads[i] = v,
                Err(why) => {
                    first = first.or(Some((i, why)));
                    count += 1;
                }
            }
        }
        (first, count)
    }

    /// Each stance foot's share of the weight the feet carry now (N): the minimum-norm
    /// vertical forces (`stance_forces`) on the last step's stance contacts about the COG (the
    /// mass model's with `sag`, else the body's origin), the weight the sum of the accepted
    /// loads (so that no mass model is needed, and a robot lifted off the ground asks for no
    /// load); a pull (the COG near an edge) asks for none. Into `self.shares`.
    pub(super) fn update_shares(&mut self) {
        let n = self.config.robot.n_legs();
        let st = &self.state;
        let weight: f64 = self.loads[..n].iter().sum();
        let cog = match &self.config.sag {
            Some(s) => s.cog(&self.config.robot, &st.X_WB, &st.q[..n]),
            None => st.X_WB.position,
        };
        let mut f = [Vec3::zeros(); MAX_LEGS];
        stance_forces(&st.contacts[..n], &st.stance[..n], &cog, &Vec3::z(), weight, &mut f[..n]);
        for i in 0..n {
            self.shares[i] = f[i].z.max(0.0);
        }
    }

    /// With loads (`step_loaded`): a foot that has just landed (`handover[i]`) has taken its
    /// hand-over load, `handover_share` of its share and above `Limits::contact_load`, and held it for
    /// `Limits::handover_hold` (at least one reading), or has been pressed as deep as a stance
    /// may be (then it is taken as loaded: the wait is bounded). Only on a reading taken at this
    /// step: a refused one neither counts towards the hold nor breaks it, and releases nothing
    /// (the feet that hand over to it would lift off onto a load that may be out of date).
    pub(super) fn release_handovers(&mut self) {
        let l = &self.config.limits;
        // readings in a row that make the hold (at least one)
        let hold = ceil((l.handover_hold / self.dt) * (1.0 - 1e-9)).max(1.0) as u32;
        for i in 0..self.config.robot.n_legs() {
            let fresh = self.load_fresh[i];
            if fresh {
                let above = self.loads[i] > l.contact_load.max(l.handover_share * self.shares[i]);
                self.handover_held[i] = if above { self.handover_held[i].saturating_add(1) } else { 0 };
            }
            if !self.handover[i] {
                continue;
            }
            let done = match self.legs[i] {
                LegMode::Stance { pressed, .. } => (fresh && self.handover_held[i] >= hold) || pressed >= l.max_search_depth,
                LegMode::Swing { .. } => true,
            };
            if done {
                self.handover[i] = false;
            }
        }
    }

    /// With loads: how many readings in a row each stance foot has carried no more than
    /// `contact_load` (`lost_steps`); a refused reading neither counts nor breaks the run, a
    /// swinging foot has none.
    fn count_lost_loads(&mut self) {
        let contact = self.config.limits.contact_load;
        for i in 0..self.config.robot.n_legs() {
            if !matches!(self.legs[i], LegMode::Stance { .. }) {
                self.lost_steps[i] = 0;
            } else if self.load_fresh[i] {
                self.lost_steps[i] = if self.loads[i] <= contact { self.lost_steps[i].saturating_add(1) } else { 0 };
            }
        }
    }

    /// With loads: stance foot `i` is to be pressed down this step: it has yet to take its
    /// hand-over load, or carries less than `press_share` of its share (it has lost load it
    /// had, or never took it from its neighbours).
    #[inline]
    pub(super) fn wants_press(&self, i: usize) -> bool {
        if !self.weighing {
            return false;
        }
        let l = &self.config.limits;
        let load = self.loads[i];
        (self.handover[i] && load <= l.contact_load.max(l.handover_share * self.shares[i])) || load < l.press_share * self.shares[i]
    }

    /// With loads: stance foot `i` is to rise this step: it carries more than its share by as
    /// much as `press_share` allows below it (load > (2 - press_share) share) while another
    /// stance foot is to be pressed (`wants_press`): the load goes back to it.
    #[inline]
    pub(super) fn wants_rise(&self, i: usize) -> bool {
        if !self.weighing || self.handover[i] {
            return false;
        }
        let l = &self.config.limits;
        self.loads[i] > (2.0 - l.press_share) * self.shares[i] + l.contact_load
            && (0..self.config.robot.n_legs()).any(|j| j != i && self.state.stance[j] && (self.loads[j] <= l.contact_load || self.wants_press(j)))
    }

    /// With loads: a lift-off waits while a foot that stays down has yet to take its
    /// hand-over load (`due`: the legs due first, which hand over), or has lost the load it
    /// took: it carries no more than `contact_load`, for less than `LOST_LOAD_WAIT_S`, short
    /// of `max_search_depth` pressed (it is pressed meanwhile).
    #[inline]
    pub(super) fn handover_pending(&self, legs: &[LegMode; MAX_LEGS], due: &[f64; MAX_LEGS], first: f64) -> bool {
        let l = &self.config.limits;
        let lost_wait = LOST_LOAD_WAIT_S * (1.0 - 1e-9);
        self.weighing
            && (0..self.config.robot.n_legs()).any(|i| {
                due[i] != first
                    && match legs[i] {
                        LegMode::Stance { pressed, .. } => {
                            self.handover[i]
                                || (self.loads[i] <= l.contact_load
                                    && pressed < l.max_search_depth
                                    && f64::from(self.lost_steps[i]) * self.dt < lost_wait)
                        }
                        LegMode::Swing { .. } => false,
                    }
            })
    }
}
