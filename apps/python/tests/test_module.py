"""The Python module against the CLI (docs/python.md).

Each subcommand runs on a shipped config through the built rgeso-tune (RGESO_TUNE)
and through the module; every number of report.json must be the module's (the same
library run: equal to the last bit), every key present in both. The arrays the module
adds beside the report (`responses`, `series`) are checked against the report's own
numbers. Run by ctest (python.module) with PYTHONPATH at the built module.
"""
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import rgeso

CLI = os.environ["RGESO_TUNE"]
CONFIGS = pathlib.Path(os.environ["RGESO_CONFIGS"])

# Keys not compared. Wall-clock times, which differ between two runs:
TIMING_KEYS = {"seconds", "global_seconds", "redesign_time_us"}
# and the report header's keys that name the tool's version and the config's path (the
# module's header has "<dict>" for a dict):
HEADER_KEYS = {"tool", "config"}
# Keys the module adds beside the report (the CLI writes these data as plots and CSV).
EXTRA_KEYS = {"responses", "series"}


# The keys that become numpy arrays on these configs (docs/python.md, "Arrays"; list
# elements as []), besides `responses` and `series`.
DESIGN = {"design.controller_gains", "design.observer_gains", "design.resonance_frequencies",
          "design.resonant_peak_db", "design.zeta_d", "design.zeta_n"}
POLES = {"closed_loop.poles"}
REALISATION = {"realisation.A_z", "realisation.B_1z", "realisation.B_2z", "realisation.C_z", "realisation.D_1z",
               "realisation.alpha", "realisation.beta"}
ARRAY_KEYS = {
    "margins": DESIGN | POLES,
    "tune": DESIGN | POLES | REALISATION | {"robust.worst_case.omega", "tuning.solver_codes"},
    "robust_check": DESIGN | POLES | {"robust.worst_case.omega"},
    "export": DESIGN | {"implementation.closed_loop.poles", "implementation.continuous.closed_loop.poles",
                        "implementation.delta_sections", "implementation.predictor", "implementation.sections",
                        "implementation.state_space.A", "implementation.state_space.B",
                        "implementation.state_space.C", "implementation.state_space.D"},
    "simulate": DESIGN | {"simulation.adaptive.final_frequencies", "simulation.adaptive.settling_time_s",
                          "simulation.fixed.final_frequencies"},
    "bsf": {"bsf." + k for k in ("a", "b", "closed_loop.expected_poles", "closed_loop.poles", "filters[].den",
                                 "filters[].num", "p", "p0", "p_bsf", "q", "r", "r0", "s", "s0", "s_bsf")},
    "dob": {"dob." + k for k in ("F_pinv", "N_c", "Q", "R", "R_eigenvalues", "S", "U", "V", "loop.closed_loop.poles",
                                 "loop.controller_gains.K", "model.A_delta", "model.B_delta", "model.alpha",
                                 "model.omega", "observer.A", "observer.B", "observer.C", "observer.D",
                                 "simulation.runs[].harmonic_residual")},
}
ARRAY_KEYS["table_point"] = ARRAY_KEYS["tune"]


def array_paths(v, path=""):
    if isinstance(v, dict):
        return set().union(*[array_paths(x, f"{path}.{k}" if path else k) for k, x in v.items()
                             if not (path == "" and k in EXTRA_KEYS)])
    if isinstance(v, list):
        return set().union(*[array_paths(x, path + "[]") for x in v])
    return {path} if isinstance(v, np.ndarray) else set()


def assert_arrays(command, result):
    found = array_paths(result)
    assert found == ARRAY_KEYS[command], (found - ARRAY_KEYS[command], ARRAY_KEYS[command] - found)


def cli_report(command, config, tmp_path, *flags):
    """report.json of `rgeso-tune command config flags` (exit 0 or 1: a verdict)."""
    out = tmp_path / command
    r = subprocess.run([CLI, command, str(config), "-o", str(out), "--quiet", *flags],
                       capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    return json.loads((out / "report.json").read_text())


def same_number(expected, actual):
    # report.json writes a non-finite number as null; the module keeps it a float.
    if expected is None:
        return isinstance(actual, float) and not math.isfinite(actual)
    return isinstance(actual, (int, float)) and not isinstance(actual, bool) and actual == expected


def compare(expected, actual, path=""):
    """Every key and number of `expected` (the CLI's report) in `actual`; returns the differences."""
    if isinstance(expected, dict):
        if not isinstance(actual, dict):
            return [f"{path}: {type(actual).__name__} instead of an object"]
        diffs = []
        keys = set(expected) | set(actual)
        if path == "":
            keys -= HEADER_KEYS
            if set(actual) - set(expected) - EXTRA_KEYS:
                diffs.append(f"extra keys {set(actual) - set(expected) - EXTRA_KEYS}")
            keys -= EXTRA_KEYS
        for k in sorted(keys - TIMING_KEYS):
            if k not in expected or k not in actual:
                diffs.append(f"{path}/{k}: only in {'the module' if k in actual else 'report.json'}")
            else:
                diffs += compare(expected[k], actual[k], f"{path}/{k}")
        return diffs
    if isinstance(expected, list):
        if isinstance(actual, np.ndarray):
            actual = actual.tolist()
        if not isinstance(actual, list) or len(actual) != len(expected):
            return [f"{path}: {actual!r:.80} instead of a list of {len(expected)}"]
        return [d for i, (e, a) in enumerate(zip(expected, actual)) for d in compare(e, a, f"{path}/{i}")]
    if isinstance(expected, (str, bool)) or (expected is None and actual is None):
        return [] if expected == actual and type(expected) is type(actual) else [f"{path}: {actual!r} != {expected!r}"]
    return [] if same_number(expected, actual) else [f"{path}: {actual!r} != {expected!r}"]


def assert_same(expected, actual):
    diffs = compare(expected, actual)
    assert not diffs, "\n".join(diffs[:20])


def test_margins_responses_against_the_report(tmp_path):
    config = CONFIGS / "vcm_paper.json"
    expected = cli_report("margins", config, tmp_path)
    actual = rgeso.margins(json.loads(config.read_text()))  # a dict
    assert_same(expected, actual)
    assert_arrays("margins", actual)
    # The arrays beside the report: |G_d^y| at each w_i is the attenuation constraint
    # (w_i is a point of the analysis grid), and no grid point exceeds the H-inf peak.
    r = actual["responses"]
    w, gdy = r["frequency"], r["gdy_db"]
    assert isinstance(w, np.ndarray) and w.shape == gdy.shape == r["loop_deg"].shape
    for c in actual["constraints"]:
        if c["name"] == "attenuation":
            (k,) = np.nonzero(w == c["frequency"])[0]
            assert abs(gdy[k] - c["value_db"]) <= 1e-9 * abs(c["value_db"])  # one formula, rounding only
    assert gdy.max() <= actual["hinf"]["gdy_peak_db"] + 1e-9


def test_tune(tmp_path):
    config = CONFIGS / "vcm_tune_margins.json"
    actual = rgeso.tune(config)  # a pathlib.Path
    assert_same(cli_report("tune", config, tmp_path), actual)
    assert_arrays("tune", actual)


def test_tune_stops_when_the_callback_returns_false():
    calls = []

    def progress(p):
        calls.append(p)
        return False

    r = rgeso.tune(str(CONFIGS / "vcm_tune_margins.json"), progress=progress)
    assert len(calls) == 1 and set(calls[0]) == {"evaluations", "budget", "best_omega_o", "best_violation_db"}
    assert r["tuning"]["status"] == "budget_ended"
    assert "stopped by the caller" in r["tuning"]["message"]


def test_tune_raises_what_the_callback_raised():
    class Stop(Exception):
        pass

    def progress(p):
        raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        rgeso.tune(str(CONFIGS / "vcm_tune_margins.json"), progress=progress)


# The commands whose whole check is the report against the CLI's (robust-check by a str
# path, the others by a Path).
@pytest.mark.parametrize("name,command,config,as_str", [
    ("robust_check", "robust-check", "vcm_paper.json", True),
    ("bsf", "bsf", "vcm_bsf.json", False),
    ("dob", "dob", "dc_motor_dob.json", False),
])
def test_report_equals_the_cli(tmp_path, name, command, config, as_str):
    path = CONFIGS / config
    actual = getattr(rgeso, name)(str(path) if as_str else path)
    assert_same(cli_report(command, path, tmp_path), actual)
    assert_arrays(name, actual)


# compare in both forms, against the CLI's report.
@pytest.mark.parametrize("methods", [None, "rgeso,geso"])
def test_compare(tmp_path, methods):
    config = CONFIGS / "vcm_paper.json"
    actual = rgeso.compare(config, methods=methods)
    flags = ["--methods", methods] if methods else []
    assert_same(cli_report("compare", config, tmp_path, *flags), actual)
    assert ("methods" in actual) == (methods is not None)


def test_export(tmp_path):
    config = CONFIGS / "vcm_paper.json"
    actual = rgeso.export(config)
    assert_same(cli_report("export", config, tmp_path), actual)
    assert_arrays("export", actual)
    ss = actual["implementation"]["state_space"]
    n = ss["A"].shape[0]
    assert ss["A"].shape == (n, n) and ss["B"].shape[0] == n and ss["C"].shape[1] == n


def test_simulate_series_against_the_report(tmp_path):
    config = CONFIGS / "vcm_simulate.json"
    actual = rgeso.simulate(config)
    assert_same(cli_report("simulate", config, tmp_path), actual)
    assert_arrays("simulate", actual)
    s, rep = actual["series"], actual["simulation"]
    assert s["t"].shape == (rep["samples"],)
    assert np.all(np.diff(s["t"]) > 0)
    for run in ("adaptive", "fixed"):
        # The report's figures recomputed from the series.
        assert s[run]["w"].shape == (len(rep[run]["final_frequencies"]), rep["samples"])
        assert s[run]["w"][:, -1].tolist() == rep[run]["final_frequencies"].tolist()
        assert np.max(np.abs(s[run]["u"])) == rep[run]["max_abs_u"]


def test_table_point(tmp_path):
    config = CONFIGS / "vcm_table.json"
    axes = json.loads(config.read_text())["table"]["axes"]
    points = math.prod(a["linspace"][2] for a in axes)
    index = 4  # shard 5 of `points` computes this point alone
    out = tmp_path / "table"
    r = subprocess.run([CLI, "table", str(config), "--shard", f"{index + 1}/{points}", "-o", str(out), "--quiet"],
                       capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    expected = json.loads((out / "points" / f"{index}.json").read_text())
    actual = rgeso.table_point(config, index)
    assert actual["point"]["index"] == index
    assert_same(expected, actual)
    assert_arrays("table_point", actual)
    with pytest.raises(IndexError):
        rgeso.table_point(config, points)


def test_schema():
    r = subprocess.run([CLI, "schema"], capture_output=True, text=True, check=True)
    expected = json.loads(r.stdout)
    assert not compare(expected, rgeso.schema())


def test_config_error_names_the_pointer():
    assert issubclass(rgeso.ConfigError, ValueError) and issubclass(rgeso.NumericalError, RuntimeError)
    config = json.loads((CONFIGS / "vcm_paper.json").read_text())
    config["spec"]["omega_minimum"] = 300  # a key the spec does not have
    with pytest.raises(rgeso.ConfigError) as e:
        rgeso.margins(config)
    assert e.value.pointer == "/spec/omega_minimum"
    assert e.value.rule and e.value.rule in str(e.value)
    config = json.loads((CONFIGS / "vcm_paper.json").read_text())
    config["spec"]["omega_min"] = -1.0
    with pytest.raises(rgeso.ConfigError) as e:
        rgeso.margins(config)
    assert e.value.pointer == "/spec/omega_min"
    with pytest.raises(rgeso.ConfigError) as e:
        rgeso.margins(str(CONFIGS / "no_such_config.json"))
    assert e.value.pointer == ""
