"""srsplan's solvers from Python: every registered solver's answers checked by the tests' own forward
kinematics (iiwa_oracle), batches equal to single solves whatever the threads, options read with the
scenario files' field table and messages."""

import re
import sys
import threading

import numpy as np
import pytest

import srsplan
from conftest import SCENARIOS, run_cli
from iiwa_oracle import rotation_angle

# TRAC-IK deterministic: one thread and a work cap, a time budget it never reaches.
TRACIK = dict(workers=1, max_work=20000, timeout_ms=600000)


def options_for(name):
    if not name.startswith("tracik"):
        return {}
    # The types other than Speed spend their whole budget on every target: a smaller one keeps them cheap.
    return TRACIK if name == "tracik" else {**TRACIK, "max_work": 3000}


def reachable(model, chain, rng, count):
    qs = chain.sample(rng, count)
    return qs, np.array([chain.fk(q) for q in qs])


def test_solver_names_are_the_registrys():
    # The command line lists the same registry in its help text.
    cli = run_cli("bench", "ik", "--help")
    listed = re.search(r"Comma-separated solvers: ([a-z0-9_, ]+?) \(default", cli.stdout.replace("\n", " "))
    assert listed, cli.stdout
    assert srsplan.solver_names() == [s.strip() for s in listed.group(1).split(",")]
    assert [n for n, _ in srsplan.solver_summaries()] == srsplan.solver_names()


@pytest.mark.parametrize("name", srsplan.solver_names())
def test_every_solver_solves_reachable_poses(model, chain, rng, name):
    _, poses = reachable(model, chain, rng, 12)
    solver = srsplan.make_solver(model, name, tolerances={"position_m": 1e-6, "rotation_rad": 1e-6}, **options_for(name))
    assert solver.name == name
    # TRAC-IK's kSolved bounds each twist axis by the tolerance (TracIkOptions::fit_eps_to_norms): the
    # Eq. (40) norms of its answers reach sqrt(3) times it.
    bound = 1e-6 * (np.sqrt(3) if name.startswith("tracik") else 1.0) * (1 + 1e-9)
    solved = 0
    for T in poses:
        r = solver.solve(T)
        assert r.q.shape == (7,)
        if r.status != srsplan.IkStatus.solved:
            continue
        solved += 1
        fk = chain.fk(r.q)
        assert np.linalg.norm(fk[:3, 3] - T[:3, 3]) <= bound
        assert rotation_angle(fk[:3, :3], T[:3, :3]) <= bound + 1e-6  # acos resolution near 0
        assert np.all(r.q >= model.lower) and np.all(r.q <= model.upper)
        assert abs(r.position_error_m - np.linalg.norm(fk[:3, 3] - T[:3, 3])) < 1e-9
    assert solved >= 6, f"{name} solved {solved} of 12"


def test_batch_equals_single_solves_and_does_not_depend_on_threads(model, chain, rng):
    _, poses = reachable(model, chain, rng, 300)
    seeds = chain.sample(rng, 300)
    solver = srsplan.make_solver(model, "srs_fallback")
    one = solver.solve_batch(poses, seeds, threads=1)
    two = solver.solve_batch(poses, seeds, threads=2)
    three = solver.solve_batch(poses, seeds, threads=3)
    assert one.threads == 1 and two.threads == 2 and three.threads == 3
    assert len(one) == 300 and one.q.shape == (300, 7) and one.status.dtype == np.int8
    for other in (two, three):
        np.testing.assert_array_equal(one.q, other.q)
        np.testing.assert_array_equal(one.status, other.status)
        np.testing.assert_array_equal(one.position_error_m, other.position_error_m)
        np.testing.assert_array_equal(one.iterations, other.iterations)
    for i in range(0, 300, 7):
        r = solver.solve(poses[i], seeds[i])
        np.testing.assert_array_equal(r.q, one.q[i])
        assert int(r.status) == one.status[i]
        assert r.rotation_error_rad == one.rotation_error_rad[i]
    # Every solved answer by the tests' own FK.
    assert one.solved.sum() >= 290
    for i in np.flatnonzero(one.solved):
        fk = chain.fk(one.q[i])
        assert np.linalg.norm(fk[:3, 3] - poses[i][:3, 3]) <= 1e-6 * (1 + 1e-9)


def test_tracik_batch_on_two_threads_is_deterministic(model, chain, rng):
    _, poses = reachable(model, chain, rng, 100)
    solver = srsplan.make_solver(model, "tracik", **TRACIK)
    a = solver.solve_batch(poses, threads=2)
    b = solver.solve_batch(poses, threads=1)
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(a.status, b.status)


def test_one_seed_for_all_and_no_seed(model, chain, rng):
    _, poses = reachable(model, chain, rng, 20)
    solver = srsplan.make_solver(model, "kdl")
    zero = solver.solve_batch(poses)
    same = solver.solve_batch(poses, np.zeros(7))
    each = solver.solve_batch(poses, np.zeros((20, 7)))
    np.testing.assert_array_equal(zero.q, same.q)
    np.testing.assert_array_equal(zero.q, each.q)
    assert len(solver.solve_batch(np.zeros((0, 4, 4)))) == 0


def test_ctrl_c_stops_a_batch_that_runs_without_the_gil(model, chain, rng):
    # A helper thread waits for the GIL while the main thread starts a long batch; the main thread keeps
    # the GIL until it blocks (the switch interval is made longer than any batch), so the helper gets it
    # only if the batch releases it: it then sends Ctrl-C (interrupt_main), which the batch must honour
    # between its blocks. With the GIL held the helper runs only after the batch has returned, sees it
    # returned and sends nothing; without the signal checks the handler runs after the batch returned,
    # at the first Python code after it: the profiler's call for the return. The handler is inside the
    # batch when the profiler has seen solve_batch called and not return, and the frame it interrupts
    # is this test's. No verdict depends on speed: the batch (200,000 solves) only has to outlast the
    # helper's wake-up.
    import _thread
    import signal

    _, poses = reachable(model, chain, rng, 200)
    poses = np.repeat(poses, 1000, axis=0)
    solver = srsplan.make_solver(model, "srs")
    state = {"inside": False, "handled_inside": None, "handled_in": None, "returned": False}
    gate = threading.Lock()
    gate.acquire()

    def helper():
        with gate:
            pass
        if not state["returned"]:
            _thread.interrupt_main()

    def handler(signum, frame):
        state["handled_inside"] = state["inside"]
        state["handled_in"] = frame.f_code.co_name
        raise KeyboardInterrupt

    def profile(frame, event, arg):
        if event.startswith("c_") and getattr(arg, "__name__", "") == "solve_batch":
            state["inside"] = event == "c_call"

    interval = sys.getswitchinterval()
    previous = signal.signal(signal.SIGINT, handler)
    interrupted = False
    try:
        t = threading.Thread(target=helper)
        t.start()
        sys.setswitchinterval(1000.0)
        sys.setprofile(profile)
        gate.release()
        try:
            solver.solve_batch(poses, threads=1)
            state["returned"] = True
        except KeyboardInterrupt:
            interrupted = True
        sys.setprofile(None)
        sys.setswitchinterval(interval)
        t.join()
    finally:
        sys.setprofile(None)
        sys.setswitchinterval(interval)
        signal.signal(signal.SIGINT, previous)
    assert interrupted and not state["returned"]
    assert state["handled_inside"] is True
    assert state["handled_in"] == "test_ctrl_c_stops_a_batch_that_runs_without_the_gil"
    # The solver is still usable after the interrupted batch.
    np.testing.assert_array_equal(solver.solve_batch(poses[:5]).status, np.zeros(5))


def file_error(tmp_path, solver_yaml):
    """The command line's message for a scenario whose srs solver entry is `solver_yaml`."""
    text = (SCENARIOS / "circle.yaml").read_text().replace("  srs: {}\n", f"  srs: {solver_yaml}\n")
    text = text.replace("../meshes", str(SCENARIOS.parent / "meshes"))
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    cli = run_cli("run", path, "--out", tmp_path / "out")
    assert cli.returncode == 1
    return cli.stderr.strip().removeprefix("srsplan: error: ")


def test_an_unknown_option_is_the_files_error(model, tmp_path):
    expected = file_error(tmp_path, "{no_such_option: 1}")
    with pytest.raises(srsplan.ScenarioError) as e:
        srsplan.make_solver(model, "srs", no_such_option=1)
    assert e.value.file == "make_solver('srs')"
    assert e.value.field == "no_such_option"
    # The same text as the file's after the file and the entry's path.
    assert str(e.value).removeprefix("make_solver('srs'): ") == expected.split(": solvers.srs.", 1)[1]
    assert "unknown key (expected one of: solver, q0, eps1" in str(e.value)


def test_a_bad_value_is_the_files_error(model, tmp_path):
    expected = file_error(tmp_path, "{eps1: -1}")
    with pytest.raises(srsplan.ScenarioError, match="eps1: expected a positive number, got -1") as e:
        srsplan.make_solver(model, "srs", eps1=-1)
    assert str(e.value).removeprefix("make_solver('srs'): ") == expected.split(": solvers.srs.", 1)[1]
    with pytest.raises(srsplan.ScenarioError, match="workers: expected 1 or 2, got 3"):
        srsplan.make_solver(model, "tracik", workers=3)
    with pytest.raises(srsplan.ScenarioError, match=r"q0\[3\]: expected a value inside the limits of joint 4"):
        srsplan.make_solver(model, "srs", q0=np.array([0, 0, 0, 3.0, 0, 0, 0]))
    with pytest.raises(srsplan.ScenarioError, match="q0: auto needs a scene"):
        srsplan.make_solver(model, "srs", q0="auto")
    with pytest.raises(srsplan.ScenarioError, match="tolerances.position_m: expected a positive number"):
        srsplan.make_solver(model, "srs", tolerances={"position_m": 0})
    with pytest.raises(srsplan.ScenarioError, match="unknown solver 'nope' .expected one of: kdl, srs"):
        srsplan.make_solver(model, "nope")
    with pytest.raises(srsplan.ScenarioError, match="solver: not an option here"):
        srsplan.make_solver(model, "srs", solver="kdl")
    with pytest.raises(srsplan.ScenarioError, match="expected numbers, booleans, text or lists of them, got object"):
        srsplan.make_solver(model, "srs", eps1=object())


def test_options_reach_the_solver(model, chain, rng):
    _, poses = reachable(model, chain, rng, 40)
    capped = srsplan.make_solver(model, "kdl", max_iterations=1).solve_batch(poses)
    free = srsplan.make_solver(model, "kdl").solve_batch(poses)
    assert (capped.iterations <= 1).all() and capped.solved.sum() < free.solved.sum()
    loose = srsplan.make_solver(model, "srs", tolerances={"position_m": 1e-3, "rotation_rad": 1e-3})
    assert loose.position_tolerance_m == 1e-3 and loose.rotation_tolerance_rad == 1e-3
    exact = srsplan.make_solver(model, "srs", exact_fixed_point=True)
    assert exact.name == "srs_exact"


@pytest.mark.parametrize(
    "pose, message",
    [
        (np.eye(3), r"pose: expected shape \(4, 4\), got \(3, 3\)"),
        (np.full((4, 4), np.nan), r"pose: expected finite numbers, got nan at \[0, 0\]"),
        (np.diag([2.0, 1, 1, 1]), r"pose: expected a rotation \(orthonormal to 1e-6\)"),
        (np.diag([-1.0, 1, 1, 1]), r"pose: expected a rotation, got a reflection"),
        (np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]]), r"pose: expected a homogeneous transform"),
        ("pose", r"pose: expected an array of real numbers .* got dtype <U4"),
    ],
)
def test_bad_poses_are_refused_clearly(model, pose, message):
    solver = srsplan.make_solver(model, "srs")
    with pytest.raises(ValueError, match=message):
        solver.solve(pose)


def test_bad_batches_are_refused_clearly(model):
    solver = srsplan.make_solver(model, "srs")
    poses = np.repeat(np.eye(4)[None], 5, axis=0)
    poses[3, 0, 3] = np.inf
    with pytest.raises(ValueError, match=r"poses: expected finite numbers, got inf at \[3, 0, 3\]"):
        solver.solve_batch(poses)
    poses[3, 0, 3] = 0
    poses[2, :3, :3] *= 1.1
    with pytest.raises(ValueError, match=r"poses\[2\]: expected a rotation"):
        solver.solve_batch(poses)
    with pytest.raises(ValueError, match=r"poses: expected shape \(N, 4, 4\), got \(4, 4\)"):
        solver.solve_batch(np.eye(4))
    with pytest.raises(ValueError, match=r"seeds: expected shape \(7,\) or \(5, 7\), got \(4, 7\)"):
        solver.solve_batch(np.repeat(np.eye(4)[None], 5, axis=0), np.zeros((4, 7)))
    with pytest.raises(ValueError, match=r"seed: expected shape \(7,\), got \(8,\)"):
        solver.solve(np.eye(4), np.zeros(8))
    with pytest.raises(ValueError, match="threads: expected 0"):
        solver.solve_batch(np.repeat(np.eye(4)[None], 5, axis=0), threads=-1)
