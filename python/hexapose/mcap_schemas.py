"""The JSON schemas of log.mcap's messages (`mcap_export.py`), by name: Foxglove's own
(`foxglove.PoseInFrame`, `foxglove.FrameTransform`, `foxglove.FrameTransforms`,
`foxglove.SceneUpdate`, `foxglove.JointStates`), verbatim from the npm package
`@foxglove/schemas` 2.1.0 (`foxglove_schemas.json` beside this file, MIT licence; the same
package is pinned in web/package-lock.json and the tests compare the two), `std_msgs/String` (the
robot description, the one type Foxglove and Lichtblick draw a URDF from), and ours
(`hexapose.*`), which list the fields every message has (`required`) and refuse others, so
that a reader can validate every message."""

from __future__ import annotations

import json
import pathlib
from typing import Any

__all__ = ["SCHEMAS", "FOXGLOVE_SCHEMAS", "FOXGLOVE_SCHEMAS_VERSION"]

FOXGLOVE_SCHEMAS_VERSION = "2.1.0"
"""The version of `@foxglove/schemas` (npm) that `foxglove_schemas.json` is copied from."""
_FOXGLOVE_FILE = pathlib.Path(__file__).with_name("foxglove_schemas.json")
FOXGLOVE_SCHEMAS: dict[str, dict[str, Any]] = {
    name: schema for name, schema in json.loads(_FOXGLOVE_FILE.read_text(encoding="utf-8")).items()
    if not name.startswith("_")}
"""Foxglove's official JSON schemas of the types log.mcap writes, by name (`foxglove.*`)."""


# --- JSON schemas --------------------------------------------------------------------------
# Ours are closed (every field required but the optional ones, no other field), so a reader
# validates what we write; the pieces (time, vector, colour) have Foxglove's field names.


def _obj(properties: dict[str, Any], title: str | None = None, description: str | None = None,
         optional: tuple[str, ...] = ()) -> dict[str, Any]:
    out: dict[str, Any] = {"type": "object"}
    if title:
        out["title"] = title
    if description:
        out["description"] = description
    out["properties"] = properties
    out["required"] = [k for k in properties if k not in optional]
    out["additionalProperties"] = False
    return out


def _num(description: str) -> dict[str, Any]:
    return {"type": "number", "description": description}


_TIME = _obj({"sec": {"type": "integer", "minimum": 0},
              "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}, "time")
_VECTOR3 = _obj({a: _num(f"{a} coordinate length") for a in "xyz"}, "foxglove.Vector3")


def _array(items: dict[str, Any], description: str) -> dict[str, Any]:
    return {"type": "array", "items": items, "description": description}


SCHEMAS: dict[str, dict[str, Any]] = {
    **FOXGLOVE_SCHEMAS,
    "std_msgs/String": _obj({"data": {"type": "string", "description": "the robot's URDF"}},
                            "std_msgs/String", "ROS's std_msgs/String: here the robot description"),
    "hexapose.Attitude": _obj({
        "timestamp": _TIME,
        "heading": _num("rad, rotation about the world's z axis (paper convention)"),
        "roll": _num("rad (paper convention)"),
        "pitch": _num("rad (paper convention)"),
    }, "hexapose.Attitude", "The body's attitude (heading, roll, pitch) in the paper's convention"),
    "hexapose.Stance": _obj({
        "timestamp": _TIME,
        "name": _array({"type": "string"}, "leg names"),
        "in_stance": _array({"type": "boolean"}, "the plan has the leg on the ground"),
    }, "hexapose.Stance", "The plan's stance legs"),
    "hexapose.FootContacts": _obj({
        "timestamp": _TIME,
        "feet": _array(_obj({
            "name": {"type": "string", "description": "the leg's name"},
            "in_contact": {"type": "boolean", "description": "the foot touches the ground"},
            "normal_force": _num("N, >= 0"),
            "tangential_force": _VECTOR3 | {"description": "N, world frame: the friction force on the foot"},
            "point": _VECTOR3 | {"description": "m, world frame: the contact point (absent off the ground)"},
            "slip_velocity": _VECTOR3 | {"description": "m/s, world frame: the foot's material point at the "
                                                        "contact point (0 for pure rolling; absent off the ground)"},
        }, optional=("in_contact", "normal_force", "tangential_force", "point", "slip_velocity")),
            "one per leg, in robot-file order; a value the run did not record, or that is undefined "
            "(a point off the ground), is absent"),
    }, "hexapose.FootContacts", "Each foot's contact with the ground"),
}
"""Every schema the file may hold, by name."""
