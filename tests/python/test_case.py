"""tbeam.load_case / case_from_dict: the keys, validation and messages of the CLI."""

import pytest

import tbeam
from conftest import case_path


def test_a_case_file_reads_as_the_cli_reads_it(paper):
    assert paper.name == "uic60_paper"
    assert paper.v == 200.0
    # the resolved ω is the CLI's ω_r (README: 391.52 rad/s), omega_ratio = 1
    assert paper.omega == pytest.approx(391.52, abs=0.01)
    assert paper.omega == paper.omega_r
    assert "load.v = 200" in paper.resolved


def test_set_overrides_as_flat_or_nested_keys():
    flat = tbeam.load_case(case_path("uic60_paper"), set={"load.v": 300.0, "load.omega": 0})
    nested = tbeam.load_case(case_path("uic60_paper"), set={"load": {"v": 300.0, "omega": 0}})
    assert flat.v == nested.v == 300.0
    assert flat.omega == nested.omega == 0.0
    assert flat.resolved == nested.resolved


def test_a_case_from_a_dict_is_the_file_with_the_same_keys(paper):
    keys = {}
    for line in paper.resolved:  # "section.key = value", every key as used
        key, value = (s.strip() for s in line.split("=", 1))
        keys[key] = value
    as_dict = {}
    for k in ("beam.E", "beam.G", "beam.A", "beam.I", "beam.kappa", "beam.m", "beam.J",
              "foundation.ks", "foundation.xi", "load.F0", "load.v"):
        as_dict[k] = float(keys[k])
    as_dict["load.omega_ratio"] = 1.0
    c = tbeam.case_from_dict(as_dict)
    assert c.omega == paper.omega
    r1 = tbeam.response(c, [0.5])["Phi"]
    r2 = tbeam.response(paper, [0.5])["Phi"]
    assert r1[0] == r2[0]


def test_the_model_and_load_are_the_case_files_values():
    import math
    import tomllib
    with open(case_path("ci_harmonic"), "rb") as f:
        given = tomllib.load(f)  # read here independently of tbeam's reader
    c = tbeam.load_case(case_path("ci_harmonic"))
    for key in ("E", "G", "A", "I", "kappa", "m", "J", "N"):
        assert c.model[key] == given["beam"][key], key
    assert c.model["ks"] == given["foundation"]["ks"]
    # c_d from xi = c_d / (2 sqrt(m k_s)) (docs/case-files.md), to round-off
    cd = 2 * given["foundation"]["xi"] * math.sqrt(given["beam"]["m"] * given["foundation"]["ks"])
    assert c.model["cd"] == pytest.approx(cd, rel=4e-16)
    assert c.load == {k: float(given["load"][k]) for k in ("F0", "M0", "v", "omega")}
    assert c.window == (given["fem"]["x1_min"], given["fem"]["x1_max"])


def test_the_window_and_periods_are_the_gates():
    paper = tbeam.load_case(case_path("uic60_paper"))
    assert paper.window == (-20.0, 20.0)  # fem.x1_min, fem.x1_max defaults (case-files.md)
    assert paper.periods == 2  # compare.periods defaults to fem.periods, 2
    assert tbeam.load_case(case_path("uic60_paper"), set={"fem.periods": 3}).periods == 3
    assert tbeam.load_case(case_path("uic60_paper"),
                           set={"fem.periods": 3, "compare.periods": 5}).periods == 5


@pytest.mark.parametrize("keys, key", [
    ({"load.v": -1.0}, "load.v"),
    ({"load.vv": 1.0}, "load.vv"),
    ({"foundation.xi": float("nan")}, "foundation.xi"),
    ({"load.v": "fast"}, "load.v"),
    ({"load.v": object()}, "load.v"),
])
def test_bad_values_raise_input_error_naming_the_key(keys, key):
    with pytest.raises(tbeam.InputError) as e:
        tbeam.load_case(case_path("uic60_paper"), set=keys)
    assert e.value.key == key
    assert isinstance(e.value, ValueError)
    assert key in str(e.value)


def test_the_message_is_the_clis(paper):
    from conftest import cli
    code, _, err = cli("summary", case_path("uic60_paper"), "--set", "load.v=-1", check=False)
    assert code == 2
    with pytest.raises(tbeam.InputError) as e:
        tbeam.load_case(case_path("uic60_paper"), set={"load.v": -1})
    assert str(e.value) in err


def test_a_missing_file_is_an_input_error_naming_it():
    with pytest.raises(tbeam.InputError) as e:
        tbeam.load_case("/nonexistent/case.toml")
    assert "/nonexistent/case.toml" in str(e.value)


def test_a_trains_loads_are_the_case_files_with_the_irregularity_phases():
    case = tbeam.load_case(case_path("uic60_paper"), set={
        "load.offsets": [0.0, -2.5], "load.phase_rule": "irregularity"})
    assert [l["offset"] for l in case.train] == [0.0, -2.5]
    assert [l["scale"] for l in case.train] == [1.0, 1.0]
    # phi_i = omega o_i / v (docs/theory.md, "Load trains"), omega_ratio resolved
    assert case.train[1]["phase"] == case.omega * -2.5 / case.v
    assert tbeam.load_case(case_path("uic60_paper")).train == []
