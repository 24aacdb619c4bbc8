"""Box, Discrete and MultiDiscrete: Gymnasium's classes when ``gymnasium`` is
importable, else this module's own, which have the same attributes and methods
(``shape``, ``dtype``, ``low``, ``high``, ``n``, ``nvec``, ``sample()``,
``contains()``, ``seed()``, ``np_random``)."""

from __future__ import annotations

import numpy as np

try:  # pragma: no cover - depends on what is installed
    import gymnasium.spaces as _gym_spaces

    HAVE_GYMNASIUM = True
except ImportError:
    _gym_spaces = None
    HAVE_GYMNASIUM = False


class Space:
    """What every space here has: a shape, a dtype and its own generator."""

    def __init__(self, shape, dtype, seed=None):
        self._shape = None if shape is None else tuple(int(s) for s in shape)
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def shape(self):
        return self._shape

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        """Seeds the space's generator (from entropy when None), as Gymnasium."""
        seq = np.random.SeedSequence(seed)
        self._np_random = np.random.Generator(np.random.PCG64(seq))
        return [seq.entropy]

    def __contains__(self, x):
        return self.contains(x)


class Discrete(Space):
    """The integers start .. start + n - 1."""

    def __init__(self, n, seed=None, start=0):
        if int(n) <= 0:
            raise ValueError(f"Discrete needs n > 0, not {n}")
        self.n = np.int64(n)
        self.start = np.int64(start)
        super().__init__((), np.int64, seed)

    def sample(self, mask=None):
        if mask is not None:
            mask = np.asarray(mask, dtype=np.int8)
            allowed = np.flatnonzero(mask == 1)
            if len(allowed) == 0:
                return self.start
            return self.start + self.np_random.choice(allowed)
        return self.start + self.np_random.integers(self.n)

    def contains(self, x) -> bool:
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, int):
            v = np.int64(x)
        elif isinstance(x, (np.generic, np.ndarray)) and np.issubdtype(x.dtype, np.integer) and x.shape == ():
            v = np.int64(x)
        else:
            return False
        return bool(self.start <= v < self.start + self.n)

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start


class Box(Space):
    """Real (or integer) arrays of one shape between low and high."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.shape(low) != () else np.shape(high)
        shape = tuple(int(s) for s in shape)
        self.low = np.full(shape, low, dtype=dtype) if np.isscalar(low) else np.asarray(low, dtype=dtype)
        self.high = np.full(shape, high, dtype=dtype) if np.isscalar(high) else np.asarray(high, dtype=dtype)
        if self.low.shape != shape or self.high.shape != shape:
            raise ValueError(f"Box: low {self.low.shape} and high {self.high.shape} must have shape {shape}")
        if np.any(self.low > self.high):
            raise ValueError("Box: low must not exceed high")
        self.bounded_below = -np.inf < self.low
        self.bounded_above = np.inf > self.high
        super().__init__(shape, dtype, seed)

    def is_bounded(self, manner="both") -> bool:
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self, mask=None):
        """Uniform where bounded on both sides, exponential where on one,
        normal where on none (Gymnasium's rule)."""
        if mask is not None:
            raise ValueError("Box.sample takes no mask")
        high = self.high if self.dtype.kind == "f" else self.high.astype("int64") + 1
        out = np.empty(self.shape)
        unbounded = ~self.bounded_below & ~self.bounded_above
        upp = ~self.bounded_below & self.bounded_above
        low = self.bounded_below & ~self.bounded_above
        both = self.bounded_below & self.bounded_above
        out[unbounded] = self.np_random.normal(size=unbounded[unbounded].shape)
        out[low] = self.np_random.exponential(size=low[low].shape) + self.low[low]
        out[upp] = -self.np_random.exponential(size=upp[upp].shape) + high[upp]
        out[both] = self.np_random.uniform(low=self.low[both], high=high[both], size=both[both].shape)
        if self.dtype.kind in "iu":
            out = np.floor(out)
        return out.astype(self.dtype)

    def contains(self, x) -> bool:
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(
            np.can_cast(x.dtype, self.dtype)
            and x.shape == self.shape
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (
            isinstance(other, Box)
            and self.shape == other.shape
            and self.dtype == other.dtype
            and np.array_equal(self.low, other.low)
            and np.array_equal(self.high, other.high)
        )


class MultiDiscrete(Space):
    """An array of discrete values, element i in 0 .. nvec[i] - 1 (the batched
    Discrete of a vector environment)."""

    def __init__(self, nvec, dtype=np.int64, seed=None):
        self.nvec = np.asarray(nvec, dtype=dtype)
        if np.any(self.nvec <= 0):
            raise ValueError("MultiDiscrete: every nvec must be positive")
        self.start = np.zeros_like(self.nvec)
        super().__init__(self.nvec.shape, dtype, seed)

    def sample(self, mask=None):
        return (self.np_random.random(self.nvec.shape) * self.nvec).astype(self.dtype)

    def contains(self, x) -> bool:
        if isinstance(x, (list, tuple)):
            x = np.array(x)
        return bool(
            isinstance(x, np.ndarray)
            and x.shape == self.shape
            and x.dtype != object
            and np.issubdtype(x.dtype, np.integer)
            and np.all(0 <= x)
            and np.all(x < self.nvec)
        )

    def __repr__(self):
        return f"MultiDiscrete({self.nvec})"


if HAVE_GYMNASIUM:  # pragma: no cover - depends on what is installed
    Space = _gym_spaces.Space  # noqa: F811
    Box = _gym_spaces.Box  # noqa: F811
    Discrete = _gym_spaces.Discrete  # noqa: F811
    MultiDiscrete = _gym_spaces.MultiDiscrete  # noqa: F811


def from_core(d: dict, float32: bool = False):
    """A space from the binding's description of a plugin's space."""
    if d["kind"] == "discrete":
        return Discrete(int(d["n"]))
    dtype = np.float32 if float32 else np.float64
    return Box(low=d["low"].astype(dtype), high=d["high"].astype(dtype), shape=tuple(d["shape"]), dtype=dtype)


def batch(space, n: int):
    """The space of n values of `space` stacked (Gymnasium's batch_space for
    Box and Discrete)."""
    if isinstance(space, Discrete):
        return MultiDiscrete(np.full((n,), space.n, dtype=np.int64))
    low = np.repeat(space.low[np.newaxis], n, axis=0)
    high = np.repeat(space.high[np.newaxis], n, axis=0)
    return Box(low=low, high=high, shape=(n,) + tuple(space.shape), dtype=space.dtype)
