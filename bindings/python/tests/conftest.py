"""Shared fixtures: the paper's lightly damped cable on the project's default coefficient set."""

import pathlib
import shutil
import subprocess

import pytest

import stay_cable as sc

REPO = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def light():
    return sc.Scenario(sc.CableParams.light())


@pytest.fixture(scope="session")
def xtask():
    """Run `cargo xtask ...` in the repository (skipped where cargo is absent)."""
    if shutil.which("cargo") is None:
        pytest.skip("cargo not installed")

    def run(*args, check=True):
        return subprocess.run(
            ["cargo", "xtask", *args], cwd=REPO, capture_output=True, text=True, check=check
        )

    return run
