"""Parameter objects pickle (Dask and Ray ship them to workers) and compute the same after."""

import pickle

import numpy as np

import stay_cable as sc


def test_every_object_round_trips(light):
    cable = sc.CableParams.heavy().replace(damping_rivulet=0.02)
    assert pickle.loads(pickle.dumps(cable)) == cable
    table = sc.CoefficientTable.project_default()
    again = pickle.loads(pickle.dumps(table))
    assert np.array_equal(again.C_m, table.C_m) and again.provenance == table.provenance
    phi0 = sc.Phi0Table.from_arrays([9.0, 12.0, 16.0], [60.0, 65.0, 70.0], source="test")
    assert np.array_equal(pickle.loads(pickle.dumps(phi0)).phi0_deg, phi0.phi0_deg)
    scenario = sc.Scenario(cable, table, phi0)
    copy = pickle.loads(pickle.dumps(scenario))
    U = np.linspace(9.0, 16.0, 15)
    assert np.array_equal(sc.analyse(copy, U).eigenvalues, sc.analyse(scenario, U).eigenvalues)
    grid = sc.SweepGrid(light, sc.grid_spec(U, [0.0, 0.01]))
    moved = pickle.loads(pickle.dumps(grid))
    assert moved.spec == grid.spec and len(moved) == len(grid)
