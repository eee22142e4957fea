"""Shared fixtures for the fmpy cross-checks.

The FMUs are built by `cargo xtask fmu` (tests/run-all.sh does it first); a missing FMU is a
test failure with a clear message, not a skip, so a broken build cannot pass silently.
"""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
FMU_DIR = TARGET / "fmu"
RELEASE = TARGET / "release"

JOINTS = ["hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"]


def _fmu(name: str) -> str:
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo xtask fmu` first")
    return str(path)


@pytest.fixture(scope="session")
def body_fmu() -> str:
    return _fmu("body")


@pytest.fixture(scope="session")
def controller_fmu() -> str:
    return _fmu("controller")


def release_binary(name: str) -> pathlib.Path:
    path = RELEASE / name
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo build --release --workspace` first")
    return path


def run_checked(args, **kwargs) -> subprocess.CompletedProcess:
    """Runs a command, failing the test with its output when it exits non-zero."""
    result = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kwargs)
    if result.returncode != 0:
        pytest.fail(f"{args} exited {result.returncode}\nstdout:\n{result.stdout}\nstderr:\n{result.stderr}")
    return result
