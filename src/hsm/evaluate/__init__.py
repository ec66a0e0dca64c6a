"""Scene evaluation after SceneEval: plausibility (COL, SUP, NAV, ACC, OOB) and fidelity (CNT, ATR, OOR, OAR).

Geometry follows SceneEval's definitions; its VLM steps are replaced by local
rules (:mod:`.judges`, :mod:`.attributes`), so numbers are "SceneEval-geometry +
local judge", not GPT-4o-comparable. Definitions live in each module's docstring.
"""

from .annotations import Annotation, load_annotations
from .fidelity import FidelityResult, evaluate_fidelity
from .geometry import EvalScene, build_eval_scene
from .plausibility import PlausibilityResult, evaluate_plausibility
from .runner import EvalReport, SceneEvaluation, evaluate_dirs, evaluate_scene, format_table

__all__ = ["Annotation", "load_annotations", "FidelityResult", "evaluate_fidelity", "EvalScene",
           "build_eval_scene", "PlausibilityResult", "evaluate_plausibility", "EvalReport", "SceneEvaluation",
           "evaluate_dirs", "evaluate_scene", "format_table"]
