"""The serial link: one port (a USB-serial adapter, a pseudo-terminal, any pyserial URL).

`SerialLink` opens the port with pyserial's `serial_for_url`, so a device path
(`/dev/ttyUSB0`, `COM3`), a pseudo-terminal path (`/dev/pts/5`, from the virtual robot) or
a pyserial URL (`loop://` in tests) all work. Reads never block longer than asked
(`read_available` returns at once with what has arrived; `read` waits at most `timeout`
s); a write that cannot complete within `write_timeout` s raises `LinkTimeoutError`, which
the run treats as a silent servo link (a USB adapter that is unplugged, or a bus that stopped
taking bytes). Any other failure of the port raises `LinkError`. Both are `HexaposeError`s.
"""

from __future__ import annotations

import serial

from ..errors import HexaposeError

__all__ = ["LinkError", "LinkTimeoutError", "SerialLink"]


class LinkError(HexaposeError):
    """The port cannot be opened, read or written (unplugged, no permission, ...)."""


class LinkTimeoutError(LinkError):
    """A write did not complete within the link's write timeout."""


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
        try:
            self._serial = serial.serial_for_url(port, baudrate=self.baudrate, timeout=0,
                                                 write_timeout=write_timeout,
                                                 bytesize=serial.EIGHTBITS,
                                                 parity=serial.PARITY_NONE,
                                                 stopbits=serial.STOPBITS_ONE)
        except (serial.SerialException, OSError, ValueError) as exc:
            raise LinkError(f"{name} port {port}: cannot open: {exc}") from None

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
        except (serial.SerialException, OSError) as exc:
            raise LinkError(f"{self.name} port {self.port}: write failed: {exc}") from None
        if n is not None and n != len(data):
            raise LinkTimeoutError(f"{self.name} port {self.port}: wrote {n} of "
                                   f"{len(data)} bytes")
        self.bytes_written += len(data)

    def read_available(self) -> bytes:
        """The bytes that have arrived, at once (b"" when none)."""
        try:
            data = self._serial.read(max(1, self._serial.in_waiting))
        except (serial.SerialException, OSError) as exc:
            raise LinkError(f"{self.name} port {self.port}: read failed: {exc}") from None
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
        except (serial.SerialException, OSError, TypeError) as exc:
            # TypeError: pyserial reading a port closed under it by another thread
            raise LinkError(f"{self.name} port {self.port}: read failed: {exc}") from None
        finally:
            try:
                self._serial.timeout = 0
            except (serial.SerialException, OSError, ValueError):
                pass
        self.bytes_read += len(data)
        return data

    def reset_input(self) -> None:
        """Drop whatever has arrived and not been read."""
        try:
            self._serial.reset_input_buffer()
        except (serial.SerialException, OSError) as exc:
            raise LinkError(f"{self.name} port {self.port}: {exc}") from None

    def close(self) -> None:
        try:
            self._serial.close()
        except (serial.SerialException, OSError):
            pass

    def __enter__(self) -> "SerialLink":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
