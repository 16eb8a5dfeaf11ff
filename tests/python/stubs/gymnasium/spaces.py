"""gymnasium.spaces stand-in: Discrete only."""


class Discrete:
    def __init__(self, n, seed=None, start=0):
        self.n, self.start = int(n), start

    def sample(self):
        return 0

    def contains(self, x):
        return 0 <= int(x) < self.n
