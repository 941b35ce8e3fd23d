# The pitching airfoil from Python (FORMATS.md sections 9 and 11): cbm.airfoil() returns the document
# `cbm airfoil` writes, bit for bit; its errors are cbm.InputError with the CLI's one-line message.
import pytest

import cbm
from conftest import SOURCE, cli_error, load_json, run_cli


def test_airfoil_equals_cli(tmp_path):
    run_cli("airfoil", "naca0012", "--mach", 0.3, "--alpha", "10:10", "--k", 0.1, "-o", tmp_path)
    doc = load_json(tmp_path / "airfoil.json")
    d = cbm.airfoil("naca0012", mach=0.3, alpha=(10, 10), k=0.1)
    assert sorted(d) == sorted(["mach", "k", "alpha_deg", "cl", "cd", "cm", "cn", "cc", "static", "units"])
    assert d == doc
    # Dynamic stall in kind (VALIDATION.md F): the normal force beyond the static maximum, a nose-down peak.
    assert max(d["cn"]) > max(d["static"]["cl"])
    assert min(d["cm"]) < -0.15


def test_airfoil_models_and_constants(tmp_path):
    th = cbm.airfoil("linear:6.2832", mach=0.2, alpha=(0, 2), k=0.2, unsteady="theodorsen", cycles=3)
    assert len(th["alpha_deg"]) == len(th["cl"]) == 720
    constants = tmp_path / "c.yaml"
    constants.write_text("Tp: 1.7\nTf: 3.0\nTv: 6.0\nTvl: 7.0\nCN1: 1.45\nK0: 0\nK1: -0.135\nK2: 0\n")
    table = SOURCE / "tests" / "aero" / "data" / "naca0012.c81"
    d = cbm.airfoil(str(table), mach=0.3, alpha=(10, 10), k=0.1, constants=str(constants))
    assert max(d["cn"]) > 1.5


def test_airfoil_errors_are_the_cli_messages(tmp_path):
    with pytest.raises(cbm.InputError) as e:
        cbm.airfoil("naca0012", mach=0.3, alpha=(10, 10), k=0.0)
    assert str(e.value) == cli_error("airfoil", "naca0012", "--mach", 0.3, "--alpha", "10:10", "--k", 0, "-o", tmp_path)
    table = SOURCE / "tests" / "aero" / "data" / "naca0012.c81"
    with pytest.raises(cbm.InputError, match="no dynamic-stall constants"):
        cbm.airfoil(str(table), mach=0.3, alpha=(10, 10), k=0.1)
    with pytest.raises(cbm.InputError, match="unsteady: unknown unsteady model"):
        cbm.airfoil("naca0012", mach=0.3, alpha=(10, 10), k=0.1, unsteady="beddoes")
