"""Streaming frame splitting shared by the serial protocols' parsers.

Bytes arrive in arbitrary chunks, with garbage, truncation and corruption. A parser keeps a
buffer, finds the protocol's header, asks its protocol how long the frame there is, and
decodes it once complete. Anything that cannot start a frame, and a frame whose checksum
fails, costs one byte: the search goes on from the next, so a real frame hidden behind a
corrupted length is still found. Counters say what was dropped; nothing raises.
"""

from __future__ import annotations

from typing import Any

from .errors import CrcError, FrameError

__all__ = ["FrameSplitter"]


class FrameSplitter:
    """Base of the streaming parsers. Subclasses set `header` and implement `frame_length`
    and `decode`; `accept` may filter or convert what is decoded."""

    header: bytes = b""
    min_bytes: int = 1
    """bytes (from the header on) needed before `frame_length` can tell"""

    def __init__(self) -> None:
        self._buf = bytearray()
        self.frames = 0
        self.checksum_errors = 0
        self.frame_errors = 0
        self.discarded_bytes = 0

    def frame_length(self, buf: bytearray) -> int:
        """The length of the frame at the start of `buf` (which starts with the header and
        has at least `min_bytes`), or 0 when these bytes cannot start a frame."""
        raise NotImplementedError

    def decode(self, frame: bytes) -> Any:
        """The frame's value; raises CrcError or FrameError."""
        raise NotImplementedError

    def confirmed_by_next(self, buf: bytearray) -> bool:
        """Whether the frame at the start of `buf` is taken only once the bytes after it start
        a header (a frame whose check is too weak to trust alone; it waits for them). No frame
        by default."""
        return False

    def accept(self, value: Any, out: list) -> None:
        out.append(value)

    def split(self, chunk: bytes) -> list:
        """Feed `chunk`; the values of the frames it completes, in order."""
        buf = self._buf
        buf += chunk
        out: list = []
        while True:
            start = buf.find(self.header)
            if start < 0:
                keep = self._partial_header(buf)
                self.discarded_bytes += len(buf) - keep
                del buf[: len(buf) - keep]
                return out
            if start:
                self.discarded_bytes += start
                del buf[:start]
            if len(buf) < self.min_bytes:
                return out
            total = self.frame_length(buf)
            if total <= 0:
                self.frame_errors += 1
                self._drop_one(buf)
                continue
            if len(buf) < total:
                return out
            if self.confirmed_by_next(buf):
                h = len(self.header)
                if len(buf) < total + h:
                    return out
                if buf[total:total + h] != self.header:
                    self.frame_errors += 1
                    self._drop_one(buf)
                    continue
            try:
                value = self.decode(bytes(buf[:total]))
            except CrcError:
                self.checksum_errors += 1
                self._drop_one(buf)
                continue
            except FrameError:
                self.frame_errors += 1
                self._drop_one(buf)
                continue
            del buf[:total]
            self.frames += 1
            self.accept(value, out)

    def _drop_one(self, buf: bytearray) -> None:
        self.discarded_bytes += 1
        del buf[0]

    def _partial_header(self, buf: bytearray) -> int:
        """How many bytes at the end of `buf` may be the start of a header."""
        for k in range(min(len(self.header) - 1, len(buf)), 0, -1):
            if buf[-k:] == self.header[:k]:
                return k
        return 0
