"""The base classes of coral's environments: PettingZoo's ParallelEnv and AECEnv and
Gymnasium's Env when those packages are importable (so isinstance checks and wrappers of user
code keep working), otherwise stand-ins with the same attributes and methods. coral's
environments override every method they use, so they behave the same on either base.
"""
import numpy as np

try:
    from pettingzoo import AECEnv, ParallelEnv

    PETTINGZOO = True
except ImportError:
    PETTINGZOO = False

    class _MultiAgentBase:
        metadata = {}
        possible_agents = []
        agents = []
        render_mode = None

        @property
        def num_agents(self):
            return len(self.agents)

        @property
        def max_num_agents(self):
            return len(self.possible_agents)

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

        def __str__(self):
            return self.metadata.get("name", type(self).__name__)

    class ParallelEnv(_MultiAgentBase):
        """PettingZoo's parallel API: every live agent acts at every step."""

    class AECEnv(_MultiAgentBase):
        """PettingZoo's agent-environment-cycle API: one agent acts at a time."""

        def agent_iter(self, max_iter=2**63):
            count = 0
            while self.agents and count < max_iter:
                yield self.agent_selection
                count += 1

try:
    import gymnasium

    Env = gymnasium.Env
    GYMNASIUM = True
except ImportError:
    GYMNASIUM = False

    class Env:
        """Gymnasium's Env: reset(seed=None, options=None) → (observation, info),
        step(action) → (observation, reward, terminated, truncated, info)."""

        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        _np_random = None

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random = np.random.default_rng()
            return self._np_random

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random = np.random.default_rng(seed)

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *args):
            self.close()
            return False


def episode_seeds(seed):
    """The generator of the episode seeds of reset(seed=None): from `seed`, or from the operating
    system's entropy when it is None (as Gymnasium seeds an environment never seeded)."""
    return np.random.default_rng(seed)


def next_seed(generator):
    """The next 63-bit episode seed of `generator`."""
    return int(generator.integers(2**63))


__all__ = ["AECEnv", "Env", "ParallelEnv", "PETTINGZOO", "GYMNASIUM", "episode_seeds", "next_seed"]
