"""tbeam.verify: on tbeam's own run, on a history file, on the same history as
arrays (the same verdict and figures), on perturbed arrays (fails), and the
reports it writes."""

import json
import threading
import time

import numpy as np
import pytest

import tbeam
from conftest import case_path, cli, read_history

QUANTITIES = ("Phi", "Psi", "M", "V")


def figures(result):
    q = result.json["quantities"]
    return {k: (q[k]["verdict"], q[k]["away"]["rel_max"]) for k in QUANTITIES if k in q}


def history_arrays(path, scale=1.0):
    x_start, cols = read_history(path)
    return tbeam.History(t=cols["t"], x=cols["x"], w=np.array(cols["w"]) * scale,
                         theta=cols.get("theta"), x_start=x_start)


@pytest.fixture(scope="module")
def ci_harmonic():
    return tbeam.load_case(case_path("ci_harmonic"))


def test_verify_on_arrays_is_verify_on_the_file(ci_harmonic, exported_history):
    on_file = tbeam.verify(ci_harmonic, history=exported_history)
    on_arrays = tbeam.verify(ci_harmonic, history=history_arrays(exported_history))
    assert on_file.verdict == "pass" and on_file.passed
    assert on_arrays.verdict == "pass"
    assert figures(on_arrays) == figures(on_file)  # the same reduction, to the bit
    assert on_arrays.json["fem"]["format"] == "arrays"
    # and the CLI's verdict on the file is the same
    code, out, _ = cli("verify", case_path("ci_harmonic"), "--fe-results", str(exported_history))
    assert code == 0 and "RESULT: PASS" in out


def test_arrays_perturbed_by_three_percent_fail(ci_harmonic, exported_history):
    r = tbeam.verify(ci_harmonic, history=history_arrays(exported_history, scale=1.03))
    assert r.verdict == "fail" and not r.passed
    assert r.json["quantities"]["Phi"]["verdict"] == "fail"


def test_a_history_on_a_grid_is_its_rows(ci_harmonic):
    # a fixed mesh sampled at every step, as a user's code holds it: w[time, node]
    T = 2 * np.pi / ci_harmonic.omega
    times = np.arange(0, 3 * T, T / 64)
    nodes = np.arange(20.0, 120.0, 0.15)
    x_start = 50.0
    grid = np.array([np.real(tbeam.response(ci_harmonic, nodes - x_start - ci_harmonic.v * t)
                             ["Phi"] * np.exp(1j * ci_harmonic.omega * t)) for t in times])
    on_grid = tbeam.History(t=times, x=nodes, w=grid, x_start=x_start)
    rows = on_grid.rows()
    assert np.array_equal(rows.t, np.repeat(times, nodes.size))
    assert np.array_equal(rows.x, np.tile(nodes, times.size))
    assert rows.w[nodes.size + 3] == grid[1, 3]  # row-major: time, then node
    assert figures(tbeam.verify(ci_harmonic, history=on_grid)) == figures(
        tbeam.verify(ci_harmonic, history=rows))
    with pytest.raises(tbeam.InputError) as e:
        tbeam.verify(ci_harmonic, history=tbeam.History(t=times, x=nodes, w=grid[:, 1:],
                                                         x_start=x_start))
    assert e.value.key == "history.w"


@pytest.mark.parametrize("change, key", [
    (dict(w=[float("nan")]), "history.w"),
    (dict(x_start=float("inf")), "history.x_start"),
    (dict(theta=[0.0, 1.0]), "history.theta"),
    (dict(dt=-1.0), "history.dt"),
    # not real numbers: refused, never cast (a complex w to its real part)
    (dict(w=[1j]), "history.w"),
    (dict(t=["a"]), "history.t"),
    (dict(x_start=None), "history.x_start"),
    (dict(dt=None), "history.dt"),
    (dict(x_start=[0.0, 1.0]), "history.x_start"),
])
def test_bad_arrays_raise_input_error_naming_the_column(ci_harmonic, change, key):
    h = dict(t=[0.0], x=[1.0], w=[0.0], x_start=0.0)
    h.update(change)
    with pytest.raises(tbeam.InputError) as e:
        tbeam.verify(ci_harmonic, history=tbeam.History(**h))
    assert e.value.key == key


def test_an_empty_path_is_refused_not_replaced_by_tbeams_own_run(ci_harmonic):
    for path in ("", b""):
        with pytest.raises(tbeam.InputError) as e:
            tbeam.verify(ci_harmonic, history=path)
        assert e.value.key == "history"


def test_a_node_twice_at_one_time_is_refused(ci_harmonic):
    h = tbeam.History(t=[0.0, 0.0], x=[1.0, 1.0], w=[0.0, 0.0], x_start=0.0)
    with pytest.raises(tbeam.InputError) as e:
        tbeam.verify(ci_harmonic, history=h)
    assert e.value.key == "history.x"


def test_a_history_shorter_than_a_period_cannot_be_judged(ci_harmonic, exported_history):
    x_start, cols = read_history(exported_history)
    t = np.array(cols["t"])
    keep = t <= t.min() + 0.5 * 2 * np.pi / ci_harmonic.omega
    h = tbeam.History(t=t[keep], x=np.array(cols["x"])[keep], w=np.array(cols["w"])[keep],
                      x_start=x_start)
    r = tbeam.verify(ci_harmonic, history=h)
    assert r.verdict == "cannot_judge" and not r.passed
    assert "load period" in r.reason
    assert r.error_kind == "cannot_judge"
    with pytest.raises(tbeam.CannotJudge):
        tbeam.verify(ci_harmonic, history=h, strict=True)


def test_reports_are_the_clis(ci_harmonic, exported_history, tmp_path):
    r = tbeam.verify(ci_harmonic, history=exported_history)
    r.to_json(tmp_path / "r.json")
    r.to_junit(tmp_path / "r.xml")
    cli("verify", case_path("ci_harmonic"), "--fe-results", str(exported_history), "--json",
        str(tmp_path / "cli.json"), "--junit", str(tmp_path / "cli.xml"))
    assert json.loads((tmp_path / "r.json").read_text()) == json.loads(
        (tmp_path / "cli.json").read_text())
    assert (tmp_path / "r.xml").read_text() == (tmp_path / "cli.xml").read_text()
    assert "RESULT: PASS" in r.table
    with pytest.raises(tbeam.InputError) as e:
        r.to_json(tmp_path / "no" / "such" / "dir" / "r.json")
    assert e.value.key == "path"


def test_tbeams_own_run_passes_and_releases_the_gil(ci_harmonic):
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    try:
        start = time.perf_counter()
        # no progress callable: no Python code runs during the run, so a held
        # GIL would leave the other thread no tick at all
        r = tbeam.verify(ci_harmonic)
        end = time.perf_counter()
    finally:
        stop.set()
        thread.join()
    assert r.passed, r.reason
    # the other thread ran while the FE model did (it could not, holding the GIL)
    during = [s for s in ticks if start < s < end]
    assert len(during) >= 10, f"{len(during)} ticks in {end - start:.2f} s"


def test_progress_reports_the_model_time(ci_harmonic):
    seen = []
    tbeam.fem(ci_harmonic, progress=lambda t, t_end: seen.append((t, t_end)))
    assert len(seen) > 10
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:]))
    assert seen[-1][0] == seen[-1][1]


def test_an_error_in_the_progress_callable_ends_the_run(ci_harmonic):
    def fail(t, t_end):
        if t > 0:
            raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        tbeam.fem(ci_harmonic, progress=fail)


def test_fem_gives_the_window_and_statistics(ci_harmonic):
    r = tbeam.fem(ci_harmonic)
    ref = tbeam.response(ci_harmonic, r.x1)
    away = np.abs(r.x1) > 1.0
    err = np.max(np.abs(r.Phi[away] - ref["Phi"][away])) / np.max(np.abs(ref["Phi"]))
    assert err < 1e-2  # the gate's default tolerance (the run's own figure is ~1e-4)
    assert r.stats["dofs"] > 0 and r.stats["steps"] > 0
    assert np.array_equal(r["Phi"], r.Phi)
