"""The DYNAMIXEL Protocol 2.0 session of a run (`session.ServoSession`).

Startup: a broadcast Ping that every servo of the calibration must answer (naming any id that
does not, and saying when what came back was not DYNAMIXEL 2.0; refusing models with another
control table), each servo's Present Position against the plan's first pose, then torque on.
Heartbeat: after each tick's command, a Sync Read of Present Load, Velocity and Position (one
block, `dynamixel2.HEARTBEAT_READ`) of the next servos in turn (`budget.heartbeat_share`), each
reply logged (servo.csv: position and load) and its error byte read, the latest of each servo
kept (`present_load`, `present_ticks`: what `hardware.foot_loads` turns into the feet's loads);
a hardware alert is
named from the servo's Hardware Error Status.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from . import budget, dynamixel2
from .link import LinkError
from .session import ServoSession, SessionStop, id_list

__all__ = ["DynamixelSession", "OTHER_CONTROL_TABLES", "PRESENT_LOAD_MODELS", "LOADS_NEED",
           "models_without_load"]

PRESENT_LOAD_MODELS = {1060: "XL430-W250", 1090: "2XL430-W250"}
"""DYNAMIXEL models known to hold Present Load (0.1 % of the maximum torque) at address 126
(e-Manual control tables). Others of the X series hold Present Current there (the XM430's, in
mA): their 126 is logged raw in servo.csv but not taken as a load (`present_load` stays NaN
and the foot's load unknown) until its conversion is written."""

LOADS_NEED = ("the feet's loads need DYNAMIXEL XL430-W250 or 2XL430-W250 servos (Present Load) on a "
              "link fast enough to read it with the position")
"""What makes the feet's loads readable, for a refusal's words."""


def models_without_load(model_numbers: dict[int, int]) -> str | None:
    """The servos whose model holds no Present Load (`PRESENT_LOAD_MODELS`), in words, or None
    when every servo's does."""
    bad = {i: m for i, m in sorted(model_numbers.items()) if m not in PRESENT_LOAD_MODELS}
    if not bad:
        return None
    return ("dynamixel " + ", ".join(f"id {i} (model {m})" for i, m in bad.items())
            + " hold no Present Load at address 126 (another model's register, Present Current): "
            + LOADS_NEED)


OTHER_CONTROL_TABLES = {350: "XL-320"}
"""DYNAMIXEL models that speak Protocol 2.0 with a control table other than the X series'
(the run's addresses would write other registers): refused at the startup ping."""


class DynamixelSession(ServoSession):
    """A DYNAMIXEL Protocol 2.0 bus: the startup ping and position check, the heartbeat's Sync
    Read, the status replies' errors (module doc)."""

    has_replies = True

    def __init__(self, *args: Any) -> None:
        super().__init__(*args)
        self.parser = dynamixel2.StatusParser()
        self._cursor = 0
        self.pending_since: dict[int, float] = {}
        """servo id -> perf_counter time of its oldest status request not answered yet"""
        self.needs_loads = False
        """drive --loads: the startup refuses, before the torque goes on, servos whose model
        reports no load (`models_without_load`)"""
        self.read_loads = True
        """the heartbeat reads Present Load with the position (`HEARTBEAT_READ`); False (a
        link that cannot carry it, `budget.Link.loads`): Present Position alone"""
        self._joint_of = {int(i): (leg, j) for (leg, j), i in np.ndenumerate(self.mapping.addresses)}
        self.present_load = np.full(self.mapping.addresses.shape, np.nan)
        """(n_legs, 3) Present Load (0.1 %) of each joint's servo's latest heartbeat reply (NaN:
        none yet); with `present_ticks` (Present Position, ticks), what
        `hardware.foot_loads` turns into the feet's loads"""
        self.present_ticks = np.full(self.mapping.addresses.shape, np.nan)
        shape = self.mapping.addresses.shape
        self.present_velocity = np.full(shape, np.nan)
        """(n_legs, 3) Present Velocity (0.229 rev/min) of each servo's latest heartbeat reply
        and its perf_counter time (`velocity_time`); the reply's before (`velocity_before`,
        `velocity_time_before`; NaN: none yet): the joints' accelerations for the rotors' share
        of the loads (`HardwareBody.foot_loads`)"""
        self.velocity_time = np.full(shape, np.nan)
        self.velocity_before = np.full(shape, np.nan)
        self.velocity_time_before = np.full(shape, np.nan)
        self.model_numbers: dict[int, int] = {}
        """servo id -> the model number it answered the startup ping with"""
        self.firmware: dict[int, int] = {}
        """servo id -> the firmware version it answered the startup ping with"""
        self.goal_profile_ms = 0
        """ms: each goal reached at a constant speed over this long (the robot file's [servo]
        goal_profile "linear", one control period: a time-based rectangular profile, set at the
        startup, `set_goal_profile`); 0: the servos' profile left as it is"""
        self.present_replies = 0
        """heartbeat replies with a load so far (a new one: the arrays changed)"""
        self._asking_positions = False
        """the startup is asking each servo's Present Position (its 4-byte replies are logged as such)"""

    def _now(self) -> float:
        return time.perf_counter() - self.t0

    def _statuses(self) -> list[dynamixel2.StatusPacket]:
        out = self.parser.feed(self.link.read_available())
        now = time.perf_counter()
        for s in out:
            self.counters["status_replies"] += 1
            if s.servo_id in self.last_reply:
                self.last_reply[s.servo_id] = now
                self.pending_since.pop(s.servo_id, None)
            else:  # a servo on the bus that the calibration does not list
                self.counters["unexpected_ids"] = self.counters.get("unexpected_ids", 0) + 1
            position: int | str = ""
            load: int | str = ""
            if len(s.params) >= dynamixel2.HEARTBEAT_READ[1]:  # the heartbeat's block
                load, position = dynamixel2.heartbeat_values(s.params)
                joint = self._joint_of.get(s.servo_id)
                if joint is not None:
                    if self.model_numbers.get(s.servo_id) in PRESENT_LOAD_MODELS:
                        self.present_load[joint] = load
                    self.present_ticks[joint] = position
                    self.velocity_before[joint] = self.present_velocity[joint]
                    self.velocity_time_before[joint] = self.velocity_time[joint]
                    self.present_velocity[joint] = dynamixel2.heartbeat_velocity(s.params)
                    self.velocity_time[joint] = now
                    self.present_replies += 1
            elif len(s.params) >= 4 and self._asking_positions:  # the startup's Present Position
                position = s.u32()
            self.log.servo.row([now - self.t0, s.servo_id, s.error, position, load])
        return out

    def _what_came_back(self) -> str:
        """What the bus answered so far, for a message about a servo that did not."""
        p = self.parser
        if self.link.bytes_read == 0:
            return ("nothing came back at all: check the servos' power and wiring, the port, "
                    "and --baud (the servos' own baud rate)")
        if p.packets == 0 or p.packets == p.skipped:
            return (f"{self.link.bytes_read} bytes came back but no DYNAMIXEL 2.0 status packet "
                    f"({p.crc_errors} CRC errors, {p.discarded_bytes} bytes discarded): is it "
                    "a DYNAMIXEL Protocol 2.0 bus (--servo), at --baud?")
        return ""

    def _request(self, packet: bytes, servo_id: int, timeout: float) -> dynamixel2.StatusPacket:
        self.link.write(packet)
        end = time.perf_counter() + timeout
        while True:
            for s in self._statuses():
                if s.servo_id == servo_id:
                    return s
            if time.perf_counter() > end:
                hint = self._what_came_back()
                raise SessionStop("servo_silent", f"watchdog: servo link silent (no reply from "
                                            f"dynamixel id {servo_id} within {timeout * 1e3:.0f} ms"
                                            + (f"; {hint}" if hint else "") + ")")
            time.sleep(0.0005)

    def _find_servos(self, timeout: float) -> None:
        """Broadcast Ping: every listed servo must answer; name the ones that do not."""
        self.link.write(dynamixel2.ping(dynamixel2.BROADCAST_ID))
        answered: set[int] = set()
        models = self.model_numbers
        want = set(self.ids)
        # servos answer a broadcast ping one after another, each after its return delay
        end = time.perf_counter() + timeout + len(self.ids) * budget.STATUS_DELAY_S
        while not want <= answered and time.perf_counter() < end:
            for s in self._statuses():
                answered.add(s.servo_id)
                if len(s.params) >= 2:
                    models[s.servo_id] = int.from_bytes(s.params[:2], "little")
                if len(s.params) >= 3:
                    self.firmware[s.servo_id] = s.params[2]
                if s.error and s.servo_id in want:
                    self._raise_error(s)
            time.sleep(0.0005)
        missing = sorted(want - answered)
        self.log.events.write({"event": "ping", "t_s": self._now(), "answered": sorted(answered),
                               "missing": missing, "model_numbers": models})
        other_table = sorted(i for i in want & answered if models.get(i) in OTHER_CONTROL_TABLES)
        if other_table:
            i = other_table[0]
            raise SessionStop("servo_error",
                        f"dynamixel id{'s' if len(other_table) > 1 else ''} {id_list(other_table)}: "
                        f"model {models[i]} ({OTHER_CONTROL_TABLES[models[i]]}) has another "
                        "control table than the X series hexapose drives (Goal Position 116, "
                        "Present Position 132); use X-series servos (XL430, XM430, XC430, ...)")
        if not missing:
            return
        hint = self._what_came_back()
        if hint:
            raise SessionStop("servo_silent", f"no servo answered a ping within {timeout * 1e3:.0f} ms: "
                                        f"{hint}")
        where = {int(i): (self.mapping.leg_names[leg], ("coxa", "femur", "tibia")[j])
                 for (leg, j), i in np.ndenumerate(self.mapping.addresses)}
        named = ", ".join(f"{i} (leg {where[i][0]} {where[i][1]})" for i in missing[:6])
        more = f" and {len(missing) - 6} more" if len(missing) > 6 else ""
        others = sorted(answered - want)
        raise SessionStop("servo_missing",
                    f"dynamixel id{'s' if len(missing) > 1 else ''} {named}{more} did not answer "
                    f"a ping ({len(answered & want)} of {len(want)} listed servos did"
                    + (f"; ids not in the calibration answered: {others}" if others else "")
                    + "): check the id set on each servo and calibration.legs.<leg>.ids")

    def _raise_error(self, s: dynamixel2.StatusPacket) -> None:
        parts = []
        if s.error_number:
            parts.append(s.error_name)
        if s.alert:
            hw = None
            try:
                reply = self._request(dynamixel2.read(s.servo_id, dynamixel2.ADDR_HARDWARE_ERROR_STATUS, 1),
                                      s.servo_id, 0.05)
                hw = reply.params[0] if reply.params else None
            except (SessionStop, LinkError):
                pass
            names = ([n for bit, n in dynamixel2.HARDWARE_ERROR_BITS.items() if hw & bit] if hw else [])
            parts.append("hardware alert" + (f": {', '.join(names)}" if names else "")
                         + (f" (hardware error status 0x{hw:02X})" if hw is not None else ""))
        raise SessionStop("servo_error", f"servo error: dynamixel id {s.servo_id}: {'; '.join(parts)} "
                                   f"(error byte 0x{s.error:02X})")

    def startup(self, q0: np.ndarray, tolerance: float, timeout: float) -> None:
        self._find_servos(timeout)
        missing = models_without_load(self.model_numbers) if self.needs_loads else None
        if missing is not None:
            raise SessionStop("servo_error", f"the feet's loads (--loads) refused: {missing}")
        ticks = np.zeros(self.mapping.addresses.shape, dtype=np.int64)
        # (servo.csv takes a 4-byte reply for a position only while these are asked: the
        # startup's other 4-byte reads, Profile Velocity, are no position)
        self._asking_positions = True
        try:
            for (leg, j), i in np.ndenumerate(self.mapping.addresses):
                s = self._request(dynamixel2.read(int(i), dynamixel2.ADDR_PRESENT_POSITION, 4),
                                  int(i), timeout)
                if s.error:
                    self._raise_error(s)
                ticks[leg, j] = s.u32()
        finally:
            self._asking_positions = False
        q_now = self.mapping.from_device(ticks)
        self.log.events.write({"event": "present_position", "t_s": self._now(),
                               "q_deg": np.degrees(q_now).round(3).tolist()})
        off = np.abs(q_now - q0)
        if np.max(off) > tolerance:
            leg, j = (int(x) for x in np.unravel_index(np.argmax(off), off.shape))
            raise SessionStop("not_at_start",
                        f"refused: the robot is not at the plan's start pose: leg "
                        f"{self.mapping.leg_names[leg]} {('coxa', 'femur', 'tibia')[j]} is at "
                        f"{math.degrees(q_now[leg, j]):.1f} deg, the plan starts at "
                        f"{math.degrees(q0[leg, j]):.1f} deg (tolerance "
                        f"{math.degrees(tolerance):.1f} deg); move it there first")
        if self.mapping.return_delay_s is not None:
            self.set_return_delay(self.mapping.return_delay_s, timeout)
        if self.goal_profile_ms > 0:
            self.set_goal_profile(self.goal_profile_ms, timeout)
        else:
            self.clear_goal_profile(timeout)
        for i in self.ids:
            s = self._request(dynamixel2.torque_enable(i, True), i, timeout)
            if s.error:
                self._raise_error(s)
        self.restart_watch()

    def _write(self, servo_id: int, address: int, data: bytes, timeout: float) -> None:
        s = self._request(dynamixel2.write(servo_id, address, data), servo_id, timeout)
        if s.error:
            self._raise_error(s)

    def _read_register(self, servo_id: int, address: int, size: int, timeout: float) -> int:
        """The unsigned `size`-byte register at `address` of one servo (its error byte read)."""
        s = self._request(dynamixel2.read(servo_id, address, size), servo_id, timeout)
        if s.error:
            self._raise_error(s)
        if len(s.params) < size:
            raise SessionStop("servo_error", f"dynamixel id {servo_id}: {len(s.params)} data bytes in its reply "
                                             f"to a read of {size} at address {address}")
        return int.from_bytes(s.params[:size], "little")

    def _read_u8(self, servo_id: int, address: int, timeout: float) -> int:
        return self._read_register(servo_id, address, 1, timeout)

    def _write_eeprom(self, servo_id: int, address: int, name: str, value: int, why: str,
                      timeout: float) -> None:
        """One byte of a servo's EEPROM area, which a servo takes only with its torque off:
        refused, before any torque goes on, when its torque is on (switching it off under a
        standing robot would drop it); read back."""
        if self._read_u8(servo_id, dynamixel2.ADDR_TORQUE_ENABLE, timeout):
            raise SessionStop("servo_error",
                              f"dynamixel id {servo_id}: its {name} must be written ({why}), and its "
                              f"torque is on: hexapose writes {name} only with the torque off, not under "
                              "a robot that may be standing on it. Put the robot down and switch its "
                              "torque off (or power the servos off and on), then start again")
        self._write(servo_id, address, bytes([value]), timeout)
        back = self._read_u8(servo_id, address, timeout)
        if back != value:
            raise SessionStop("servo_error", f"dynamixel id {servo_id}: its {name} reads {back} after "
                                             f"hexapose wrote {value}: not set")

    def set_return_delay(self, seconds: float, timeout: float) -> None:
        """Every servo's Return Delay Time to `seconds` (the robot file's [calibration]
        return_delay_us; EEPROM, 2 us units): written where it differs, only with the servo's
        torque off (`_write_eeprom`), each change logged (the `return_delay` event: was, now)."""
        units = int(round(seconds / dynamixel2.RETURN_DELAY_UNIT_S))
        if not 0 <= units <= dynamixel2.RETURN_DELAY_MAX:
            raise SessionStop("servo_error", f"a Return Delay Time of {seconds * 1e6:g} us is not a "
                                             "DYNAMIXEL's (0 to 508 us)")
        for i in self.ids:
            was = self._read_u8(i, dynamixel2.ADDR_RETURN_DELAY_TIME, timeout)
            if was == units:
                continue
            self._write_eeprom(i, dynamixel2.ADDR_RETURN_DELAY_TIME, "Return Delay Time", units,
                               f"the robot file's [calibration] return_delay_us = {2 * units}, it has "
                               f"{2 * was} us", timeout)
            self.log.events.write({"event": "return_delay", "t_s": self._now(), "id": i,
                                   "was_us": 2 * was, "now_us": 2 * units})

    def set_goal_profile(self, ms: int, timeout: float) -> None:
        """Every servo to a time-based rectangular profile of `ms` (the robot file's [servo]
        goal_profile "linear": each goal at a constant speed over one control period, as the
        simulation moves its servos; docs/hardware.md, "The estimate in simulated time"): Drive Mode's
        bit 2 (EEPROM: written only with the servo's torque off, its direction bit kept, and
        read back), Profile Acceleration 0, Profile Velocity `ms`. Refused, before any torque
        goes on, for a servo whose firmware predates the time-based profile, or whose Drive
        Mode must be written while its torque is on: switching the torque off under a standing
        robot would drop it."""
        old = sorted(i for i in self.ids if self.firmware.get(i, 0) < dynamixel2.TIME_BASED_PROFILE_FIRMWARE)
        if old:
            raise SessionStop("servo_error",
                              f"dynamixel id{'s' if len(old) > 1 else ''} {id_list(old)}: firmware "
                              f"{self.firmware.get(old[0], 'unknown')} has no time-based profile (from "
                              f"{dynamixel2.TIME_BASED_PROFILE_FIRMWARE}), which the robot file's [servo] "
                              "goal_profile = \"linear\" needs: update the firmware (DYNAMIXEL Wizard) or "
                              "use \"step\"")
        for i in self.ids:
            mode = self._read_u8(i, dynamixel2.ADDR_DRIVE_MODE, timeout)
            if not mode & dynamixel2.DRIVE_MODE_TIME_BASED:
                self._write_eeprom(i, dynamixel2.ADDR_DRIVE_MODE, "Drive Mode", mode | dynamixel2.DRIVE_MODE_TIME_BASED,
                                   f"0x{mode:02X} is not time-based, which the robot file's [servo] "
                                   "goal_profile = \"linear\" needs", timeout)
                self.log.events.write({"event": "drive_mode", "t_s": self._now(), "id": i,
                                       "was": mode, "now": mode | dynamixel2.DRIVE_MODE_TIME_BASED})
            self._write(i, dynamixel2.ADDR_PROFILE_ACCELERATION, (0).to_bytes(4, "little"), timeout)
            self._write(i, dynamixel2.ADDR_PROFILE_VELOCITY, int(ms).to_bytes(4, "little"), timeout)
        self.log.events.write({"event": "goal_profile", "t_s": self._now(), "profile": "linear",
                               "profile_velocity_ms": int(ms), "ids": list(self.ids)})

    def clear_goal_profile(self, timeout: float) -> None:
        """Every servo's goals at once (the robot file's [servo] goal_profile "step", the
        default): a servo whose Profile Velocity is not 0 (left, until its power goes off, by a
        run with "linear", or by another program) gets 0, which is no profile whatever its Drive
        Mode; RAM, written with the torque on as off. Each change is a `goal_profile` event
        ("step", the ids and what they had), so that a servo set so can be told from one that
        was already."""
        was: dict[int, int] = {}
        for i in self.ids:
            velocity = self._read_register(i, dynamixel2.ADDR_PROFILE_VELOCITY, 4, timeout)
            if velocity:
                self._write(i, dynamixel2.ADDR_PROFILE_VELOCITY, (0).to_bytes(4, "little"), timeout)
                was[i] = velocity
        if was:
            self.log.events.write({"event": "goal_profile", "t_s": self._now(), "profile": "step",
                                   "ids": sorted(was), "profile_velocity_was": was})

    def heartbeat_packet(self, ids: list[int]) -> bytes:
        """Sync Read (0x82) of Present Load, Velocity and Position (`HEARTBEAT_READ`; Present
        Position alone without `read_loads`) from `ids`: one reply per servo, in the order of
        the ids, each carrying that servo's error byte."""
        address, length = (dynamixel2.HEARTBEAT_READ if self.read_loads
                           else (dynamixel2.ADDR_PRESENT_POSITION, 4))
        params = address.to_bytes(2, "little") + length.to_bytes(2, "little") + bytes(ids)
        return dynamixel2.instruction_packet(dynamixel2.BROADCAST_ID, dynamixel2.SYNC_READ, params)

    def heartbeat(self, k: int) -> None:
        """Ask the next `k` servos in turn (the run's `budget.heartbeat_share`)."""
        start = self._cursor
        ids = [self.ids[(start + m) % len(self.ids)] for m in range(k)]
        self._cursor = (start + k) % len(self.ids)
        self.link.write(self.heartbeat_packet(ids))
        now = time.perf_counter()
        for i in ids:
            self.pending_since.setdefault(i, now)
        self.counters["heartbeats_sent"] += 1

    def unanswered(self, now: float, grace_s: float) -> list[int]:
        """Servos with a status request older than `grace_s` still unanswered."""
        return [i for i, t in self.pending_since.items() if now - t > grace_s]

    def poll(self) -> None:
        for s in self._statuses():
            if s.error:
                self._raise_error(s)

    def torque_off(self) -> None:
        self.link.write(dynamixel2.sync_torque_enable(self.ids, False))

    def parser_counters(self) -> dict[str, int]:
        p = self.parser
        return {"packets": p.packets, "crc_errors": p.crc_errors, "frame_errors": p.frame_errors,
                "discarded_bytes": p.discarded_bytes, "skipped_instruction_packets": p.skipped}
