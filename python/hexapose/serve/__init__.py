"""`hexapose serve`: a 3D page to pose, drive and watch the robot live (docs/serve.md).

The command's options are `hexapose.cli.serve`'s; this package is the server they start.

- `server`: the process: the drive loop in the main thread, the web thread (websockets: the
  page's static files and the WebSocket);
- `routes`: every HTTP request's gate and the page's static files;
- `tabs`: one WebSocket connection a tab: who drives, each message read, checked and applied
  within its budget;
- `session`: `PageSource`, the drive loop's command source fed by the page, and the frames of
  state sent back;
- `kinematics`: the kinematics-only mode (`Robot.solve` with a correction, and where each
  contact point has rolled to);
- `recorder`: the record button: a `Recording` and its run folder;
- `recording_writer`: the recordings written by a thread of their own, one at a time;
- `guard`: who may reach the server (Host, Origin, the token beyond loopback) and the token
  buckets of the budgets;
- `messages`: the page's messages at the boundary: each kind's fields, each value's range,
  each kind's budget;
- `static/`: index.html and style.css (sources) and page.js, page.css, bundled from web/ by `make page`
  and kept by git (the package and its wheel have the page: docs/serve.md).
"""

from .server import ServeSettings, Server

__all__ = ["Server", "ServeSettings"]
