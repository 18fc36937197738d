"""srsplan.RobotModel against the tests' own reading of the URDF (iiwa_oracle: ElementTree and a
product of exponentials) and against `srsplan model --json`."""

import json
import math

import numpy as np
import pytest

import srsplan
from conftest import IIWA_URDF, run_cli
from iiwa_oracle import numeric_jacobian, rotation_angle


def test_joints_and_limits_are_the_urdfs(model, chain):
    assert model.joint_names == chain.names
    np.testing.assert_array_equal(model.lower, chain.lower)
    np.testing.assert_array_equal(model.upper, chain.upper)
    assert model.base_link == chain.base == "iiwa_link_0"
    assert model.tip_link == "iiwa_flange"
    assert model.num_joints == 7


def test_forward_kinematics_matches_the_product_of_exponentials(model, chain, rng):
    qs = chain.sample(rng, 200)
    batch = model.forward_kinematics(qs)
    assert batch.shape == (200, 4, 4)
    for q, T in zip(qs, batch):
        oracle = chain.fk(q)
        np.testing.assert_allclose(T[:3, 3], oracle[:3, 3], rtol=0, atol=1e-12)
        assert rotation_angle(T[:3, :3], oracle[:3, :3]) < 1e-7  # acos near 0: 1e-7 rad ~ 1e-15 in the trace
        np.testing.assert_allclose(T[3], [0, 0, 0, 1], rtol=0, atol=0)
        np.testing.assert_array_equal(model.forward_kinematics(q), T)


def test_forward_kinematics_at_the_datasheet_points(model):
    # The URDF's comment: the flange at (0, 0, 1.306) m at q = 0; with the paper's Theta_init (theta4 as
    # the real arm's +1.431) about (-0.516, -0.300, 0.398) m, pointing down.
    np.testing.assert_allclose(model.forward_kinematics(np.zeros(7))[:3, 3], [0, 0, 1.306], atol=1e-12)
    T = model.forward_kinematics([0.526, -0.609, 0, 1.431, 0, -1.102, 0.526])
    np.testing.assert_allclose(T[:3, 3], [-0.516, -0.300, 0.398], atol=1e-3)
    assert T[2, 2] < -0.999


def test_jacobian_matches_central_differences(model, chain, rng):
    qs = chain.sample(rng, 30)
    Js = model.jacobian(qs)
    assert Js.shape == (30, 6, 7)
    for q, J in zip(qs, Js):
        np.testing.assert_allclose(J, numeric_jacobian(chain, q), rtol=0, atol=1e-8)
        np.testing.assert_array_equal(model.jacobian(q), J)


def test_srs_is_what_srsplan_model_json_reports(model, tmp_path):
    cli = run_cli("model", IIWA_URDF, "--json", "-")
    assert cli.returncode == 0, cli.stderr
    assert model.srs == json.loads(cli.stdout)["srs"]


def test_srs_lengths_are_the_datasheets(model):
    # Base to shoulder 0.36 m, shoulder to elbow 0.42 m, elbow to wrist 0.40 m, wrist to flange 0.126 m;
    # joint 4 turns about -y: sign -1 (the URDF's comment).
    srs = model.srs
    assert srs["is_srs"] is True and srs["error"] is None
    np.testing.assert_allclose(srs["lengths_m"], [0.36, 0.42, 0.40, 0.126], atol=1e-12)
    assert srs["sign"] == [1, 1, 1, -1, 1, 1, 1]


def test_a_missing_urdf_is_a_model_error_naming_the_file(tmp_path):
    missing = tmp_path / "no_such.urdf"
    with pytest.raises(srsplan.ModelError, match="no_such.urdf"):
        srsplan.RobotModel.from_urdf(str(missing))


def test_an_unknown_tip_is_a_model_error():
    with pytest.raises(srsplan.ModelError, match="no_such_link"):
        srsplan.RobotModel.from_urdf(str(IIWA_URDF), tip="no_such_link")


def test_a_sub_chain_by_base_and_tip(chain):
    m = srsplan.RobotModel.from_urdf(str(IIWA_URDF), base="iiwa_link_2", tip="iiwa_link_5")
    assert m.joint_names == ["iiwa_joint_3", "iiwa_joint_4", "iiwa_joint_5"]
    assert m.srs["is_srs"] is False


def test_srs_tolerance_is_checked():
    with pytest.raises(ValueError, match="srs_tolerance_mm: expected a positive number"):
        srsplan.RobotModel.from_urdf(str(IIWA_URDF), srs_tolerance_mm=-1)
    assert srsplan.RobotModel.from_urdf(str(IIWA_URDF), srs_tolerance_mm=2.5).srs["tolerance_mm"] == 2.5


@pytest.mark.parametrize(
    "q, message",
    [
        (np.zeros(6), r"q: expected shape \(7,\) or \(N, 7\), got \(6,\)"),
        (np.zeros((2, 3, 7)), r"q: expected shape \(7,\) or \(N, 7\), got \(2, 3, 7\)"),
        ([0, 0, 0, math.nan, 0, 0, 0], r"q: expected finite numbers, got nan at \[3\]"),
        (np.full((2, 7), np.inf), r"q: expected finite numbers, got inf at \[0, 0\]"),
        (np.array(["a"] * 7), r"q: expected an array of real numbers .* got dtype <U1"),
        (np.zeros(7, dtype=complex), r"q: expected an array of real numbers .* got dtype complex128"),
        (np.zeros(7, dtype=bool), r"q: expected an array of real numbers .* got dtype bool"),
        ([[0] * 7, [0] * 6], r"q: expected an array of numbers"),
        (None, r"q: expected an array of real numbers .* got dtype object"),
    ],
)
def test_bad_joints_are_refused_clearly(model, q, message):
    for f in (model.forward_kinematics, model.jacobian):
        with pytest.raises(ValueError, match=message):
            f(q)


def test_integer_and_float32_joints_are_converted(model):
    np.testing.assert_array_equal(model.forward_kinematics(np.zeros(7, dtype=np.int32)),
                                  model.forward_kinematics(np.zeros(7)))
    q = np.array([0.5, -0.25, 0.125, 1.0, 0.0, -0.5, 0.75], dtype=np.float32)
    np.testing.assert_array_equal(model.forward_kinematics(q), model.forward_kinematics(q.astype(np.float64)))


def test_non_contiguous_joints(model, chain, rng):
    qs = chain.sample(rng, 10)
    wide = np.zeros((10, 14))
    wide[:, ::2] = qs
    np.testing.assert_array_equal(model.forward_kinematics(wide[:, ::2]), model.forward_kinematics(qs))
