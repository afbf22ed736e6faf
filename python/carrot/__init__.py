"""carrot from Python: the navigation environment with the Gymnasium API, the planners, the
committed policies, scenarios and suite runs. The simulation and the MPC run in C++.

    import carrot
    env = carrot.NavigationEnv(suite="train", seed=1)
    obs, info = env.reset()
    policy = carrot.load_policy("sac-demo")
    obs, reward, terminated, truncated, info = env.step(policy.act(obs))

See docs/python.md for the whole API and the observation contract.
"""
import json
import math

import numpy as np

from . import _carrot, spaces

__all__ = [
    "NavigationEnv", "VectorEnv", "Command", "Planner", "Policy", "load_policy", "make_planner",
    "load_suite", "generate_suite", "run", "evaluate", "normalise_scalars", "observation_space",
    "action_space", "SCALAR_NAMES", "PLANNERS", "WALKERS", "STRESS_FAMILIES", "WALLS_FAMILIES", "spaces",
]

SCALAR_NAMES = list(_carrot.SCALAR_NAMES)
PLANNERS = list(_carrot.PLANNERS)
WALKERS = list(_carrot.WALKERS)
STRESS_FAMILIES = list(_carrot.STRESS_FAMILIES)
WALLS_FAMILIES = list(_carrot.WALLS_FAMILIES)
GRID_CELLS = _carrot.GRID_CELLS
MAX_DISTANCE = _carrot.MAX_DISTANCE
MAX_DIRECTION = _carrot.MAX_DIRECTION
Command = _carrot.Command

# Bounds of the raw scalars where the state has them (docs/mdp.md); the rest are unbounded.
_SCALAR_BOUNDS = {
    "theta": (-math.pi, math.pi), "i_l": (-1.0, 1.0), "d_g": (0.0, math.inf),
    "dtheta_g": (-math.pi, math.pi), "d_o": (0.0, 4.5), "d_c_prev": (0.0, MAX_DISTANCE),
    "phi_c_prev": (-MAX_DIRECTION, MAX_DIRECTION), "stall_steps": (0.0, 50.0), "d_g_retreat": (-0.05, math.inf),
    "steps": (0.0, math.inf), "d_c_guide": (0.0, MAX_DISTANCE), "phi_c_guide": (-MAX_DIRECTION, MAX_DIRECTION),
}


def observation_space(batch=None):
    """Dict(grid: uint8 {0,1} (64, 64), scalars: float64 (19,) raw SI values), optionally batched."""
    lead = () if batch is None else (batch,)
    low = np.array([_SCALAR_BOUNDS.get(n, (-math.inf, math.inf))[0] for n in SCALAR_NAMES])
    high = np.array([_SCALAR_BOUNDS.get(n, (-math.inf, math.inf))[1] for n in SCALAR_NAMES])
    return spaces.Dict({
        "grid": spaces.Box(0, 1, lead + (GRID_CELLS, GRID_CELLS), np.uint8),
        "scalars": spaces.Box(np.broadcast_to(low, lead + low.shape), np.broadcast_to(high, lead + high.shape),
                              lead + low.shape, np.float64),
    })


def action_space(batch=None):
    """Box([0, -pi/4], [3, pi/4]): (d_c in m, phi_c in rad), float32, optionally batched."""
    lead = () if batch is None else (batch,)
    low = np.broadcast_to(np.array([0.0, -MAX_DIRECTION]), lead + (2,))
    high = np.broadcast_to(np.array([MAX_DISTANCE, MAX_DIRECTION]), lead + (2,))
    return spaces.Box(low, high, lead + (2,), np.float32)


def _source(suite):
    """A suite name or path as is; scenario dicts or YAML texts as a list of YAML texts."""
    if isinstance(suite, str):
        return suite
    if hasattr(suite, "__fspath__"):
        return str(suite)
    if isinstance(suite, dict):
        suite = [suite]
    import yaml  # python3-yaml, only needed for scenario dicts

    return [item if isinstance(item, str) else yaml.safe_dump(item, sort_keys=False) for item in suite]


def _yaml_to_dicts(texts):
    import yaml

    return [yaml.safe_load(t) for t in texts]


def load_suite(suite):
    """The scenarios of a suite name (train, unseen, stress, walls) or a file / folder, as dicts."""
    return _yaml_to_dicts(_carrot.suite_yaml(_source(suite)))


def generate_suite(kind, seed):
    """The generator's suite `kind` (train, unseen, stress, walls) with another seed, as dicts."""
    return _yaml_to_dicts(_carrot.generate_suite_yaml(kind, int(seed)))


def normalise_scalars(scalars):
    """Raw scalars (..., 19) -> the networks' inputs (float32), as carrot's policies see them."""
    return _carrot.normalise_scalars(np.asarray(scalars, dtype=np.float64))


class NavigationEnv:
    """One walking step per env step (SPEC 8), with the Gymnasium API.

    suite: "train", "unseen", "stress", "walls", a scenario file or folder, or scenario dicts.
    walker: "lip" (embedded LIP simulator) or "mujoco" (full-body biped).
    Each episode draws a scenario uniformly; reset(options={"scenario": i or name}) picks one.
    options: max_steps, mpc_rate_hz, goal_tolerance, velocity_noise, push_probability, push_magnitude,
    reward ("normalised", "paper-literal" or "near-barrier", docs/reward.md), guide_view ("local", "memory"
    or "seen": a guide plans at every step, its action fills scalars 17-18 and an action is walked as
    a correction of it, docs/mdp.md) and guide_correction (the correction's share, default 1).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 2.5}

    def __init__(self, suite="train", walker="lip", seed=0, render_mode=None, **options):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: only 'rgb_array' (got {render_mode!r})")
        self._env = _carrot.Env(_source(suite), walker, int(seed), options)
        self.render_mode = render_mode
        self.observation_space = observation_space()
        self.action_space = action_space()
        self.walker = walker
        self.spec = None

    @property
    def scenario_names(self):
        return list(self._env.scenario_names)

    @property
    def scenario(self):
        """The current episode's scenario as a dict."""
        return _yaml_to_dicts([self._env.scenario_yaml])[0]

    @property
    def walker_state(self):
        return self._env.walker_state

    @property
    def unwrapped(self):
        return self

    def reset(self, *, seed=None, options=None):
        options = options or {}
        unknown = set(options) - {"scenario"}
        if unknown:
            raise ValueError(f"reset: unknown options {sorted(unknown)} (known: scenario)")
        if seed is not None:
            self.action_space.seed(seed)
            self.observation_space.seed(seed)
        return self._env.reset(seed, options.get("scenario"))

    def step(self, action):
        """action: (d_c, phi_c) (clipped to the bounds) or a carrot.Command from a Planner."""
        return self._env.step(action)

    def render(self, view=None, pixels_per_metre=40, width=640, height=480):
        """An RGB image (H, W, 3) uint8. view="map": top-down, the obstacles, goal, walked path and
        robot (pixels_per_metre); view="frame": the MuJoCo biped from its tracking camera with the
        scenario drawn in (width x height; walker="mujoco" only). Default: frame for the MuJoCo
        walker, map for the LIP walker."""
        return self._env.render(view or "", int(pixels_per_metre), int(width), int(height))

    def episode_result(self):
        """The episode so far as carrot run's JSON (outcome, steps, reward, solve counts, ...)."""
        return json.loads(self._env.episode_result)["episodes"][0]

    def close(self):
        self._env = None


class VectorEnv:
    """num_envs NavigationEnvs stepped together on carrot's thread pool, the GIL released.

    Autoreset is same-step, as Gymnasium 0.29's SyncVectorEnv: when env i ends, step returns the
    first observation of its next episode; infos["final_observation"][i] and
    infos["final_info"][i] hold the last observation and info of the one that ended (masks
    infos["_final_observation"], infos["_final_info"]).
    """

    metadata = NavigationEnv.metadata

    def __init__(self, num_envs, suite="train", walker="lip", seed=0, threads=0, **options):
        self._env = _carrot.VectorEnv(_source(suite), walker, int(num_envs), int(seed), int(threads), options)
        self.num_envs = int(num_envs)
        self.single_observation_space = observation_space()
        self.single_action_space = action_space()
        self.observation_space = observation_space(self.num_envs)
        self.action_space = action_space(self.num_envs)

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError("VectorEnv.reset: no options are supported")
        return self._env.reset(seed)

    def step(self, actions):
        return self._env.step(np.asarray(actions, dtype=np.float64))

    def close(self):
        self._env = None


class Policy:
    """A trained policy (carrot's actor) for inference: act(observation) -> (d_c, phi_c)."""

    def __init__(self, name_or_path="sac-demo"):
        self._policy = _carrot.Policy(str(name_or_path))
        self.path = self._policy.path
        self.metadata = json.loads(self._policy.metadata_json or "{}")
        # A guided (observation version 4) policy's action corrects its guide's: act on
        # observations of an env made with guide_view=policy.guide_view (docs/python.md).
        self.guided = self._policy.guided
        self.guide_view = self._policy.guide_view or None
        self.guide_correction = self._policy.guide_correction

    def act(self, observation, deterministic=True):
        return self._policy.act(observation, deterministic)

    def seed(self, seed):
        self._policy.seed(int(seed))


def load_policy(name_or_path="sac-demo"):
    """A committed policy by name (sac-demo, sac, cql, ppo: policies/NAME/policy.pt) or a file."""
    return Policy(name_or_path)


class Planner:
    """A subgoal planner (lmpc, rrt-lmpc, nmpc, policy) that commands a NavigationEnv."""

    def __init__(self, name, policy=None, stochastic=False):
        self._planner = _carrot.Planner(name, "" if policy is None else str(policy), stochastic)
        self.name = name

    def plan(self, env):
        """The Command for env's current step (restarting the planner at each new episode)."""
        return self._planner.plan(env._env)


def make_planner(name, policy=None, stochastic=False):
    """lmpc, rrt-lmpc, nmpc or policy; plan(env) returns a Command for env.step."""
    return Planner(name, policy, stochastic)


def run(planner, suite="train", trials=1, seed=1, walker="lip", policy=None, stochastic=False, threads=0, **options):
    """carrot run in-process: the JSON object `carrot run --json` prints (summary fields and "episodes")."""
    return json.loads(_carrot.run_json(planner, _source(suite), int(trials), int(seed), walker,
                                       "" if policy is None else str(policy), stochastic, int(threads), options))


def evaluate(methods=("lmpc", "rrt-lmpc", "policy"), suites=("train", "unseen"), trials=4, seed=1, walker="lip",
             policy=None, **options):
    """Summaries per suite and method: {suite: {method: summary}}, carrot evaluate's numbers
    without its figures, report and time ratios. suites: names / paths, or {label: suite}."""
    def summary(method, suite):
        result = run(method, suite, trials, seed, walker, policy, **options)
        result.pop("episodes")
        return result

    labelled = suites.items() if isinstance(suites, dict) else ((s, s) for s in suites)
    return {label: {m: summary(m, suite) for m in methods} for label, suite in labelled}
