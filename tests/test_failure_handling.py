"""Step boundaries catch only the project's own errors: a failed planner step becomes a report entry, a
programming error surfaces as a crash with its traceback (and a non-zero exit from the CLI)."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

import hsm
from hsm.cli import app
from hsm.errors import InputError
from hsm.pipeline import GenerateOptions
from hsm.planner.base import PlannerStepError
from hsm.planner.rules import RulePlanner

TEXT = "a bedroom with a bed, a nightstand and a desk with a chair"
FAST = GenerateOptions(small_objects=False, wall_and_ceiling=False, extra_objects=False)


class Broken(RulePlanner):
    """The rule planner with one step replaced by ``error``."""

    def __init__(self, step: str, error: Exception) -> None:
        super().__init__()
        self.step, self.error = step, error

    def __getattribute__(self, name: str):
        if name != "step" and name == object.__getattribute__(self, "step"):
            err = object.__getattribute__(self, "error")

            def fail(*_a, **_k):
                raise err

            return fail
        return object.__getattribute__(self, name)


@pytest.mark.parametrize("step", ["group_motifs", "place_motifs", "motif_call"])
def test_a_failed_planner_step_is_a_report_entry(step):
    scene = hsm.generate(TEXT, seed=0, options=FAST, planner=Broken(step, PlannerStepError(f"{step}: no answer")))
    assert scene.objects
    assert any(f"{step}: no answer" in w for w in scene.report.warnings), scene.report.warnings


@pytest.mark.parametrize("step", ["group_motifs", "place_motifs", "motif_call", "extra_objects"])
def test_a_programming_error_in_a_step_surfaces(step):
    options = GenerateOptions(small_objects=False, wall_and_ceiling=False)
    # a roomy floor, so that the extras step is asked too (a full room asks for no extras)
    text = TEXT if step != "extra_objects" else "a living room of 8 m by 6 m with a sofa"
    with pytest.raises(ZeroDivisionError):
        hsm.generate(text, seed=0, options=options, planner=Broken(step, ZeroDivisionError("bug")))


@pytest.mark.parametrize("step", ["small_hosts", "distribute_small"])
def test_a_programming_error_in_a_small_object_step_surfaces(step):
    options = GenerateOptions(wall_and_ceiling=False, extra_objects=False)
    with pytest.raises(KeyError):
        hsm.generate(TEXT, seed=0, options=options, planner=Broken(step, KeyError("bug")))


def test_the_cli_exits_non_zero_with_the_traceback_on_a_bug(tmp_path, monkeypatch):
    import hsm.planner as planner_mod

    monkeypatch.setattr(planner_mod, "get_planner", lambda *_a, **_k: Broken("group_motifs", AttributeError("bug")))
    r = CliRunner().invoke(app, ["generate", TEXT, "-o", str(tmp_path / "o"), "-q", "--no-extra"])
    assert r.exit_code != 0 and r.exit_code != 2
    assert isinstance(r.exception, AttributeError)
    assert not (tmp_path / "o").exists()


def test_bad_input_is_still_a_clean_error():
    with pytest.raises(InputError):
        hsm.generate("   ")
