"""bristlebot: the perturbation engine of the bristle-bot from Python.

    import bristlebot
    d = bristlebot.derive(order=6, at={"xi": 2, "lambda": "1/2", "tan_alpha": "3/4", "c": "1/3"})
    d.mean_velocity[2]            # Fraction(-3, 13), the paper's w*
    d.mean_velocity_at(0.1)       # sum_j 0.1^j mean(w_j), a float
    d.evaluate(eta, tau)["theta"] # numpy, eta and tau broadcast together

derive(), verify() and sweep() are the command line's `derive --json`,
`verify --json` and `sweep --csv`, with the same parameter names, the same
results and the same one-line error messages, as Python exceptions:

    Error (RuntimeError)
     +-- UsageError (also ValueError)   bad argument, unknown parameter, missing file
     +-- ModelError (also ValueError)   malformed or unsolvable model
     +-- NumericFailure                 an integration or evaluation failed
     +-- InternalError                  a bug of the engine

Exact coefficients are fractions.Fraction where they are real rationals and
otherwise strings in GiNaC's input syntax (irrational or complex numbers,
symbolic expressions, decimals of numeric=True runs); bristlebot.sympify()
reads such a string into sympy exactly. The engine is single-threaded
(GiNaC): calls from several Python threads run one after the other, each
without the GIL. See docs/python.md.
"""

import json
import math
import numbers
import re
from fractions import Fraction
from typing import NamedTuple

import numpy as np

from . import _core, _ginac_syntax
from ._core import Error, InternalError, ModelError, NumericFailure, UsageError

__all__ = [
    "derive", "verify", "sweep", "sympify", "Derivation", "Harmonic", "VerifyReport", "SweepResult",
    "Error", "UsageError", "ModelError", "NumericFailure", "InternalError",
]

# The command line's limit (src/cli/common.cpp, parse_order): beyond it a run
# is impractical even in double, so a typo gets an error instead of a hang.
_MAX_ORDER = 2000

_RATIONAL = re.compile(r"-?[0-9]+(/[0-9]+)?\Z")


def _exact(text):
    """A JSON exact string as Python: Fraction if a real rational, else the string."""
    return Fraction(text) if _RATIONAL.match(text) else text


def _value(x):
    # The JSON writes a non-finite double as null.
    return math.nan if x is None else float(x)


def _check_order(order, name="order"):
    if isinstance(order, bool) or not isinstance(order, numbers.Integral) or order < 0:
        raise UsageError(f"{name} must be a non-negative integer (got {order!r})")
    if order > _MAX_ORDER:
        raise UsageError(f"{name} {order} is too large (at most {_MAX_ORDER})")
    return int(order)


def _flag(value, name):
    """A yes/no argument: True or False (numpy's bool too), never a string such as "no"."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise UsageError(f"{name} must be True or False (got {type(value).__name__})")


def _point_text(value, name):
    if isinstance(value, bool):
        raise UsageError(f"at: the value of {name} must be a number (got {value!r})")
    if isinstance(value, Fraction):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        # repr is the shortest decimal that reads back as this double; the
        # engine reads a decimal exactly (0.1 is 1/10).
        if not math.isfinite(float(value)):
            raise UsageError(f"at: the value of {name} must be finite (got {value!r})")
        return repr(float(value))
    if isinstance(value, str):
        return value.strip()
    raise UsageError(f"at: the value of {name} must be a number or a string (got {type(value).__name__})")


def _point_spec(at):
    """The --at text of a parameter point: None, "NAME=VALUE,...", or a mapping."""
    if at is None:
        return ""
    if isinstance(at, str):
        return at
    if not hasattr(at, "items"):
        raise UsageError(f"at must be a dict NAME -> VALUE or a string 'NAME=VALUE,...' (got {type(at).__name__})")
    items = []
    for name, value in at.items():
        text = _point_text(value, name)
        if not isinstance(name, str) or any(ch in name + text for ch in ",="):
            raise UsageError(f"at: malformed entry {name!r}: {value!r}")
        items.append(f"{name}={text}")
    return ",".join(items)


def sympify(text, symbols=()):
    """A GiNaC input-syntax string (an exact coefficient) as a sympy expression, exactly.

    sympy.sympify reads the same syntax except for two names: Pi (sympy's pi)
    and lambda (a Python keyword: here it becomes Symbol("lambda")). Names in
    `symbols` are always symbols, never sympy functions (e.g. a parameter gamma).
    """
    import sympy

    names = {"Pi": sympy.pi}
    for s in symbols:
        names[s] = sympy.Symbol(s)
    # One pass that builds each sum and product whole (_ginac_syntax: the same canonical
    # expression, without sympify's quadratic pairwise sums); sympy's parser for anything else.
    try:
        return _ginac_syntax.parse(str(text), dict(names, I=sympy.I))
    except ValueError:
        pass
    names["lambda__bristlebot"] = sympy.Symbol("lambda")
    names.pop("lambda", None)
    return sympy.sympify(re.sub(r"\blambda\b", "lambda__bristlebot", str(text)), locals=names)


class Harmonic(NamedTuple):
    """One harmonic cos*cos(k tau) + sin*sin(k tau) of a series order; values are doubles or None."""
    k: int
    cos: object
    sin: object
    cos_value: object = None
    sin_value: object = None


class Derivation:
    """The series of a model to order K at a parameter point (the JSON of `bristlebot derive`).

    mean_velocity[j], omega_inv[p], forcing_amplitude[j], eta_of_r0[j]: exact
    coefficients of the small parameter's powers; constants[name][j]: those of a
    resonant model's unknown constants (empty dict otherwise); series[name][j]: the
    harmonics (Harmonic) of order j of theta, w, n, f. *_values: the doubles
    (numpy arrays) when every parameter is numeric, else None.
    """

    def __init__(self, document_text):
        self._text = document_text
        doc = json.loads(document_text)
        self._doc = doc
        self.model = doc["model"]
        self.order = doc["order"]
        self.small_parameter = doc["small_parameter"]
        self.ring = doc["ring"]
        self.parameters = {name: _exact(p["exact"]) for name, p in doc["parameters"].items()}
        self.parameter_values = {name: p.get("value") for name, p in doc["parameters"].items()}
        self.numeric = all(v is not None for v in self.parameter_values.values())
        self.series = {
            name: [[Harmonic(h["k"], _exact(h["cos"]), _exact(h["sin"]), h.get("cos_value"), h.get("sin_value"))
                    for h in order] for order in orders]
            for name, orders in doc["series"].items()
        }
        for key in ("mean_velocity", "omega_inv", "forcing_amplitude", "eta_of_r0"):
            entries = doc.get(key, [])
            setattr(self, key, [_exact(e["exact"]) for e in entries])
            setattr(self, key + "_values", np.array([_value(e["value"]) for e in entries]) if self.numeric else None)
        # A resonant model's unknown constants: name -> exact coefficients c_0..c_K
        # (constants_values: name -> numpy array, when every parameter is numeric).
        constants = doc.get("constants", {})
        self.constants = {name: [_exact(e["exact"]) for e in entries] for name, entries in constants.items()}
        self.constants_values = ({name: np.array([_value(e["value"]) for e in entries])
                                  for name, entries in constants.items()} if self.numeric else None)
        first = doc.get("first_order_forcing", {})
        self.first_order_forcing = {key: _exact(first[key]) for key in ("rho_omega", "phi_omega") if key in first}

    def __repr__(self):
        return (f"<bristlebot.Derivation {self.model} order {self.order} in {self.small_parameter}, "
                f"ring {self.ring}, {', '.join(f'{k}={v}' for k, v in self.parameters.items())}>")

    def to_json(self):
        """The JSON document, byte for byte what `bristlebot derive --json -` prints."""
        return self._text

    def _require_values(self, what):
        if not self.numeric:
            symbolic = [name for name, v in self.parameter_values.items() if v is None]
            raise UsageError(f"{what} needs a value for every parameter; {', '.join(symbolic)} "
                             f"{'is' if len(symbolic) == 1 else 'are'} symbolic (give them in derive(at=...))")

    def _truncation(self, order):
        if order is None:
            return self.order
        order = _check_order(order)
        if order > self.order:
            raise UsageError(f"order {order} is beyond the derivation's order {self.order}")
        return order

    def mean_velocity_at(self, eta, order=None):
        """sum_{j<=order} eta^j mean_velocity[j] (doubles; order defaults to the derivation's).

        eta: a number (-> float) or an array of any shape (-> an array of that shape).
        """
        self._require_values("mean_velocity_at()")
        top = self._truncation(order)
        x = np.asarray(eta, dtype=float)
        acc = np.zeros_like(x)
        for c in self.mean_velocity_values[top::-1]:
            acc = acc * x + c
        return float(acc) if acc.ndim == 0 else acc

    def evaluate(self, eta, tau, names=None, order=None):
        """{name: sum_{j<=order} eta^j x_j(tau)} for the series `names` (default all), in doubles.

        eta and tau (numbers or arrays) broadcast together like numpy operands;
        each value has the broadcast shape, a float if both are numbers.
        """
        self._require_values("evaluate()")
        top = self._truncation(order)
        x, t = np.broadcast_arrays(np.asarray(eta, dtype=float), np.asarray(tau, dtype=float))
        names = list(self.series) if names is None else list(names)
        for name in names:
            if name not in self.series:
                raise UsageError(f"no series '{name}' (the model has {', '.join(self.series)})")
        # cos(k tau), sin(k tau) for every k that occurs, computed once.
        kmax = max((h.k for name in names for order in self.series[name] for h in order), default=0)
        cos_k = [np.cos(k * t) for k in range(kmax + 1)]
        sin_k = [np.sin(k * t) for k in range(kmax + 1)]
        out = {}
        for name in names:
            acc = np.zeros(x.shape)
            for harmonics in self.series[name][top::-1]:  # Horner in eta
                term = np.zeros(x.shape)
                for h in harmonics:
                    term = term + _value(h.cos_value) * cos_k[h.k] + _value(h.sin_value) * sin_k[h.k]
                acc = acc * x + term
            out[name] = float(acc) if acc.ndim == 0 else acc
        return out

    def sympy(self):
        """Every coefficient as a sympy expression (needs sympy): a dict with the attributes' names."""
        names = set(self.parameters) | {self.small_parameter}
        convert = lambda v: sympify(v, names)
        out = {key: [convert(v) for v in getattr(self, key)]
               for key in ("mean_velocity", "omega_inv", "forcing_amplitude", "eta_of_r0")}
        out["series"] = {name: [[Harmonic(h.k, convert(h.cos), convert(h.sin), h.cos_value, h.sin_value) for h in order]
                                for order in orders] for name, orders in self.series.items()}
        out["constants"] = {name: [convert(v) for v in values] for name, values in self.constants.items()}
        out["parameters"] = {name: convert(v) for name, v in self.parameters.items()}
        out["first_order_forcing"] = {key: convert(v) for key, v in self.first_order_forcing.items()}
        return out


def derive(order=4, model="bristlebot", at=None, numeric=False, digits=None, reversal=True, symbolic=False,
           yes=False):
    """Expand `model` (a name under derivations/ or a .model path) to `order` at the point `at`.

    at: {"xi": 2, "lambda": "1/2", ...} or "xi=2,lambda=1/2"; values exact
    (int, Fraction, "3/2", "0.25" = 1/4; a float is read as its shortest
    decimal). Parameters left out stay symbols. Without at, the model's
    example point if it declares one (origin "example point"), as
    `bristlebot derive` does; symbolic=True: every parameter symbolic.
    numeric=True: double coefficients (CLN floats of `digits` digits if
    given), every parameter numeric. reversal=False skips omega_inv.
    A request estimated beyond 120 s raises UsageError unless yes=True.
    Returns a Derivation.
    """
    order = _check_order(order)
    if digits is not None:
        if isinstance(digits, bool) or not isinstance(digits, numbers.Integral) or digits <= 0:
            raise UsageError(f"digits must be a positive integer (got {digits!r})")
    if not isinstance(model, str):
        model = str(model)  # e.g. a pathlib.Path
    text = _core.derive(model=model, at=_point_spec(at), order=order, numeric=_flag(numeric, "numeric"),
                        digits=int(digits or 0), reversal=_flag(reversal, "reversal"), symbolic=_flag(symbolic, "symbolic"),
                        yes=_flag(yes, "yes"))
    return Derivation(text)


def _table(rows):
    """A list of JSON rows as {column: numpy array} (null -> nan)."""
    if not rows:
        return {}
    return {key: np.array([_value(row[key]) for row in rows]) for key in rows[0]}


class VerifyReport:
    """The series against direct integration (`bristlebot verify --json`), for any model.

    errors[quantity]: {"error": array, "order": array} for every quantity of
    the model's own equations ("theta max", "theta k=1", "mean(w)"), one
    entry per eta; the bristle-bot also has tables["ngiven" | "forced" |
    "reversal"]: {column: numpy array}, one row per eta; predicted[...]: the
    predicted convergence orders ("model" for the model's own equations);
    eta_ladder: how the default etas were chosen (None if given); ok,
    failures: the pass/fail verdict and its reasons (an order short by more
    than 0.3, a Floquet multiplier outside the unit circle).
    """

    def __init__(self, document_text):
        self._text = document_text
        doc = json.loads(document_text)
        self.document = doc
        # The paper's report carries the model file's under "model_file".
        own = doc.get("model_file", doc)
        self.ok = doc["ok"] and own["ok"]
        self.failures = list(doc["failures"]) + (list(own["failures"]) if own is not doc else [])
        self.order = doc["order"]
        self.point = doc["point"]
        self.model = own["model"]
        self.etas = np.array(doc["eta"], dtype=float)
        self.max_floquet = max(doc["max_floquet"], own["max_floquet"])
        self.eta_ladder = doc.get("eta_ladder")
        self.tables, self.predicted = {}, {"model": own["predicted_order"]}
        for name in ("ngiven", "forced", "reversal"):
            if name in doc:
                self.tables[name] = _table(doc[name]["rows"])
                self.predicted[name] = doc[name]["predicted_order"]
        self.errors = {e["quantity"]: {"error": np.array(e["error"], dtype=float),
                                       "order": np.array([_value(x) for x in e["order"]])}
                       for e in own["errors"]}

    def __repr__(self):
        return f"<bristlebot.VerifyReport order {self.order} at {self.point}: {'passed' if self.ok else 'FAILED'}>"

    def to_json(self):
        """The JSON document of `bristlebot verify --json -`."""
        return self._text


def verify(order=4, model="bristlebot", at=None, etas=None, reversal=True, yes=False):
    """Check the series of `order` against periodic orbits of the integrated equations, for any model.

    at: as for derive(), every parameter numeric (default: the model's
    example point; for the paper's bristle-bot models the paper's point
    xi=2, lambda=1/2, tan_alpha=3/4, c=1/3); etas: decreasing amplitudes
    (default: chosen from the series as `bristlebot verify` does, see
    VerifyReport.eta_ladder). A request estimated beyond 120 s raises
    UsageError unless yes=True. Returns a VerifyReport.
    """
    order = _check_order(order)
    spec = _point_spec(at)
    eta_list = [] if etas is None else [float(e) for e in np.ravel(np.asarray(etas, dtype=float))]
    if etas is not None and (not eta_list or not all(e > 0 and math.isfinite(e) for e in eta_list)):
        raise UsageError(f"etas must be a non-empty list of positive numbers (got {etas!r})")
    return VerifyReport(_core.verify(model=str(model), at=spec, order=order, etas=eta_list, reversal=_flag(reversal, "reversal"),
                                     yes=_flag(yes, "yes")))


class SweepResult:
    """A physical robot against motor frequency (`bristlebot sweep`).

    table: {column: numpy array} with the CSV's columns (f_Hz, Omega_rad_per_s,
    ..., vbar_orderK_m_per_s, and vbar_sim_* with simulate=True; NaN outside
    the model's regime), and the status columns ("status", "sim_status") as
    numpy arrays of str ("ok", "n_not_positive", "series_diverging", ...);
    reversal: the predicted reversal (Omega_leading, Omega_2, Omega_4 in
    rad/s, delta2, delta4, r0, eps); simulated_reversal_hz: sign changes of
    the simulated mean speed.
    """

    def __init__(self, result):
        self.robot = result["robot"]
        self.columns = list(result["columns"])
        self.table = {name: np.asarray(col) for name, col in dict(result["table"]).items()}
        self.reversal = dict(result["reversal"])
        self.simulated_reversal_hz = result["simulated_reversal_hz"]

    def __repr__(self):
        return f"<bristlebot.SweepResult {self.robot}: {len(self.table['f_Hz'])} frequencies, columns {', '.join(self.columns)}>"


def sweep(robot=None, f_from=None, f_to=None, points=41, order=4, simulate=False, set=None,
          model="bristlebot_forced", threads=0):
    """Mean speed of a physical robot from f_from to f_to Hz (`points` frequencies, linearly spaced).

    robot: a robot file (JSON) or the name of one under derivations/robots/
    ("toothbrush", "lab_robot"); set: SI overrides {"M": 0.01, ...} or
    "M=0.01,...". order: series through r0^order (>= 2); simulate=True also
    integrates the dimensional model at every frequency. threads: worker
    processes for the series and threads for the integrations (0 = all
    cores). Returns a SweepResult.
    """
    if f_from is None or f_to is None:
        raise UsageError("sweep needs f_from and f_to (Hz)")
    order = _check_order(order)
    if isinstance(points, bool) or not isinstance(points, numbers.Integral):
        raise UsageError(f"points must be an integer (got {points!r})")
    if isinstance(threads, bool) or not isinstance(threads, numbers.Integral) or threads < 0:
        raise UsageError(f"threads must be a non-negative integer (got {threads!r})")
    try:
        lo, hi = float(f_from), float(f_to)
    except (TypeError, ValueError):
        raise UsageError(f"f_from and f_to must be numbers in Hz (got {f_from!r}, {f_to!r})") from None
    return SweepResult(_core.sweep(robot="" if robot is None else str(robot), set=_point_spec(set), model=str(model),
                                   from_hz=lo, to_hz=hi, points=int(points), order=order, simulate=_flag(simulate, "simulate"),
                                   threads=int(threads)))
