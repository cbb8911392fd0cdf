"""Policy files written by coral's command line (``policy.json`` of a run folder), loaded and
acted with from Python::

    policy = coral.policy.load("runs/mpe/policy.json")
    actions = policy.act(observations)      # {agent: observation} → {agent: action}

What ``act`` takes depends on the file's kind (``policy.kind``):

- "shared-actor" (``coral mpe train``): one agent's observation (a float array) → its action
  (an int; for a continuous actor of ``--algo maddpg|matd3|masac|…``, a float32 array of the
  action's numbers in its bounds); an (M, D) array → M actions; a dict {agent: observation} →
  {agent: action}, which is what a coral.mpe (or MPE2) parallel_env's step takes.
- "tabular", "linear-q", "softmax-linear", "mlp-q" (``coral grid learn``): a GridWorld state
  (int) → an action, with the file's rule (ε-greedy by the file's ε, or `epsilon`).
- "team-linear" (``coral marl train``, ``coral arena train``, ``coral arena import-table``): the
  agents' positions, an (N, 2) array → N actions (the softmax or ε-greedy rule of the file, or
  the most preferred action with ``greedy=True``).

A file that cannot be read, is not a coral policy or is malformed raises coral.Error naming
the file and the field.
"""
import os

from coral import _coral


class Policy:
    """A policy file with its action rule (see the module's documentation)."""

    def __init__(self, core):
        self._core = core

    @property
    def kind(self):
        return self._core.kind

    @property
    def path(self):
        return self._core.path

    @property
    def env(self):
        """{"name": ..., "config": {...}}: the environment the policy was learned on."""
        return self._core.env

    @property
    def config(self):
        """The learner's configuration."""
        return self._core.config

    def act(self, observation):
        return self._core.act(observation)

    def __repr__(self):
        return f"Policy({self.path!r}: {self._core.description})"


def load(path, *, seed=0, epsilon=None, greedy=False):
    """The policy of the file `path`. `seed` seeds the draws of stochastic rules; `epsilon`
    overrides an ε-greedy file's ε; `greedy` makes a team-linear policy pick its most preferred
    actions."""
    return Policy(_coral.policy.Policy(os.fspath(path), int(seed), epsilon, bool(greedy)))


__all__ = ["Policy", "load"]
