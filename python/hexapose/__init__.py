"""hexapose: position-posture control of multilegged walking robots.

Inverse kinematics corrected for round rigid feet that roll on the ground.
The kinematics live in the Rust core; this package is its Python face.
"""

from ._core import __version__

__all__ = ["__version__"]
