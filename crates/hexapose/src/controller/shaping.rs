//! Command shaping: the rate- and acceleration-limited filter (`Follower`) the body's velocity
//! and posture go through, and the command brought into the limits (`clamp_command`), what was
//! changed reported as clamps.

use super::config::speed_share;
use super::types::{BodyPosture, Clamps, Command, Twist};
use super::Controller;
use crate::math::sqrt;

/// A value that follows a target with its rate and the rate's change limited: time-optimal
/// in discrete time (it brakes on the discrete braking curve and lands on the target exactly).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct Follower {
    pub(super) value: f64,
    pub(super) rate: f64,
}

impl Follower {
    pub(super) fn follow(self, target: f64, rate_max: f64, accel_max: f64, dt: f64) -> Follower {
        let e = target - self.value;
        let step = accel_max * dt;
        // the largest rate from which braking at accel_max, one step at a time, stops within |e|:
        // (n + 1) n / 2 steps of accel_max dt^2 cover it with rate n accel_max dt
        let brake = 0.5 * (sqrt(step * step + 8.0 * accel_max * e.abs()) - step);
        let wanted = (brake.min(e.abs() / dt).min(rate_max)).copysign(e);
        let change = (wanted - self.rate).clamp(-step, step);
        let rate = self.rate + change;
        let value = self.value + rate * dt;
        // on the target to round-off, and able to stop there in one step: exactly there, at
        // rest (so that a zero command gives a body velocity of exactly zero)
        if (target - value).abs() <= 1e-12 && rate.abs() <= step {
            return Follower { value: target, rate: 0.0 };
        }
        Follower { value, rate }
    }

    /// The follower after only `s` of the step from `self` to `next` was done.
    pub(super) fn partial(self, next: Follower, s: f64, rate_max: f64, dt: f64) -> Follower {
        let value = self.value + s * (next.value - self.value);
        Follower { value, rate: ((value - self.value) / dt).clamp(-rate_max, rate_max) }
    }
}

impl Follower {
    /// `self` with its rate made that of the move from `previous` (bounded by `rate_max`)
    pub(super) fn partial_rate(self, previous: Follower, rate_max: f64, dt: f64) -> Follower {
        Follower { value: self.value, rate: ((self.value - previous.value) / dt).clamp(-rate_max, rate_max) }
    }
}

impl Controller {
    /// The command brought into the limits; what was changed is added to `clamps`.
    pub(super) fn clamp_command(&mut self, command: &Command, clamps: &mut Clamps) -> Command {
        let l = self.config.limits;
        let last = self.last_command;
        let mut c = *command;
        // non-finite fields keep their last value
        let mut keep = |x: &mut f64, previous: f64| {
            if !x.is_finite() {
                *x = previous;
                clamps.insert(Clamps::COMMAND);
            }
        };
        keep(&mut c.twist.forward, last.twist.forward);
        keep(&mut c.twist.sideways, last.twist.sideways);
        keep(&mut c.twist.turn, last.twist.turn);
        let (mut axes, last_axes) = (c.posture.to_axes(), last.posture.to_axes());
        for j in 0..6 {
            keep(&mut axes[j], last_axes[j]);
        }
        keep(&mut c.step_height, last.step_height);
        keep(&mut c.cycle_time, last.cycle_time);

        // speeds: each axis, then the stride of every leg at the gait in use
        let clamp = |x: f64, lo: f64, hi: f64, flag: Clamps, clamps: &mut Clamps| {
            let y = x.clamp(lo, hi);
            if y != x {
                clamps.insert(flag);
            }
            y
        };
        let v = &mut c.twist;
        v.forward = clamp(v.forward, -l.max_forward, l.max_forward, Clamps::SPEED, clamps);
        v.sideways = clamp(v.sideways, -l.max_sideways, l.max_sideways, Clamps::SPEED, clamps);
        v.turn = clamp(v.turn, -l.max_turn, l.max_turn, Clamps::SPEED, clamps);
        // the share depends on the velocity, the gait's duty, the cycle and the share of a
        // swing its move along takes only: kept while they stay (with the feet's loads and a
        // `landing_share` the swing goes along first and down its band after, in the same time)
        let along = if self.lands_slowly() { 1.0 - l.landing_share } else { 1.0 };
        let key = (*v, self.gait.duty(), self.cycle_time, along);
        let share = match self.speed_share {
            Some((k, share)) if k == key => share,
            _ => {
                let share = speed_share(
                    &self.config.robot,
                    self.config.footholds(),
                    &self.config.joint_rates,
                    l.max_stride,
                    l.max_joint_speed,
                    v,
                    &self.gait,
                    self.cycle_time,
                    along,
                );
                self.speed_share = Some((key, share));
                share
            }
        };
        if share < 1.0 - 1e-12 {
            *v = Twist { forward: v.forward * share, sideways: v.sideways * share, turn: v.turn * share };
            clamps.insert(Clamps::SPEED);
        }

        // posture bounds
        axes[0] = clamp(axes[0], -l.max_offset, l.max_offset, Clamps::POSTURE, clamps);
        axes[1] = clamp(axes[1], -l.max_offset, l.max_offset, Clamps::POSTURE, clamps);
        axes[2] = clamp(axes[2], l.height_range[0], l.height_range[1], Clamps::POSTURE, clamps);
        for a in &mut axes[3..] {
            *a = clamp(*a, -l.max_tilt, l.max_tilt, Clamps::POSTURE, clamps);
        }
        c.posture = BodyPosture::from_axes(axes);

        // a gait change: checked once, then waits for the next cycle start
        let (active, _) = self.pending.unwrap_or((self.gait, self.cycle_time));
        if c.gait != active {
            if self.refused == Some(c.gait) {
                clamps.insert(Clamps::GAIT);
                c.gait = active;
            } else if self.config.check_gait(&c.gait).is_err() {
                self.refused = Some(c.gait);
                clamps.insert(Clamps::GAIT);
                c.gait = active;
            }
        }
        c.step_height = clamp(c.step_height, 0.0, l.max_step_height, Clamps::GAIT, clamps);
        // the shortest cycle whose swing lasts two control periods (it wins over the longest,
        // which a configuration that passed its check keeps above it)
        let cycle = c.cycle_time.min(l.max_cycle_time).max(self.config.min_cycle_time(&c.gait));
        if cycle != c.cycle_time {
            clamps.insert(Clamps::GAIT);
        }
        // with the contact signal, at least the swing the slow landing is made for
        // (`min_sensed_swing`, within `max_cycle_time`): the controller's own cycle on sensed
        // ground, not a refusal of the command (no clamp; `State::cycle_time` is the one in use)
        c.cycle_time = if self.sensing { cycle.max((l.min_sensed_swing / c.gait.swing_share()).min(l.max_cycle_time)) } else { cycle };
        if c.gait != self.gait || c.cycle_time != self.cycle_time {
            self.pending = Some((c.gait, c.cycle_time));
        } else {
            self.pending = None;
        }
        self.last_command = c;
        c
    }
}
