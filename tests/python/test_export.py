"""carrot export: TorchScript (and ONNX) policies that act as carrot's, and their contract."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np
import torch

import carrot
import onnx_numpy

CARROT = os.environ.get("CARROT_BINARY", "carrot")


def recorded_observations(count, seed=1):
    """Observations the committed policy meets, over the train, unseen and stress suites."""
    policy = carrot.load_policy("sac-demo")
    grids, scalars = [], []
    for suite in ("train", "unseen", "stress"):
        env = carrot.NavigationEnv(suite=suite, seed=seed)
        obs, _ = env.reset(seed=seed)
        while len(grids) < count * (1 + ("train", "unseen", "stress").index(suite)) // 3:
            grids.append(obs["grid"])
            scalars.append(obs["scalars"])
            obs, _, terminated, truncated, _ = env.step(policy.act(obs))
            if terminated or truncated:
                obs, _ = env.reset()
    return policy, np.stack(grids), np.stack(scalars)


class TorchScriptExport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.path = os.path.join(cls.folder.name, "sac-demo.ts")
        subprocess.run([CARROT, "export", "--format", "torchscript", "--out", cls.path, "--quiet"], check=True)
        with open(os.path.join(cls.folder.name, "policy_contract.json")) as f:
            cls.contract = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_the_module_acts_as_carrot_on_a_thousand_recorded_observations(self):
        policy, grids, scalars = recorded_observations(1000)
        self.assertEqual(len(grids), 1000)
        module = torch.jit.load(self.path)
        with torch.no_grad():
            exported = module(torch.from_numpy(grids), torch.from_numpy(scalars)).numpy()
        expected = np.stack([policy.act({"grid": g, "scalars": s}) for g, s in zip(grids, scalars)])
        self.assertEqual(exported.shape, (1000, 2))
        self.assertEqual(exported.dtype, np.float64)
        self.assertLessEqual(np.abs(exported - expected).max(), 1e-5)
        self.assertGreater(np.ptp(expected[:, 1]), 0.1)  # the observations are not all alike

    def test_the_contract_gives_the_layout_and_the_normalisation(self):
        c = self.contract
        self.assertEqual(c["format"], "carrot-policy-contract")
        entries = c["inputs"]["scalars"]["entries"]
        self.assertEqual([e["name"] for e in entries], carrot.SCALAR_NAMES)
        self.assertEqual(c["observation_version"], 2)
        self.assertEqual(c["inputs"]["grid"]["shape"], ["B", 64, 64])
        np.testing.assert_allclose(c["output"]["bounds"], [[0, 3], [-np.pi / 4, np.pi / 4]])
        offset = np.array([e["offset"] for e in entries])
        scale = np.array([e["scale"] for e in entries])
        raw = np.random.default_rng(2).normal(size=(200, len(entries))) * 5
        np.testing.assert_allclose((raw - offset) / scale, carrot.normalise_scalars(raw), rtol=1e-6, atol=1e-6)
        # The module carries the same contract inside.
        extra = {"policy_contract.json": ""}
        torch.jit.load(self.path, _extra_files=extra)
        self.assertEqual(json.loads(extra["policy_contract.json"]), c)

    def test_a_missing_policy_is_a_one_line_error(self):
        result = subprocess.run([CARROT, "export", "no/such.pt", "--out", os.path.join(self.folder.name, "x.ts")],
                                capture_output=True, text=True)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("no/such.pt", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)


class OnnxExport(unittest.TestCase):
    def test_the_onnx_file_passes_the_checker_with_a_dynamic_batch(self):
        import onnx

        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "sac-demo.onnx")
            subprocess.run([CARROT, "export", "--format", "onnx", "--out", path, "--quiet"], check=True)
            model = onnx.load(path)
            onnx.checker.check_model(model)
            self.assertEqual([i.name for i in model.graph.input], ["grid", "scalars"])
            self.assertEqual([o.name for o in model.graph.output], ["action"])
            self.assertEqual(model.graph.input[1].type.tensor_type.shape.dim[0].dim_param, "B")
            self.assertTrue(os.path.exists(os.path.join(folder, "policy_contract.json")))
            self.assertEqual(sorted(os.listdir(folder)), ["policy_contract.json", "sac-demo.onnx"])  # no leftovers
            # Its actions, with the graph run in NumPy (onnx_numpy.py: Debian has no ONNX runtime).
            policy, grids, scalars = recorded_observations(1000)
            exported = onnx_numpy.run(model, {"grid": grids.astype(np.float32), "scalars": scalars})[0]
            expected = np.stack([policy.act({"grid": g, "scalars": s}) for g, s in zip(grids, scalars)])
            self.assertEqual(exported.shape, (1000, 2))
            self.assertLessEqual(np.abs(exported - expected).max(), 1e-5)


if __name__ == "__main__":
    unittest.main()
