"""Spaces: gymnasium.spaces.Discrete where gymnasium is importable, else a small stand-in
with the same duck type (n, sample(), contains(), seed())."""

import random

try:
    from gymnasium.spaces import Discrete  # noqa: F401  (the real one, when installed)
except ImportError:

    class Discrete:
        """The integers 0 .. n-1. sample() draws from the space's own seeded stream (seed 0
        until seed() is called: no clock seeds)."""

        def __init__(self, n, seed=None):
            if int(n) < 1:
                raise ValueError(f"Discrete needs n >= 1 (got {n})")
            self.n = int(n)
            self.start = 0
            self.shape = ()
            self._rng = random.Random(0 if seed is None else seed)

        def seed(self, seed=None):
            self._rng = random.Random(0 if seed is None else seed)
            return [seed]

        def sample(self):
            return self._rng.randrange(self.n)

        def contains(self, x):
            try:
                value = int(x)
            except (TypeError, ValueError):
                return False
            return value == x and 0 <= value < self.n

        __contains__ = contains

        def __eq__(self, other):
            return isinstance(other, Discrete) and other.n == self.n

        def __repr__(self):
            return f"Discrete({self.n})"
