# Errors: Python exceptions of the bristlebot hierarchy, carrying exactly the
# one-line message the command line prints for the same input.
import os
import threading

import pytest

import bristlebot
from conftest import cli_error


def test_hierarchy():
    assert issubclass(bristlebot.Error, RuntimeError)
    for cls in (bristlebot.UsageError, bristlebot.ModelError):
        assert issubclass(cls, bristlebot.Error) and issubclass(cls, ValueError)
    for cls in (bristlebot.NumericFailure, bristlebot.InternalError):
        assert issubclass(cls, bristlebot.Error) and not issubclass(cls, ValueError)


def test_unknown_parameter_has_the_cli_message():
    message = cli_error("derive", "--order", "2", "--at", "xi=2,bogus=1")
    assert "bogus" in message
    with pytest.raises(bristlebot.UsageError) as e:
        bristlebot.derive(order=2, at={"xi": 2, "bogus": 1})
    assert str(e.value) == message


def test_malformed_value_has_the_cli_message():
    message = cli_error("derive", "--order", "2", "--at", "c=1/0")
    with pytest.raises(bristlebot.UsageError) as e:
        bristlebot.derive(order=2, at="c=1/0")
    assert str(e.value) == message


def test_missing_model_has_the_cli_message():
    message = cli_error("derive", "--model", "no_such_model")
    with pytest.raises(bristlebot.UsageError) as e:
        bristlebot.derive(model="no_such_model")
    assert str(e.value) == message


def test_malformed_model_file(tmp_path):
    bad = tmp_path / "bad.model"
    bad.write_text("this is not a model\n")
    message = cli_error("derive", "--order", "2", "--model", str(bad))
    assert message.startswith(f"{bad}:1: ")  # file and line
    # src/model/model.cpp still throws std::runtime_error for a malformed file
    # (bristlebot.Error here, exit status 2 on the command line); ModelError
    # once it throws the hierarchy's type.
    with pytest.raises(bristlebot.Error) as e:
        bristlebot.derive(order=2, model=bad)
    assert str(e.value) == message


def test_bad_arguments():
    for kwargs in ({"order": -1}, {"order": 2.5}, {"order": True}, {"order": 10**6},
                   {"digits": 0}, {"at": {"xi": "2,c=1"}}, {"at": 3}):
        with pytest.raises(bristlebot.UsageError):
            bristlebot.derive(**kwargs)
    with pytest.raises(bristlebot.UsageError, match="numeric=True needs a value for every parameter"):
        bristlebot.derive(order=2, numeric=True)
    with pytest.raises(bristlebot.UsageError, match="digits needs numeric=True"):
        bristlebot.derive(order=2, digits=20)


def test_numeric_failure_of_verify():
    # eta = 1.5: the tuned normal force would reach n <= 0 (README); the CLI exits 2.
    message = cli_error("verify", "--order", "2", "--eta", "1.5,1.4", "--no-reversal")
    with pytest.raises(bristlebot.NumericFailure) as e:
        bristlebot.verify(order=2, etas=[1.5, 1.4], reversal=False)
    assert str(e.value) == message


def test_sweep_errors():
    with pytest.raises(bristlebot.UsageError, match="robot 'nobody' not found"):
        bristlebot.sweep("nobody", 20, 120)
    message = cli_error("sweep", "--robot", os.path.join(os.path.dirname(bristlebot.__file__), "nothing.json"),
                        "--from", "20", "--to", "10")
    with pytest.raises(bristlebot.UsageError) as e:
        bristlebot.sweep(os.path.join(os.path.dirname(bristlebot.__file__), "nothing.json"), 20, 10)
    assert str(e.value) == message


def test_threads_are_serialized():
    # GiNaC is not thread-safe: concurrent calls must run one after the other
    # and give the same result as a single call.
    expected = bristlebot.derive(order=4, at={"xi": 2, "lambda": "1/2", "tan_alpha": "3/4", "c": "1/3"}).to_json()
    results, errors = [], []

    def work():
        try:
            results.append(bristlebot.derive(order=4, at="xi=2,lambda=1/2,tan_alpha=3/4,c=1/3").to_json())
        except Exception as exc:  # pragma: no cover - reported below
            errors.append(exc)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors and results == [expected] * 4


def test_gil_is_released_during_a_derivation():
    # While the engine runs in one thread, the interpreter keeps running the
    # others: the main thread's ticks go on during the call, with gaps much
    # shorter than the call (holding the GIL would make one gap of its length).
    import time

    done = threading.Event()
    span = []

    def work():
        t0 = time.monotonic()
        bristlebot.derive(order=30, at="xi=2,lambda=1/2,tan_alpha=3/4,c=1/3", numeric=True, digits=30, reversal=False)
        span.extend([t0, time.monotonic()])
        done.set()

    thread = threading.Thread(target=work)
    thread.start()
    ticks = []
    while not done.is_set():
        ticks.append(time.monotonic())
        time.sleep(0.005)
    thread.join()
    t0, t1 = span
    inside = [t for t in ticks if t0 <= t <= t1]
    gaps = [b - a for a, b in zip([t0] + inside, inside + [t1])]
    assert len(inside) >= 5, (t1 - t0, len(inside))
    assert max(gaps) < 0.5 * (t1 - t0), (t1 - t0, max(gaps))
