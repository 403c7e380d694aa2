"""`hexapose serve`: a 3D page to pose, drive and watch the robot live (docs/serve.md).

- `server`: the process: the drive loop in the main thread, the web thread (websockets: the
  page's static files and the WebSocket);
- `session`: `PageSource`, the drive loop's command source fed by the page, and the frames of
  state sent back;
- `kinematics`: the kinematics-only mode (`Robot.solve` with a correction, and where each
  contact point has rolled to);
- `recorder`: the record button: a `Recording` and its run folder;
- `guard`: who may reach the server (Host, Origin, the token beyond loopback) and the token
  buckets of the budgets;
- `messages`: the page's messages at the boundary: each kind's fields, each value's range,
  each kind's budget;
- `static/`: index.html and style.css (sources) and page.js, bundled from web/ by `make build`.
"""

from .server import ServeSettings, Server

__all__ = ["Server", "ServeSettings"]
