# One rule for every interface (issue 23, audit findings 1, 7, 8, 24, 33):
# the command line and the Python module give the same JSON, byte for
# byte, for the same request; a model's example point is used by both when
# no point is given, labelled "example point"; symbolic=True / --symbolic
# is all-symbolic; both refuse the same over-long requests with their own
# override; verify works for any model in both. Detects change between the
# interfaces (the CLI is the reference), and checks the values of the rule:
# the example point of duffing.model is mu=1/2, kappa=2, nu=1 and its
# symbolic result keeps mu, kappa, nu free.
import json
import os
import pathlib

import pytest

import bristlebot
from conftest import cli_error, run_cli

DERIVATIONS = pathlib.Path(__file__).resolve().parents[2] / "derivations"


def cli_text(*args):
    status, out, err = run_cli(*args, "--json", "-")
    assert status == 0, err
    return out


@pytest.mark.parametrize("request_", [
    dict(model="duffing", order=3),                              # the example point
    dict(model="duffing", order=3, symbolic=True),               # all symbolic
    dict(model="duffing", order=3, at="mu=1/3"),                 # given values, others symbolic
    dict(model="bristlebot", order=2),                           # no example point: symbolic
    dict(model="modulated_pole", order=4),                       # its example a=3/2
])
def test_derive_json_byte_for_byte(request_):
    args = ["derive", "--model", request_["model"], "--order", str(request_["order"])]
    if request_.get("symbolic"):
        args.append("--symbolic")
    if "at" in request_:
        args += ["--at", request_["at"]]
    assert bristlebot.derive(**request_).to_json() == cli_text(*args)


def test_example_point_is_labelled_and_symbolic_is_free():
    d = bristlebot.derive(model="duffing", order=3)
    doc = json.loads(d.to_json())
    assert d.ring == "exact"
    assert {name: (p["exact"], p["origin"]) for name, p in doc["parameters"].items()} == {
        "mu": ("1/2", "example point"), "kappa": ("2", "example point"), "nu": ("1", "example point")}
    s = bristlebot.derive(model="duffing", order=3, symbolic=True)
    assert s.ring == "symbolic"
    assert s.parameters == {"mu": "mu", "kappa": "kappa", "nu": "nu"}
    given = json.loads(bristlebot.derive(model="duffing", order=1, at="mu=1/2,kappa=2,nu=1").to_json())
    assert {p["origin"] for p in given["parameters"].values()} == {"given"}
    # The summary says where the values came from.
    status, out, err = run_cli("derive", "--model", "duffing", "--order", "1")
    assert status == 0, err
    assert "example point" in out and "--symbolic" in out
    status, out, err = run_cli("derive", "--model", "duffing", "--order", "1", "--symbolic")
    assert status == 0 and "example point" not in out and "ring: symbolic" in out


def test_symbolic_with_values_is_refused_alike():
    msg = cli_error("derive", "--model", "duffing", "--order", "1", "--symbolic", "--at", "mu=1")
    assert msg == "give either --at or --symbolic, not both"
    with pytest.raises(bristlebot.UsageError, match=r"^give either at= or symbolic=True, not both$"):
        bristlebot.derive(model="duffing", order=1, symbolic=True, at="mu=1")


def test_cost_guard_on_both_interfaces():
    # Symbolic bristle-bot: 0.8 s at K = 6, x6 per order -> K = 9 estimated 173 s > 120 s.
    msg = cli_error("derive", "--order", "9")
    assert "is estimated to take 3 minutes" in msg and "add --yes" in msg
    with pytest.raises(bristlebot.UsageError, match=r"estimated to take 3 minutes .*pass yes=True"):
        bristlebot.derive(order=9)
    # --check is part of the estimate (symbolic check x60 per order: K = 4 ~ 9 min).
    msg = cli_error("derive", "--order", "4", "--check")
    assert msg.startswith("derive --order 4 --check with symbolic parameters is estimated to take"), msg
    # A rational point at order 70 (0.6 s (70/32)^7.2 = 170 s + the reversal series).
    with pytest.raises(bristlebot.UsageError, match="estimated"):
        bristlebot.derive(order=70, at="xi=2,lambda=1/2,tan_alpha=3/4,c=1/3")
    # verify is guarded too.
    msg = cli_error("verify", "--order", "2000")
    assert msg.startswith("verify --order 2000 is estimated to take more than"), msg
    with pytest.raises(bristlebot.UsageError, match=r"^verify\(order=2000\) is estimated to take .*pass yes=True"):
        bristlebot.verify(order=2000)


def test_default_orders_agree():
    import inspect
    assert inspect.signature(bristlebot.derive).parameters["order"].default == 4
    assert inspect.signature(bristlebot.verify).parameters["order"].default == 4
    # The command line's defaults, shown by CLI11 as "INT=4" on the --order line.
    for command in ("derive", "verify"):
        status, out, _ = run_cli(command, "--help")
        order_line = [line for line in out.splitlines() if "--order" in line]
        assert status == 0 and order_line and "INT=4" in order_line[0], (command, order_line)


@pytest.mark.parametrize("model", ["duffing", "shaken_floor", "bristlebot_forced", "modulated_pole",
                                   str(DERIVATIONS / "pendulum.model")])
def test_verify_any_model_equals_the_cli(model):
    r = bristlebot.verify(model=model, order=2)
    assert r.ok, r.failures
    assert r.to_json() == cli_text("verify", "--model", model, "--order", "2")
    # Every judged slope of the model's own equations reaches K+1 - 0.3.
    for quantity, e in r.errors.items():
        judged = [o for o in e["order"] if o == o]
        assert all(o >= 3 - 0.3 for o in judged), (quantity, e["order"])
    assert r.eta_ladder is not None and r.eta_ladder["eta"] == list(r.etas)
