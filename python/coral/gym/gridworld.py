"""The stochastic gridworld of the thesis §2.2 (SPEC §2) under Gymnasium's Env API.

A rows × cols grid (30 × 30): start (5, 5), goal (25, 25) +1 and terminal, obstacle (15, 15)
−1 and terminal, 0 elsewhere; an action moves as intended with probability 1 − slip (0.8) and
to each side with slip/2; moves off the grid stay put; 3000 steps, then truncation.

Observations are the state (i − 1)·cols + (j − 1) of cell (i, j), an int in Discrete(rows·cols);
actions Discrete(4): 0 +i, 1 +j, 2 −i, 3 −j (the thesis' order). ``info["cell"]`` is (i, j).
"""
from coral import _api, _coral, spaces


class GridWorld(_api.Env):
    """GridWorld(size=30, *, render_mode=None, **options)

    `size` is the thesis' transfer setting: the 30 × 30 grid scaled by size / 30 (grid, start,
    goal, obstacle and step cap; 300 gives the 300 × 300 world). `options` are the gridworld's
    configuration fields (SPEC §2): rows, cols, start, goal, obstacle ((i, j) pairs),
    goal_reward, obstacle_reward, step_reward, slip, max_steps, random_start (episodes start in
    a uniformly random non-terminal cell, as the thesis' learning runs do). A misspelt option
    raises TypeError; a value out of range coral.Error naming the field.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    def __init__(self, size=None, *, render_mode=None, **options):
        if render_mode not in (None, "ansi"):
            raise ValueError(f"render_mode {render_mode!r}: GridWorld renders 'ansi' (text) or None")
        rows = options.get("rows", 30)
        self._core = _coral.grid.GridWorld(rows if size is None else size, options)
        self.render_mode = render_mode
        self.observation_space = spaces.Discrete(self._core.num_states)
        self.action_space = spaces.Discrete(4)
        self._seeded = False

    @property
    def config(self):
        """The configuration the world runs (a dict of SPEC §2's fields)."""
        return self._core.config

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if seed is not None:
            state = self._core.reset(int(seed))
        elif not self._seeded:  # never seeded: a seed from the environment's own generator
            state = self._core.reset(_api.next_seed(self.np_random))
        else:
            state = self._core.reset()
        self._seeded = True
        return state, {"cell": self._core.cell_of(state)}

    def step(self, action):
        if not self._seeded:
            raise RuntimeError("step() before reset(): call reset() first")
        state, reward, terminated, truncated = self._core.step(action)
        return state, reward, terminated, truncated, {"cell": self._core.cell_of(state)}

    def render(self):
        """The grid as text (render_mode "ansi"): A the agent, G the goal, X the obstacle."""
        if self.render_mode != "ansi":
            return None
        config = self._core.config
        agent = self._core.cell_of(self._core.state)
        marks = {tuple(config["goal"]): "G", tuple(config["obstacle"]): "X", tuple(agent): "A"}
        return "\n".join("".join(marks.get((i, j), ".") for j in range(1, self._core.cols + 1))
                         for i in range(1, self._core.rows + 1)) + "\n"
