"""Bad input: a typed exception naming the argument and the value, never a crash or a NaN."""

import numpy as np
import pytest

import stay_cable as sc


@pytest.mark.parametrize(
    "kwargs, words",
    [
        (dict(U_mps=["a", "b"]), ["U_mps", "dtype"]),
        (dict(U_mps=np.array([1 + 2j])), ["U_mps", "complex"]),
        (dict(U_mps=[]), ["U_mps", "empty"]),
        (dict(U_mps=[10.0, np.inf]), ["U_mps[(1,)]", "inf"]),
        (dict(U_mps=[10.0, 11.0], R_c_m=[0.0, 0.0, 0.0]), ["broadcast", "(2,)", "(3,)"]),
        (dict(U_mps=[10.0], R_c_m=[1.0]), ["R_c", "1"]),
        (dict(U_mps=[-10.0]), ["U", "-10"]),
    ],
)
def test_bad_arrays_are_refused(light, kwargs, words):
    with pytest.raises(sc.InvalidParameterError) as raised:
        sc.analyse(light, **kwargs)
    for w in words:
        assert w in str(raised.value)
    assert isinstance(raised.value, ValueError)


def test_no_equilibrium_names_the_point(light):
    with pytest.raises(sc.NoEquilibriumError) as raised:
        sc.analyse(light, [10.5, 3.0, 12.0])
    assert raised.value.index == 1
    assert "point 1" in str(raised.value)


def test_phi0_outside_the_data_is_out_of_range():
    # a table over 0-100 degrees (the paper's Fig. 3 range) does not cover the circle
    default = sc.CoefficientTable.project_default()
    keep = np.asarray(default.alpha_deg) <= 100.0
    columns = [np.asarray(c)[keep] for c in (default.alpha_deg, default.C_l, default.C_d, default.C_m)]
    table = sc.CoefficientTable.from_arrays(*columns, source="test: the default set to 100 degrees")
    scenario = sc.Scenario(sc.CableParams.light(), table)
    with pytest.raises(sc.OutOfRangeError):
        sc.analyse(scenario, 10.0, 0.0, 120.0)


def test_the_default_set_covers_the_circle(light):
    # mirrored, the default set runs round the whole cable: 500 degrees is the rivulet at 140
    turned = sc.analyse(light, 10.0, 0.0, 500.0).stability_index
    there = sc.analyse(light, 10.0, 0.0, 140.0).stability_index
    assert np.allclose(turned, there, rtol=1e-9, atol=0.0)


def test_bad_cable_fields_are_named():
    with pytest.raises(sc.InvalidParameterError, match="mass"):
        sc.CableParams(mass=-1.0)
    with pytest.raises(sc.InvalidParameterError, match="diametre"):
        sc.CableParams.light().replace(diametre=0.2)
    with pytest.raises(sc.InvalidParameterError, match="(?i)nan"):
        sc.CableParams(diameter=float("nan"))


def test_tables_with_too_few_or_bad_points_are_refused():
    with pytest.raises(sc.DataError):
        sc.CoefficientTable.from_arrays([10.0, 5.0], [0.1, 0.2], [1.0, 1.0], [0.0, 0.0], source="t")
    with pytest.raises(sc.InvalidParameterError, match="C_d"):
        sc.CoefficientTable.from_arrays([1.0, 2.0], [0.1, 0.2], [1.0, np.nan], [0.0, 0.0], source="t")
    with pytest.raises(sc.DataFileError):
        sc.CoefficientTable.from_file("/nonexistent/table.csv")
    with pytest.raises(sc.DataError, match="at least 3"):
        sc.CoefficientTable.from_arrays([40.0, 50.0], [0.1, 0.2], [1.0, 1.0], [0.0, -0.1], source="t")


def test_bad_options_are_refused(light):
    with pytest.raises(sc.InvalidParameterError, match="threads"):
        sc.analyse(light, 10.0, threads=0)
    with pytest.raises(sc.InvalidParameterError, match="fit"):
        sc.Scenario(fit="cubic")
    with pytest.raises(sc.InvalidParameterError, match="forces"):
        light.coupled_run(10.5, 0.1, forces="steady")
    with pytest.raises(sc.InvalidParameterError, match="average"):
        light.fixed_rivulet_run(40.0, average_s=-1.0)


def test_refusals_name_the_value_in_the_units_given(light):
    # mm/h and degrees, as the arguments are named, not the library's m/s and radians
    with pytest.raises(sc.InvalidParameterError) as raised:
        light.film_rule(np.array([10.0]), rain_mm_per_h=-1.0)
    assert "rain intensity (mm/h) = -1 " in str(raised.value)
    with pytest.raises(sc.InvalidParameterError) as raised:
        light.film_rule(np.array([10.0]), 10.0, inclination_deg=90.0)
    assert "inclination (deg) = 90 " in str(raised.value)
    for text in (str(raised.value),):
        assert "rad" not in text and "1.5707963" not in text
