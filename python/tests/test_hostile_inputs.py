# Hostile inputs through the Python module (issue 20, item 5), the twins of tests/cli/hostile_inputs.sh:
# the module runs the checks the CLI runs (cbm/rotor/input_checks.hpp), raises cbm.InputError (a
# ValueError) with the CLI's one-line message, and accepts nothing the CLI refuses.
import math

import numpy as np
import pytest
import yaml

import cbm
from conftest import SOURCE, cli_error

ROTOR = SOURCE / "examples" / "rotors" / "uniform_tip_mass.yaml"
WIND_TUNNEL = SOURCE / "examples" / "rotors" / "model_rotor_wind_tunnel.yaml"


def edited_rotor(tmp_path, name, edit, source=ROTOR):
    d = yaml.safe_load(source.read_text())
    edit(d)
    p = tmp_path / name
    p.write_text(yaml.safe_dump(d, sort_keys=False))
    return p


def square_mesh(elements):
    nodes = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]) * 0.01
    return dict(nodes=nodes, elements=np.array(elements), material=np.zeros(len(elements), dtype=int),
                theta1=np.zeros(len(elements)), theta3=np.zeros(len(elements)),
                materials=[cbm.Material.isotropic(E=70e9, nu=0.3, rho=2700.0)])


def test_negative_node_index_is_an_error_not_padding():
    cbm.SectionMesh(**square_mesh([[0, 1, 2, -1], [0, 2, 3, -1]]))  # -1 fills the unused column: legal
    with pytest.raises(cbm.InputError, match=r"elements\[0\].*node index -2 is negative"):
        cbm.SectionMesh(**square_mesh([[0, 1, 2, -2]]))
    with pytest.raises(cbm.InputError, match=r"elements\[0\].*follows a -1"):
        cbm.SectionMesh(**square_mesh([[0, -1, 2, 3]]))


@pytest.mark.parametrize("rpm", [-10.0, math.nan, math.inf])
def test_modes_at_an_impossible_speed_are_refused(rpm):
    rotor = cbm.read_rotor(str(ROTOR))
    with pytest.raises(cbm.InputError, match="rpm.*finite number >= 0"):
        rotor.modes(rpm=rpm)


@pytest.mark.parametrize("kwargs, words", [(dict(modes=0), r"modes: 0 is outside \[1, 100000\]"),
                                           (dict(elements=0), r"elements: 0 is outside \[1, 100000\]")])
def test_counts_the_cli_refuses_are_refused(kwargs, words):
    rotor = cbm.read_rotor(str(ROTOR))
    with pytest.raises(cbm.InputError, match=words):
        rotor.modes(**kwargs)
    with pytest.raises(cbm.InputError, match=words):
        rotor.fanplot(**kwargs)


def test_missing_root_and_blades_are_said(tmp_path):
    r = cbm.read_rotor(str(edited_rotor(tmp_path, "no_root.yaml", lambda d: d.pop("root"))))
    assert any("root: missing" in w and "clamped" in w for w in r.warnings), r.warnings
    r = cbm.read_rotor(str(edited_rotor(tmp_path, "no_blades.yaml", lambda d: d.pop("blades"))))
    assert r.blades == 1
    assert any("blades: missing; taken as 1" in w for w in r.warnings), r.warnings


def test_scaled_stiffness_and_blade_count_give_the_cli_message(tmp_path):
    def stiff(d):
        for s in d["blade"]["stations"]:
            s["stiffness"] = [[float(v) * 1e42 for v in row] for row in s["stiffness"]]
    for name, edit, words in [("stiff.yaml", stiff, "wrong units"),
                              ("blades.yaml", lambda d: d.update(blades=1000), r"blades: 1000 is outside \[1, 64\]")]:
        p = edited_rotor(tmp_path, name, edit)
        with pytest.raises(cbm.InputError, match=words) as e:
            cbm.read_rotor(str(p))
        assert str(e.value) == cli_error("modes", p, "-o", tmp_path)


def test_flight_refuses_what_the_cli_refuses():
    rotor = cbm.read_rotor(str(WIND_TUNNEL))
    with pytest.raises(cbm.InputError, match=r"flight.mu: 1.5 is outside \[0, 1\]"):
        rotor.flight(mu=1.5)
    with pytest.raises(cbm.InputError, match="shaft_deg"):
        rotor.flight(shaft_deg=math.nan)
    with pytest.raises(cbm.InputError, match=r"hover.collective_deg\[0\]"):
        rotor.hover(collective_deg=math.inf)


def test_jobs_zero_is_refused():
    with pytest.raises(cbm.InputError, match=r"jobs: 0 is outside \[1, 256\]"):
        cbm.analyse_blade(str(SOURCE / "layups" / "uh60a_blade.yaml"), jobs=0)
    with pytest.raises(cbm.InputError, match=r"jobs: -3 is outside"):
        cbm.read_rotor(str(ROTOR), jobs=-3)


def test_a_directory_is_named(tmp_path):
    with pytest.raises(cbm.InputError, match="is a directory") as e:
        cbm.read_rotor(str(tmp_path))
    assert str(e.value) == cli_error("modes", tmp_path, "-o", tmp_path / "out")


def test_mesh_resolution_zero_is_refused():
    section = cbm.read_layup(str(SOURCE / "layups" / "box_cus.yaml"))
    with pytest.raises(cbm.InputError, match="resolution"):
        section.mesh(resolution=0)


def test_outputs_say_what_they_are():
    rotor = cbm.read_rotor(str(SOURCE / "examples" / "rotors" / "caradonna_tung_hover.yaml"))
    h = rotor.hover(collective_deg=8.0)
    assert h["units"]["thrust_N"] == "N" and h["units"]["CT"] == "-"
    m = h["models"]
    assert m["inflow"]["model"] and "default" in m["inflow"]
    assert m["air"]["density_kg_m3"] > 0 and isinstance(m["air"]["density_default"], bool)
    assert m["airfoils"] and "r" in m["airfoils"][0]
    modes = cbm.read_rotor(str(ROTOR)).modes()
    assert modes["units"]["frequency_hz"] == "Hz"
