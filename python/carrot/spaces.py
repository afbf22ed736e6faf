"""Box and Dict spaces with gymnasium.spaces semantics.

Gymnasium is not a Debian package, so carrot ships this small stand-in. When Gymnasium is
installed, `carrot.spaces.Box` and `carrot.spaces.Dict` are Gymnasium's own classes instead.
"""
import numpy as np

try:  # pragma: no cover - depends on the machine
    from gymnasium.spaces import Box, Dict  # noqa: F401

    GYMNASIUM = True
except ImportError:
    GYMNASIUM = False

    class Space:
        def __init__(self, shape, dtype, seed=None):
            self.shape = None if shape is None else tuple(shape)
            self.dtype = None if dtype is None else np.dtype(dtype)
            self._np_random = np.random.default_rng(seed)

        @property
        def np_random(self):
            return self._np_random

        def seed(self, seed=None):
            self._np_random = np.random.default_rng(seed)
            return [seed]

        def __contains__(self, x):
            return self.contains(x)

    class Box(Space):
        """A (possibly unbounded) box in R^n: low <= x <= high, elementwise."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            dtype = np.dtype(dtype)
            if shape is None:
                shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
            super().__init__(shape, dtype, seed)
            self.low = np.broadcast_to(np.asarray(low, dtype=dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=dtype), self.shape).copy()
            if np.any(self.low > self.high):
                raise ValueError("Box: low must not exceed high")
            self.bounded_below = np.isfinite(self.low) if dtype.kind == "f" else np.ones(self.shape, bool)
            self.bounded_above = np.isfinite(self.high) if dtype.kind == "f" else np.ones(self.shape, bool)

        def sample(self):
            """Uniform where bounded on both sides, exponential where half-bounded, normal otherwise."""
            if self.dtype.kind in "iu":
                return self.np_random.integers(self.low, self.high, size=self.shape, endpoint=True).astype(self.dtype)
            rng = self.np_random
            out = np.empty(self.shape, dtype=np.float64)
            both = self.bounded_below & self.bounded_above
            lower = self.bounded_below & ~self.bounded_above
            upper = ~self.bounded_below & self.bounded_above
            neither = ~self.bounded_below & ~self.bounded_above
            out[both] = rng.uniform(self.low[both], self.high[both])
            out[lower] = self.low[lower] + rng.exponential(size=lower.sum())
            out[upper] = self.high[upper] - rng.exponential(size=upper.sum())
            out[neither] = rng.normal(size=neither.sum())
            return out.astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype, casting="same_kind"):
                return False
            return bool(np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                    and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    class Dict(Space):
        """A dictionary of named sub-spaces (sorted by key, like Gymnasium's)."""

        def __init__(self, spaces, seed=None):
            super().__init__(None, None, seed)
            self.spaces = dict(sorted(dict(spaces).items()))

        def seed(self, seed=None):
            seeds = np.random.SeedSequence(seed).spawn(len(self.spaces))
            for space, s in zip(self.spaces.values(), seeds):
                space.seed(int(s.generate_state(1)[0]))
            return [seed]

        def sample(self):
            return {key: space.sample() for key, space in self.spaces.items()}

        def contains(self, x):
            return (isinstance(x, dict) and set(x) == set(self.spaces)
                    and all(space.contains(x[key]) for key, space in self.spaces.items()))

        def __getitem__(self, key):
            return self.spaces[key]

        def keys(self):
            return self.spaces.keys()

        def items(self):
            return self.spaces.items()

        def __repr__(self):
            return "Dict(" + ", ".join(f"{k!r}: {v}" for k, v in self.spaces.items()) + ")"
