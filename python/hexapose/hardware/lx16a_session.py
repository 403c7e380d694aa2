"""The Hiwonder / LewanSoul LX-16A session of a run (`session.ServoSession`): commands only, and
the torque-off (Load or Unload) on a stop."""

from __future__ import annotations

from . import lx16a
from .session import ServoSession

__all__ = ["Lx16aSession"]


class Lx16aSession(ServoSession):
    """An LX-16A bus: no status is asked for; torque off unloads every servo."""

    def torque_off(self) -> None:
        self.link.write(b"".join(lx16a.load_or_unload(i, False) for i in self.ids))
