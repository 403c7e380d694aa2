"""The serial link: one port (a USB-serial adapter, a pseudo-terminal, any pyserial URL).

`SerialLink` opens the port with pyserial's `serial_for_url`, so a device path
(`/dev/ttyUSB0`, `COM3`), a pseudo-terminal path (`/dev/pts/5`, from the virtual robot) or
a pyserial URL (`loop://` in tests) all work. Reads never block longer than asked
(`read_available` returns at once with what has arrived; `read` waits at most `timeout`
s); a write that cannot complete within `write_timeout` s raises `LinkTimeoutError`, which
the run treats as a silent servo link (a USB adapter that is unplugged, or a bus that stopped
taking bytes). Any other failure of the port raises `LinkError`, whatever the layer it came
from (pyserial's `SerialException`, an `OSError`, or a `termios.error` from `tcdrain` when a
USB adapter disappears mid-write, which is neither). Both are `HexaposeError`s, and their
messages are one line that says what to check (no such device, permission, busy, not a
serial port).

A device path is opened exclusively (an advisory lock), so a second `hexapose run` on the
same port is refused instead of interleaving its packets with the first one's.
"""

from __future__ import annotations

import errno

import serial

from ..errors import HexaposeError

__all__ = ["LinkError", "LinkTimeoutError", "SerialLink"]


class LinkError(HexaposeError):
    """The port cannot be opened, read or written (unplugged, no permission, ...)."""


class LinkTimeoutError(LinkError):
    """A write did not complete within the link's write timeout."""


try:  # POSIX: termios errors (tcdrain, tcgetattr on a vanished device) are not OSErrors
    import termios

    _PORT_ERRORS: tuple[type[BaseException], ...] = (serial.SerialException, OSError,
                                                     termios.error)
except ImportError:  # pragma: no cover - Windows
    _PORT_ERRORS = (serial.SerialException, OSError)
# TypeError / ValueError: pyserial using a port closed under it (another thread, or the
# device gone between two calls)
_PORT_ERRORS = _PORT_ERRORS + (TypeError, ValueError)

_OPEN_HINTS = {
    errno.ENOENT: "no such device (is the adapter plugged in? list the ports with "
                  "`ls /dev/ttyUSB* /dev/ttyACM*`)",
    errno.ENXIO: "no such device (is the adapter plugged in?)",
    errno.ENODEV: "no such device (is the adapter plugged in?)",
    errno.EACCES: "permission denied (on Linux add yourself to the group that owns it, "
                  "usually dialout, and log in again)",
    errno.EPERM: "permission denied",
    errno.EBUSY: "busy: another program has it open",
    errno.EAGAIN: "busy: another program has it open (close it, or the other hexapose run)",
    errno.ENOTTY: "not a serial port",
    errno.EISDIR: "is a directory, not a serial port",
}


def _errno_of(exc: BaseException) -> int | None:
    """The errno in an exception from pyserial, the OS or termios, if it carries one."""
    if isinstance(exc, OSError) and exc.errno is not None:
        return exc.errno
    for arg in exc.args:
        if isinstance(arg, int):
            return arg
        if isinstance(arg, tuple) and arg and isinstance(arg[0], int):
            return arg[0]  # "Could not configure port: (25, 'Inappropriate ioctl ...')"
    text = str(exc)
    for code, name in ((errno.ENOTTY, "Inappropriate ioctl"), (errno.EAGAIN, "exclusively lock")):
        if name in text:
            return code
    return None


def _describe(exc: BaseException) -> str:
    """One line for an exception of the port layers."""
    code = _errno_of(exc)
    if code in _OPEN_HINTS:
        return _OPEN_HINTS[code]
    if (len(exc.args) == 2 and isinstance(exc.args[0], int) and isinstance(exc.args[1], str)):
        return f"[Errno {exc.args[0]}] {exc.args[1]}"  # termios.error(5, "Input/output error")
    return " ".join(str(exc).split()) or type(exc).__name__


class SerialLink:
    """One serial port, 8N1, no flow control. `port`: a path or a pyserial URL."""

    def __init__(self, port: str, baudrate: int, write_timeout: float = 0.2,
                 name: str = "serial") -> None:
        if write_timeout <= 0:
            raise LinkError(f"{name} link: write_timeout must be > 0, got {write_timeout!r}")
        self.port = port
        self.name = name
        self.baudrate = int(baudrate)
        self.bytes_written = 0
        self.bytes_read = 0
        options: dict[str, object] = {}
        if "://" not in port and serial.Serial.__module__.endswith("serialposix"):
            options["exclusive"] = True
        try:
            self._serial = serial.serial_for_url(port, baudrate=self.baudrate, timeout=0,
                                                 write_timeout=write_timeout,
                                                 bytesize=serial.EIGHTBITS,
                                                 parity=serial.PARITY_NONE,
                                                 stopbits=serial.STOPBITS_ONE, **options)
        except _PORT_ERRORS as exc:
            raise LinkError(f"{name} port {port}: cannot open: {_describe(exc)}") from None

    @property
    def is_open(self) -> bool:
        return bool(self._serial.is_open)

    def write(self, data: bytes) -> None:
        """Write all of `data`; `LinkTimeoutError` if the port does not take it in time."""
        try:
            n = self._serial.write(data)
            self._serial.flush()
        except serial.SerialTimeoutException:
            raise LinkTimeoutError(f"{self.name} port {self.port}: write timed out") from None
        except _PORT_ERRORS as exc:
            raise LinkError(f"{self.name} port {self.port}: write failed: {_describe(exc)} "
                            "(adapter unplugged?)") from None
        if n is not None and n != len(data):
            raise LinkTimeoutError(f"{self.name} port {self.port}: wrote {n} of "
                                   f"{len(data)} bytes")
        self.bytes_written += len(data)

    def read_available(self) -> bytes:
        """The bytes that have arrived, at once (b"" when none)."""
        try:
            data = self._serial.read(max(1, self._serial.in_waiting))
        except _PORT_ERRORS as exc:
            raise LinkError(f"{self.name} port {self.port}: read failed: {_describe(exc)} "
                            "(adapter unplugged?)") from None
        self.bytes_read += len(data)
        return data

    def read(self, timeout: float, size: int = 4096) -> bytes:
        """Up to `size` bytes, waiting at most `timeout` s for the first ones."""
        try:
            self._serial.timeout = timeout
            data = self._serial.read(1)
            if data:
                self._serial.timeout = 0
                waiting = self._serial.in_waiting
                if waiting:
                    data += self._serial.read(min(size - 1, waiting))
        except _PORT_ERRORS as exc:
            raise LinkError(f"{self.name} port {self.port}: read failed: {_describe(exc)} "
                            "(adapter unplugged?)") from None
        finally:
            try:
                self._serial.timeout = 0
            except _PORT_ERRORS:
                pass
        self.bytes_read += len(data)
        return data

    def reset_input(self) -> None:
        """Drop whatever has arrived and not been read."""
        try:
            self._serial.reset_input_buffer()
        except _PORT_ERRORS as exc:
            raise LinkError(f"{self.name} port {self.port}: {_describe(exc)}") from None

    def close(self) -> None:
        try:
            self._serial.close()
        except _PORT_ERRORS:
            pass

    def __enter__(self) -> "SerialLink":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
