"""Bad input: each kind of malformed input gets one clear error naming
the problem (and its index), never a traceback and never an answer."""
import json
import math
import subprocess
import sys

import pytest

from snmotion.verify import ProblemError, instances, solve
from snmotion.verify.jsonio import instance_to_json

GOOD = instance_to_json(instances.make(3, "generic", 0), 30)


def _with(x=None, y=None):
    return (GOOD["x"] if x is None else x), (GOOD["y"] if y is None else y)


@pytest.mark.parametrize("x,y,message", [
    ([[1, 2, 3], [4, 5, 6], [7, 8, 9]], None, "x has 3 rows and 3 columns; expected n rows and n\\+1"),
    ([[1, 2, 3], [4, 5, 6]], [[1, 2, 3], [4, 5, 6]], "n = 2, but problem \\(1\\) needs n >= 3"),
    (None, [[1] * 5] * 4, "x is 3 x 4 but y is 4 x 5"),
    ([[1, 2, 3, 4], [1, 2, 3], [1, 2, 3, 4]], None, "x is ragged"),
    ([], None, "x is empty"),
    ("abc", None, "x must be a list of rows"),
    ([[1, 2, 3, 4], 5, [1, 2, 3, 4]], None, "x\\[1\\] must be a row of numbers"),
])
def test_shape_errors(x, y, message):
    with pytest.raises(ProblemError, match=message):
        solve(*_with(x, y))


@pytest.mark.parametrize("bad,message", [
    (float("nan"), "is not finite"),
    (float("inf"), "is not finite"),
    ("-Infinity", "is not finite"),
    ("NaN", "is not finite"),
    ("1.2.3", "is not a decimal number: '1.2.3'"),
    ("", "is not a decimal number"),
    (None, "has type NoneType"),
    (True, "is a boolean"),
    ([1.0], "has type list"),
    (1 + 2j, "has type complex"),
])
def test_entry_errors_name_the_entry(bad, message):
    y = [row[:] for row in GOOD["y"]]
    y[2][1] = bad
    with pytest.raises(ProblemError, match=message) as e:
        solve(*_with(y=y))
    assert "y[2][1]" in str(e.value)


@pytest.mark.parametrize("kw,message", [({"dps": 5}, "dps must be an integer >= 15"),
                                        ({"dps": "60"}, "dps must be an integer"),
                                        ({"tol": 0}, "tol must be in \\(0, 1\\)"),
                                        ({"tol": 2}, "tol must be in \\(0, 1\\)")])
def test_option_errors(kw, message):
    with pytest.raises(ProblemError, match=message):
        solve(*_with(), **kw)


def _cli(args, stdin=None):
    return subprocess.run([sys.executable, "-m", "snmotion", *args], input=stdin,
                          capture_output=True, text=True)


@pytest.mark.parametrize("content,message", [
    ("", "is empty; expected a JSON list of problems"),
    ("   \n", "is empty"),
    ("[1, 2", "is not valid JSON"),
    ("{\"x\": [], \"y\": []}", "single problem object"),
    ("42", "holds a JSON int; expected a JSON list"),
    ("[]", "is an empty list"),
    ("[[1, 2]]", "problem 0: expected an object with keys x and y"),
    ('[{"x": [[1, 2, 3, 4]]}]', "problem 0: missing key 'y'"),
])
def test_cli_file_errors(tmp_path, content, message):
    f = tmp_path / "p.json"
    f.write_text(content)
    r = _cli(["solve", str(f)])
    assert r.returncode == 2
    assert message in r.stderr
    assert "Traceback" not in r.stderr and r.stdout == ""


def test_cli_names_the_index_of_the_bad_problem(tmp_path):
    bad = dict(GOOD, x=[row[:3] for row in GOOD["x"]])
    nan = json.loads(json.dumps(GOOD))
    nan["x"][0][0] = "nan"
    for k, probs in ((1, [GOOD, bad]), (2, [GOOD, GOOD, nan])):
        f = tmp_path / "p.json"
        f.write_text(json.dumps(probs))
        r = _cli(["solve", str(f)])
        assert r.returncode == 2 and r.stdout == ""     # nothing solved before the error
        assert r.stderr.startswith(f"error: problem {k}: x")
        assert "Traceback" not in r.stderr


def test_cli_missing_file_and_bad_options(tmp_path):
    r = _cli(["solve", str(tmp_path / "nope.json")])
    assert r.returncode == 2 and "cannot read" in r.stderr and "Traceback" not in r.stderr
    f = tmp_path / "p.json"
    f.write_text(json.dumps([GOOD]))
    for args, msg in ((["--tol", "abc"], "--tol must be a number"),
                      (["--dps", "3"], "expected an integer >= 15"),
                      (["--backend", "fortran"], "invalid choice")):
        r = _cli(["solve", *args, str(f)])
        assert r.returncode == 2 and msg in r.stderr and "Traceback" not in r.stderr


def test_cli_instances_errors():
    r = _cli(["instances", "--n", "3", "--kind", "multiplicity_fails"])
    assert r.returncode == 2 and "needs n >= 4" in r.stderr and "Traceback" not in r.stderr
    r = _cli(["instances", "--n", "2"])
    assert r.returncode == 2 and "expected an integer >= 3" in r.stderr
    r = _cli(["instances", "--n", "3", "--kind", "generic", "--t-rel", "1e-3"])
    assert r.returncode == 2 and "--t-rel applies only" in r.stderr


def test_no_nan_in_any_result_of_a_degenerate_input():
    """All-zero, repeated and collinear directions are judged, not computed on."""
    zero = [[0] * 4 for _ in range(3)]
    assert solve(zero, zero).reason == "not_in_general_position"
    rep = [[1, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    assert solve(rep, rep).reason == "not_in_general_position"
    r = solve([[1e-300, 0, 0, 1e-300], [0, 1, 0, 1], [0, 0, 1e300, 1e300]],
              [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])
    assert r.case != "none" or r.reason
    for s in r.solutions:
        assert all(math.isfinite(float(v)) for v in s.alpha + s.beta)


def test_cli_backends_without_generated_code_say_so(tmp_path):
    probs = _cli(["instances", "--n", "7"]).stdout
    f = tmp_path / "p7.json"
    f.write_text(probs)
    for backend in ("c", "python"):
        r = _cli(["solve", "--backend", backend, str(f)])
        assert r.returncode == 2 and "run  snmotion codegen --n 7" in r.stderr
        assert "Traceback" not in r.stderr


@pytest.mark.parametrize("backend", ["c", "numpy"])
@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_a_value_not_finite_is_named_beside_a_zero_column_too(n, backend):
    """NaN or an infinity is an InputError naming its entry on every path of
    snmotion.solve (one problem, a batch), also where a column is zero too
    (the C solver of n >= 4 scales the columns first and reports the zero
    column)."""
    import numpy as np
    import snmotion
    rng = np.random.default_rng(n)
    x, y = rng.normal(size=(n, n + 1)), rng.normal(size=(n, n + 1))
    x[:, 0] = 0.0
    for bad in (np.nan, np.inf):
        y2 = y.copy()
        y2[1, 2] = bad
        with pytest.raises(snmotion.InputError, match=r"y has a non-finite entry .* at index \(1, 2\)"):
            snmotion.solve(x, y2, backend=backend)
        with pytest.raises(snmotion.InputError, match=r"y has a non-finite entry .* at index \(0, 1, 2\)"):
            snmotion.solve(x[None], y2[None], backend=backend)
    # without the value not finite, the zero column is what the answer says
    assert snmotion.solve(x, y, backend=backend).status == snmotion.Status.NOT_GENERAL_POSITION
