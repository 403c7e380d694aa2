"""Who may reach `hexapose serve`, and how much each connection may ask of it.

A page served by this process drives a robot, so every request is checked before it is
answered (`Access.refusal`, for the page's files and for the WebSocket's handshake alike):

- **Host.** The Host header must name the address served: the bound host and port, the
  address the connection arrived on (an IP literal: the socket's own), and, bound to loopback,
  localhost, 127.0.0.1 and [::1]; bound to every interface, also this machine's host names.
  A name that is not one of these is refused: that is how a page of another site reaches a
  server on loopback by DNS rebinding (its name resolved to 127.0.0.1, its Host its own name).
- **Origin.** A browser sends its page's origin with a WebSocket handshake and with a script
  or fetch request; when present it must be one of the served addresses above (`null`, a
  sandboxed page or a file, is refused). A request with no Origin is a top-level navigation or
  a program: the token (next) still applies.
- **Token.** Beyond loopback (or with `require_token`) a secret (`secrets.token_urlsafe`, 32
  bytes) is needed, as Jupyter does: in the URL printed (`?token=...`), or in the cookie the
  page's first answer sets (HttpOnly, SameSite=Strict: the page's own files and WebSocket carry
  it, another site's requests do not). Compared in constant time.

A refusal is a 403 with the reason, and one line in the server's output saying who (the peer's
address) and why; those lines are rate-limited (`LineBudget`) so a flood of refusals cannot
fill the terminal.

Budgets: `TokenBucket` (a rate and a burst) for each kind of message per connection, and for
the lines said.
"""

from __future__ import annotations

import http.cookies
import ipaddress
import secrets
import socket
import time
import urllib.parse
from dataclasses import dataclass, field
from typing import Any, Callable

__all__ = ["Access", "TokenBucket", "LineBudget", "EVERY_INTERFACE", "bind_words", "is_loopback",
           "new_token", "split_host"]

EVERY_INTERFACE = ("", "0.0.0.0", "::", "*")
"""Hosts that mean "listen on every interface" (asyncio's `''` and None included)."""

_LOOPBACK_NAMES = ("localhost", "127.0.0.1", "[::1]")


def new_token() -> str:
    """A secret for the URL (32 random bytes, URL-safe text)."""
    return secrets.token_urlsafe(32)


def is_loopback(host: str | None) -> bool:
    """Whether listening on `host` reaches this machine only: localhost and 127.0.0.0/8, ::1."""
    if host is None or host in EVERY_INTERFACE:
        return False
    h = host.strip("[]").lower()
    if h == "localhost" or h.endswith(".localhost"):
        return True
    try:
        return ipaddress.ip_address(h).is_loopback
    except ValueError:
        return False  # a name: whatever it resolves to, it is not promised to stay loopback


def bind_words(host: str | None) -> str:
    """`host` said in words, for the line printed at the start."""
    if host is None or host in EVERY_INTERFACE:
        shown = "''" if not host else host
        return (f"every interface ({shown}: every address of this machine, on every network it is "
                f"on)")
    if is_loopback(host):
        return f"loopback ({host}: this machine only)"
    return f"the address {host} (whoever can reach it on its network)"


def split_host(value: str) -> tuple[str, int | None]:
    """A Host header's (or an origin's netloc's) name and port: ("127.0.0.1", 8765),
    ("[::1]", 8765), ("example", None). A malformed one gives ("", None)."""
    value = value.strip().lower()
    if value.startswith("["):
        end = value.find("]")
        if end < 0:
            return "", None
        name, rest = value[: end + 1], value[end + 1:]
        if not rest:
            return name, None
        if not rest.startswith(":"):
            return "", None
        port_text = rest[1:]
    elif value.count(":") == 1:
        name, port_text = value.split(":")
    elif ":" in value:
        return "", None  # a bare IPv6 address: not a Host
    else:
        return value, None
    if not port_text.isdigit() or len(port_text) > 5:
        return "", None
    return name, int(port_text)


def _literal(address: str) -> str:
    """An IP address as a Host names it: IPv6 in brackets."""
    return f"[{address.lower()}]" if ":" in address else address.lower()


def _machine_names() -> set[str]:
    names: set[str] = set()
    try:
        host = socket.gethostname().lower()
    except OSError:
        return names
    names |= {host, f"{host}.local"}
    try:
        names.add(socket.getfqdn(host).lower())
    except OSError:
        pass
    return {n for n in names if n}


@dataclass
class Refusal:
    status: int
    reason: str
    """in words, for the 403's body and the server's line"""


@dataclass
class Access:
    """The rules for one server (module doc). `port` is set once the socket is bound."""

    host: str
    port: int
    token: str | None = None
    """None: no token needed (loopback, unless `require_token`)"""
    extra_hosts: tuple[str, ...] = ()
    """more names the server is reached by (`--allow-host`: a DNS name, a proxy's)"""
    _names: set[str] = field(default_factory=set, init=False, repr=False)

    @classmethod
    def for_bind(cls, host: str, port: int, require_token: bool | None = None,
                 extra_hosts: tuple[str, ...] = ()) -> "Access":
        """The rules for a server bound to `host`: a token beyond loopback (or as
        `require_token` says)."""
        needs = (not is_loopback(host)) if require_token is None else require_token
        access = cls(host, port, new_token() if needs else None, tuple(h.lower() for h in extra_hosts))
        access._names = access._served_names()
        return access

    @property
    def cookie_name(self) -> str:
        return f"hexapose-token-{self.port}"  # one per port: two servers on one host keep theirs

    def _served_names(self) -> set[str]:
        names = set(self.extra_hosts)
        host = self.host
        if host in EVERY_INTERFACE:
            names |= set(_LOOPBACK_NAMES) | _machine_names()
        else:
            names.add(_literal(host.strip("[]")))
            if is_loopback(host):
                names |= set(_LOOPBACK_NAMES)
        return names

    def served_hosts(self) -> list[str]:
        """The host:port values a Host header may hold (besides the connection's own address)."""
        return sorted(f"{n}:{self.port}" for n in self._names)

    def _host_ok(self, value: str, local_address: str | None) -> bool:
        name, port = split_host(value)
        if not name or (port if port is not None else 80) != self.port:
            return False
        if name in self._names:
            return True
        return local_address is not None and name == _literal(local_address)

    def token_in(self, query: str, cookie_header: str | None) -> str | None:
        """The token the request carries (query `token=`, else the cookie), or None."""
        got = urllib.parse.parse_qs(query, keep_blank_values=True).get("token")
        if got:
            return got[-1]
        if cookie_header:
            jar = http.cookies.SimpleCookie()
            try:
                jar.load(cookie_header)
            except http.cookies.CookieError:
                return None
            if self.cookie_name in jar:
                return jar[self.cookie_name].value
        return None

    def refusal(self, headers: Any, query: str, local_address: str | None) -> Refusal | None:
        """Why this request is refused (None: it is served). `headers`: the request's (a
        mapping with `get`), `query`: its URL's query, `local_address`: the IP the connection
        arrived on."""
        host = headers.get("Host")
        if host is None:
            return Refusal(403, "no Host header (a browser always sends one)")
        if not self._host_ok(host, local_address):
            return Refusal(403, f"Host {host[:100]!r} is not an address this server serves "
                                f"({', '.join(self.served_hosts()[:4])})")
        origin = headers.get("Origin")
        if origin is not None:
            parsed = urllib.parse.urlsplit(origin) if origin != "null" else None
            if parsed is None or parsed.scheme != "http" or parsed.path not in ("", "/") or \
                    not self._host_ok(parsed.netloc, local_address):
                return Refusal(403, f"Origin {origin[:100]!r} is another site's page, not this server's")
        if self.token is not None:
            got = self.token_in(query, headers.get("Cookie"))
            if got is None:
                return Refusal(403, "no token: this server needs the token of the URL it printed "
                                    "(?token=...)")
            if not secrets.compare_digest(got.encode("utf-8", "replace"), self.token.encode()):
                return Refusal(403, "a wrong token")
        return None


class TokenBucket:
    """`rate` a second, up to `burst` at once: `take` says whether one more is allowed now."""

    def __init__(self, rate: float, burst: float, clock: Callable[[], float] = time.monotonic) -> None:
        self.rate = float(rate)
        self.burst = float(burst)
        self.clock = clock
        self._level = float(burst)
        self._at = clock()

    def _fill(self) -> float:
        now = self.clock()
        self._level = min(self.burst, self._level + (now - self._at) * self.rate)
        self._at = now
        return self._level

    def take(self) -> bool:
        if self._fill() >= 1.0:
            self._level -= 1.0
            return True
        return False

    def available(self) -> float:
        """How many are allowed now (up to the burst)."""
        return self._fill()

    def wait_s(self) -> float:
        """How long until one is allowed (0: now)."""
        level = self._fill()
        return 0.0 if level >= 1.0 else (1.0 - level) / self.rate


class LineBudget:
    """At most `rate` lines a second (burst `burst`) through `say`; the lines held back are
    counted and the count said with the next line that passes."""

    def __init__(self, say: Callable[[str], None], rate: float = 2.0, burst: float = 10.0) -> None:
        self.say = say
        self.bucket = TokenBucket(rate, burst)
        self.held = 0

    def __call__(self, line: str) -> None:
        if not self.bucket.take():
            self.held += 1
            return
        if self.held:
            line += f" (and {self.held} more such lines not shown)"
            self.held = 0
        self.say(line)
