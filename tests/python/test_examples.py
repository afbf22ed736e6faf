"""The analysis scripts of examples/ on hand-made inputs whose figures are worked out by hand."""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

EXAMPLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples")


def run_example(name, *arguments):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *arguments], capture_output=True, text=True)


def write_json(path, value):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(value, f)


def step(turn_rate, velocity, heading=0.0):
    return {"turn_rate": turn_rate, "velocity": velocity, "heading": heading}


class SpeedCap(unittest.TestCase):
    def test_bound_speed_and_share_match_the_hand_computed_figures(self):
        k = 3.6 / math.pi
        with tempfile.TemporaryDirectory() as folder:
            # Policy: steps after the first turn at 0.1 and 0.3 rad/s, walking 0.6 and 0.5 m/s
            # forward (the second along a heading of pi/2). Expert: no turn, 0.75 m/s.
            policy = [step(0.0, [0.0, 0.0]), step(0.1, [0.6, 0.05]), step(-0.3, [0.0, 0.5], math.pi / 2)]
            expert = [step(0.0, [0.0, 0.0]), step(0.0, [0.75, 0.0]), step(0.0, [0.75, 0.0])]
            for method, steps in (("sac-demo", policy), ("rrt-lmpc", expert)):
                write_json(os.path.join(folder, "traces", method, "train", "train-00-trial0.json"),
                           {"scenario": "train-00", "outcome": "success", "steps_detail": steps})
            # A scenario only the expert solved is left out of both.
            write_json(os.path.join(folder, "traces", "rrt-lmpc", "train", "train-01-trial0.json"),
                       {"scenario": "train-01", "outcome": "success", "steps_detail": [step(0.0, [0.0, 0.0]), step(1.0, [0.1, 0.0])]})
            result = run_example("speed_cap.py", folder, "--suites", "train")
            self.assertEqual(result.returncode, 0, result.stderr)
            policy_bound = 0.8 - k * (0.1 + 0.3) / 2  # 0.5708
            policy_speed = (0.6 + 0.5) / 2
            self.assertIn(f"| train | 1 | sac-demo (2 steps) | 0.200 | {policy_bound:.3f} | {policy_speed:.3f} | "
                          f"{policy_bound - policy_speed:.3f} |", result.stdout)
            self.assertIn("| train | 1 | rrt-lmpc (2 steps) | 0.000 | 0.800 | 0.750 | 0.050 |", result.stdout)
            share = (0.8 - policy_bound) / (0.75 - policy_speed)
            self.assertIn(f"rrt-lmpc walks {0.75 - policy_speed:.3f} m/s faster; its higher bound accounts for "
                          f"{0.8 - policy_bound:.3f} m/s ({100 * share:.0f} %)", result.stdout)

    def test_a_folder_without_traces_is_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            result = run_example("speed_cap.py", folder)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("no traces/ folder", result.stderr)


def run_json(episodes, path_ratio=1.0):
    return {"episodes": [{"scenario": s, "trial": t, "outcome": o, "time_s": time} for s, t, o, time in episodes],
            "mean_steps": 10.0, "collisions": 0,
            "diagnostics": {"path_ratio": path_ratio, "turn_rate_change_mean": 0.01, "discounted_return": 90.0}}


class CompareRuns(unittest.TestCase):
    def test_time_ratio_is_the_mean_over_the_pairs_both_solved(self):
        with tempfile.TemporaryDirectory() as folder:
            reference = os.path.join(folder, "reference.json")
            other = os.path.join(folder, "other.json")
            write_json(reference, run_json([("a", 0, "success", 10.0), ("b", 0, "success", 20.0), ("c", 0, "timeout", 60.0)]))
            # 8 / 10 and 30 / 20 are the pairs; c failed in the reference.
            write_json(other, run_json([("a", 0, "success", 8.0), ("b", 0, "success", 30.0), ("c", 0, "success", 12.0)]))
            result = run_example("compare_runs.py", reference, other)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("| other.json | 100.0 | 1.150 (2) | 10.0 | 1.000 | 0.010 | 90.00 | 0 |", result.stdout)

    def test_a_run_of_another_suite_is_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            reference = os.path.join(folder, "reference.json")
            other = os.path.join(folder, "other.json")
            write_json(reference, run_json([("a", 0, "success", 10.0)]))
            write_json(other, run_json([("z", 0, "success", 10.0)]))
            result = run_example("compare_runs.py", reference, other)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("episode ('z', 0) is not in", result.stderr)


def write_demos(path, d_o, stalls, episodes, attributes=None):
    """A file with the demonstration layout's scalars and episode index (other columns 0)."""
    import h5py
    import numpy as np
    names = "p_x,p_y,v_x,v_y,theta,i_l,d_g,dtheta_g,d_o,G_x,G_y,omega,d_c_prev,phi_c_prev,stall_steps,d_g_retreat,steps"
    scalars = np.zeros((len(d_o), 17), dtype=np.float32)
    scalars[:, 8] = d_o
    scalars[:, 14] = stalls
    with h5py.File(path, "w") as f:
        f.attrs["scalar_names"] = np.bytes_(names)
        for key, value in (attributes or {}).items():
            f.attrs[key] = np.bytes_(value)
        f["observations/scalars"] = scalars
        f["infos/episode"] = np.array(episodes, dtype=np.int32)


class DemoCoverage(unittest.TestCase):
    def test_counts_stands_and_their_recoveries(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "demos.h5")
            # Episode 0: a stand at 0.30 m (stall 6) that recovers (stall back to 0), then one at
            # 0.31 m (stall 9) that does not. Episode 1: a stall far from obstacles, a near state
            # that is not stalled, and a stand whose only later stall-0 row is in episode 2.
            write_demos(path, d_o=[1.0, 0.30, 0.9, 0.31, 2.0, 0.34, 0.30, 0.5],
                        stalls=[0, 6, 0, 9, 7, 0, 5, 0], episodes=[0, 0, 0, 0, 1, 1, 1, 2],
                        attributes={"greedy_chance": "0.02"})
            result = run_example("demo_coverage.py", path)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn(f"| {path} | greedy_chance 0.02 | 8 | 0.300 | 3 / 4 / 4 | 4 | 3 | 1 |", result.stdout)

    def test_a_file_without_the_version_3_columns_is_refused(self):
        import h5py
        import numpy as np
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "old.h5")
            with h5py.File(path, "w") as f:
                f.attrs["scalar_names"] = np.bytes_("p_x,d_o")
                f["observations/scalars"] = np.zeros((2, 2), dtype=np.float32)
                f["infos/episode"] = np.zeros(2, dtype=np.int32)
            result = run_example("demo_coverage.py", path)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("field scalar_names has no stall_steps", result.stderr)


def trace(scenario, outcome, coms, last_d_o):
    return {"scenario": scenario, "outcome": outcome,
            "steps_detail": [{"com": com, "d_o": 4.5} for com in coms[:-1]] + [{"com": coms[-1], "d_o": last_d_o}]}


class Stands(unittest.TestCase):
    def test_counts_the_failures_that_end_standing(self):
        with tempfile.TemporaryDirectory() as folder:
            traces = os.path.join(folder, "traces", "cql", "unseen")
            # Standing: 60 steps, the last 50 within 0.04 m of the end, at 0.30 m from an obstacle.
            stand = [[0.1 * k, 0.0] for k in range(10)] + [[1.0, 0.04 if k == 0 else 0.0] for k in range(50)]
            write_json(os.path.join(traces, "unseen-01-trial0.json"), trace("unseen-01", "timeout", stand, 0.30))
            # Moving: 0.5 m over the window.
            moving = [[0.01 * k, 0.0] for k in range(60)]
            write_json(os.path.join(traces, "unseen-02-trial0.json"), trace("unseen-02", "timeout", moving, 0.30))
            # Still but far from any obstacle; a success; another trial.
            write_json(os.path.join(traces, "unseen-03-trial0.json"), trace("unseen-03", "timeout", [[2.0, 2.0]] * 60, 1.5))
            write_json(os.path.join(traces, "unseen-04-trial0.json"), trace("unseen-04", "success", [[0.0, 0.0]] * 5, 0.30))
            write_json(os.path.join(traces, "unseen-01-trial1.json"), trace("unseen-01", "timeout", stand, 0.30))
            result = run_example("stands.py", folder, "--methods", "cql", "--suites", "unseen")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("| cql | unseen | 3 | 1 | unseen-01 (timeout, 60, 0.040, 0.300), unseen-02 (timeout, 60, "
                          "0.490, 0.300), unseen-03 (timeout, 60, 0.000, 1.500) |", result.stdout)

    def test_an_unknown_method_is_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            os.makedirs(os.path.join(folder, "traces", "cql"))
            result = run_example("stands.py", folder, "--methods", "sac")
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("no traces of method sac", result.stderr)


ONE_DISC = """- name: one-disc
  start: {x: 0, y: 0}
  goal: {x: 5, y: 0.5}
  obstacles:
    - {type: circle, center: [2.5, 0.2], radius: 0.5}
"""


def one_disc_suite(folder):
    """Writes ONE_DISC to folder/one.yaml and returns its path."""
    suite = os.path.join(folder, "one.yaml")
    with open(suite, "w") as f:
        f.write(ONE_DISC)
    return suite


def walk_one_disc(folder, *arguments):
    """rollout_headroom.py on the one-disc scenario; returns its result and its --json rows."""
    suite = one_disc_suite(folder)
    out = os.path.join(folder, "rows.json")
    result = run_example("rollout_headroom.py", "--suites", suite, "--processes", "1", "--json", out, *arguments)
    if result.returncode != 0:
        return result, None
    with open(out) as f:
        return result, json.load(f)


class RolloutHeadroom(unittest.TestCase):
    def test_the_rollout_is_never_slower_than_the_expert_it_improves(self):
        with tempfile.TemporaryDirectory() as folder:
            result, rows = walk_one_disc(folder, "--seeds", "1,2")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual([(r["scenario"], r["seed"]) for r in rows], [("one-disc", 1), ("one-disc", 2)])
            for row in rows:
                # The expert's own command is always a candidate and the env is deterministic.
                self.assertIsNotNone(row["rrt-lmpc"])
                self.assertIsNotNone(row["rollout"])
                self.assertLessEqual(row["rollout"], row["rrt-lmpc"] + 1e-9)
                self.assertLessEqual(row["rollout_steps"], 150)
            # Round the disc there is something to gain: the lookahead finds it.
            self.assertLess(min(r["rollout"] - r["rrt-lmpc"] for r in rows), -0.01)
            mean = sum(r["rrt-lmpc"] / r["rollout"] for r in rows) / 2
            self.assertIn(f"| 2 / 2 / 2 |", result.stdout)
            self.assertIn(f"| {mean:.3f} |", result.stdout)

    def test_free_walks_remove_the_obstacles_and_an_unknown_suite_is_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            free, rows = walk_one_disc(folder, "--free")
            self.assertEqual(free.returncode, 0, free.stderr)
            row = rows[0]
            # Without the disc the goal-direct LMPC and the expert walk the same straight line.
            self.assertAlmostEqual(row["lmpc"], row["rrt-lmpc"], delta=0.05)
            refused = run_example("rollout_headroom.py", "--suites", os.path.join(folder, "none.yaml"))
            self.assertNotEqual(refused.returncode, 0)
            self.assertIn("rollout_headroom.py:", refused.stderr)
            self.assertIn("none.yaml", refused.stderr)

    def test_a_rollout_over_the_expert_with_its_turn_scaled_is_never_slower_than_that_base(self):
        with tempfile.TemporaryDirectory() as folder:
            result, rows = walk_one_disc(folder, "--base-gain", "0.5")
            self.assertEqual(result.returncode, 0, result.stderr)
            row = rows[0]
            self.assertEqual(row["base_gain"], 0.5)
            self.assertIsNotNone(row["base"])
            self.assertLessEqual(row["rollout"], row["base"] + 1e-9)
            self.assertNotEqual(row["base"], row["rrt-lmpc"])
            refused, _ = walk_one_disc(folder, "--base-gain", "0")
            self.assertNotEqual(refused.returncode, 0)
            self.assertIn("--base-gain 0.0: must lie in (0, 1]", refused.stderr)

    def test_saved_rows_give_the_ratios_and_the_free_walk_bound_worked_out_by_hand(self):
        def row(scenario, expert, lmpc, rollout):
            return {"suite": "train", "scenario": scenario, "seed": 1, "rrt-lmpc": expert, "lmpc": lmpc,
                    "rollout": rollout, "rollout_steps": 10}
        with tempfile.TemporaryDirectory() as folder:
            rows, free = os.path.join(folder, "rows.json"), os.path.join(folder, "free.json")
            # a: expert 10.5, lmpc 12, rollout 10, free walk 10. b: lmpc failed; 20 / 19, free 16.
            write_json(rows, [row("a", 10.5, 12.0, 10.0), row("b", 20.0, None, 19.0)])
            write_json(free, [row("a", 10.0, 10.0, 10.0), row("b", 16.0, 16.0, 16.0)])
            result = run_example("rollout_headroom.py", "--rows", rows, "--against-free", free)
            self.assertEqual(result.returncode, 0, result.stderr)
            expert_ratio = (10.5 / 10 + 20 / 19) / 2
            self.assertIn(f"| train | 2 | 2 / 1 / 2 | 15.25 / 14.50 (2) | {expert_ratio:.3f} | 1.200 (1 pairs) | 2 | - |",
                          result.stdout)
            self.assertIn(f"| train | rrt-lmpc | 2 | {(1.05 + 1.25) / 2:.3f} ({(1.05 + 1.25) / 2:.3f}) |", result.stdout)
            self.assertIn("| train | lmpc | 1 | 1.200 (1.200) |", result.stdout)
            self.assertIn(f"| train | rollout | 2 | {(1.0 + 19 / 16) / 2:.3f} ({(1.0 + 19 / 16) / 2:.3f}) |", result.stdout)
            # A free file without scenario b's free walk leaves nothing to bound b against.
            write_json(free, [row("c", 10.0, 10.0, 10.0)])
            refused = run_example("rollout_headroom.py", "--rows", rows, "--against-free", free)
            self.assertNotEqual(refused.returncode, 0)
            self.assertIn("no episode of rrt-lmpc has a free walk", refused.stderr)


GUIDED = os.path.join(EXAMPLES, "..", "policies", "experiments", "guided-memory-gamma097-seed1", "policy.pt")


class GuidedCorrections(unittest.TestCase):
    def test_the_walked_subgoal_is_the_guide_plus_the_correction_clipped_to_the_bounds(self):
        sys.path.insert(0, EXAMPLES)
        try:
            import guided_corrections
        finally:
            sys.path.pop(0)
        self.assertEqual(guided_corrections.walked((2.0, 0.1), (1.5, 0.0), 1.0), (2.0, 0.1))
        d, phi = guided_corrections.walked((2.0, 0.1), (2.5, 0.2), 0.5)
        self.assertAlmostEqual(d, 2.5)
        self.assertAlmostEqual(phi, 0.2)
        d, phi = guided_corrections.walked((2.8, 0.7), (3.0, 0.5), 1.0)
        self.assertEqual(d, 3.0)
        self.assertAlmostEqual(phi, math.pi / 4)

    def test_a_guided_policy_is_tabled_against_its_guide_and_an_unguided_one_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            suite = one_disc_suite(folder)
            result = run_example("guided_corrections.py", GUIDED, "--suites", suite)
            self.assertEqual(result.returncode, 0, result.stderr)
            row = [line for line in result.stdout.splitlines() if "one.yaml" in line]
            self.assertEqual(len(row), 1, result.stdout)
            cells = [c.strip() for c in row[0].strip("|").split("|")]
            # The guide walks the scenario and so does the policy (pairs 1 in all three walks).
            self.assertEqual([c[-3:] for c in cells[-3:]], ["(1)", "(1)", "(1)"])
            refused = run_example("guided_corrections.py", "sac-demo", "--suites", suite)
            self.assertNotEqual(refused.returncode, 0)
            self.assertIn("sac-demo: not a guided policy", refused.stderr)


class TurnGain(unittest.TestCase):
    def test_gain_one_is_the_planner_itself_and_every_gain_gets_a_row(self):
        with tempfile.TemporaryDirectory() as folder:
            suite = one_disc_suite(folder)
            result = run_example("turn_gain.py", "--suites", suite, "--views", "global,memory", "--gains", "0.5")
            self.assertEqual(result.returncode, 0, result.stderr)
            rows = [[c.strip() for c in line.strip("|").split("|")] for line in result.stdout.splitlines()
                    if "one.yaml" in line]
            # Gain 1 is added as the reference when not asked for.
            self.assertEqual([(r[1], r[2]) for r in rows], [("global", "1"), ("global", "0.5"), ("memory", "1"),
                                                           ("memory", "0.5")])
            for row in rows:
                self.assertEqual(row[3], "1/1")
            self.assertEqual(rows[0][4], "1.000 (1)")
            self.assertEqual(rows[2][4], "1.000 (1)")
            # Halving the turn round the disc steers less.
            self.assertLess(float(rows[1][6]), float(rows[0][6]))

    def test_an_unknown_view_is_refused(self):
        result = run_example("turn_gain.py", "--views", "global,everything")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("unknown view 'everything'", result.stderr)


if __name__ == "__main__":
    unittest.main()
