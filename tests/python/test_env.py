"""carrot.NavigationEnv: the Gymnasium API on the C++ env."""
import math
import os
import tempfile
import unittest

import numpy as np

import carrot

WEIGHTS = {"goal": 0.2, "heading": 0.1, "action": 0.25, "velocity": 0.2, "obstacle": 0.25}  # SPEC 8


class ResetAndStep(unittest.TestCase):
    def setUp(self):
        self.env = carrot.NavigationEnv(suite="train", seed=3)

    def test_reset_gives_an_observation_in_the_space_and_the_scenario(self):
        obs, info = self.env.reset(seed=5)
        self.assertTrue(self.env.observation_space.contains(obs))
        self.assertEqual(obs["grid"].shape, (64, 64))
        self.assertEqual(obs["grid"].dtype, np.uint8)
        self.assertEqual(obs["scalars"].shape, (len(carrot.SCALAR_NAMES),))
        self.assertIn(info["scenario"], self.env.scenario_names)
        # The start is (0, 0) (SPEC 2) and the goal distance is |G - p|.
        s = dict(zip(carrot.SCALAR_NAMES, obs["scalars"]))
        self.assertAlmostEqual(s["p_x"], 0.0)
        self.assertAlmostEqual(s["p_y"], 0.0)
        self.assertAlmostEqual(s["d_g"], math.hypot(s["G_x"], s["G_y"]), places=9)

    def test_the_reward_is_the_weighted_sum_of_the_terms_in_info(self):
        self.env.reset(seed=1, options={"scenario": "train-12"})
        for _ in range(5):
            obs, reward, terminated, truncated, info = self.env.step(np.array([1.5, 0.1]))
            terms = info["reward_terms"]
            expected = sum(WEIGHTS[k] * terms[k] for k in WEIGHTS) + terms["terminal"]
            self.assertAlmostEqual(reward, expected, places=9)
            self.assertGreater(info["mpc"]["solves"], 0)
            self.assertEqual(info["outcome"], "running")
            self.assertFalse(terminated or truncated)
        self.assertEqual(info["step"], 5)
        # The observation carries the last command (observation version 2).
        s = dict(zip(carrot.SCALAR_NAMES, obs["scalars"]))
        self.assertAlmostEqual(s["d_c_prev"], 1.5)
        self.assertAlmostEqual(s["phi_c_prev"], 0.1)

    def test_the_paper_literal_reward_changes_only_the_normalised_terms(self):
        # train-00 has no obstacle: h = 1 at both times, so r_o is zeta = 0.4 instead of 1; the
        # unchanged terms (heading, velocity) and the walk itself are the same.
        literal = carrot.NavigationEnv(suite="train", seed=3, reward="paper-literal")
        for env in (self.env, literal):
            env.reset(seed=1, options={"scenario": "train-00"})
        for _ in range(3):
            a = self.env.step(np.array([2.0, 0.2]))
            b = literal.step(np.array([2.0, 0.2]))
            np.testing.assert_array_equal(a[0]["scalars"], b[0]["scalars"])
            ta, tb = a[4]["reward_terms"], b[4]["reward_terms"]
            self.assertAlmostEqual(ta["obstacle"], 1.0)
            self.assertAlmostEqual(tb["obstacle"], 0.4)
            for key in ("heading", "velocity"):
                self.assertEqual(ta[key], tb[key])
            self.assertAlmostEqual(b[1], sum(WEIGHTS[k] * tb[k] for k in WEIGHTS) + tb["terminal"], places=9)
        with self.assertRaisesRegex(ValueError, r"reward .literal. is not a variant \(normalised, paper-literal, near-barrier\)"):
            carrot.NavigationEnv(reward="literal")

    def test_the_same_seed_gives_the_same_episodes(self):
        other = carrot.NavigationEnv(suite="train", seed=3)
        for env in (self.env, other):
            env.reset(seed=11)
        rng = np.random.default_rng(0)
        for _ in range(8):
            action = rng.uniform([0, -0.7], [3, 0.7])
            a = self.env.step(action)
            b = other.step(action)
            np.testing.assert_array_equal(a[0]["scalars"], b[0]["scalars"])
            np.testing.assert_array_equal(a[0]["grid"], b[0]["grid"])
            self.assertEqual(a[1], b[1])
            if a[2] or a[3]:
                break
        # Without a seed, reset continues the stream: the scenario draws follow the seed too.
        names_a = [self.env.reset()[1]["scenario"] for _ in range(6)]
        names_b = [other.reset()[1]["scenario"] for _ in range(6)]
        self.assertEqual(names_a, names_b)

    def test_an_episode_ends_at_the_time_out_as_truncated(self):
        env = carrot.NavigationEnv(suite="unseen", seed=0, max_steps=4)
        env.reset()
        for step in range(4):
            _, _, terminated, truncated, info = env.step((0.0, 0.0))
        self.assertTrue(truncated)
        self.assertFalse(terminated)
        self.assertEqual(info["outcome"], "timeout")
        self.assertEqual(info["episode"]["steps"], 4)
        with self.assertRaisesRegex(ValueError, "reset"):
            env.step((0.0, 0.0))

    def test_render_draws_the_goal_and_the_robot(self):
        self.env.reset(seed=2, options={"scenario": 0})
        self.env.step((2.0, 0.0))
        image = self.env.render()
        self.assertEqual(image.dtype, np.uint8)
        self.assertEqual(image.ndim, 3)
        self.assertEqual(image.shape[2], 3)
        green = np.all(image == [40, 170, 60], axis=2).sum()
        red = np.all(image == [210, 50, 40], axis=2).sum()
        self.assertGreater(green, 100)  # the 0.3 m goal disc at 40 px/m: about 450 px
        self.assertGreater(red, 100)


class FullBodyWalker(unittest.TestCase):
    def test_the_mujoco_walker_steps_from_python(self):
        env = carrot.NavigationEnv(suite="train", walker="mujoco", seed=1)
        obs, _ = env.reset(options={"scenario": "train-05"})
        for _ in range(5):
            obs, reward, terminated, truncated, info = env.step((2.0, 0.0))
        self.assertEqual(info["outcome"], "running")
        self.assertGreater(info["mpc"]["solves"], 0)
        s = dict(zip(carrot.SCALAR_NAMES, obs["scalars"]))
        self.assertGreater(np.hypot(s["p_x"], s["p_y"]), 0.5)  # it walked
        self.assertGreater(s["v_x"] ** 2 + s["v_y"] ** 2, 0.01)
        # render(): the biped's camera by default, the top-down map on request.
        frame = env.render()
        self.assertEqual(frame.shape, (480, 640, 3))
        self.assertGreater(frame.std(), 10.0)  # a scene, not a blank buffer
        top_down = env.render(view="map")
        self.assertGreater(np.all(top_down == [210, 50, 40], axis=2).sum(), 100)  # the robot's disc
        with self.assertRaisesRegex(ValueError, "view"):
            env.render(view="side")


class ScenariosAndErrors(unittest.TestCase):
    def test_scenario_dicts_and_suites_round_trip(self):
        unseen = carrot.load_suite("unseen")
        self.assertEqual(len(unseen), 25)
        self.assertEqual(unseen[7]["name"], "unseen-07")
        env = carrot.NavigationEnv(suite=unseen[:2], seed=0)
        self.assertEqual(env.scenario_names, ["unseen-00", "unseen-01"])
        obs, _ = env.reset(options={"scenario": "unseen-01"})
        reference = carrot.NavigationEnv(suite="unseen", seed=0)
        obs_ref, _ = reference.reset(options={"scenario": "unseen-01"})
        np.testing.assert_array_equal(obs["grid"], obs_ref["grid"])
        np.testing.assert_allclose(obs["scalars"], obs_ref["scalars"], atol=1e-3)  # YAML keeps 3 decimals

    def test_a_hand_written_scenario_dict(self):
        scenario = {"name": "wall-ahead", "start": {"x": 0.0, "y": 0.0, "heading": 0.0}, "goal": {"x": 5.0, "y": 0.0},
                    "obstacles": [{"type": "circle", "center": [1.5, 0.0], "radius": 0.5}]}
        env = carrot.NavigationEnv(suite=scenario, seed=0)
        obs, info = env.reset()
        self.assertEqual(info["scenario"], "wall-ahead")
        self.assertGreater(obs["grid"].sum(), 0)  # the disc 1 m ahead is on the map
        self.assertAlmostEqual(dict(zip(carrot.SCALAR_NAMES, obs["scalars"]))["d_o"], 1.0, places=6)

    def test_generated_suites_follow_the_seed(self):
        a = carrot.generate_suite("stress", 7)
        b = carrot.generate_suite("stress", 7)
        self.assertEqual(a, b)
        self.assertEqual(len(a), 5 * len(carrot.STRESS_FAMILIES))
        self.assertNotEqual(a, carrot.load_suite("stress"))
        walls = carrot.load_suite("walls")
        self.assertEqual(len(walls), 15 * len(carrot.WALLS_FAMILIES))
        self.assertEqual(carrot.WALLS_FAMILIES, ["scattered", "block", "elbow", "stagger"])
        self.assertEqual(carrot.load_suite("train+walls")[50:], walls)
        with self.assertRaisesRegex(ValueError, "train, unseen, stress or walls"):
            carrot.generate_suite("wall", 1)

    def test_bad_input_is_a_clear_error(self):
        with self.assertRaisesRegex(ValueError, "no-such-folder"):
            carrot.NavigationEnv(suite="no-such-folder")
        with self.assertRaisesRegex(TypeError, "unknown option 'max_step'"):
            carrot.NavigationEnv(max_step=3)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "bad.yaml")
            with open(path, "w") as f:
                f.write("name: bad\nstart: {x: 0, y: 0}\ngoal: {x: 1e308, y: 10}\n")
            with self.assertRaisesRegex(ValueError, "bad.yaml.*goal"):
                carrot.NavigationEnv(suite=path)
        env = carrot.NavigationEnv(seed=0)
        with self.assertRaisesRegex(ValueError, "reset"):
            env.step((1.0, 0.0))
        env.reset()
        with self.assertRaisesRegex(ValueError, "expected 1 actions"):
            env.step((1.0, 0.0, 2.0))
        with self.assertRaisesRegex(ValueError, "no scenario named"):
            env.reset(options={"scenario": "train-99"})
        with self.assertRaisesRegex(ValueError, "walker"):
            carrot.NavigationEnv(walker="wheels")


class Spaces(unittest.TestCase):
    def test_the_action_space_holds_the_action_bounds(self):
        space = carrot.action_space()
        self.assertEqual(space.shape, (2,))
        np.testing.assert_allclose(space.low, [0.0, -math.pi / 4], rtol=1e-6)
        np.testing.assert_allclose(space.high, [3.0, math.pi / 4], rtol=1e-6)
        space.seed(4)
        for _ in range(20):
            self.assertTrue(space.contains(space.sample()))
        self.assertFalse(space.contains(np.array([3.5, 0.0], dtype=np.float32)))

    def test_normalised_scalars_are_what_the_networks_read(self):
        env = carrot.NavigationEnv(seed=0)
        obs, _ = env.reset(options={"scenario": "train-30"})
        n = carrot.normalise_scalars(obs["scalars"])
        s = obs["scalars"]
        names = carrot.SCALAR_NAMES
        self.assertEqual(n.dtype, np.float32)
        self.assertAlmostEqual(n[names.index("G_x")], s[names.index("G_x")] / 10.0, places=6)
        self.assertAlmostEqual(n[names.index("d_g")], s[names.index("d_g")] / 15.0, places=6)
        self.assertAlmostEqual(n[names.index("d_c_prev")], -1.0, places=6)  # 2 * 0 / 3 - 1
        batch = carrot.normalise_scalars(np.stack([s, s]))
        self.assertEqual(batch.shape, (2, len(names)))


if __name__ == "__main__":
    unittest.main()
