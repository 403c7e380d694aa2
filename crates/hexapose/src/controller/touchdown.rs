//! Touchdown sensing with the feet's contact signal (`Controller::step_sensed`): a swinging
//! foot lands where it is loaded, or searches down past its planned touchdown; an unloaded
//! stance foot is pressed down; the ground plane under each foot and under the body. With the
//! feet's loads (`loads`): pressed towards their share, an overloaded one rising, a swing
//! that meets a step's face rising from there (`Controller::raise`), and one whose leg is
//! caught on an edge rising clear of it and landing beyond (`caught`).

use crate::body::MAX_LEGS;
use crate::foot::GroundPlane;
use crate::math::ceil;
use crate::pose::Pose;
use crate::rotation::Vec3;
use crate::swing::{swing_point_back, swing_point_climbing, swing_point_landing, swing_point_over, swing_point_vertical, swing_profile, vertical_landing_end_speed};

use super::backoff::{cause, Infeasible};
use super::caught::CAUGHT_ADVANCE;
use super::faces::{face_swing_point, FACE_BACK};
use super::footholds::foothold_height;
use super::legs::contact_point;
use super::refusal::{StepRefusal, StepRefusalReason};
use super::shaping::Follower;
use super::types::{ByFace, LegMode};
use super::Controller;

/// m: with the contact signal, the last part of a swing's descent above its foothold that
/// the foot goes slowly (`swing_point_landing`), where it may meet the ground: the 9 mm by
/// which a first step onto a 10 deg ramp meets it early, with a margin; ground met higher past
/// the swing's peak is met in its fast descent (and more than this above the lift-off, before
/// it, is a step's face). With the feet's loads and a `landing_share`: `SLOW_LANDING_BAND`
pub const LANDING_BAND: f64 = 0.012;

/// m: `LANDING_BAND` where the feet land slowly (`Controller::lands_slowly`: the feet's loads
/// and a `landing_share`, the default with loads), for the landing's path and the faces alike
/// (`Controller::landing_band`). 12 mm until session 17; 15 since: the first feet onto a 15 deg
/// ramp meet it up to a stride's rise early (the tripod's rear foot 15.8 mm, 5.9 cm past the
/// bend), and the terrain table met the 25 ms hand-over on 44 of 66 cells at each of three
/// phases of the new ground and three loaded feet on 25 (12 mm: 35 and 18; docs/controller.md,
/// "A taller landing band")
pub const SLOW_LANDING_BAND: f64 = 0.015;

/// m: with the feet's loads, a swinging foot loaded past its peak but still this far (or
/// more) from its foothold has met a step's face on its way, not its ground: it rises
/// (`Controller::raise`). An early touchdown on a ramp comes within 2 mm of the foothold
pub(super) const BUMP_DISTANCE: f64 = 0.01;

/// with the feet's loads, a stance foot that carries nothing is pressed at this many times
/// `press_speed`
pub(super) const UNLOADED_PRESS: f64 = 2.0;

/// s: with the feet's loads, a stance foot is pressed or risen on its load for at most this
/// long before it waits for a reading taken after the servos followed (`load_settle_steps`;
/// one step at 100 Hz, its 0.2-0.4 mm). A loop that acts on every reading, its moves' effect a
/// lag behind, overshoots by the press's speed x the lag x the legs' stiffness (0.04 m/s x 30
/// ms x 14 N/mm = 17 N on the paper's hexapod), more than the band between pressing and rising
/// (1.5 shares, 7 N): a standing robot whose readings came 40 ms late rocked at 0-14 N for good
pub(super) const PRESS_PULSE: f64 = 0.01;

/// the share of `max_joint_speed` a landed foot's rise back to where it met the ground may
/// take (`landing_rise_speed`; the rest for the body's own motion over it)
pub(super) const LANDING_RISE_BUDGET: f64 = 0.5;

/// m: with the feet's loads and a `landing_share`, the first this much of a search below a
/// vertically landing swing's foothold goes at no more than the band's end speed
/// (`vertical_landing_end_speed`, 0.028 m/s on the tripod at 0.5): half the tripod's landings
/// on its ramps are read just past the foothold (within 0.2 mm), where the search's own 0.04
/// m/s had the servos' lag press the foot in with 14 N
pub(super) const SLOW_SEARCH: f64 = 0.002;

/// how many times one swing may rise so
pub(super) const MAX_RAISES: u8 = 3;

/// and how many more times one that meets the face again high up while it still rises
pub(super) const MAX_RAISES_UP: u8 = 2;

/// a search that found no ground refuses the step (`refusal`) only when it ended at least this
/// share of `max_search_depth` below where the foot lifted off (on the simulated 4 cm step, with
/// the hardware-like sensor, a foot's search from a foothold its gradient planned 4.4 cm high
/// ended 0.6 cm above its lift-off: taken as down there, not refused)
pub(super) const TOO_DEEP_SHARE: f64 = 0.5;

/// a risen swing takes what was left of its swing, but at least this share of a swing
pub(super) const RAISE_SHARE: f64 = 0.6;

impl Controller {
    /// The touchdowns of a step with the contact signal (`step_sensed`), in `legs` (the
    /// candidate's, phase `phase0` to `phase1`, the body at `X_WB`, `p` the phase's share of
    /// the step). `contacts` were measured after the last step's targets: a foot seen loaded
    /// now met the ground on its way to the last step's point, and its stance begins there;
    /// with a `touchdown_lag` it then rises back (at `press_speed`) to where its target was
    /// that long before, where the lagging foot met the ground. A swinging foot lands so when it is loaded past its swing's peak (and was seen unloaded
    /// since lift-off) or past its planned touchdown; past its planned touchdown and unloaded
    /// it searches on down, and at `max_search_depth` is taken as down there (the first value
    /// returned: reported). A stance foot that is unloaded is pressed down at `press_speed`
    /// (to `max_search_depth` below where it landed) until it is loaded again: a foot that
    /// landed short of the ground its neighbours found, or that they lifted off it, takes its
    /// load back. Without a signal at this step a foot lands at its planned touchdown (or
    /// where its search has brought it). The second value: the legs whose stance foothold
    /// moved (pressed or risen), which must be solved again even under a body that stays put.
    /// The third: a step refused at this step (`refusal`): a swing that met ground it cannot
    /// step onto, or found none within its search, swings back to where it lifted off.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn touchdowns(
        &self,
        legs: &mut [LegMode; MAX_LEGS],
        X_WB: &Pose,
        phase0: f64,
        phase1: f64,
        p: f64,
        walking: bool,
        contacts: Option<&[bool; MAX_LEGS]>,
        time_s: f64,
    ) -> core::result::Result<(bool, [bool; MAX_LEGS], Option<StepRefusal>), Infeasible> {
        let robot = &self.config.robot;
        let l = &self.config.limits;
        let mut bound = false;
        let mut moved = [false; MAX_LEGS];
        let mut refused = None;
        let search_step = l.search_speed * self.dt * p;
        for i in 0..robot.n_legs() {
            let loaded = contacts.map(|c| c[i]);
            // with the feet's loads: no reading of this foot at this step (refused), no move on
            // the one held (a stance foot is not pressed or risen, a swing's landing is not
            // judged nor its search taken deeper: below)
            let fresh = !self.weighing || self.load_fresh[i];
            let (from, p_WF, mut lift, share, height, aired, depth, grade, raised, back, advance, over, face, by_face) = match legs[i] {
                LegMode::Swing { from, p_WF, lift, share, height, aired, depth, grade, raised, back, advance, over, face, by_face } => {
                    (from, p_WF, lift, share, height, aired, depth, grade, raised, back, advance, over, face, by_face)
                }
                LegMode::Stance { p_WF, contact, pressed, rise, .. } => {
                    let here = contact.map_or(p_WF, |c| if self.rolls { c.p_WA } else { p_WF });
                    // with the feet's loads, a landed foot pressed its whole depth without taking
                    // its hand-over load (`no_footing`): not ground it can stand on, refused
                    if let Some((j, reason)) = self.no_footing {
                        if j == i {
                            let lifted = self.lifted_from[i].unwrap_or(here);
                            let (height, grade) = (self.last_command.step_height, self.ground_slope);
                            let (mode, r) = self.swing_back(i, &here, &lifted, &here, phase1, height, grade, reason, time_s);
                            legs[i] = mode;
                            refused = refused.or(Some(r));
                            bound = true;
                            continue;
                        }
                    }
                    // with the feet's loads, a foot that carries nothing is pressed at twice the speed
                    // (its neighbours carry the body meanwhile; the flag alone juggled the load
                    // at four times)
                    let fast = if self.weighing && loaded == Some(false) { UNLOADED_PRESS } else { 1.0 };
                    let press_step = fast * l.press_speed * self.dt * p;
                    // with the feet's loads and a `landing_lag`, a foot that landed rises back to
                    // where it met the ground at the joints' speed while it carries more than its
                    // hand-over load: the servos' lag had its target below the ground, pressing
                    // it in and lifting the body off the feet beside it. Once it carries no more
                    // (or nothing), it has reached the ground: no more rising
                    let undo = self.weighing && l.landing_lag > 0.0;
                    if undo && rise > 0.0 {
                        if loaded == Some(true) && !self.wants_press(i) {
                            let dz = (self.landing_rise_speed(i) * self.dt * p).min(rise);
                            if dz > 0.0 && fresh {
                                legs[i] = LegMode::Stance { p_WF: here + Vec3::z() * dz, contact: None, centre_step: Vec3::zeros(), pressed, rise: rise - dz };
                                moved[i] = true;
                            }
                            continue;
                        }
                        if let LegMode::Stance { rise, .. } = &mut legs[i] {
                            *rise = 0.0;
                        }
                    }
                    let rise = if undo { 0.0 } else { rise };
                    // with the feet's loads, a foot is pressed or risen only on a reading taken
                    // at this step (not on a held one: no reading, no move), and, standing, in
                    // pulses, each judged on a reading that can show the last (`PRESS_PULSE`,
                    // `load_settle_steps`). Walking, a foot that lost its load must have it back
                    // within a hand-over (the next lift-off waits for it): the pulses' wait is
                    // longer than that (docs/controller.md, "Pressing on late readings")
                    let judged = fresh && (!self.weighing || walking || self.handover[i] || self.load_settle[i] == 0);
                    // (with the feet's loads: also one below its hand-over load or its share's
                    // `press_share`, `wants_press`)
                    if judged && (loaded == Some(false) || (loaded.is_some() && self.wants_press(i))) && pressed < l.max_search_depth && press_step > 0.0 {
                        // unloaded in stance: pressed down (it has lost load it had, or has yet
                        // to take it from its neighbours), no deeper than its leg reaches: a
                        // press beyond the reach was out of reach at every share of the step,
                        // and a search the clock waited for, which goes on with the phase's
                        // share, stalled with it (a rear foot stretched on the 15 deg ramp,
                        // docs/controller.md "The gait that stalled")
                        let dz = press_step.min(l.max_search_depth - pressed);
                        let deeper = here - Vec3::z() * dz;
                        if self.stance_reachable(i, X_WB, &deeper) {
                            legs[i] = LegMode::Stance { p_WF: deeper, contact: None, centre_step: Vec3::zeros(), pressed: pressed + dz, rise: 0.0 };
                            moved[i] = true;
                        }
                    } else if judged && loaded == Some(true) && press_step > 0.0 && pressed > -l.max_search_depth && self.wants_rise(i) {
                        // with the feet's loads: carrying much more than its share while a
                        // neighbour goes without (a landing foot pressed in by the servos' lag):
                        // it rises, handing load back
                        let dz = press_step.min(pressed + l.max_search_depth);
                        legs[i] = LegMode::Stance {
                            p_WF: here + Vec3::z() * dz,
                            contact: None,
                            centre_step: Vec3::zeros(),
                            pressed: pressed - dz,
                            rise: 0.0,
                        };
                        moved[i] = true;
                    } else if loaded == Some(true) && rise > 0.0 && press_step > 0.0 {
                        // landed: back up to where its contact began
                        let dz = press_step.min(rise);
                        legs[i] = LegMode::Stance {
                            p_WF: here + Vec3::z() * dz,
                            contact: None,
                            centre_step: Vec3::zeros(),
                            pressed,
                            rise: rise - dz,
                        };
                        moved[i] = true;
                    }
                    continue;
                }
            };
            let Some(loaded) = loaded else {
                if phase1 >= lift + share {
                    legs[i] = LegMode::Stance { p_WF: p_WF - Vec3::z() * depth, contact: None, centre_step: Vec3::zeros(), pressed: 0.0, rise: 0.0 };
                }
                continue;
            };
            if (raised > 0 || back) && phase1 == phase0 {
                // a risen swing (or one back from a refused step) goes on while the clock waits
                // for it (its lift-off shifted back by the step's share of the cycle): the next
                // lift-off waits for it to land
                lift -= p * self.dt / self.cycle_time;
            }
            if !fresh {
                // its swing goes on along its path; a search below its foothold holds its depth
                legs[i] = LegMode::Swing { from, p_WF, lift, share, height, aired, depth, grade, raised, back, advance, over, face, by_face };
                continue;
            }
            let tau0 = (phase0 - lift) / share;
            let past = phase0 >= lift + share;
            // with the feet's loads: met on its way (before its peak, or still short of its
            // foothold by `BUMP_DISTANCE`): a step's face, not the ground it lands on. It
            // rises from there (`raise`), or, where the legs cannot take that step, the step
            // is refused: the foot swings back to where it lifted off (`swing_back`, `GROUND`)
            let point = self.state.contacts[i];
            let lifted = self.lifted_from[i].unwrap_or(from);
            let met = aired && !past && (tau0 < swing_profile::PEAK || (p_WF - point).xy().norm() > BUMP_DISTANCE);
            if self.weighing && loaded && !back && met {
                let peak = point.z + height - lifted.z;
                // met before its peak, or higher than it lifted off by more than the landing's
                // band: a step's face in front of it, which its rise goes back from (`faces`);
                // met past its peak no higher, the ground came early (a ramp, a stone): it rises
                // as before
                let face = face || tau0 < swing_profile::PEAK || point.z - lifted.z > self.landing_band();
                if raised < MAX_RAISES && peak <= l.max_step_height {
                    legs[i] = self.raise(&point, &p_WF, phase1, lift + share, height, grade, raised, advance, over, face);
                    continue;
                }
                // its rises spent and still rising against the face it met, high up: it slides
                // up the face (the ripple's front foot, lifted off 4 mm from the 4 cm step, met
                // it at 0.7, 1.1 and 2.5 cm and then pushed on up it at 28-48 N, its body turned
                // 6 deg and lifted off its other feet): it rises again, up to `MAX_RAISES_UP`
                // more times (a face met low down, within the landing's band of the lift-off's
                // height, `landing_band`, is climbed as before)
                if raised < MAX_RAISES + MAX_RAISES_UP && tau0 < swing_profile::PEAK && point.z - lifted.z > self.landing_band() && peak <= l.max_step_height {
                    legs[i] = self.raise(&point, &p_WF, phase1, lift + share, height, grade, raised, advance, over, face);
                    continue;
                }
                bound = true;
                if peak > l.max_step_height {
                    let reason = StepRefusalReason::TooHigh { height_m: peak, limit_m: l.max_step_height };
                    let (mode, r) = self.swing_back(i, &point, &lifted, &p_WF, phase1, height, grade, reason, time_s);
                    legs[i] = mode;
                    refused = refused.or(Some(r));
                    continue;
                }
                // its rises spent below the step height: on as before (it lands where it is
                // loaded past its peak; on the paper hexapod the 4 cm step's face is met a fourth
                // time low down and climbed so), refused only if it finds no footing there
                // (`no_footing`)
            }
            if self.weighing && !loaded && past && aired && !back && raised < MAX_RAISES && self.leg_caught() {
                // searching below its foothold while the feet carry much less than the weight:
                // its leg rests on an edge just ahead (`caught`). Up clear of it from here and
                // on, `CAUGHT_ADVANCE` further along its step, to land beyond the edge
                let along = (p_WF - lifted).xy();
                let norm = along.norm();
                if norm > 1e-3 {
                    let d = along * (CAUGHT_ADVANCE / norm);
                    let advance = [advance[0] + d.x, advance[1] + d.y];
                    let to = p_WF + Vec3::new(d.x, d.y, 0.0);
                    legs[i] = self.raise(&point, &to, phase1, lift + share, height, grade, raised, advance, true, face);
                    continue;
                }
            }
            // (a swing back goes along at its peak until its descent: a load before it is its
            // leg on an edge it rises from, not ground)
            let descends = if back { swing_profile::BACK_DESCENT } else { swing_profile::PEAK };
            if loaded && (past || (aired && tau0 >= descends)) {
                // the stance begins where the contact began: the foot lags its targets by
                // `touchdown_lag`, so where the target was that long before the last step's
                let swing_s = share * self.cycle_time;
                let searched_s = if past { depth / l.search_speed } else { 0.0 };
                let undo = self.weighing && l.landing_lag > 0.0;
                let lag = if undo { l.landing_lag } else { l.touchdown_lag };
                let to = if self.corrected && !self.rolls {
                    let plane = self.foot_plane(p_WF.z);
                    let qi = robot.solve_leg(i, X_WB, &p_WF, &plane, self.config.correction).map_err(cause)?;
                    contact_point(robot, i, X_WB, &qi)
                } else {
                    p_WF
                };
                let here = if lag <= searched_s {
                    to - Vec3::z() * (depth - lag * l.search_speed)
                } else {
                    let tau = if past { 1.0 } else { tau0 } - (lag - searched_s) / swing_s;
                    // (on the descent)
                    let tau = tau.max(descends);
                    self.sensed_swing_point(&from, &to, height, tau, raised, back, over, face, by_face)
                };
                // the stance begins where the last step put the foot, which then rises there
                // (the foothold whose contact is there: the stateless corrections' offset)
                let last = self.state.contacts[i];
                let rise = (here.z - last.z).max(0.0);
                let mut p_WF = last + (p_WF - to);
                // with the feet's loads and `landing_lag` the rise begins at once, at the joints'
                // speed
                let now = if undo { (self.landing_rise_speed(i) * self.dt * p).min(rise) } else { 0.0 };
                p_WF.z += now;
                legs[i] = LegMode::Stance { p_WF, contact: None, centre_step: Vec3::zeros(), pressed: 0.0, rise: rise - now };
                continue;
            }
            let aired = aired || !loaded;
            // past its planned touchdown and unloaded: down, at the search speed (a vertical
            // landing's first `SLOW_SEARCH` at no more than its band's end speed)
            let search_step = if self.vertical_landing(raised, over, face, by_face) && depth < SLOW_SEARCH {
                let v_end = vertical_landing_end_speed(self.landing_band(), l.landing_share, share * self.cycle_time);
                search_step.min(v_end * self.dt * p)
            } else {
                search_step
            };
            let depth = if past { (depth + search_step).min(l.max_search_depth) } else { depth };
            // (no ground within the search's reach and more than half of it below where the
            // foot lifted off: a search from a foothold planned high, along a gradient that
            // climbed a step, ends near the lift-off's height and is taken as down as before)
            let below = lifted.z - (p_WF.z - depth);
            if depth >= l.max_search_depth && !back && below >= TOO_DEEP_SHARE * l.max_search_depth {
                // no ground within the search's reach: refused, back to where it lifted off
                bound = true;
                let reason = StepRefusalReason::TooDeep { depth_m: below, limit_m: l.max_search_depth };
                let (mode, r) = self.swing_back(i, &self.state.contacts[i], &lifted, &p_WF, phase1, height, grade, reason, time_s);
                legs[i] = mode;
                refused = refused.or(Some(r));
            } else if depth >= l.max_search_depth {
                // back where it lifted off and still no ground: taken as down there
                bound = true;
                legs[i] = LegMode::Stance { p_WF: p_WF - Vec3::z() * depth, contact: None, centre_step: Vec3::zeros(), pressed: 0.0, rise: 0.0 };
            } else {
                legs[i] = LegMode::Swing { from, p_WF, lift, share, height, aired, depth, grade, raised, back, advance, over, face, by_face };
            }
        }
        Ok((bound, moved, refused))
    }

    /// A swing that met ground on its way at `point` (the last step's), at phase `now`, due to
    /// land at phase `end`, `height` m high, towards `p_WF`: it starts again from there, `height`
    /// above the line to its foothold, whose height is then carried from `point` (at least the
    /// face's height: the step's top is higher), for what is left of its swing but at least
    /// `RAISE_SHARE` of a swing (the next lift-off waits for it).
    #[allow(clippy::too_many_arguments)]
    fn raise(&self, point: &Vec3, p_WF: &Vec3, now: f64, end: f64, height: f64, grade: [f64; 2], raised: u8, advance: [f64; 2], over: bool, face: bool) -> LegMode {
        let share = (end - now).max(RAISE_SHARE * self.gait.swing_share());
        let mut to = *p_WF;
        to.z = to.z.max(foothold_height(point, &grade, p_WF, self.max_graded_rise()));
        LegMode::Swing { from: *point, p_WF: to, lift: now, share, height, aired: false, depth: 0.0, grade, raised: raised + 1, back: false, advance, over, face, by_face: ByFace::Away }
    }

    /// The slope (dz/dx, dz/dy) of the least-squares plane through every foot's last contact
    /// (a stance foot's contact point, a swinging foot's point at lift-off), and its height
    /// under the COG's ground projection at `posture` (the posture's x, y in H). None when the
    /// points do not make a plane.
    pub(super) fn ground_fit(&self, posture: &[Follower; 6]) -> Option<([f64; 2], f64)> {
        let n = self.config.robot.n_legs();
        let mut points = [Vec3::zeros(); MAX_LEGS];
        for i in 0..n {
            points[i] = match self.legs[i] {
                LegMode::Stance { .. } => self.state.contacts[i],
                // (a swing back from a refused step: where it lifted off, not where it met the
                // ground it could not take, or its search ended)
                LegMode::Swing { p_WF, back: true, .. } => p_WF,
                LegMode::Swing { from, .. } => from,
            };
        }
        let plane = GroundPlane::fit(&points[..n]).ok()?;
        let nz = plane.normal.z;
        if !(nz > 1e-6) {
            return None;
        }
        let slope = [-plane.normal.x / nz, -plane.normal.y / nz];
        let p = self.heading.point_in_world(&Vec3::new(posture[0].value, posture[1].value, 0.0));
        let z = plane.point.z + slope[0] * (p.x - plane.point.x) + slope[1] * (p.y - plane.point.y);
        Some((slope, z))
    }

    /// With the feet's loads: the steps a stance foot pressed or risen on its load waits after
    /// a pulse (`PRESS_PULSE`) before its load is judged again, so that the reading judged was
    /// taken after the servos followed the move: the servos' lag (`landing_lag`) and one step
    /// for the reading.
    pub(super) fn load_settle_steps(&self) -> u32 {
        ceil(self.config.limits.landing_lag / self.dt * (1.0 - 1e-9)) as u32 + 1
    }

    /// With the feet's loads, at a step's commit: stance foot `i`'s pulse of presses or rises
    /// on its load (`pressed` changed; a hand-over's too) counted, and once it is `PRESS_PULSE`
    /// long, or ends, the wait for a reading that shows it (`load_settle_steps`) begun.
    pub(super) fn count_load_pulse(&mut self, i: usize, next: &LegMode) {
        let moved = match (self.legs[i], next) {
            (LegMode::Stance { pressed: a, .. }, LegMode::Stance { pressed: b, .. }) => self.weighing && a != *b,
            _ => false,
        };
        let pulse_steps = libm::round(PRESS_PULSE / self.dt).max(1.0) as u32;
        if moved {
            self.load_pulse[i] += 1;
        }
        if self.load_pulse[i] > 0 && (!moved || self.load_pulse[i] >= pulse_steps) {
            self.load_pulse[i] = 0;
            self.load_settle[i] = self.load_settle_steps();
        } else if !moved {
            self.load_settle[i] = self.load_settle[i].saturating_sub(1);
        }
    }

    /// m/s: how fast leg `i`'s stance target may rise back to where its foot met the ground
    /// (`landing_lag`): `LANDING_RISE_BUDGET` of `max_joint_speed` on its fastest joint, by
    /// the joints' rates per vertical foot velocity at its nominal foothold (rad/m).
    pub(super) fn landing_rise_speed(&self, i: usize) -> f64 {
        let rates = &self.config.joint_rates[i];
        let fastest = rates.iter().map(|r| r[2].abs()).fold(0.0, f64::max);
        if fastest > 0.0 {
            LANDING_RISE_BUDGET * self.config.limits.max_joint_speed / fastest
        } else {
            0.0
        }
    }

    /// A sensed swing's point at `tau` from `from` to `to`, `height` high, `raised` times risen
    /// from a face it met: a leg caught on an edge (`over`) up clear of it first, then over
    /// (`swing_point_over`); a swing risen from a face it met (`face`) back from it as it rises
    /// (`faces`); else the landing: with the feet's loads, a `landing_share`, not risen and not
    /// beside a step's face (`by_face`), the vertical, slow landing (`swing_point_vertical`: its last
    /// `SLOW_LANDING_BAND` over the swing's last `landing_share`; at 0.5 five eighths of the
    /// speed of `swing_point_landing`'s 12 mm band in the same swing, so that the servos' lag
    /// presses a landing foot in less deep); one that climbs a face with a `landing_share` the climb's
    /// (`swing_point_climbing`: straight up above the top, then along, then straight down the
    /// band as slowly); else (and one short of a face) `swing_point_landing`.
    /// A risen swing keeps the path that meets a step's top slantwise (with the vertical path
    /// there too the tripod's 4 cm step up tilted 8 deg and was stopped `unloaded`).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn sensed_swing_point(&self, from: &Vec3, to: &Vec3, height: f64, tau: f64, raised: u8,
                                     back: bool, over: bool, face: bool, by_face: ByFace) -> Vec3 {
        let share = self.config.limits.landing_share;
        let band = self.landing_band();
        if back {
            swing_point_back(from, to, height, tau)
        } else if over {
            swing_point_over(from, to, height, tau, band)
        } else if face {
            face_swing_point(from, to, height, tau, band, FACE_BACK)
        } else if self.slow_landing(raised, over, face) {
            match by_face {
                ByFace::Away => swing_point_vertical(from, to, height, tau, band, share),
                ByFace::Climbs => swing_point_climbing(from, to, height, tau, band, share),
                ByFace::Short => swing_point_landing(from, to, height, tau, band),
            }
        } else {
            swing_point_landing(from, to, height, tau, band)
        }
    }

    /// The feet land slowly (with the feet's loads and a `landing_share`): the swings that may
    /// (`slow_landing`), the command's speed share (`shaping`) and the footholds at the ground
    /// found (`found`) follow it.
    #[inline]
    pub(super) fn lands_slowly(&self) -> bool {
        self.weighing && self.config.limits.landing_share > 0.0
    }

    /// m: the landing's band (`LANDING_BAND`; `SLOW_LANDING_BAND` where the feet land slowly,
    /// `lands_slowly`)
    #[inline]
    pub(super) fn landing_band(&self) -> f64 {
        if self.lands_slowly() { SLOW_LANDING_BAND } else { LANDING_BAND }
    }

    /// A sensed swing `raised` times, `over` an edge or back from a `face`, lands slowly along
    /// its `by_face` path (`sensed_swing_point`): `lands_slowly`, not risen, neither over an
    /// edge nor back from a face.
    #[inline]
    fn slow_landing(&self, raised: u8, over: bool, face: bool) -> bool {
        self.lands_slowly() && raised == 0 && !over && !face
    }

    /// A sensed swing lands vertically (`swing_point_vertical`): a slow landing
    /// (`slow_landing`) with no climbed face near its foothold (`ByFace::Away`).
    #[inline]
    pub(super) fn vertical_landing(&self, raised: u8, over: bool, face: bool, by_face: ByFace) -> bool {
        self.slow_landing(raised, over, face) && by_face == ByFace::Away
    }

    /// The ground plane under a foot at height `z`: horizontal in W (flat z = 0 without the
    /// contact signal).
    #[inline]
    pub(super) fn foot_plane(&self, z: f64) -> GroundPlane {
        if self.sensing {
            GroundPlane { point: Vec3::new(0.0, 0.0, z), normal: Vec3::z() }
        } else {
            GroundPlane::FLAT
        }
    }
}
