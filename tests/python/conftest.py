# Shared helpers of the Python module's tests (run by ctest with Debian's
# /usr/bin/python3, PYTHONPATH = the module in the build tree and
# BRISTLEBOT_CLI = the bristlebot executable of the same build).
import json
import os
import subprocess

import pytest

CLI = os.environ.get("BRISTLEBOT_CLI", "")


def run_cli(*args):
    """The command line's (exit status, stdout, stderr)."""
    if not CLI:
        pytest.fail("BRISTLEBOT_CLI is not set (run the tests through ctest)")
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    status, out, err = run_cli(*args, "--json", "-")
    assert status == 0, err
    return out, json.loads(out)


def cli_error(*args):
    """The one-line message of a failing command, without the 'bristlebot: error: ' prefix."""
    status, out, err = run_cli(*args)
    assert status == 2, (status, out, err)
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("bristlebot: error: "), err
    return lines[0][len("bristlebot: error: "):]
