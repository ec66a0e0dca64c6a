"""The motif library (paper Sec. 3.1/3.4, SceneMotifCoder): typed motif programs, safe call parsing,
nested rigid arrangements, motif-level optimisation, validation views and a rule-based hierarchy decomposer."""

from .arrangement import Arrangement, Leaf, Pose
from .build import Builder, ObjectSpec, build_call
from .calls import MotifCall, MotifCallError, ObjectRef, parse_call
from .registry import describe_library, names

__all__ = ["Arrangement", "Builder", "Leaf", "MotifCall", "MotifCallError", "ObjectRef", "ObjectSpec", "Pose",
           "build_call", "describe_library", "names", "parse_call"]
