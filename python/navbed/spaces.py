"""Observation and action spaces: real ``gymnasium.spaces`` objects when Gymnasium can be
imported, otherwise these small stand-ins with the same ``shape``, ``dtype``, ``low``,
``high``, ``sample()``, ``contains()`` and ``seed()`` (Gymnasium is not in Debian 12, and
navbed does not require it)."""

import numpy as np

try:  # pragma: no cover - depends on what is installed
    import gymnasium.spaces as _gym_spaces
except ImportError:  # the usual case on Debian 12
    _gym_spaces = None


class Box:
    """A box of arrays: every element within [low, high]."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low)
        self.shape = tuple(shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Reseeds sample()."""
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform draw from the box (integers: low..high inclusive)."""
        if np.issubdtype(self.dtype, np.integer):
            return self._rng.integers(self.low, self.high, endpoint=True, dtype=self.dtype)
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x) -> bool:
        """Whether x has this shape, a castable dtype and every element in the box."""
        x = np.asarray(x)
        if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype, "same_kind"):
            return False
        return bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Dict:
    """A dict of spaces."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        """Reseeds every subspace (with seed, seed + 1, ... in key order)."""
        for k, key in enumerate(sorted(self.spaces)):
            self.spaces[key].seed(None if seed is None else seed + k)
        return [seed]

    def sample(self):
        return {key: space.sample() for key, space in self.spaces.items()}

    def contains(self, x) -> bool:
        return (isinstance(x, dict) and set(x) == set(self.spaces)
                and all(self.spaces[k].contains(x[k]) for k in self.spaces))

    __contains__ = contains

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {v}" for k, v in self.spaces.items()) + ")"


def box(low, high, shape=None, dtype=np.float32):
    """A gymnasium.spaces.Box when Gymnasium is there, else a :class:`Box`."""
    if _gym_spaces is not None:
        return _gym_spaces.Box(low=low, high=high, shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)


def dict_space(spaces):
    """A gymnasium.spaces.Dict when Gymnasium is there, else a :class:`Dict`."""
    if _gym_spaces is not None:
        return _gym_spaces.Dict(spaces)
    return Dict(spaces)
