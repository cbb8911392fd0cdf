"""The spaces of coral's environments: gymnasium.spaces when gymnasium is importable, otherwise
stand-ins with the same names and the part of their API an environment's user relies on
(``n``/``start``, ``low``/``high``, ``shape``, ``dtype``, ``nvec``, ``sample()``, ``contains()``
and ``in``, ``seed()``, equality and gymnasium's repr).
"""
import numpy as np

try:
    from gymnasium.spaces import Box, Discrete, MultiDiscrete, Space  # noqa: F401

    GYMNASIUM = True
except ImportError:
    GYMNASIUM = False

    class Space:
        """A set of values with a shape, a dtype and a random generator to sample it."""

        def __init__(self, shape=None, dtype=None, seed=None):
            self._shape = None if shape is None else tuple(shape)
            self.dtype = None if dtype is None else np.dtype(dtype)
            self._np_random = None
            if seed is not None:
                self.seed(seed)

        @property
        def shape(self):
            return self._shape

        @property
        def np_random(self):
            if self._np_random is None:
                self.seed()
            return self._np_random

        def seed(self, seed=None):
            self._np_random = np.random.default_rng(seed)
            return [seed]

        def __contains__(self, x):
            return self.contains(x)

    class Discrete(Space):
        """The integers start, ..., start + n - 1 (an int64 scalar)."""

        def __init__(self, n, seed=None, start=0):
            if int(n) <= 0:
                raise ValueError(f"Discrete needs n > 0, not {n}")
            self.n = np.int64(n)
            self.start = np.int64(start)
            super().__init__((), np.int64, seed)

        def sample(self, mask=None):
            if mask is not None:
                choices = np.flatnonzero(np.asarray(mask, dtype=np.int8))
                return self.start + (self.np_random.choice(choices) if choices.size else 0)
            return self.start + self.np_random.integers(self.n)

        def contains(self, x):
            if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
                value = int(x)
            elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
                value = int(x)
            else:
                return False
            return int(self.start) <= value < int(self.start + self.n)

        def __repr__(self):
            return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"

        def __eq__(self, other):
            return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    class Box(Space):
        """The arrays of `shape` and `dtype` between low and high (bounds may be infinite)."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            dtype = np.dtype(dtype)
            if shape is None:
                shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
            shape = tuple(shape)
            self.low = np.full(shape, low, dtype=dtype) if np.isscalar(low) else np.asarray(low, dtype)
            self.high = np.full(shape, high, dtype=dtype) if np.isscalar(high) else np.asarray(high, dtype)
            if self.low.shape != shape or self.high.shape != shape:
                raise ValueError(f"Box bounds of shapes {self.low.shape} and {self.high.shape} for shape {shape}")
            super().__init__(shape, dtype, seed)

        def is_bounded(self, manner="both"):
            below, above = bool(np.all(np.isfinite(self.low))), bool(np.all(np.isfinite(self.high)))
            return {"both": below and above, "below": below, "above": above}[manner]

        def sample(self, mask=None):
            if np.issubdtype(self.dtype, np.integer):
                return self.np_random.integers(self.low, self.high, endpoint=True).astype(self.dtype)
            low = np.where(np.isfinite(self.low), self.low, -1e6).astype(np.float64)
            high = np.where(np.isfinite(self.high), self.high, 1e6).astype(np.float64)
            sample = self.np_random.uniform(low, high, size=self.shape)
            unbounded = ~np.isfinite(self.low) & ~np.isfinite(self.high)
            sample[unbounded] = self.np_random.normal(size=int(unbounded.sum()))
            return sample.astype(self.dtype)

        def contains(self, x):
            if not isinstance(x, np.ndarray):
                try:
                    x = np.asarray(x, dtype=self.dtype)
                except (ValueError, TypeError):
                    return False
            return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                        and np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            def bound(b):
                return str(b.flat[0]) if b.size and np.all(b == b.flat[0]) else str(b)
            return f"Box({bound(self.low)}, {bound(self.high)}, {self.shape}, {self.dtype})"

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                    and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    class MultiDiscrete(Space):
        """Arrays of integers, entry k in 0 .. nvec[k] - 1."""

        def __init__(self, nvec, dtype=np.int64, seed=None):
            self.nvec = np.asarray(nvec, dtype=dtype)
            super().__init__(self.nvec.shape, dtype, seed)

        def sample(self, mask=None):
            return self.np_random.integers(self.nvec).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return bool(x.shape == self.shape and np.issubdtype(x.dtype, np.integer)
                        and np.all(x >= 0) and np.all(x < self.nvec))

        def __repr__(self):
            return f"MultiDiscrete({self.nvec})"

        def __eq__(self, other):
            return isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)

__all__ = ["Box", "Discrete", "MultiDiscrete", "Space", "GYMNASIUM"]
