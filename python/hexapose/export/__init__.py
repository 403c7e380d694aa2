"""Exports of a robot spec to other tools' model formats (URDF)."""

from .urdf import robot_to_urdf, urdf_joint_names, urdf_leg_prefix

__all__ = ["robot_to_urdf", "urdf_joint_names", "urdf_leg_prefix"]
