"""FRIQ-learning and its environments with Gymnasium's interface (core/friq, docs/python.md).

Environments follow gymnasium.Env: reset(seed=None, options=None) -> (obs, info) and
step(action) -> (obs, reward, terminated, truncated, info); action_space is a Discrete(n, start)
and observation_space a Box(low, high, shape, dtype) -- gymnasium.spaces objects when Gymnasium
is installed, otherwise the small stand-ins below with the same attribute names. When Gymnasium
is importable every environment is registered as "ethoarena/<id>" (gymnasium.make works).
"""

import numpy as np

from ._core import friq as _friq

try:  # optional: Debian 12 has no Gymnasium package
    import gymnasium as _gym
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None


class Discrete:
    """The integers start ... start + n - 1 (gymnasium.spaces.Discrete's attributes)."""

    def __init__(self, n, start=0, seed=None):
        self.n = np.int64(n)
        self.start = np.int64(start)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        return np.int64(self.start + self.np_random.integers(self.n))

    def contains(self, x):
        try:
            v = np.int64(x)
        except (TypeError, ValueError):
            return False
        return v == x and self.start <= v < self.start + self.n

    __contains__ = contains

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"


class Box:
    """A box low <= x <= high (gymnasium.spaces.Box's attributes)."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        self.low = np.asarray(low, dtype=self.dtype)
        self.high = np.asarray(high, dtype=self.dtype)
        self.shape = tuple(shape) if shape is not None else self.low.shape
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self.np_random.uniform(low, high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x, dtype=self.dtype)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


def _spaces(core):
    if _gym is not None:
        action = _gym.spaces.Discrete(int(core.action_n), start=int(core.action_start))
        observation = _gym.spaces.Box(core.observation_low, core.observation_high,
                                      dtype=np.float64)
    else:
        action = Discrete(core.action_n, core.action_start)
        observation = Box(core.observation_low, core.observation_high)
    return action, observation


_EnvBase = _gym.Env if _gym is not None else object


class FriqEnv(_EnvBase):
    """A registered FRIQ environment (`ethoarena friq envs`) with its time limit."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, env_id="cartpole-v1"):
        self._core = _friq.Env(env_id)
        self.env_id = env_id
        self.action_space, self.observation_space = _spaces(self._core)
        self.max_episode_steps = self._core.max_episode_steps
        self.reward_threshold = self._core.reward_threshold

    def reset(self, *, seed=None, options=None):
        if _gym is not None:
            super().reset(seed=seed)
        return self._core.reset(None if seed is None else int(seed))

    def step(self, action):
        obs, reward, terminated, truncated, info = self._core.step(int(action))
        return obs, float(reward), bool(terminated), bool(truncated), info

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"<FriqEnv {self.env_id}>"


def envs():
    """The registry: a list of dicts with id, title, max_episode_steps, reward_threshold."""
    return _friq.envs()


def make(env_id):
    """A fresh environment (the same as gymnasium.make("ethoarena/" + env_id) when registered)."""
    return FriqEnv(env_id)


def register_with_gymnasium(gym=None):
    """Registers every environment as "ethoarena/<id>" with Gymnasium (when it is importable, or
    with the module passed in). Returns the registered ids; [] without Gymnasium. The time limit
    is part of the environment, so Gymnasium adds none."""
    gym = gym if gym is not None else _gym
    if gym is None:
        return []
    ids = []
    for spec in _friq.envs():
        gid = "ethoarena/" + spec["id"]
        if gid in getattr(gym, "registry", {}):
            ids.append(gid)
            continue
        gym.register(id=gid, entry_point="ethoarena.friq:FriqEnv",
                     kwargs={"env_id": spec["id"]},
                     reward_threshold=spec["reward_threshold"],
                     max_episode_steps=None)
        ids.append(gid)
    return ids


def _hyperparameters(values):
    out = {}
    for key, value in values.items():
        if isinstance(value, bool):
            value = "true" if value else "false"
        out[key] = repr(value) if isinstance(value, float) else str(value)
    return out


def train(env, episodes=None, stop=True, **hyperparameters):
    """FRIQ-learning on a registered environment (docs/friq.md). Hyperparameters by name
    (alpha=0.3, gamma=0.99, epsilon=..., bootstrap_terminal=False, seed=...: the keys of
    `hyperparameter_names()`). Returns a dict: rules (array (n, d+1): antecedents then q),
    columns, episodes (array: episode, steps, reward, rules), converged, converged_episode,
    total_steps."""
    return _friq.train(env, episodes, stop, _hyperparameters(hyperparameters))


def reduce(env, rules, strategy="min-q", tolerance=0.0):
    """Decremental reduction (min-q, max-q or group; tolerance 0 strict, inf lenient). Returns a
    dict: rules (array), evaluations (array: evaluation, rules, steps, reward, removed, removed_q,
    accepted), reward, steps."""
    return _friq.reduce(env, np.asarray(rules, dtype=np.float64), strategy, float(tolerance))


def evaluate(env, rules, episodes=1, seed=0):
    """Greedy episodes with reset seeds seed, seed + 1, ...: a dict with returns, steps (arrays),
    mean_return, std_return, min_return, max_return."""
    return _friq.evaluate(env, np.asarray(rules, dtype=np.float64), int(episodes), int(seed))


def load_rule_base(path, env):
    """A rule-base file (rulebase.csv, the reference's text files) as an array (n, d+1)."""
    return _friq.load_rule_base(str(path), env)


hyperparameter_names = _friq.hyperparameter_names

__all__ = ["Box", "Discrete", "FriqEnv", "envs", "evaluate", "hyperparameter_names",
           "load_rule_base", "make", "reduce", "register_with_gymnasium", "train"]
