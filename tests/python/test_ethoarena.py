"""The Python package as a user runs it (python/ethoarena, docs/python.md). Expected values come
from the references: the FRIQ reference run (tests/data/friq), the FIVE formula on
tests/data/cli/two_rules.fll (y = x / 10), Gymnasium's CartPole-v1 semantics, and the SST report
of the in-process run."""

import importlib
import math
import os
import sys
import types
import unittest

import numpy as np

import ethoarena
from ethoarena import five, friq, sst

DATA = os.environ.get("ETHOARENA_TEST_DATA_DIR",
                      os.path.join(os.path.dirname(__file__), "..", "data"))


def data(*parts):
    return os.path.join(DATA, *parts)


def golden_trace():
    rows = []
    with open(data("friq", "cartpole_golden_trace.txt")) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                rows.append([float(v) for v in line.split()])
    return np.array(rows)


class Five(unittest.TestCase):
    def test_conclude_over_arrays_follows_the_formula(self):
        rb = five.load_fll(data("cli", "two_rules.fll"))
        self.assertEqual(rb.inputs, ["x"])
        self.assertEqual(rb.outputs, ["y"])
        x = np.arange(0.0, 10.01, 0.5).reshape(-1, 1)
        y = rb.conclude(x)
        self.assertIsInstance(y, np.ndarray)
        self.assertEqual(y.shape, (x.shape[0],))
        np.testing.assert_allclose(y, x[:, 0] / 10, atol=1e-12)
        self.assertEqual(rb.conclude(np.array([np.nan])), 0.5)  # don't care: mean of both rules
        self.assertAlmostEqual(rb.conclude([2.5]), 0.25, places=12)

    def test_rows_equal_single_observations_and_outputs_by_name(self):
        rb = five.load_fll(data("five", "example.fll"))
        x = np.array([[3.3, 0.25, np.nan], [0.1, 0.3, 1.0], [9.0, -0.5, 2.0]])
        for name in rb.outputs:
            y = rb.conclude(x, output=name)
            for i in range(len(x)):
                self.assertEqual(y[i], rb.conclude(x[i], output=name))
        w = rb.weights(x[1], output="turn")
        self.assertAlmostEqual(float(np.sum(w)), 1.0, places=12)
        self.assertTrue(any("implication AlgebraicProduct" in s for s in rb.warnings))
        with self.assertRaises(ethoarena.Error):
            rb.conclude(np.zeros((2, 2)))
        with self.assertRaises(ValueError):  # ethoarena.Error is a ValueError
            rb.conclude(x[0], output="nope")

    def test_parse_errors_name_file_and_line(self):
        with self.assertRaises(ethoarena.Error) as e:
            five.load_fll(data("cli", "broken.fll"))
        self.assertIn("broken.fll:7", str(e.exception))


class Environments(unittest.TestCase):
    def test_gymnasium_interface(self):
        env = friq.make("cartpole-v1")
        self.assertEqual(int(env.action_space.n), 2)
        self.assertEqual(int(env.action_space.start), 0)
        self.assertEqual(env.observation_space.shape, (4,))
        np.testing.assert_allclose(env.observation_space.high[[0, 2]],
                                   [np.float32(4.8), np.float32(0.41887903)])
        obs, info = env.reset(seed=5)
        self.assertIsInstance(obs, np.ndarray)
        self.assertIsInstance(info, dict)
        self.assertTrue(env.observation_space.contains(obs))
        self.assertTrue(np.all(np.abs(obs) <= 0.05))  # Gymnasium's reset range
        again, _ = env.reset(seed=5)
        np.testing.assert_array_equal(obs, again)
        steps, total = 0, 0.0
        while True:
            result = env.step(1)  # always push right: the pole falls
            self.assertEqual(len(result), 5)
            obs, reward, terminated, truncated, info = result
            steps += 1
            total += reward
            self.assertEqual(reward, 1.0)  # +1 on every step, the terminating one included
            if terminated or truncated:
                break
        self.assertTrue(terminated)
        self.assertFalse(truncated)
        self.assertLess(steps, 100)
        self.assertEqual(total, steps)
        self.assertTrue(env.action_space.contains(1))
        self.assertFalse(env.action_space.contains(2))
        with self.assertRaises(ethoarena.Error):
            env.step(7)

    def test_registry_lists_every_environment(self):
        ids = [e["id"] for e in friq.envs()]
        for name in ("cartpole", "cartpole-v1", "mountaincar", "acrobot"):
            self.assertIn(name, ids)
        spec = {e["id"]: e for e in friq.envs()}["cartpole-v1"]
        self.assertEqual(spec["max_episode_steps"], 500)
        self.assertEqual(spec["reward_threshold"], 475)

    def test_registers_with_gymnasium_when_available(self):
        registered = {}

        class FakeGym(types.ModuleType):
            registry = {}

            @staticmethod
            def register(id, entry_point, **kwargs):
                registered[id] = (entry_point, kwargs)

        ids = friq.register_with_gymnasium(FakeGym("gymnasium"))
        self.assertIn("ethoarena/cartpole-v1", ids)
        entry, kwargs = registered["ethoarena/cartpole-v1"]
        module, _, attr = entry.partition(":")
        env = getattr(importlib.import_module(module), attr)(**kwargs["kwargs"])  # as gym.make
        self.assertEqual(env.env_id, "cartpole-v1")
        self.assertEqual(kwargs["reward_threshold"], 475)
        if "gymnasium" not in sys.modules:
            self.assertEqual(friq.register_with_gymnasium(), [])  # Debian 12: no Gymnasium


class Learning(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.reference_run = friq.train("cartpole")

    def test_train_reproduces_the_reference_run(self):
        golden = golden_trace()
        episodes = self.reference_run["episodes"]
        self.assertEqual(episodes.shape, (58, 4))
        np.testing.assert_array_equal(episodes[:, [0, 1, 3]], golden[:, [0, 1, 3]])
        np.testing.assert_allclose(episodes[:, 2], golden[:, 2], atol=0.5e-4)
        self.assertTrue(self.reference_run["converged"])
        self.assertEqual(self.reference_run["columns"], ["s1", "s2", "s3", "s4", "a", "q"])
        reference = friq.load_rule_base(data("friq", "cartpole_58ep_rulebase.txt"), "cartpole")
        self.assertEqual(self.reference_run["rules"].shape, (182, 6))
        np.testing.assert_array_equal(self.reference_run["rules"][:, :5], reference[:, :5])
        np.testing.assert_allclose(self.reference_run["rules"][:, 5], reference[:, 5], rtol=1e-9)

    def test_reduce_keeps_seven_rules_strictly(self):
        reduced = friq.reduce("cartpole", self.reference_run["rules"], "min-q", 0.0)
        self.assertEqual(reduced["rules"].shape, (7, 6))  # docs/friq.md "Reduction"
        self.assertEqual(reduced["evaluations"].shape[1], 7)
        self.assertAlmostEqual(reduced["reward"], 5010.5752, places=4)
        again = friq.evaluate("cartpole", reduced["rules"])
        self.assertAlmostEqual(again["mean_return"], reduced["reward"], places=9)

    def test_hyperparameters_by_name(self):
        short = friq.train("cartpole", episodes=2, stop=False, alpha=0.2,
                           bootstrap_terminal=True)
        self.assertEqual(short["episodes"].shape, (2, 4))
        with self.assertRaises(ethoarena.Error) as e:
            friq.train("cartpole", episodes=1, alpah=0.2)
        self.assertIn("alpah", str(e.exception))


class Sst(unittest.TestCase):
    def test_in_process_run_returns_the_report(self):
        report = sst.run(seed=3)
        self.assertIsInstance(report, dict)
        self.assertEqual(len(report["episodes"]), 7)
        self.assertEqual(report, sst.run(seed=3))  # deterministic for a seed


if __name__ == "__main__":
    unittest.main()
