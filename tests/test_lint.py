"""Static checks on the modules made clean so far: ruff (lint and format) and mypy.

The list of files is ``[tool.mypy] files`` in ``pyproject.toml``; widen it module by module.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FILES: list[str] = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["mypy"]["files"]


def _tool(name: str) -> str:
    exe = Path(sys.executable).with_name(name)
    found = str(exe) if exe.exists() else shutil.which(name)
    if found is None:
        pytest.skip(f"{name} is not installed (it comes with the `dev` extra)")
    return found


def _run(*cmd: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)


def test_clean_files_exist() -> None:
    missing = [f for f in FILES if not (ROOT / f).is_file()]
    assert not missing, f"listed in [tool.mypy] files but missing: {missing}"


def test_ruff_check() -> None:
    r = _run(_tool("ruff"), "check", "--no-cache", *FILES)
    assert r.returncode == 0, r.stdout + r.stderr


def test_ruff_format() -> None:
    r = _run(_tool("ruff"), "format", "--no-cache", "--check", *FILES)
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy() -> None:
    r = _run(_tool("mypy"), "--no-incremental", "--cache-dir", "/dev/null")
    assert r.returncode == 0, r.stdout + r.stderr
