import pytest

from motionsim import simulate
from motionsim.core.convergence import step_study
from motionsim.models.reference import MODEL, ReferenceParams


@pytest.mark.parametrize("method,order,tol", [("euler", 1, 1e-4), ("seed-pc2", 2, 1e-7), ("rk4", 4, 1e-9)])
def test_step_study_reports_order_and_step(method, order, tol):
    prm = ReferenceParams(k_ps2=1.0, x0_m=1.0, t_end_s=2.0)
    study = step_study(lambda dt: simulate(MODEL, prm, method=method, dt=dt).final["x"],
                       "x at 2 s", dt0=0.1, tol=tol, max_halvings=14)
    assert study.converged
    assert abs(study.observed_order - order) < 0.3
    assert study.recommended_dt <= 0.1
