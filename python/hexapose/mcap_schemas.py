"""The JSON schemas of log.mcap's messages (`mcap_export.py`), by name: Foxglove's own
(`foxglove.PoseInFrame`, `foxglove.FrameTransform`, `foxglove.FrameTransforms`,
`foxglove.SceneUpdate`), written from Foxglove's published field tables, and ours
(`hexapose.*`), which also list the fields every message has (`required`) and refuse others,
so that a reader can validate every message."""

from __future__ import annotations

from typing import Any

__all__ = ["SCHEMAS"]


# --- JSON schemas --------------------------------------------------------------------------
# Foxglove's are open (no `required`); ours, and the parts of Foxglove's we fill, are closed, so
# a reader validates what we write. The field names and meanings are Foxglove's own.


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
_QUATERNION = _obj({a: _num(f"{a} value") for a in "xyzw"}, "foxglove.Quaternion")
_POSE = _obj({"position": _VECTOR3, "orientation": _QUATERNION}, "foxglove.Pose",
             "A position and orientation for an object or reference frame in 3D space")
_COLOUR = _obj({c: _num(f"{c} between 0 and 1") for c in "rgba"}, "foxglove.Color")
_DURATION = _obj({"sec": {"type": "integer"},
                  "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}, "duration")

_FRAME_TRANSFORM = _obj({
    "timestamp": _TIME,
    "parent_frame_id": {"type": "string", "description": "Name of the parent frame"},
    "child_frame_id": {"type": "string", "description": "Name of the child frame"},
    "translation": _VECTOR3,
    "rotation": _QUATERNION,
}, "foxglove.FrameTransform", "A transform between two reference frames in 3D space")

_SPHERE = _obj({"pose": _POSE, "size": _VECTOR3, "color": _COLOUR}, "foxglove.SpherePrimitive",
               "A sphere (size: its diameter along each axis)")


def _array(items: dict[str, Any], description: str) -> dict[str, Any]:
    return {"type": "array", "items": items, "description": description}


SCHEMAS: dict[str, dict[str, Any]] = {
    "foxglove.PoseInFrame": _obj({
        "timestamp": _TIME,
        "frame_id": {"type": "string", "description": "Frame of reference for pose position and orientation"},
        "pose": _POSE,
    }, "foxglove.PoseInFrame", "A timestamped pose for an object or reference frame in 3D space"),
    "foxglove.FrameTransform": _FRAME_TRANSFORM,
    "foxglove.FrameTransforms": _obj({"transforms": _array(_FRAME_TRANSFORM, "Array of transforms")},
                                     "foxglove.FrameTransforms", "An array of FrameTransform messages"),
    "foxglove.SceneUpdate": _obj({
        "deletions": _array(_obj({}), "Scene entities to delete (none: each update replaces its entity)"),
        "entities": _array(_obj({
            "timestamp": _TIME,
            "frame_id": {"type": "string"},
            "id": {"type": "string"},
            "lifetime": _DURATION,
            "frame_locked": {"type": "boolean"},
            "spheres": _array(_SPHERE, "Sphere primitives"),
        }, "foxglove.SceneEntity"), "Scene entities to add or replace"),
    }, "foxglove.SceneUpdate", "An update to the entities displayed in a 3D scene"),
    "hexapose.Attitude": _obj({
        "timestamp": _TIME,
        "heading": _num("rad, rotation about the world's z axis (paper convention)"),
        "roll": _num("rad (paper convention)"),
        "pitch": _num("rad (paper convention)"),
    }, "hexapose.Attitude", "The body's attitude (heading, roll, pitch) in the paper's convention"),
    "hexapose.JointState": _obj({
        "timestamp": _TIME,
        "name": _array({"type": "string"}, "joint names, legs in robot-file order x (coxa, femur, tibia)"),
        "position": _array({"type": "number"}, "rad, one per name, or empty"),
        "velocity": _array({"type": "number"}, "rad/s, one per name, or empty"),
        "effort": _array({"type": "number"}, "N m, one per name, or empty"),
    }, "hexapose.JointState", "Joint states, the fields of ROS's sensor_msgs/JointState"),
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
