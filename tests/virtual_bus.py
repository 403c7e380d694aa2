"""A DYNAMIXEL session on the virtual robot's bus, for the tests of what the startup writes into
the servos (the goal profile, the return delay): the session's servos found as the startup's
ping finds them, and the virtual servos' torque switched off as a robot put down has it."""

from __future__ import annotations

import contextlib
import time
from typing import Any, Iterator

from hexapose.hardware.dynamixel2_session import DynamixelSession
from hexapose.hardware.link import SerialLink
from hexapose.hardware.log import EventLog
from hexapose.runtime.hardware_body import _Logs


@contextlib.contextmanager
def session_on(virtual: Any, tmp_path: Any) -> Iterator[DynamixelSession]:
    """A DYNAMIXEL session on the virtual robot's bus, its servos found (the startup's ping);
    its events in tmp_path/events.jsonl."""
    link = SerialLink(virtual.servo_port, 1_000_000, name="servo")
    logs = _Logs(tmp_path, EventLog(tmp_path / "events.jsonl"))
    try:
        session = DynamixelSession(link, virtual.mapping, logs, time.perf_counter())
        session._find_servos(1.0)
        yield session
    finally:
        link.close()
        logs.close()


def torque_off(virtual: Any) -> None:
    """Every virtual servo limp (its torque off), as on a robot lying down."""
    with virtual._lock:
        for servo_id in virtual.mapping.addresses.reshape(-1):
            virtual._set_torque(int(servo_id), False)
