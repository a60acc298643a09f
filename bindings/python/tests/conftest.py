"""Shared fixtures: the paper's lightly damped cable on the project's default coefficient set."""

import os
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
def stay_cable_cli():
    """Run the `stay-cable` command in the repository (skipped where cargo is absent).

    STAY_CABLE_CLI names a `stay-cable` binary already built to run (CI sets it to the test
    build's, which `cargo run` would rebuild with other features: minutes on 2 cores); else it
    is `cargo run -p stay-cable-cli`."""
    built = os.environ.get("STAY_CABLE_CLI")
    if built:
        command = [built]
    elif shutil.which("cargo") is not None:
        command = ["cargo", "run", "--quiet", "-p", "stay-cable-cli", "--"]
    else:
        pytest.skip("cargo not installed")

    def run(*args, check=True):
        return subprocess.run(
            [*command, *args], cwd=REPO, capture_output=True, text=True, check=check
        )

    return run
