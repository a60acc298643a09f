"""Vortex and coupled runs: histories and averages that agree with each other."""

import numpy as np
import pytest

import stay_cable as sc


def test_a_fixed_rivulet_run_averages_its_own_history(light):
    run = light.fixed_rivulet_run(40.0, time_step_factor=0.2, transient_s=0.2, average_s=0.4)
    h = run["history"]
    assert len(h["time_s"]) == len(h["C_d"]) and np.all(np.diff(h["time_s"]) > 0)
    window = h["time_s"] > run["average_from_s"] + 1e-12
    for name in ("C_d", "C_l", "C_m"):
        assert np.isclose(run[name]["mean"], h[name][window].mean(), rtol=1e-9, atol=1e-12)
        assert run[name]["ci95"] > 0.0
    assert run["final_vortex_count"] > 0


def test_a_coupled_quasi_steady_run_starts_at_its_displacement(light):
    run = light.coupled_run(10.5, 0.5, forces="quasi_steady", initial=(0.0, 0.01, 0.0), step_s=0.001)
    assert run["stop"] == "completed"
    n = len(run["time_s"])
    assert n == 501 and all(len(run[k]) == n for k in ("Y_minus_Y0_m", "energy_J_per_m"))
    assert run["Y_minus_Y0_m"][0] == pytest.approx(0.01, rel=1e-12)
    assert run["X_minus_X0_m"][0] == pytest.approx(0.0, abs=1e-15)
    assert np.isclose(run["time_s"][-1], 0.5)


def test_the_film_rule_gives_the_upper_rivulet_and_its_stability(light):
    speeds = np.array([4.0, 12.0, 16.0])
    film = light.film_rule(speeds, 10.0, inclination_deg=30.0, station_m=100.0)
    assert np.array_equal(film["U_mps"], speeds)
    # the rain's drainage film on the paper's 0.18 m cable (docs/film.md: 0.361 mm, 0.204 kg/m)
    assert film["film_thickness_m"] == pytest.approx(3.61e-4, rel=2e-3)
    assert film["water_kg_per_m"] == pytest.approx(0.204, rel=5e-3)
    has = ~np.isnan(film["upper_phi_deg"])
    # no upper rivulet at 4 m/s; one on the upper side, holding water, from 12 m/s
    assert list(has) == [False, True, True]
    assert np.all((film["upper_phi_deg"][has] > 0.0) & (film["upper_phi_deg"][has] < 180.0))
    assert np.all(film["upper_mass_kg_per_m"][has] > 0.0)
    assert np.all(film["upper_mass_kg_per_m"][~has] == 0.0)
    assert np.array_equal(np.isnan(film["stability_index"]), ~has)
    assert film["steady"].dtype == bool
    with pytest.raises(sc.errors.InvalidParameterError, match="rain intensity"):
        light.film_rule(speeds, -1.0)


def test_the_film_rule_takes_its_mean_load_from_any_source(light, tmp_path):
    speeds = np.array([12.0])
    vortex = light.film_rule(speeds, 10.0)
    measured = light.film_rule(speeds, 10.0, mean_load="measured:norberg1994_mesnardo")
    assert "vortex method" in vortex["mean_load"]
    assert "norberg1994_mesnardo" in measured["mean_load"]
    # the measured C_p moves the upper rivulet forward from the vortex method's suction peak
    assert vortex["upper_phi_deg"][0] > 80.0
    assert measured["upper_phi_deg"][0] < 70.0
    # a file of the same format; a C_p without shear gathers no upper rivulet there
    table = tmp_path / "load.csv"
    # potential flow's C_p to 70 degrees, a flat base behind (each side), every 5 degrees
    angles = np.arange(0.0, 360.0, 5.0)
    side = np.minimum(angles, 360.0 - angles)
    cp = np.where(side < 70.0, 1.0 - 4.0 * np.sin(np.radians(side)) ** 2, -1.0)
    table.write_text("# no shear\nphi_deg,C_p\n" + "".join(f"{a},{c}\n" for a, c in zip(angles, cp)))
    from_file = light.film_rule(speeds, 10.0, mean_load=str(table))
    assert "no wall shear" in from_file["mean_load"]
    with pytest.raises(sc.errors.InvalidParameterError, match="nobody"):
        light.film_rule(speeds, 10.0, mean_load="measured:nobody")
    with pytest.raises(sc.errors.DataFileError, match="missing.csv"):
        light.film_rule(speeds, 10.0, mean_load=str(tmp_path / "missing.csv"))


def test_assess_strips_gives_each_cable_as_a_whole_from_strips(light, tmp_path):
    # Fred Hartman 13S of the example inventory (its assumed values)
    inventory = tmp_path / "cables.csv"
    inventory.write_text(
        "name,diameter_m,mass_kg_per_m,length_m,inclination_deg,wind_yaw_deg,tension_N,"
        "damping_ratio_out_of_plane,rivulet_mass_kg_per_m,modes\n"
        "13S,0.19,32.5,59.523,30,45,1.65e6,0.0015,0.283,1 2 3\n"
    )
    speeds = np.array([9.0, 10.2, 12.0])
    (cable,) = sc.assess_strips(light, str(inventory), speeds, strips=10)
    assert cable["cable"] == "13S" and cable["modes"] == [1, 2, 3]
    assert np.array_equal(cable["U_mps"], speeds)
    assert cable["strip_Lambda"].shape == (3, 3)
    # unstable in mode 1 at 10.2 m/s (as the section model of docs/assess.md), stable at 12 m/s
    assert cable["strip_Lambda"][1, 0] > 0.0 > cable["strip_Lambda"][2, 0]
    assert cable["required_damping_ratio"][1] > 0.0015
    assert cable["required_damping_ratio"][2] == 0.0
    assert np.all((cable["wet_fraction"] >= 0.0) & (cable["wet_fraction"] <= 1.0))
    sheared = sc.assess_strips(light, str(inventory), speeds, strips=10, wind_profile="power:0.16")
    assert not np.array_equal(sheared[0]["strip_Lambda"], cable["strip_Lambda"])
    with pytest.raises(sc.errors.InvalidParameterError, match="wind profile `cubic`"):
        sc.assess_strips(light, str(inventory), speeds, wind_profile="cubic")
    with pytest.raises(sc.errors.InvalidParameterError, match="exponent"):
        sc.assess_strips(light, str(inventory), speeds, wind_profile="power:-1")
    with pytest.raises(sc.errors.DataFileError, match="missing.csv"):
        sc.assess_strips(light, str(tmp_path / "missing.csv"), speeds)


def test_the_film_on_the_moving_cable_keeps_its_water_and_moves_its_rivulet(light):
    film = light.film_on_moving_cable(10.0, 10.0, duration_s=1.0)
    held = light.film_on_moving_cable(10.0, 10.0, duration_s=1.0, rivulet="held")
    assert film["run_end"] == "completed" and held["run_end"] == "completed"
    # 200 coupling intervals of 5 ms
    assert len(film["time_s"]) == 200 and film["time_s"][-1] == pytest.approx(1.0)
    # the vortex method's load: the steady film's upper rivulet on its suction peak (docs/film.md)
    assert 85.0 < film["start_phi_deg"] < 89.0 and film["start_mass_kg_per_m"] > 0.0
    water = film["water_kg_per_m"]
    assert np.max(np.abs(water / film["initial_water_kg_per_m"] - 1.0)) < 1e-12
    # the film's rivulet rocks with the section; the held one stays where it started
    assert np.ptp(film["rivulet_phi_deg"]) > 0.5
    assert np.ptp(held["rivulet_phi_deg"]) == 0.0
    assert held["rivulet_phi_deg"][0] == pytest.approx(film["start_phi_deg"])
    assert film["Y_minus_Y0_m"][0] != 0.0 and film["upper_rivulet_found"].dtype == bool
    with pytest.raises(sc.errors.InvalidParameterError, match="rivulet"):
        light.film_on_moving_cable(10.0, 10.0, rivulet="free")
    with pytest.raises(sc.errors.InvalidParameterError, match="duration"):
        light.film_on_moving_cable(10.0, 10.0, duration_s=-1.0)
