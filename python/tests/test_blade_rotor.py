# Blades and rotors from Python (FORMATS.md section 9): analyse_blade equals `cbm blade`'s
# beam_properties.json; Rotor.modes() equals `cbm modes`, Rotor.fanplot() `cbm fanplot`,
# Rotor.hover() `cbm hover`; a SONATA rotor read through its beam_properties.json
# (blade: {properties: ...}) gives the modes of the SONATA blade itself. The rotor file written
# below is this test's own.
import numpy as np
import pytest

import cbm
from conftest import SOURCE, load_json, run_cli

SWEPT = SOURCE / "tests" / "chain" / "data" / "swept_blade.yaml"


def test_analyse_blade_equals_cli(tmp_path):
    run_cli("blade", SWEPT, "-o", tmp_path, "--jobs", 2)
    doc = load_json(tmp_path / "beam_properties.json")
    stations = cbm.analyse_blade(str(SWEPT), jobs=2)
    assert [s.r for s in stations] == [d["r"] for d in doc["stations"]]
    for s, d in zip(stations, doc["stations"]):
        assert s.name == d["section"]["name"]
        assert np.array_equal(s.properties.timoshenko_stiffness, np.array(d["section"]["timoshenko_stiffness"]))
        assert np.array_equal(s.properties.mass_matrix, np.array(d["section"]["mass_matrix"]))
        assert s.mesh.elements.shape[0] == d["section"]["mesh"]["elements"]
    # One thread or two: the same stations.
    one = cbm.analyse_blade(str(SWEPT), jobs=1)
    for a, b in zip(one, stations):
        assert np.array_equal(a.properties.timoshenko_stiffness, b.properties.timoshenko_stiffness)


def same_modes(a, b, tol=1e-12):
    assert len(a["modes"]) == len(b["modes"])
    for x, y in zip(a["modes"], b["modes"]):
        assert (x["kind"], x["order"]) == (y["kind"], y["order"])
        f, g = np.asarray(x["frequency_hz"]), np.asarray(y["frequency_hz"])
        assert np.abs(f - g).max() <= tol * np.abs(g).max()


@pytest.mark.parametrize("rotor", ["uniform_tip_mass.yaml", "articulated_uniform.yaml"])
def test_rotor_modes_equal_cli(tmp_path, rotor):
    path = SOURCE / "examples" / "rotors" / rotor
    run_cli("modes", path, "-o", tmp_path)
    doc = load_json(tmp_path / "modes.json")
    got = cbm.read_rotor(str(path)).modes()
    assert got["rpm"] == doc["rpm"]
    same_modes(got, doc)
    assert got == doc  # the whole document, shares and damping included


def test_rotor_fanplot_equals_cli(tmp_path):
    path = SOURCE / "examples" / "rotors" / "articulated_uniform.yaml"
    run_cli("fanplot", path, "-o", tmp_path, "--rpm", "50:300:6", "--modes", 4)
    doc = load_json(tmp_path / "fanplot.json")
    got = cbm.read_rotor(str(path)).fanplot(50, 300, 6, 4)
    assert got["speeds_rpm"] == doc["speeds_rpm"]
    same_modes(got, doc)


def test_rotor_hover_equals_cli(tmp_path):
    path = SOURCE / "examples" / "rotors" / "caradonna_tung_hover.yaml"
    run_cli("hover", path, "-o", tmp_path, "--collective", 8)
    doc = load_json(tmp_path / "hover.json")
    got = cbm.read_rotor(str(path)).hover(8.0)
    assert len(got["points"]) == 1
    for key in ["CT", "CQ", "CP", "figure_of_merit", "inflow_ratio"]:
        assert got["points"][0][key] == pytest.approx(doc["points"][0][key], rel=1e-12, abs=0), key
    assert got["points"][0]["tip_deflection"] == pytest.approx(doc["points"][0]["tip_deflection"], rel=1e-12)


def test_rotor_flight_returns_the_flight_document():
    rotor = cbm.read_rotor(str(SOURCE / "examples" / "rotors" / "caradonna_tung_hover.yaml"))
    with pytest.raises(cbm.InputError, match="trim"):
        rotor.flight(mu=0.1, trim={"type": "wind_tunel", "ct": 0.004})
    f = rotor.flight(mu=0.1, shaft_deg=-2.0, trim={"type": "none", "controls": {"theta0_deg": 8.0}})
    for key in ["converged", "mu", "shaft_deg", "trim", "CT", "hub_loads", "vibratory", "tip_response"]:
        assert key in f, key
    assert f["mu"] == pytest.approx(0.1) and f["shaft_deg"] == -2.0
    assert f["trim"]["theta0_deg"] == pytest.approx(8.0)
    assert f["CT"] > 0


def test_rotor_from_beam_properties_equals_sonata_rotor(tmp_path):
    run_cli("blade", SWEPT, "-o", tmp_path / "blade")
    common = ("blades: 4\nradius: 4.959082\nhub_radius: 0.5\n"
              "root: {type: articulated, articulated: {flap_hinge: 0.5, pitch_link_stiffness: 5e4}}\nspeed: {rpm: 400}\n")
    (tmp_path / "sonata.yaml").write_text(f"name: s\nblade: {{sonata: {SWEPT}}}\n" + common)
    (tmp_path / "props.yaml").write_text(f"name: s\nblade: {{properties: blade/beam_properties.json}}\n" + common)
    a = cbm.read_rotor(str(tmp_path / "sonata.yaml")).modes(modes=6)
    b = cbm.read_rotor(str(tmp_path / "props.yaml")).modes(modes=6)
    assert a == b
    assert not cbm.read_rotor(str(tmp_path / "props.yaml")).warnings


def test_example_sweep_runs(tmp_path):
    # The example script of examples/python/ (3 angles): EI falls and GJ peaks near 45 deg.
    import subprocess
    import sys

    r = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "ply_angle_sweep.py"), "-o", str(tmp_path),
                        "--angles", "3"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    data = np.loadtxt(tmp_path / "ply_angle_sweep.csv", delimiter=",", skiprows=1)
    assert data.shape == (3, 3)
    assert data[0, 1] > data[1, 1] > data[2, 1]  # EI: 0 > 45 > 90 deg
    assert data[1, 2] > data[0, 2] and data[1, 2] > data[2, 2]  # GJ largest at 45 deg


def test_rotor_manoeuvre_equals_cli(tmp_path):
    # The model rotor with a short pull-up appended (the rotor file is this test's own).
    src = (SOURCE / "examples" / "rotors" / "model_rotor_wind_tunnel.yaml").read_text()
    src = src.replace("naca0012.c81", str(SOURCE / "examples" / "rotors" / "naca0012.c81"))
    src += "manoeuvre:\n  duration_s: 0.05\n  t_s: [0.0, 0.05]\n  pitch_rate_deg_s: [0.0, 10.0]\n"
    path = tmp_path / "pullup.yaml"
    path.write_text(src)
    run_cli("manoeuvre", path, "-o", tmp_path, "--steps-per-rev", 72, "--lead-in", 1)
    doc = load_json(tmp_path / "manoeuvre.json")
    got = cbm.read_rotor(str(path)).manoeuvre(steps_per_rev=72, lead_in=1)
    assert got["t_s"] == pytest.approx(doc["t_s"], rel=1e-12)
    # The same analysis; the trim's Newton stops at its tolerance (1e-9, scaled), where a different
    # summation order (BLAS threads of the process) may leave it: equal to 1e-8 of the loads' scale.
    scale = max(abs(v) for v in doc["hub_loads"]["Fz"])
    for c in ["Fx", "Fz", "My"]:
        assert got["hub_loads"][c] == pytest.approx(doc["hub_loads"][c], rel=0, abs=1e-8 * scale), c
    with pytest.raises(cbm.InputError, match="steps_per_rev"):
        cbm.read_rotor(str(path)).manoeuvre(steps_per_rev=10)
    with pytest.raises(cbm.InputError, match="manoeuvre"):
        cbm.read_rotor(str(SOURCE / "examples" / "rotors" / "model_rotor_wind_tunnel.yaml")).manoeuvre()
