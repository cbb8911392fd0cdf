"""What coral.mpe's environments know of a scenario, read once from the C++ scenario made from
MPE2's options (envs/mpe/registry.h): agents' names, spaces as MPE2 builds them, groups of agents
with the same spaces (vector_env), the memory fields an initial state gives, curriculum stages.

Spaces (MPE2's SimpleEnv): agent i observes Box(-inf, inf, (obs_i,), float32); it acts in
Discrete(moves × words) (moves 5 for an agent that moves, else 1; words dim_c for one that
speaks, else 1) or, with continuous_actions, Box(0, 1, (width_i,), float32) (5 for moving, then
dim_c for speaking); the state is Box(-inf, inf, (Σ obs_i,), float32), the observations
concatenated.
"""
import numpy as np

from coral import _coral, spaces

# MPE2's curriculum stages where its raw_env has them (simple_spread: 2, simple_tag: 3; the
# scenario's CURRICULUM_STAGES): set_curriculum_stage clamps to these, as MPE2's does, whether or
# not curriculum=True (the stage only changes the numbers with it).
MPE2_STAGES = {"simple_spread_v3": 2, "simple_tag_v3": 3}


def observation_box(size):
    return spaces.Box(-np.float32(np.inf), np.float32(np.inf), (size,), np.float32)


class Group:
    """Consecutive agents with the same spaces and the same role (the name before "_<k>"):
    ``name``, ``agents`` (names), ``first`` (index of the first), ``count``, ``observation_size``
    and ``observation_offset`` (where the first's observation starts in a world's), and the action
    space (``choices`` discrete, ``width`` and ``action_offset`` continuous)."""

    def __init__(self, name, first, count, spec):
        self.name, self.first, self.count = name, first, count
        self.agents = spec.agents[first:first + count]
        self.observation_size = spec.observation_sizes[first]
        self.observation_offset = spec.observation_offsets[first]
        self.choices = spec.discrete_actions[first]
        self.width = spec.action_widths[first]
        self.action_offset = spec.action_offsets[first]

    def __repr__(self):
        return f"Group({self.name!r}, agents={self.agents})"


class Spec:
    """A scenario of MPE2's module `module` made from `options` (every MPE2 option; render_mode
    is left out of the scenario's)."""

    def __init__(self, module, options):
        self.module = module
        self.options = dict(options)
        scenario_options = {k: v for k, v in options.items() if k != "render_mode"}
        try:
            self.core = _coral.mpe.Scenario(module, scenario_options)
        except _coral.Error as error:
            if "not built yet" in str(error):
                raise NotImplementedError(f"coral.mpe.{module}: {error} (coral's C++ port of this "
                                          "scenario is still being written)") from None
            raise
        c = self.core
        self.agents = c.agent_names
        self.num_agents = c.num_agents
        self.observation_sizes = c.observation_sizes
        self.observation_offsets = list(np.cumsum([0] + self.observation_sizes[:-1]).tolist())
        self.observation_total = c.observation_total
        self.discrete_actions = c.discrete_actions
        self.action_widths = c.action_widths
        self.action_offsets = c.action_offsets
        self.continuous = c.continuous_actions
        self.max_cycles = c.max_cycles
        self.dim_c = c.dim_c
        self.sizes = c.sizes
        self.silent = c.silent
        self.entities = c.entities
        self.memory = c.memory  # (name, integer, offset, count)
        self.homogeneous = c.homogeneous
        self.mpe2_stages = MPE2_STAGES.get(module, 1)
        self.observation_spaces = {a: observation_box(n) for a, n in zip(self.agents,
                                                                         self.observation_sizes)}
        self.action_spaces = {a: self.action_space_of(i) for i, a in enumerate(self.agents)}
        self.state_space = observation_box(self.observation_total)
        self.groups = self._groups()

    def action_space_of(self, i):
        if self.continuous:
            return spaces.Box(0.0, 1.0, (self.action_widths[i],), np.float32)
        return spaces.Discrete(self.discrete_actions[i])

    def _groups(self):
        groups, start = [], 0
        for i in range(1, self.num_agents + 1):
            if i < self.num_agents and self._same(start, i):
                continue
            role = self.agents[start].rsplit("_", 1)[0]
            name = role if role not in [g.name for g in groups] else f"{role}_{start}"
            groups.append(Group(name, start, i - start, self))
            start = i
        return groups

    def _same(self, a, b):
        return (self.agents[a].rsplit("_", 1)[0] == self.agents[b].rsplit("_", 1)[0]
                and self.observation_sizes[a] == self.observation_sizes[b]
                and self.discrete_actions[a] == self.discrete_actions[b]
                and self.action_widths[a] == self.action_widths[b])

    def memory_arrays(self, memory):
        """The memory of an initial state ({field: [numbers]}, every field of the scenario) as
        the (ints, reals) lists the C++ environment takes; ValueError naming a missing or wrong
        field and the scenario's fields."""
        fields = ", ".join(f"{name} ({count} {'integer' if integer else 'number'}"
                           f"{'s' if count > 1 else ''})"
                           for name, integer, _, count in self.memory)
        if not self.memory:
            if memory:
                raise ValueError(f"initial_state.memory: {self.module} keeps no memory, yet "
                                 f"{sorted(memory)} were given")
            return None, None
        if not isinstance(memory, dict):
            raise ValueError(f"initial_state lacks memory, {{field: [numbers]}}: {self.module}'s "
                             f"fields are {fields}")
        extra = sorted(set(memory) - {name for name, *_ in self.memory})
        if extra:
            raise ValueError(f"initial_state.memory has no field {extra[0]!r}: {self.module}'s "
                             f"fields are {fields}")
        ints, reals = [0] * self.core.memory_ints, [0.0] * self.core.memory_reals
        for name, integer, offset, count in self.memory:
            if name not in memory:
                raise ValueError(f"initial_state.memory lacks {name!r}: {self.module}'s fields "
                                 f"are {fields}")
            values = np.atleast_1d(np.asarray(memory[name]))
            if values.shape != (count,) or (integer and not np.issubdtype(values.dtype,
                                                                            np.integer)):
                raise ValueError(f"initial_state.memory[{name!r}] is {memory[name]!r}: it must "
                                 f"be {count} {'integer' if integer else 'number'}"
                                 f"{'s' if count > 1 else ''}")
            target = ints if integer else reals
            target[offset:offset + count] = values.tolist()
        return ints, reals
