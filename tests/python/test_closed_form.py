"""The closed form's arrays equal the CLI's CSV to the bit (both are the same
library call; the CSV is round-trip exact)."""

import numpy as np
import pytest

import tbeam
from conftest import case_path, cli, cli_csv, read_history


def complex_column(cols, name):
    return np.array(cols[f"{name}_re"]) + 1j * np.array(cols[f"{name}_im"])


@pytest.mark.parametrize("method", ["closed", "wavenumber"])
def test_the_response_is_the_clis_to_the_bit(paper, method):
    cols = cli_csv("response", case_path("uic60_paper"), "--x1", "-5:5:0.25", "--method", method)
    r = tbeam.response(paper, cols["x1"], method=method)
    assert np.array_equal(r["x1"], np.array(cols["x1"]))
    for q in ("Phi", "Psi", "M", "V"):
        assert r[q].dtype == np.complex128
        assert np.array_equal(r[q], complex_column(cols, q)), q


def test_the_response_at_half_a_metre_is_the_clis(paper):
    cols = cli_csv("response", case_path("uic60_paper"), "--x1", "0.5:0.5:1")
    assert tbeam.response(paper, [0.5])["Phi"][0] == complex_column(cols, "Phi")[0]


def test_the_response_takes_any_1d_array(paper):
    x = np.linspace(-2, 2, 9).astype(np.float32)  # converted, as any numeric array
    assert tbeam.response(paper, x)["Phi"].shape == (9,)
    assert tbeam.response(paper, 0.5)["Phi"].shape == (1,)
    with pytest.raises(tbeam.InputError) as e:
        tbeam.response(paper, [[0.0, 1.0]])
    assert e.value.key == "x1"
    with pytest.raises(tbeam.InputError) as e:
        tbeam.response(paper, [0.0, float("inf")])
    assert e.value.key == "x1"
    with pytest.raises(tbeam.InputError) as e:
        tbeam.response(paper, [0.0], method="exact")
    assert e.value.key == "method"
    with pytest.raises(tbeam.InputError) as e:  # never the real part in silence
        tbeam.response(paper, [0.5 + 1e-3j])
    assert e.value.key == "x1"


@pytest.mark.parametrize("part", ["total", "plus", "minus"])
def test_the_stiffness_is_the_clis_to_the_bit(paper, part):
    cols = cli_csv("stiffness", case_path("uic60_paper"), "--v", "0:600:50", "--part", part)
    k = tbeam.stiffness(paper, cols["v"], part=part)
    assert np.array_equal(k["v"], np.array(cols["v"]))
    assert k["K"].shape == (len(cols["v"]), 2, 2)
    for i in range(2):
        for j in range(2):
            assert np.array_equal(k["K"][:, i, j], complex_column(cols, f"K{i + 1}{j + 1}"))
    assert np.array_equal(k["det"], complex_column(cols, "det"))


def test_critical_velocities_and_resonances_are_the_clis(paper):
    cols = cli_csv("critical", case_path("uic60_paper"), "--omega", "0:400:200")
    for w in (0.0, 200.0, 400.0):
        expected = [v for o, v in zip(cols["omega"], cols["vcr"]) if o == w]
        assert np.array_equal(tbeam.critical_velocities(paper, w), np.array(expected))
    cols = cli_csv("resonance", case_path("uic60_paper"), "--v", "100:300:100", "--omega-max",
                   "2000")
    for v in (100.0, 200.0, 300.0):
        expected = [w for s, w in zip(cols["v"], cols["omega_r"]) if s == v]
        assert np.array_equal(tbeam.resonant_frequencies(paper, v, 2000.0), np.array(expected))
    # ω_r at the case's speed is the case's resolved ω (omega_ratio = 1)
    assert tbeam.resonant_frequencies(paper, paper.v)[0] == paper.omega_r


def test_out_of_range_speeds_and_frequencies_name_the_argument(paper):
    with pytest.raises(tbeam.InputError) as e:
        tbeam.stiffness(paper, [1e5])
    assert e.value.key == "v"
    with pytest.raises(tbeam.InputError) as e:
        tbeam.critical_velocities(paper, -1.0)
    assert e.value.key == "omega"
    with pytest.raises(tbeam.InputError) as e:
        tbeam.resonant_frequencies(paper, 100.0, omega_max=-1.0)
    assert e.value.key == "omega_max"


def test_a_singular_stiffness_is_a_numerical_error_with_its_speed():
    # undamped: K(v_cr) is singular at the critical velocity (eq 28)
    c = tbeam.load_case(case_path("uic60_paper"), set={"foundation.xi": 0.0, "load.omega": 0.0})
    vcr = tbeam.critical_velocities(c, 0.0)[0]
    with pytest.raises(tbeam.NumericalError) as e:
        tbeam.stiffness(c, [vcr])
    assert isinstance(e.value, RuntimeError)
    assert not isinstance(e.value, tbeam.CannotJudge)


@pytest.mark.parametrize("method", ["closed", "wavenumber"])
def test_a_trains_response_is_the_clis_to_the_bit(method):
    train = {"load.offsets": [0.0, -2.5, -17.5, -20.0], "load.phases": [0.0, 0.5, 1.0, 1.5]}
    case = tbeam.load_case(case_path("uic60_paper"), set=train)
    cols = cli_csv("response", case_path("uic60_paper"), "--x1", "-25:5:0.5", "--method", method,
                   "--set", "load.offsets=[0, -2.5, -17.5, -20]",
                   "--set", "load.phases=[0, 0.5, 1, 1.5]")
    r = tbeam.response(case, cols["x1"], method=method)
    for q in ("Phi", "Psi", "M", "V"):
        assert np.array_equal(r[q], complex_column(cols, q)), q
    single = tbeam.response(tbeam.load_case(case_path("uic60_paper")), cols["x1"])
    assert max(abs(r["Phi"] - single["Phi"])) > 0.1 * max(abs(single["Phi"]))


def test_a_train_is_judged_with_tbeams_run_and_on_another_codes_arrays(tmp_path):
    case = tbeam.load_case(case_path("uic60_bogie"))
    assert tbeam.verify(case).passed
    history = tmp_path / "bogie.csv"
    cli("fem", case_path("uic60_bogie"), "--set", "fem.integrator=newmark",
        "--export-history", str(history), "--csv", "/dev/null")
    x_start, cols = read_history(str(history))
    arrays = tbeam.History(t=cols["t"], x=cols["x"], w=cols["w"], theta=cols["theta"],
                           x_start=x_start)
    assert tbeam.verify(case, history=arrays).passed
    perturbed = tbeam.History(t=cols["t"], x=cols["x"], w=np.array(cols["w"]) * 1.03,
                              theta=cols["theta"], x_start=x_start)
    assert tbeam.verify(case, history=perturbed).verdict == "fail"


def test_the_train_figure_is_drawn_from_two_responses(tmp_path):
    import subprocess, sys
    from conftest import SOURCE
    train, one = tmp_path / "train.csv", tmp_path / "one.csv"
    cli("response", case_path("uic60_bogie"), "--x1", "-10:5:0.1", "--csv", str(train))
    cli("response", case_path("uic60_bogie"), "--x1", "-10:5:0.1", "--set", "load.offsets=[0]",
        "--csv", str(one))
    script = str(SOURCE / "plots" / "train_response.py")
    p = subprocess.run([sys.executable, script, str(train), str(one), str(tmp_path), "f.png",
                        "--loads", "0,-2.5"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "f.png").stat().st_size > 0
    other = tmp_path / "other.csv"
    cli("response", case_path("uic60_bogie"), "--x1", "-9:5:0.1", "--csv", str(other))
    p = subprocess.run([sys.executable, script, str(train), str(other), str(tmp_path), "g.png"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode != 0 and "same x1" in p.stderr
