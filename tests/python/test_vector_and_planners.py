"""carrot.VectorEnv autoreset, and planners and policies driven from Python against carrot run."""
import os
import unittest

import numpy as np

import carrot

# A committed guided (observation version 4) policy whose guide remembers (docs/training.md).
GUIDED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "policies", "experiments",
                      "guided-memory-gamma097-seed1", "policy.pt")


class VectorEnvAutoreset(unittest.TestCase):
    def test_an_ended_env_returns_its_next_episode_and_keeps_the_last_observation(self):
        env = carrot.VectorEnv(3, suite="train", seed=4, max_steps=3)
        obs, info = env.reset(seed=4)
        self.assertEqual(obs["grid"].shape, (3, 64, 64))
        self.assertEqual(obs["scalars"].shape, (3, len(carrot.SCALAR_NAMES)))
        self.assertTrue(env.observation_space.contains(obs))
        actions = np.tile([1.5, 0.0], (3, 1))
        for step in range(3):
            obs, rewards, terminated, truncated, infos = env.step(actions)
            self.assertEqual(rewards.shape, (3,))
        # Every episode timed out at step 3 (nothing is reached in 1.2 s of walking).
        self.assertTrue(np.all(truncated))
        self.assertFalse(np.any(terminated))
        self.assertTrue(np.all(infos["_final_observation"]))
        for i in range(3):
            final = infos["final_observation"][i]
            self.assertGreater(np.hypot(*final["scalars"][:2]), 0.2)  # walked away from the start
            np.testing.assert_allclose(obs["scalars"][i][:2], [0.0, 0.0], atol=1e-12)  # the new episode's start
            self.assertEqual(infos["final_info"][i]["outcome"], "timeout")
            self.assertEqual(infos["final_info"][i]["episode"]["steps"], 3)
        # The next step continues the new episodes.
        obs, rewards, terminated, truncated, infos = env.step(actions)
        self.assertFalse(np.any(infos["_final_observation"]))
        self.assertEqual(infos["final_observation"], [None, None, None])

    def test_vector_envs_follow_their_seed_whatever_the_thread_count(self):
        results = []
        for threads in (1, 2):
            env = carrot.VectorEnv(4, suite="unseen", seed=9, threads=threads, max_steps=20)
            env.reset(seed=9)
            rng = np.random.default_rng(1)
            rewards = []
            for _ in range(25):
                _, r, _, _, _ = env.step(rng.uniform([0, -0.7], [3, 0.7], size=(4, 2)))
                rewards.append(r)
            results.append(np.array(rewards))
        np.testing.assert_array_equal(results[0], results[1])

    def test_a_wrong_action_shape_is_refused(self):
        env = carrot.VectorEnv(2, seed=0)
        env.reset()
        with self.assertRaisesRegex(ValueError, "expected 2 actions"):
            env.step(np.zeros((3, 2)))


def python_episode(planner_or_policy, scenario, max_steps=150, **env_options):
    """One episode driven from Python; returns (outcome, steps, reward)."""
    env = carrot.NavigationEnv(suite="train", seed=0, max_steps=max_steps, **env_options)
    obs, _ = env.reset(options={"scenario": scenario})
    total = 0.0
    while True:
        if isinstance(planner_or_policy, carrot.Policy):
            action = planner_or_policy.act(obs)
        else:
            action = planner_or_policy.plan(env)
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        if terminated or truncated:
            return info["outcome"], info["step"], total


class PlannersAndPolicies(unittest.TestCase):
    def test_the_committed_policy_from_python_walks_as_carrot_run(self):
        policy = carrot.load_policy("sac-demo")
        self.assertEqual(policy.metadata.get("algo"), "sac-demo")
        suite = [s for s in carrot.load_suite("train") if s["name"] in ("train-21", "train-44")]
        reference = carrot.run("policy", suite=suite, trials=1, seed=1)
        for episode in reference["episodes"]:
            outcome, steps, reward = python_episode(policy, episode["scenario"])
            self.assertEqual(outcome, episode["outcome"])
            self.assertEqual(steps, episode["steps"])
            self.assertAlmostEqual(reward, episode["reward"], places=3)

    def test_the_goal_direct_lmpc_from_python_walks_as_carrot_run(self):
        planner = carrot.make_planner("lmpc")
        reference = carrot.run("lmpc", suite=[s for s in carrot.load_suite("train") if s["name"] == "train-33"])
        episode = reference["episodes"][0]
        outcome, steps, reward = python_episode(planner, "train-33")
        self.assertEqual((outcome, steps), (episode["outcome"], episode["steps"]))
        self.assertAlmostEqual(reward, episode["reward"], places=3)

    def test_a_policy_acts_inside_the_action_bounds_and_names_a_missing_file(self):
        policy = carrot.load_policy()
        env = carrot.NavigationEnv(suite="unseen", seed=2)
        obs, _ = env.reset()
        action = policy.act(obs)
        self.assertEqual(action.shape, (2,))
        self.assertTrue(env.action_space.contains(action.astype(np.float32)))
        policy.seed(3)
        sampled = [tuple(policy.act(obs, deterministic=False)) for _ in range(3)]
        self.assertGreater(len(set(sampled)), 1)
        with self.assertRaisesRegex(ValueError, "nowhere.pt"):
            carrot.load_policy("nowhere.pt")

    def test_a_guided_policy_acts_in_an_env_with_its_guide_as_its_planner_walks(self):
        policy = carrot.load_policy(GUIDED)
        self.assertTrue(policy.guided)
        self.assertEqual((policy.guide_view, policy.guide_correction), ("memory", 1.0))
        self.assertFalse(carrot.load_policy("sac-demo").guided)
        self.assertIsNone(carrot.load_policy("sac-demo").guide_view)
        # train-40: the remembering guide and the whole-map expert disagree there, so the
        # correction matters. The env's guide and the planner's own are reset with the same
        # episode seed, so the two walks are the same step for step.
        walked = python_episode(policy, "train-40", guide_view="memory")
        planned = python_episode(carrot.make_planner("policy", policy=GUIDED), "train-40")
        self.assertEqual(walked[:2], planned[:2])
        self.assertAlmostEqual(walked[2], planned[2], places=9)
        self.assertEqual(walked[0], "success")
        # A guided env puts its guide's action into scalars 17-18, in every env of a VectorEnv too.
        env = carrot.NavigationEnv(suite="train", seed=0, guide_view="local")
        obs, _ = env.reset(options={"scenario": "train-40"})
        self.assertGreater(obs["scalars"][carrot.SCALAR_NAMES.index("d_c_guide")], 0.0)
        vector = carrot.VectorEnv(2, suite="train", seed=0, guide_view="memory")
        obs, _ = vector.reset(seed=1)
        self.assertTrue(np.all(obs["scalars"][:, 17] > 0.0))
        # Without its guide the observation carries no guide action: refused, naming the option.
        plain_obs, _ = carrot.NavigationEnv(suite="train", seed=0).reset()
        with self.assertRaisesRegex(ValueError, "guide_view='memory'"):
            policy.act(plain_obs)
        with self.assertRaisesRegex(ValueError, "guide_view must be local, memory or seen"):
            carrot.NavigationEnv(suite="train", guide_view="global")
        with self.assertRaisesRegex(ValueError, "guide_correction needs guide_view"):
            carrot.NavigationEnv(suite="train", guide_correction=0.5)
        with self.assertRaisesRegex(ValueError, "guide_correction must be in"):
            carrot.NavigationEnv(suite="train", guide_view="local", guide_correction=0.0)
        with self.assertRaisesRegex(TypeError, "guide_correction must be a number"):
            carrot.NavigationEnv(suite="train", guide_view="local", guide_correction="half")
        for option in ({"guide_view": "memory"}, {"guide_correction": 0.5}):
            with self.assertRaisesRegex(ValueError, "runs its own guide"):
                carrot.run("policy", suite=carrot.load_suite("train")[:1], policy=GUIDED, **option)

    def test_evaluate_summarises_each_method_and_suite(self):
        few = carrot.load_suite("train")[10:13]
        summary = carrot.evaluate(methods=("lmpc", "rrt-lmpc"), suites={"few": few}, trials=2)
        self.assertEqual(set(summary), {"few"})
        self.assertEqual(set(summary["few"]), {"lmpc", "rrt-lmpc"})
        for method in ("lmpc", "rrt-lmpc"):
            s = summary["few"][method]
            self.assertEqual(s["trials"], 2)
            self.assertEqual(s["successes"] + s["timeouts"] + s["collisions"] + s["falls"], 6)
        self.assertEqual(summary["few"]["rrt-lmpc"]["successes"], 6)  # the expert solves the train suite

if __name__ == "__main__":
    unittest.main()
