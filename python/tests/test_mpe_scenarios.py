"""Every MPE2 module of coral.mpe, with option combinations that change its shapes
(mpe_cases.py), against the PettingZoo API (mpe_api.py's checks: parallel episodes, seeding,
state, the AEC cycle, max_cycles) and against MPE2's own agents and spaces (read from MPE2 into
mpe_cases.MPE2_SPACES); MPE2's keyword arguments, benchmark_data infos, curriculum methods,
initial states with communication and memory, rendering (rgb_array and a headless "human"
window) and vector_env's groups of agents. A scenario whose C++ port is not built yet is skipped
(mpe_cases.need)."""
import importlib
import inspect

import numpy as np
import pytest

import coral
import mpe_api
from coral import _coral
from coral.mpe import _make, _render
from mpe_cases import CASES, MPE2_SPACES, case_id, need

MODULES = list(MPE2_SPACES)
DEFAULTS = [(module, {}) for module in MODULES]


def module_of(name):
    return importlib.import_module(f"coral.mpe.{name}")


def expected(module, options):
    for given, state, agents in MPE2_SPACES[module]:
        if given == options:
            return state, agents
    raise KeyError(options)


def test_every_mpe2_module_is_a_coral_module():
    assert sorted(MODULES) == sorted(_coral.mpe.scenario_names())
    assert set(coral.mpe.all_modules.mpe_environments) == {f"mpe/{m}" for m in MODULES}
    for name in MODULES:
        module = module_of(name)
        assert coral.mpe.all_modules.mpe_environments[f"mpe/{name}"] is module
        assert getattr(coral.mpe, name) is module
        for function in ("parallel_env", "env", "raw_env", "vector_env"):
            assert callable(getattr(module, function)), (name, function)


@pytest.mark.parametrize("name", MODULES)
def test_keyword_arguments_are_mpe2s(name):
    module = module_of(name)
    parameters = inspect.signature(module.raw_env).parameters.values()
    assert [(p.name, p.default) for p in parameters] == _make.SIGNATURES[name]
    assert "max_cycles" in inspect.signature(module.parallel_env).parameters
    assert "render_mode" not in inspect.signature(module.vector_env).parameters
    with pytest.raises(TypeError, match=f"{name}.parallel_env.*'bogus'.*max_cycles"):
        module.parallel_env(bogus=1)
    with pytest.raises(TypeError):
        module.parallel_env(25)  # keywords only, as MPE2's parallel_wrapper_fn
    with pytest.raises(ValueError, match="render_mode.*'human'.*'rgb_array'"):
        module.parallel_env(render_mode="ansi")


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_agents_and_spaces_are_mpe2s(case):
    module, options = case
    need(module)
    state, agents = expected(module, options)
    mpe_api.check_spaces(module_of(module).parallel_env(**options), agents, state)
    mpe_api.check_spaces(module_of(module).env(**options), agents, state)


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_parallel_api(case):
    module, options = case
    need(module)
    env = module_of(module).parallel_env(**options)
    assert env.metadata["name"] == module and env.metadata["is_parallelizable"]
    assert env.unwrapped is env
    rng = np.random.default_rng(0)
    for seed in (42, 43):
        steps = mpe_api.check_parallel_episode(env, seed, rng,
                                               terminates=options.get("terminate_on_success"))
        assert steps <= env.max_cycles
    with pytest.raises(RuntimeError, match="call reset"):
        env.step({})


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_seeding(case):
    module, options = case
    need(module)
    mpe_api.check_seeding(lambda: module_of(module).parallel_env(**options))


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_state_is_the_observations_concatenated(case):
    module, options = case
    need(module)
    mpe_api.check_state(module_of(module).parallel_env(**options))


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_aec_cycle(case):
    module, options = case
    need(module)
    m = module_of(module)
    mpe_api.check_aec_cycle(m.env(**options), m.parallel_env(**options), seed=11)
    mpe_api.check_aec_cycle(m.raw_env(**options), m.parallel_env(**options), seed=12)


@pytest.mark.parametrize("case", DEFAULTS, ids=case_id)
def test_max_cycles(case):
    module, _ = case
    need(module)
    m = module_of(module)
    env = m.parallel_env(max_cycles=4)
    assert mpe_api.check_parallel_episode(env, 0, np.random.default_rng(1), cycles=4) == 4
    aec = m.env(max_cycles=4)
    assert mpe_api.check_aec_cycle(aec, m.parallel_env(max_cycles=4), seed=0) == 4


@pytest.mark.parametrize("case", DEFAULTS, ids=case_id)
def test_bad_actions_name_the_agent_and_the_space(case):
    module, _ = case
    need(module)
    for continuous in (False, True):
        env = module_of(module).parallel_env(continuous_actions=continuous)
        env.reset(seed=0)
        agent = env.possible_agents[-1]
        good = {a: env.action_space(a).sample() for a in env.agents}
        with pytest.raises(KeyError, match=f"no action for {agent}"):
            env.step({a: x for a, x in good.items() if a != agent})
        with pytest.raises(KeyError, match="unknown agent 'nobody_0'"):
            env.step({**good, "nobody_0": good[agent]})
        space = env.action_space(agent)
        if continuous:
            width = space.shape[0]
            with pytest.raises(ValueError, match=rf"{agent} has shape \({width + 1},\).*"
                                                 rf"Box\(0, 1, \({width},\), float32\)"):
                env.step({**good, agent: np.zeros(width + 1, np.float32)})
            with pytest.raises(TypeError, match=agent):
                env.step({**good, agent: "left"})
        else:
            n = int(space.n)
            with pytest.raises(ValueError, match=rf"action of {agent} is {n}, outside "
                                                 rf"Discrete\({n}\)"):
                env.step({**good, agent: n})
            with pytest.raises(TypeError, match=rf"{agent} is a float.*Discrete\({n}\)"):
                env.step({**good, agent: 1.5})
        aec = module_of(module).env(continuous_actions=continuous)
        aec.reset(seed=0)
        with pytest.raises((TypeError, ValueError), match=aec.agent_selection):
            aec.step("up")
        env.step(good)  # the failed steps did not count
        assert env._core.steps == 1


@pytest.mark.parametrize("case", DEFAULTS, ids=case_id)
def test_benchmark_data_infos(case):
    module, _ = case
    need(module)
    env = module_of(module).parallel_env(benchmark_data=True)
    _, infos = env.reset(seed=3)
    assert infos == {a: {} for a in env.possible_agents}
    rng = np.random.default_rng(3)
    while env.agents:
        _, rewards, _, _, infos = env.step(mpe_api.random_actions(env, rng))
        assert set(infos) == set(env.possible_agents)
        assert all(set(info) == {"benchmark_data"} for info in infos.values())
    if module == "simple_spread_v3":
        positions, sizes = env._core.positions(), env._spec.sizes
        n = len(env.possible_agents)
        nearest = [min(np.sqrt(np.sum(np.square(positions[i] - positions[j]))) for i in range(n))
                   for j in range(n, len(positions))]
        for i, agent in enumerate(env.possible_agents):
            collisions = sum(1 for k in range(n) if k != i and np.sqrt(np.sum(np.square(
                positions[k] - positions[i]))) < sizes[k] + sizes[i])
            rew, count, min_dists, occupied = infos[agent]["benchmark_data"]
            assert count == collisions and min_dists == pytest.approx(sum(nearest))
            assert rew == pytest.approx(-sum(nearest) - collisions)
            assert occupied == sum(1 for d in nearest if d < 0.1)
    if module == "simple_speaker_listener_v4":
        assert all(infos[a]["benchmark_data"] == rewards[a] for a in env.possible_agents)
    if module in ("simple_v3", "simple_push_v3", "simple_reference_v3", "simple_formation_v1",
                  "simple_line_v1"):
        assert all(info == {"benchmark_data": {}} for info in infos.values())
    plain = module_of(module).parallel_env()
    plain.reset(seed=3)
    _, _, _, _, infos = plain.step(mpe_api.random_actions(plain, rng))
    assert infos == {a: {} for a in plain.possible_agents}


@pytest.mark.parametrize("case", DEFAULTS, ids=case_id)
def test_curriculum_methods(case):
    module, _ = case
    need(module)
    stages = {"simple_spread_v3": 2, "simple_tag_v3": 3}.get(module, 1)
    for env in (module_of(module).parallel_env(), module_of(module).env(),
                module_of(module).vector_env(num_envs=2, seed=0)):
        assert env.curriculum_stage == 0
        env.advance_curriculum()
        assert env.curriculum_stage == min(1, stages - 1)
        env.set_curriculum_stage(99)
        assert env.curriculum_stage == stages - 1
        env.advance_curriculum()
        assert env.curriculum_stage == stages - 1  # no stage past the last
        env.set_curriculum_stage(-3)
        assert env.curriculum_stage == 0


def test_simple_tag_curriculum_slows_the_prey():
    need("simple_tag_v3")
    from coral.mpe import simple_tag_v3
    speeds = []
    for stage in (0, 2):
        env = simple_tag_v3.parallel_env(curriculum=True)
        env.set_curriculum_stage(stage)
        env.reset(seed=1)
        for _ in range(10):
            env.step({a: 2 for a in env.agents})  # everyone pushes +x
        speeds.append(np.hypot(*env._core.velocities()[-1]))  # agent_0, the prey
    assert speeds[0] < speeds[1]  # stage 0: the prey at half its speed


def test_simple_spread_terminates_on_success():
    need("simple_spread_v3")
    from coral.mpe import simple_spread_v3
    env = simple_spread_v3.parallel_env(terminate_on_success=True)
    env.reset(seed=2)
    landmarks = env._core.positions()[3:]
    start = {"agent_pos": landmarks, "agent_vel": np.zeros((3, 2)), "landmark_pos": landmarks}
    env.reset(options={"initial_state": start})
    _, _, terminations, truncations, _ = env.step({a: 0 for a in env.agents})
    assert all(terminations.values()) and not any(truncations.values()) and env.agents == []
    aec = simple_spread_v3.env(terminate_on_success=True)
    aec.reset(options={"initial_state": start})
    for _ in range(3):
        aec.step(0)
    assert all(aec.terminations.values())
    for _ in range(3):
        aec.step(None)
    assert aec.agents == []


def test_initial_state_with_communication_and_memory():
    need("simple_push_v3")
    from coral.mpe import simple_push_v3
    env = simple_push_v3.parallel_env()
    start = {"agent_pos": [[0.1, 0.2], [-0.3, 0.4]], "agent_vel": np.zeros((2, 2)),
             "landmark_pos": [[0.5, 0.5], [-0.5, -0.5]], "agent_c": [[0.25, 0.5], [0, 1]],
             "memory": {"goal": [1]}}
    observations, _ = env.reset(options={"initial_state": start})
    assert env._core.memory() == {"goal": [1]}
    assert np.array_equal(env._core.comm(), start["agent_c"])
    # the good agent observes the goal relative to itself (MPE2's order: velocity, then goal)
    assert np.allclose(observations["agent_0"][2:4], [-0.5 + 0.3, -0.5 - 0.4])
    with pytest.raises(ValueError, match="memory lacks 'goal'.*goal \\(1 integer\\)"):
        env.reset(options={"initial_state": {**start, "memory": {}}})
    with pytest.raises(ValueError, match="lacks memory.*goal"):
        env.reset(options={"initial_state": {k: v for k, v in start.items() if k != "memory"}})
    with pytest.raises(ValueError, match=r"memory\['goal'\] is \[0.5\]: it must be 1 integer"):
        env.reset(options={"initial_state": {**start, "memory": {"goal": [0.5]}}})
    with pytest.raises(coral.Error, match="goal"):
        env.reset(options={"initial_state": {**start, "memory": {"goal": [7]}}})
    with pytest.raises(ValueError, match=r"agent_c must be 4 numbers.*\(2, 2\)"):
        env.reset(options={"initial_state": {**start, "agent_c": [[1, 2, 3]]}})
    with pytest.raises(ValueError, match="no field 'agent_cc'"):
        env.reset(options={"initial_state": {**start, "agent_cc": [[0, 0], [0, 0]]}})
    spread = coral.mpe.simple_spread_v3.parallel_env()
    with pytest.raises(ValueError, match="keeps no memory"):
        spread.reset(options={"initial_state": {"agent_pos": np.zeros((3, 2)),
                                                "agent_vel": np.zeros((3, 2)),
                                                "landmark_pos": np.zeros((3, 2)),
                                                "memory": {"goal": [0]}}})


@pytest.mark.parametrize("case", DEFAULTS, ids=case_id)
@pytest.mark.parametrize("draw", ["pygame", "numpy"])
def test_render_rgb_array_draws_every_entity(case, draw, monkeypatch):
    module, _ = case
    need(module)
    assert _render.pygame_module() is not None, "scripts/setup installs python3-pygame"
    monkeypatch.setattr(_render, "USE_PYGAME", draw == "pygame")
    env = module_of(module).parallel_env(render_mode="rgb_array")
    env.reset(seed=0)
    env.step({a: env.action_space(a).sample() for a in env.agents})
    image = env.render()
    assert image.shape == (700, 700, 3) and image.dtype == np.uint8
    # The agents in a row at the top, the landmarks in one at the bottom: none hides another.
    n, m = len(env.possible_agents), env._spec.entities

    def row(count, y):
        x = np.linspace(-0.9, 0.9, count) if count > 1 else np.zeros(count)
        return np.stack([x, np.full(count, y)], axis=1)

    env.reset(options={"initial_state": {"agent_pos": row(n, 0.9), "agent_vel": np.zeros((n, 2)),
                                         "landmark_pos": row(m - n, -0.9),
                                         "memory": env._core.memory()}})
    image = env.render()
    assert image.shape == (700, 700, 3) and image.dtype == np.uint8
    assert (image == 255).all(axis=2).mean() > 0.3  # a white screen
    colours, shown = env._core.colours()
    present = {tuple(c) for c in image.reshape(-1, 3)}
    for colour in colours[shown]:
        assert tuple(np.clip(colour * 200, 0, 255).astype(np.uint8)) in present, colour
    assert (0, 0, 0) in present  # the borders
    with pytest.warns(UserWarning, match="render_mode"):
        assert module_of(module).parallel_env().render() is None


@pytest.mark.parametrize("case", DEFAULTS, ids=case_id)
def test_render_human_opens_a_window(case, monkeypatch):
    module, _ = case
    need(module)
    assert _render.pygame_module() is not None, "scripts/setup installs python3-pygame"
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    env = module_of(module).env(render_mode="human", max_cycles=2)
    env.metadata["render_fps"] = 1000  # do not wait a tenth of a second a frame
    env._parallel._renderer.fps = 1000
    env.reset(seed=0)
    for agent in env.agent_iter():
        _, _, termination, truncation, _ = env.last()
        env.step(None if termination or truncation else env.action_space(agent).sample())
    assert env.render() is None
    assert env._parallel._renderer.window is not None
    env.close()
    assert env._parallel._renderer.window is None


def test_dynamic_rescaling_scales_the_discs():
    from coral.mpe import simple_v3
    pictures = []
    for dynamic in (False, True):
        env = simple_v3.parallel_env(render_mode="rgb_array", dynamic_rescaling=dynamic)
        env.reset(seed=0)
        start = env._core.positions()
        far = {"agent_pos": start[:1] * 4, "agent_vel": np.zeros((1, 2)),
               "landmark_pos": start[1:]}
        env.reset(options={"initial_state": far})
        pictures.append((env.render() != 255).any(axis=2).sum())
    assert pictures[1] < pictures[0]  # the camera zoomed out: smaller discs


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_vector_env_groups(case):
    module, options = case
    need(module)
    m = module_of(module)
    envs, seed = 3, 17
    vector = m.vector_env(num_envs=envs, seed=seed, **options)
    state, agents = expected(module, options)
    names = [a for a, *_ in agents]
    assert vector.possible_agents == names
    assert [a for group in vector.groups.values() for a in group] == names
    observations, _ = vector.reset()
    singles = [m.parallel_env(**options) for _ in range(envs)]
    seeds = [_coral.mpe.episode_seeds(seed, e, 2) for e in range(envs)]
    single_obs = [single.reset(seed=seeds[e][0])[0] for e, single in enumerate(singles)]
    by_agent = {a: (size, kind, n) for a, size, kind, n in agents}

    def per_agent(table, e):
        """{agent: the vector env's value for environment e} of a per-group or per-agent output."""
        if not vector.heterogeneous:
            return {a: table[e, i] for i, a in enumerate(names)}
        return {a: table[g][e, k] for g, group in vector.groups.items()
                for k, a in enumerate(group)}

    for name, group in vector.groups.items():
        space = vector.single_observation_spaces[name]
        assert all(space.shape == (by_agent[a][0],) for a in group)
        action = vector.single_action_spaces[name]
        assert all(action.shape == ((by_agent[a][2],) if by_agent[a][1] == "box" else ())
                   for a in group)
    if vector.heterogeneous:
        assert set(observations) == set(vector.groups)
        for name, group in vector.groups.items():
            view = observations[name]
            assert view.shape == (envs, len(group), by_agent[group[0]][0])
            assert np.shares_memory(view, vector.observations_flat)
            assert vector.observation_spaces[name].contains(view)
    else:
        assert observations.shape == (envs, len(names), agents[0][1])
        assert observations.base is vector._core
    for e in range(envs):
        got = per_agent(observations, e)
        assert all(np.array_equal(got[a], single_obs[e][a]) for a in names)
    rng = np.random.default_rng(4)
    for t in range(vector.max_cycles + 2):  # through the auto-reset
        if vector.heterogeneous:
            actions = {g: mpe_api.sample(s, rng) if isinstance(s, coral.spaces.Box)
                       else rng.integers(0, s.nvec).astype(np.int64)
                       for g, s in vector.action_spaces.items()}
        else:
            actions = (mpe_api.sample(vector.action_space, rng)
                       if isinstance(vector.action_space, coral.spaces.Box)
                       else rng.integers(0, vector.action_space.nvec))
        observations, rewards, terminations, truncations, infos = vector.step(actions)
        for e, single in enumerate(singles):
            act = per_agent(actions, e)
            obs, rew, term, trunc, _ = single.step({a: act[a] for a in names})
            got_rewards, got_trunc = per_agent(rewards, e), per_agent(truncations, e)
            got_term = per_agent(terminations, e)
            assert all(got_rewards[a] == rew[a] for a in names), (t, e)
            assert all(bool(got_trunc[a]) == trunc[a] and bool(got_term[a]) == term[a]
                       for a in names)
            if not single.agents:  # the episode ended: reset as the batch did, from its seeds
                assert infos["_final_obs"][e]
                final = per_agent(infos["final_obs"], e)
                assert all(np.array_equal(final[a], obs[a]) for a in names)
                episode = vector._core.episodes(e)
                obs, _ = single.reset(seed=_coral.mpe.episode_seeds(seed, e, episode)[-1])
            else:
                assert not infos["_final_obs"][e]
            got = per_agent(observations, e)
            assert all(np.array_equal(got[a], obs[a]) for a in names), (t, e)


def test_vector_env_heterogeneous_actions_are_checked():
    need("simple_push_v3")
    from coral.mpe import simple_push_v3
    env = simple_push_v3.vector_env(num_envs=4, seed=0)
    assert env.heterogeneous and env.groups == {"adversary": ["adversary_0"], "agent": ["agent_0"]}
    env.reset()
    good = {"adversary": np.zeros((4, 1), np.int32), "agent": np.ones((4, 1), np.int64)}
    env.step(good)
    with pytest.raises(KeyError, match="every group.*lack 'agent'"):
        env.step({"adversary": good["adversary"]})
    with pytest.raises(KeyError, match="not 'prey'"):
        env.step({**good, "prey": good["agent"]})
    with pytest.raises(ValueError, match=r"'agent' have shape \(4,\).*\(E, 1\) int array of "
                                         r"shape \(4, 1\)"):
        env.step({**good, "agent": np.ones(4, np.int32)})
    with pytest.raises(TypeError, match="'agent' are an array of dtype float64"):
        env.step({**good, "agent": np.ones((4, 1))})
    with pytest.raises(coral.Error, match="action 7 of agent 1 in environment 2"):
        bad = np.ones((4, 1), np.int32)
        bad[2, 0] = 7
        env.step({**good, "agent": bad})
    flat = np.zeros((4, 2), np.int32)  # the C++ layout, read in place
    env.step(flat)
    continuous = simple_push_v3.vector_env(num_envs=4, seed=0, continuous_actions=True)
    continuous.reset()
    continuous.step({g: np.full((4, 1, 5), 0.5, np.float32) for g in continuous.groups})
    continuous.step(np.full((4, 10), 0.5, np.float32))
    with pytest.raises(ValueError, match=r"\(E, 10\) float32 array"):
        continuous.step(np.full((4, 2, 5), 0.5, np.float32))


def test_vector_env_heterogeneous_step_allocates_nothing():
    need("simple_tag_v3")
    import tracemalloc
    from coral.mpe import simple_tag_v3
    env = simple_tag_v3.vector_env(num_envs=256, seed=4)
    observations, _ = env.reset()
    assert observations["adversary"].shape == (256, 3, 16) and observations["agent"].shape == (
        256, 1, 14)
    actions = {"adversary": np.zeros((256, 3), np.int32), "agent": np.ones((256, 1), np.int32)}
    result = env.step(actions)
    tracemalloc.start()
    for _ in range(1000):
        assert env.step(actions) is result  # the same tuple of the same views
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 2048, f"a step allocated {peak} bytes of Python objects"
    flat = env.observations_flat
    assert flat.shape == (256, 3 * 16 + 14) and flat.base is env._core
    assert np.shares_memory(observations["agent"], flat)
    assert np.array_equal(observations["agent"][:, 0], flat[:, 48:])


def test_human_render_mode_needs_pygame(monkeypatch):
    from coral.mpe import simple_v3
    monkeypatch.setattr(_render, "pygame_module", lambda: None)
    with pytest.raises(ImportError, match="pip install pygame.*'rgb_array' draws without it"):
        simple_v3.parallel_env(render_mode="human")
    env = simple_v3.parallel_env(render_mode="rgb_array")  # numpy draws it
    env.reset(seed=0)
    assert env.render().shape == (700, 700, 3)
