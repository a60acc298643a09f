"""Batch linear analysis through Python: shapes, invariants, threads, and agreement with the CLI."""

import json

import numpy as np
import pytest

import stay_cable as sc


def test_results_broadcast_to_the_inputs_shape(light):
    U = np.linspace(9.0, 16.0, 8)[:, None]
    Rc = np.array([0.0, 0.01, 0.02])[None, :]
    a = sc.analyse(light, U, Rc)
    assert a.stability_index.shape == (8, 3)
    assert a.eigenvalues.shape == (8, 3, 6)
    assert a.eigenvalues.dtype == np.complex128
    # phi0 from the rule depends on U only
    assert np.all(a.phi0_deg == a.phi0_deg[:, :1])


def test_lambda_is_the_largest_real_part_and_eigenvalues_pair_up(light):
    a = sc.analyse(light, np.linspace(9.0, 16.0, 29), 0.005)
    assert np.array_equal(a.stability_index, a.eigenvalues.real.max(axis=-1))
    omega = light.cable.omega
    np.testing.assert_allclose(a.growth_rate_per_s, a.stability_index * omega, rtol=1e-15)
    # G is real: the spectrum is closed under conjugation
    for row in a.eigenvalues:
        assert np.allclose(np.sort_complex(row), np.sort_complex(row.conj()), atol=1e-12)
    assert np.all((a.mode_character >= 0.0) & (a.mode_character <= 1.0))


def test_given_phi0_equal_to_the_rule_gives_the_same_analysis(light):
    U = np.linspace(9.5, 15.5, 13)
    phi0, ok = sc.equilibrium(light, U)
    assert ok.all()
    by_rule = sc.analyse(light, U, 0.01)
    given = sc.analyse(light, U, 0.01, phi0)
    np.testing.assert_allclose(given.stability_index, by_rule.stability_index, rtol=1e-12)


def test_thread_count_does_not_change_a_number(light):
    U = np.linspace(9.0, 16.0, 2000)
    one = sc.analyse(light, U, 0.01, threads=1)
    two = sc.analyse(light, U, 0.01, threads=2)
    assert np.array_equal(one.eigenvalues, two.eigenvalues)


def test_python_agrees_with_the_command_line(stay_cable_cli, tmp_path):
    """The same case through `stay-cable linear` (its own case loader) and through Python."""
    from conftest import REPO

    table = REPO / "crates/aero-data/data/vortex-hr0.2-phistar35.csv"
    case = tmp_path / "case.toml"
    case.write_text(
        f'preset = "light"\nU = 11.0\nR_c = 0.005\nphi0_deg = 62.0\ncoefficients_file = "{table}"\n'
    )
    cli = json.loads(stay_cable_cli("linear", "--case", str(case), "--json").stdout)
    scenario = sc.Scenario(
        sc.CableParams.light(), sc.CoefficientTable.from_file(table), fit="interpolating_spline"
    )
    mine = sc.analyse(scenario, 11.0, 0.005, 62.0)
    assert mine.stability_index[()] == pytest.approx(cli["stability_index"], rel=1e-12)
    theirs = np.array([complex(re, im) for re, im in cli["eigenvalues"]])
    np.testing.assert_allclose(mine.eigenvalues, theirs, rtol=1e-12, atol=1e-14)


def test_equilibrium_marks_speeds_without_one(light):
    phi0, ok = sc.equilibrium(light, [3.0, 10.5])
    assert not ok[0] and ok[1]
    assert np.isnan(phi0[0]) and 0.0 < phi0[1] < 120.0


def test_fitted_coefficients_have_derivatives(light):
    # the derivative per radian integrates back to the values, on each side of the fit's slope
    # break at phi* = 35 degrees (the default fit's kink: the derivative jumps there, so a
    # trapezoidal sum across it is off by half the jump times the step)
    for start, stop in [(30.0, 35.0 - 1e-9), (35.0 + 1e-9, 90.0)]:
        alpha = np.linspace(start, stop, 1201)
        c = light.coefficients(alpha)
        step = np.radians(alpha[1] - alpha[0])
        slope = c["dC_m_dalpha_per_rad"]
        integral = np.concatenate([[0.0], np.cumsum(0.5 * (slope[1:] + slope[:-1]) * step)])
        np.testing.assert_allclose(c["C_m"] - c["C_m"][0], integral, atol=1e-4)


def test_a_table_from_a_dataframe_builds_a_scenario():
    pd = pytest.importorskip("pandas")
    default = sc.CoefficientTable.project_default()
    frame = pd.DataFrame(
        {"alpha_deg": default.alpha_deg, "C_l": default.C_l, "C_d": default.C_d, "C_m": default.C_m}
    )
    table = sc.coefficient_table_from_dataframe(frame, source="test: the default set's values")
    assert len(table) == len(default) and table.intervals is None
    assert table.provenance["source"] == "test: the default set's values"
    scenario = sc.Scenario(sc.CableParams.light(), table)
    assert np.isfinite(sc.analyse(scenario, 12.0, 0.0).stability_index).all()
