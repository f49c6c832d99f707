"""Every gallery model on every surface (issue 24, item 3): the command line's
derive, export (C++, sympy, Wolfram, MATLAB), verify and verify --plot, the
Python module's derive and verify, and the "Regenerate with" line of each
export header, at each model's default point.

The models are every derivations/*.model (a glob: a model added there is
covered without editing this file). A model's default point is its `example`
statement; the paper's bristle-bot models, which declare none, take the paper's
point (verify's default for them), given with --at; a model without parameters
(van der Pol, Mathieu) needs none.

Each check compares two independent routes: Python's document with the CLI's
(byte for byte), the sympy export's coefficients with the JSON's exact strings
(exactly, through sympy), and each export with the one its own regenerate line
writes (byte for byte). verify is judged by its own pass rule (exit 0)."""
import glob
import json
import os
import re
import shlex
import subprocess

import pytest
import sympy

import bristlebot
from conftest import CLI, run_cli

DERIVATIONS = os.path.join(os.environ["BRISTLEBOT_SOURCE_DIR"], "derivations")
PAPER_POINT = "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3"
ORDER = 3  # derive and export; verify runs at order 4, the order docs/models.md shows


def _point(path):
    with open(path) as f:
        lines = f.read().splitlines()
    declares_example = any(re.match(r"\s*example\b", line) for line in lines)
    # The paper's models declare xi and lambda and no example; a model without
    # parameters (van der Pol, Mathieu) is numeric as it stands.
    paper = any(re.match(r"\s*parameter\s+xi\b", line) for line in lines)
    return PAPER_POINT if paper and not declares_example else None


# name -> the --at of its default point (None: the model's example point)
MODELS = {os.path.basename(p)[:-len(".model")]: _point(p) for p in sorted(glob.glob(os.path.join(DERIVATIONS, "*.model")))}


def at_args(model):
    return [] if MODELS[model] is None else ["--at", MODELS[model]]


def test_the_glob_finds_the_gallery():
    assert {"bristlebot", "duffing", "pendulum", "twoleg"} <= set(MODELS), sorted(MODELS)


@pytest.mark.parametrize("model", sorted(MODELS))
def test_python_derive_is_the_cli_document(model):
    status, out, err = run_cli("derive", "--model", model, "--order", str(ORDER), *at_args(model), "--json", "-")
    assert status == 0, err
    assert bristlebot.derive(model=model, order=ORDER, at=MODELS[model]).to_json() == out


def regenerate_line(text, comment):
    m = re.search(re.escape(comment) + r" Regenerate with: (bristlebot export .*?)(?: \*\))?\n", text)
    assert m, "no Regenerate line"
    return m.group(1)


@pytest.mark.parametrize("model", sorted(MODELS))
def test_exports_and_their_regenerate_lines(model, tmp_path):
    order = ORDER
    first = tmp_path / "first"
    first.mkdir()
    status, _, err = run_cli("export", "--model", model, "--order", str(order), *at_args(model),
                             "--cpp", str(first / "cpp"), "--sympy", str(first / "m.py"),
                             "--mathematica", str(first / "m.wl"), "--matlab", str(first / "matlab"))
    assert status == 0, err
    stem = [p.name for p in (first / "cpp").iterdir() if p.suffix == ".h"][0][:-2]
    outputs = {  # the file, its comment leader, the placeholder the line uses for it
        "cpp": (first / "cpp" / (stem + ".h"), "//", "DIR"),
        "sympy": (first / "m.py", "#", "FILE.py"),
        "mathematica": (first / "m.wl", "(*", "FILE.wl"),
        "matlab": (first / "matlab" / (stem + "_coefficients.m"), "%", "DIR"),
    }
    for kind, (path, comment, placeholder) in outputs.items():
        line = regenerate_line(path.read_text(), comment)
        again = tmp_path / ("again_" + kind)
        words = shlex.split(line)
        assert words[0] == "bristlebot"
        words[0] = CLI
        words[words.index(placeholder)] = str(again)
        p = subprocess.run(words, capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, (line, p.stderr)
        regenerated = again / path.name if placeholder == "DIR" else again
        assert regenerated.read_bytes() == path.read_bytes(), "%s: %s writes another file" % (kind, line)

    # The sympy module's coefficients are the JSON's exact strings.
    status, out, err = run_cli("derive", "--model", model, "--order", str(order), *at_args(model), "--json", "-")
    doc = json.loads(out)
    p = subprocess.run(["/usr/bin/python3", "-c",
                        "import json, m; print(json.dumps({k: str(v) for k, v in m.coefficients.items()}))"],
                       cwd=first, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    exported = json.loads(p.stdout)
    for name, orders in doc["series"].items():
        for j, harmonics in enumerate(orders):
            for h in harmonics:
                key = "%s_%d_cos_%d" % (name, j, h["k"])
                assert sympy.simplify(sympy.sympify(exported[key]) - bristlebot.sympify(h["cos"])) == 0, key
    # No mean-velocity functions for a model without velocity (they would return 0).
    header = outputs["cpp"][0].read_text()
    assert ("mean_velocity_sum" in header) == bool(doc["mean_velocity"])
    assert (first / "matlab" / (stem + "_mean_velocity.m")).exists() == bool(doc["mean_velocity"])


@pytest.mark.parametrize("model", sorted(MODELS))
def test_verify_on_both_interfaces_and_its_plot(model, tmp_path):
    # verify at the default point and the default eta ladder, as `verify --model NAME --order 4`.
    plot = tmp_path / "errors.svg"
    status, out, err = run_cli("verify", "--model", model, "--order", "4", *at_args(model), "--plot", str(plot))
    assert status == 0, out[-2000:] + err
    assert out.rstrip().endswith("verify     passed")
    svg = plot.read_text()
    assert svg.startswith("<?xml") and "model " + model in svg, svg[:300]
    # Python's verify is the CLI's document, byte for byte.
    status, text, err = run_cli("verify", "--model", model, "--order", "4", *at_args(model), "--json", "-")
    assert status == 0, err
    r = bristlebot.verify(model=model, order=4, at=MODELS[model])
    assert r.ok, r.failures
    assert r.to_json() == text


def test_regenerate_line_of_a_model_file(tmp_path):
    """Finding 2: a model read from a file of the user's (here with a space in its name and a
    file name that is not the declared model name) gets --model as the user gave it, shell-quoted."""
    model_text = open(os.path.join(os.environ["BRISTLEBOT_SOURCE_DIR"], "derivations", "duffing.model")).read()
    (tmp_path / "my duffing.model").write_text(model_text)
    p = subprocess.run([CLI, "export", "--model", "./my duffing.model", "--order", "3", "--at", "mu=1/2,kappa=2,nu=1",
                        "--sympy", "a.py"], cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    line = regenerate_line((tmp_path / "a.py").read_text(), "#")
    assert "--model './my duffing.model'" in line, line
    words = shlex.split(line)
    words[0] = CLI
    words[words.index("FILE.py")] = "b.py"
    p = subprocess.run(words, cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode == 0, (line, p.stderr)
    assert (tmp_path / "a.py").read_bytes() == (tmp_path / "b.py").read_bytes()
