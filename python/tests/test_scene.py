"""srsplan.Scene: per-link clearance of a configuration to a scenario's obstacles, against a closed
form (capsule to sphere: the distance of the sphere's centre to the capsule's segment, minus both
radii) evaluated on the tests' own forward kinematics of each link's frame."""

import json

import numpy as np
import pytest

import srsplan
from conftest import IIWA_URDF, SCENARIOS, run_cli

SPHERE_CENTER = np.array([0.35, 0.1, 0.75])
SPHERE_RADIUS = 0.12


def scenario(tmp_path, scene_yaml):
    text = (SCENARIOS / "circle.yaml").read_text().replace("../meshes", str(SCENARIOS.parent / "meshes"))
    text = text.replace("  urdf:", "  collision: capsules\n  urdf:", 1) + scene_yaml
    path = tmp_path / "sphere.yaml"
    path.write_text(text)
    return path


SCENE = f"""scene:
  obstacles:
    - name: ball
      sphere: {{radius_m: {SPHERE_RADIUS}}}
      position_m: [{SPHERE_CENTER[0]}, {SPHERE_CENTER[1]}, {SPHERE_CENTER[2]}]
  self_collision: {{enabled: false}}
"""


@pytest.fixture(scope="module")
def capsules():
    cli = run_cli("model", IIWA_URDF, "--json", "-")
    assert cli.returncode == 0, cli.stderr
    return json.loads(cli.stdout)["capsules"]


def segment_distance(p, a, b):
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    return np.linalg.norm(p - (a + t * (b - a)))


def oracle(chain, capsules, q):
    out = {}
    for c in capsules:
        T = np.eye(4) if c["body"] == 0 else chain.joint_frame(q, c["body"] - 1)
        a = T[:3, :3] @ np.array(c["a_m"]) + T[:3, 3]
        b = T[:3, :3] @ np.array(c["b_m"]) + T[:3, 3]
        out[c["link"]] = segment_distance(SPHERE_CENTER, a, b) - 1e-3 * c["radius_mm"] - SPHERE_RADIUS
    return out


def test_per_link_clearance_is_the_closed_form(tmp_path, chain, capsules, rng):
    scene = srsplan.Scene.from_scenario(str(scenario(tmp_path, SCENE)))
    assert scene.collision_model == "capsules"
    assert scene.obstacle_names == ["ball"]
    assert scene.link_names == [c["link"] for c in capsules]
    qs = chain.sample(rng, 60)
    batch = scene.clearance_batch(qs)
    assert batch["link_distance_m"].shape == (60, len(capsules))
    collided = 0
    for k, q in enumerate(qs):
        c = scene.clearance(q)
        expected = oracle(chain, capsules, q)
        for i, link in enumerate(c.links):
            assert c.link_distance_m[i] == pytest.approx(expected[link], abs=1e-9), link
            assert c.link(link) == c.link_distance_m[i]
            assert c.link_obstacle[i] == "ball"
        closest = min(expected, key=expected.get)
        assert c.min_clearance_m == pytest.approx(expected[closest], abs=1e-9)
        assert c.closest_link == closest and c.closest_obstacle == "ball"
        assert c.obstacle_collision == (expected[closest] <= 0.0)
        assert c.penetration_depth_m == pytest.approx(max(0.0, -expected[closest]), abs=1e-9)
        collided += c.obstacle_collision
        np.testing.assert_array_equal(batch["link_distance_m"][k], c.link_distance_m)
        assert batch["min_clearance_m"][k] == c.min_clearance_m
        assert batch["collision"][k] == c.collision
    assert 0 < collided < 60  # both sides of the surface were tested


def test_witness_points_lie_on_the_sphere(tmp_path, chain, rng):
    scene = srsplan.Scene.from_scenario(str(scenario(tmp_path, SCENE)))
    for q in chain.sample(rng, 10):
        c = scene.clearance(q)
        for i in range(len(c.links)):
            if c.link_distance_m[i] > 0:
                assert np.linalg.norm(c.p_obstacle_m[i] - SPHERE_CENTER) == pytest.approx(SPHERE_RADIUS, abs=1e-9)
                assert np.linalg.norm(c.p_link_m[i] - c.p_obstacle_m[i]) == pytest.approx(c.link_distance_m[i], abs=1e-9)


def test_overrides_change_the_scene(tmp_path, chain):
    path = scenario(tmp_path, SCENE)
    far = srsplan.Scene.from_scenario(str(path), overrides=["scene.obstacles.0.position_m=[3, 3, 3]"])
    q = np.zeros(7)
    assert far.clearance(q).min_clearance_m > 2.5
    assert far.model.joint_names == chain.names
    np.testing.assert_allclose(far.initial_joints, [0.526, -0.609, 0, 1.431, 0, -1.102, 0.526])


def test_a_scenario_without_a_scene_is_refused(tmp_path):
    with pytest.raises(srsplan.ScenarioError, match=r"circle.yaml: scene: missing") as e:
        srsplan.Scene.from_scenario(str(SCENARIOS / "circle.yaml"))
    assert e.value.field == "scene"
    assert e.value.file.endswith("circle.yaml")


def test_a_bad_scene_is_the_files_error(tmp_path):
    path = scenario(tmp_path, SCENE.replace("radius_m: 0.12", "radius_m: -1"))
    cli = run_cli("run", path, "--out", tmp_path / "out")
    assert cli.returncode == 1
    with pytest.raises(srsplan.ScenarioError) as e:
        srsplan.Scene.from_scenario(str(path))
    assert "srsplan: error: " + str(e.value) == cli.stderr.strip()
    assert e.value.field == "scene.obstacles[0].sphere.radius_m"


def test_bad_joints_are_refused(tmp_path):
    scene = srsplan.Scene.from_scenario(str(scenario(tmp_path, SCENE)))
    with pytest.raises(ValueError, match=r"q: expected shape \(7,\), got \(3,\)"):
        scene.clearance(np.zeros(3))
    with pytest.raises(ValueError, match=r"qs: expected finite numbers, got nan at \[1, 2\]"):
        qs = np.zeros((2, 7))
        qs[1, 2] = np.nan
        scene.clearance_batch(qs)
