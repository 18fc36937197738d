// srsplan.Scene: a scenario's obstacles and the robot's collision geometry, for clearance queries.
#include <cmath>
#include <mutex>

#include <pybind11/stl.h>

#include "planner/scenario/scenario_loader.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"
#include "scene/collision_world.h"
#include "scene/robot_geometry.h"

namespace srsplan::python {

namespace {

struct PyScene {
  PyRobotModel model;
  std::string file;
  Eigen::VectorXd initial_joints;
  std::unique_ptr<const RobotGeometry> geometry;
  std::unique_ptr<const CollisionWorld> world;
  std::mutex mutex;
  std::unique_ptr<CollisionWorld::Workspace> workspace;
};

struct PyClearance {
  double min_clearance_m{0};
  py::object closest_link, closest_obstacle;
  double elbow_clearance_m{0};
  bool collision{false}, obstacle_collision{false}, self_collision{false};
  double penetration_depth_m{0};
  std::vector<std::string> links;
  py::array link_distance_m, p_link_m, p_obstacle_m;
  std::vector<py::object> link_obstacle;
  py::object self_pair;
  double self_distance_m{0};
};

py::object NameOrNone(const std::vector<std::string>& names, int i) {
  return i >= 0 ? py::object(py::str(names[static_cast<std::size_t>(i)])) : py::object(py::none());
}

std::vector<std::string> LinkNames(const RobotGeometry& g) {
  std::vector<std::string> out;
  for (const auto& l : g.links()) out.push_back(l.name);
  return out;
}

std::vector<std::string> ObstacleNames(const CollisionWorld& w) {
  std::vector<std::string> out;
  for (const auto& o : w.obstacles()) out.push_back(o.name);
  return out;
}

std::unique_ptr<PyScene> FromScenario(const std::string& path, const std::vector<std::string>& overrides) {
  scenario::LoadOptions load;
  load.set = overrides;
  auto scene = std::make_unique<PyScene>();
  {
    py::gil_scoped_release release;
    scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(path, load);
    if (plan.sweep) throw scenario::ScenarioError(path, "sweep", "a scene is read from one scenario, not a sweep of them");
    scenario::Scenario& s = plan.runs.front();
    if (!s.spec.scene) {
      throw scenario::ScenarioError(path, "scene", "missing (expected a scene or scene_file section: the obstacles to measure against)");
    }
    scene->model.model = std::shared_ptr<const RobotModel>(std::move(s.model));
    scene->model.urdf = s.robot.urdf;
    scene->model.srs_tolerance_mm = s.robot.srs_tolerance_mm;
    scene->file = s.file;
    scene->initial_joints = s.spec.initial_joints;
    try {
      scene->geometry = std::make_unique<const RobotGeometry>(RobotGeometry::FromModel(*scene->model.model));
    } catch (const ModelError& e) {
      throw scenario::ScenarioError(path, "robot.urdf", e.what());
    }
    try {
      scene->world = std::make_unique<const CollisionWorld>(*scene->model.model, *scene->geometry, s.spec.scene->obstacles,
                                                           s.spec.scene->world);
    } catch (const ModelError& e) {
      throw scenario::ScenarioError(path, "scene", e.what());
    }
    scene->workspace = scene->world->MakeWorkspace();
  }
  return scene;
}

PyClearance ClearancePy(PyScene& s, const py::handle& q_in) {
  const int n = s.model.model->num_joints();
  const DoubleArray q = ReadArray(q_in, "q", {{n}});
  ClearanceResult r;
  {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(s.mutex);
    s.world->Evaluate(Eigen::Map<const Eigen::VectorXd>(q.data(), n), *s.workspace, &r);
  }
  const std::vector<std::string> links = LinkNames(*s.geometry);
  const std::vector<std::string> obstacles = ObstacleNames(*s.world);
  PyClearance c;
  c.min_clearance_m = r.min_clearance_m;
  c.closest_link = NameOrNone(links, r.closest_link);
  c.closest_obstacle = NameOrNone(obstacles, r.closest_obstacle);
  c.elbow_clearance_m = r.elbow_clearance_m;
  c.collision = r.collision;
  c.obstacle_collision = r.obstacle_collision;
  c.self_collision = r.self_collision;
  c.penetration_depth_m = r.penetration_depth_m;
  c.links = links;
  const py::ssize_t L = static_cast<py::ssize_t>(r.links.size());
  py::array_t<double> d(L), pl({L, py::ssize_t{3}}), po({L, py::ssize_t{3}});
  for (py::ssize_t i = 0; i < L; ++i) {
    const LinkClearance& l = r.links[static_cast<std::size_t>(i)];
    d.mutable_data()[i] = l.distance_m;
    for (int k = 0; k < 3; ++k) {
      pl.mutable_data()[3 * i + k] = l.p_link_B[k];
      po.mutable_data()[3 * i + k] = l.p_obstacle_B[k];
    }
    c.link_obstacle.push_back(NameOrNone(obstacles, l.obstacle));
  }
  c.link_distance_m = d;
  c.p_link_m = pl;
  c.p_obstacle_m = po;
  c.self_distance_m = r.self.distance_m;
  c.self_pair = r.self.link_a >= 0 ? py::object(py::make_tuple(links[static_cast<std::size_t>(r.self.link_a)],
                                                               links[static_cast<std::size_t>(r.self.link_b)]))
                                   : py::object(py::none());
  return c;
}

py::dict ClearanceBatchPy(PyScene& s, const py::handle& qs_in) {
  const int n = s.model.model->num_joints();
  const DoubleArray qs = ReadArray(qs_in, "qs", {{-1, n}});
  const py::ssize_t N = qs.shape(0);
  const py::ssize_t L = s.geometry->num_links();
  py::array_t<double> min(N), elbow(N), d({N, L});
  py::array_t<bool> collision(N);
  {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(s.mutex);
    ClearanceResult r;
    for (py::ssize_t k = 0; k < N; ++k) {
      s.world->Evaluate(Eigen::Map<const Eigen::VectorXd>(qs.data() + k * n, n), *s.workspace, &r);
      min.mutable_data()[k] = r.min_clearance_m;
      elbow.mutable_data()[k] = r.elbow_clearance_m;
      collision.mutable_data()[k] = r.collision;
      for (py::ssize_t i = 0; i < L; ++i) d.mutable_data()[k * L + i] = r.links[static_cast<std::size_t>(i)].distance_m;
    }
  }
  py::dict out;
  out["min_clearance_m"] = min;
  out["elbow_clearance_m"] = elbow;
  out["collision"] = collision;
  out["link_distance_m"] = d;
  return out;
}

}  // namespace

void BindScene(py::module_& m) {
  py::class_<PyClearance>(m, "Clearance", "One configuration's clearance to the scene (m; +inf with nothing to measure).")
      .def_readonly("min_clearance_m", &PyClearance::min_clearance_m, "Smallest signed link-obstacle distance.")
      .def_readonly("closest_link", &PyClearance::closest_link)
      .def_readonly("closest_obstacle", &PyClearance::closest_obstacle)
      .def_readonly("elbow_clearance_m", &PyClearance::elbow_clearance_m, "Smallest over the elbow links.")
      .def_readonly("collision", &PyClearance::collision, "obstacle_collision or self_collision.")
      .def_readonly("obstacle_collision", &PyClearance::obstacle_collision, "min_clearance_m <= the scene's margin.")
      .def_readonly("self_collision", &PyClearance::self_collision)
      .def_readonly("penetration_depth_m", &PyClearance::penetration_depth_m)
      .def_readonly("links", &PyClearance::links, "Link names, the order of the per-link arrays.")
      .def_readonly("link_distance_m", &PyClearance::link_distance_m, "(L,) signed distance of each link to its nearest obstacle.")
      .def_readonly("link_obstacle", &PyClearance::link_obstacle, "Each link's nearest obstacle (None: none checked).")
      .def_readonly("p_link_m", &PyClearance::p_link_m, "(L, 3) witness points on the links, base frame.")
      .def_readonly("p_obstacle_m", &PyClearance::p_obstacle_m, "(L, 3) witness points on the obstacles, base frame.")
      .def_readonly("self_pair", &PyClearance::self_pair, "The nearest checked self-collision pair (two link names).")
      .def_readonly("self_distance_m", &PyClearance::self_distance_m)
      .def("link", [](const PyClearance& c, const std::string& name) -> double {
        for (std::size_t i = 0; i < c.links.size(); ++i) {
          if (c.links[i] == name) return c.link_distance_m.cast<py::array_t<double>>().at(static_cast<py::ssize_t>(i));
        }
        throw py::key_error("no link '" + name + "' in the scene's geometry");
      }, py::arg("name"), "The signed distance of the link called `name`.");

  py::class_<PyScene>(m, "Scene", "A scenario's obstacles and the robot's collision geometry (its collision model and margin).")
      .def_static("from_scenario", &FromScenario, py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
                  "Loads the scenario file's robot and scene section (`overrides`: FIELD=VALUE strings as `--set`). "
                  "Raises ScenarioError (no scene section, an invalid field) or ModelError.")
      .def_property_readonly("file", [](const PyScene& s) { return s.file; })
      .def_property_readonly("model", [](const PyScene& s) { return s.model; })
      .def_property_readonly("initial_joints", [](const PyScene& s) {
        DoubleArray a(s.initial_joints.size());
        for (Eigen::Index i = 0; i < s.initial_joints.size(); ++i) a.mutable_data()[i] = s.initial_joints[i];
        return a;
      }, "The scenario's initial joints (URDF convention).")
      .def_property_readonly("link_names", [](const PyScene& s) { return LinkNames(*s.geometry); })
      .def_property_readonly("elbow_links", [](const PyScene& s) {
        std::vector<std::string> out;
        for (int i : s.geometry->elbow_links()) out.push_back(s.geometry->link(i).name);
        return out;
      })
      .def_property_readonly("obstacle_names", [](const PyScene& s) { return ObstacleNames(*s.world); })
      .def_property_readonly("collision_model", [](const PyScene& s) { return to_string(s.world->options().model); })
      .def_property_readonly("clearance_margin_m", [](const PyScene& s) { return s.world->options().clearance_margin_m; })
      .def("clearance", &ClearancePy, py::arg("q"), "The clearance of configuration q (n,) to the scene, per link.")
      .def("clearance_batch", &ClearanceBatchPy, py::arg("qs"),
           "The clearance of every row of qs (N, n): a dict of min_clearance_m (N,), elbow_clearance_m (N,), "
           "collision (N,) and link_distance_m (N, L).");
}

}  // namespace srsplan::python
