"""The MPE2 scenarios and option combinations coral.mpe's tests run, with the spaces MPE2
itself (mpe2 1.1.0) gives each: MPE2_SPACES[module] is a list of (options, state size, agents),
each agent (name, observation size, "discrete" or "box", choices or width) — read from MPE2's
parallel_env(**options) (observation_space, action_space, state_space), not from coral. To extend
it, add the options and read the row from MPE2: [(a, env.observation_space(a).shape[0], "box",
env.action_space(a).shape[0]) or (..., "discrete", env.action_space(a).n) for a in
env.possible_agents] and env.state_space.shape[0] after env.reset(seed=0).

CASES (every row's module and options) are what test_mpe_scenarios.py and
tools/pettingzoo_check.py run."""


MPE2_SPACES = {
    'simple_v3': [
        ({}, 4, [('agent_0', 4, 'discrete', 5)]),
        ({'continuous_actions': True}, 4, [('agent_0', 4, 'box', 5)]),
    ],
    'simple_adversary_v3': [
        ({}, 28, [('adversary_0', 8, 'discrete', 5), ('agent_0', 10, 'discrete', 5), ('agent_1',
         10, 'discrete', 5)]),
        ({'N': 3}, 54, [('adversary_0', 12, 'discrete', 5), ('agent_0', 14, 'discrete', 5),
         ('agent_1', 14, 'discrete', 5), ('agent_2', 14, 'discrete', 5)]),
        ({'N': 3, 'num_agent_neighbors': 1, 'num_landmark_neighbors': 2}, 30, [('adversary_0', 6,
         'discrete', 5), ('agent_0', 8, 'discrete', 5), ('agent_1', 8, 'discrete', 5), ('agent_2',
         8, 'discrete', 5)]),
        ({'continuous_actions': True}, 28, [('adversary_0', 8, 'box', 5), ('agent_0', 10, 'box',
         5), ('agent_1', 10, 'box', 5)]),
    ],
    'simple_crypto_v3': [
        ({}, 20, [('eve_0', 4, 'discrete', 4), ('bob_0', 8, 'discrete', 4), ('alice_0', 8,
         'discrete', 4)]),
        ({'continuous_actions': True}, 20, [('eve_0', 4, 'box', 4), ('bob_0', 8, 'box', 4),
         ('alice_0', 8, 'box', 4)]),
    ],
    'simple_push_v3': [
        ({}, 27, [('adversary_0', 8, 'discrete', 5), ('agent_0', 19, 'discrete', 5)]),
        ({'continuous_actions': True}, 27, [('adversary_0', 8, 'box', 5), ('agent_0', 19, 'box',
         5)]),
    ],
    'simple_reference_v3': [
        ({}, 42, [('agent_0', 21, 'discrete', 50), ('agent_1', 21, 'discrete', 50)]),
        ({'local_ratio': 0.2, 'continuous_actions': True}, 42, [('agent_0', 21, 'box', 15),
         ('agent_1', 21, 'box', 15)]),
    ],
    'simple_speaker_listener_v4': [
        ({}, 14, [('speaker_0', 3, 'discrete', 3), ('listener_0', 11, 'discrete', 5)]),
        ({'continuous_actions': True}, 14, [('speaker_0', 3, 'box', 3), ('listener_0', 11, 'box',
         5)]),
    ],
    'simple_spread_v3': [
        ({}, 54, [('agent_0', 18, 'discrete', 5), ('agent_1', 18, 'discrete', 5), ('agent_2', 18,
         'discrete', 5)]),
        ({'N': 1}, 6, [('agent_0', 6, 'discrete', 5)]),
        ({'N': 5}, 150, [('agent_0', 30, 'discrete', 5), ('agent_1', 30, 'discrete', 5),
         ('agent_2', 30, 'discrete', 5), ('agent_3', 30, 'discrete', 5), ('agent_4', 30,
         'discrete', 5)]),
        ({'N': 4, 'num_agent_neighbors': 2, 'num_landmark_neighbors': 2}, 64, [('agent_0', 16,
         'discrete', 5), ('agent_1', 16, 'discrete', 5), ('agent_2', 16, 'discrete', 5),
         ('agent_3', 16, 'discrete', 5)]),
        ({'N': 2, 'num_agent_neighbors': 3, 'num_landmark_neighbors': 3}, 44, [('agent_0', 22,
         'discrete', 5), ('agent_1', 22, 'discrete', 5)]),
        ({'continuous_actions': True}, 54, [('agent_0', 18, 'box', 5), ('agent_1', 18, 'box', 5),
         ('agent_2', 18, 'box', 5)]),
        ({'curriculum': True, 'terminate_on_success': True}, 54, [('agent_0', 18, 'discrete', 5),
         ('agent_1', 18, 'discrete', 5), ('agent_2', 18, 'discrete', 5)]),
    ],
    'simple_tag_v3': [
        ({}, 62, [('adversary_0', 16, 'discrete', 5), ('adversary_1', 16, 'discrete', 5),
         ('adversary_2', 16, 'discrete', 5), ('agent_0', 14, 'discrete', 5)]),
        ({'num_good': 2, 'num_adversaries': 4, 'num_obstacles': 3, 'num_agent_neighbors': 3,
         'num_landmark_neighbors': 1}, 108, [('adversary_0', 18, 'discrete', 5), ('adversary_1',
         18, 'discrete', 5), ('adversary_2', 18, 'discrete', 5), ('adversary_3', 18, 'discrete',
         5), ('agent_0', 18, 'discrete', 5), ('agent_1', 18, 'discrete', 5)]),
        ({'num_good': 1, 'num_adversaries': 1, 'num_obstacles': 0}, 14, [('adversary_0', 8,
         'discrete', 5), ('agent_0', 6, 'discrete', 5)]),
        ({'continuous_actions': True}, 62, [('adversary_0', 16, 'box', 5), ('adversary_1', 16,
         'box', 5), ('adversary_2', 16, 'box', 5), ('agent_0', 14, 'box', 5)]),
        ({'curriculum': True, 'terminate_on_success': True}, 62, [('adversary_0', 16, 'discrete',
         5), ('adversary_1', 16, 'discrete', 5), ('adversary_2', 16, 'discrete', 5), ('agent_0',
         14, 'discrete', 5)]),
    ],
    'simple_world_comm_v3': [
        ({}, 192, [('leadadversary_0', 34, 'discrete', 20), ('adversary_0', 34, 'discrete', 5),
         ('adversary_1', 34, 'discrete', 5), ('adversary_2', 34, 'discrete', 5), ('agent_0', 28,
         'discrete', 5), ('agent_1', 28, 'discrete', 5)]),
        ({'num_good': 3, 'num_adversaries': 3, 'num_obstacles': 2, 'num_food': 3, 'num_forests':
         1}, 204, [('leadadversary_0', 37, 'discrete', 20), ('adversary_0', 37, 'discrete', 5),
         ('adversary_1', 37, 'discrete', 5), ('agent_0', 31, 'discrete', 5), ('agent_1', 31,
         'discrete', 5), ('agent_2', 31, 'discrete', 5)]),
        ({'continuous_actions': True}, 192, [('leadadversary_0', 34, 'box', 9), ('adversary_0', 34,
         'box', 5), ('adversary_1', 34, 'box', 5), ('adversary_2', 34, 'box', 5), ('agent_0', 28,
         'box', 5), ('agent_1', 28, 'box', 5)]),
    ],
    'collect_treasure_v1': [
        ({}, 684, [('collector_0', 86, 'discrete', 5), ('collector_1', 86, 'discrete', 5),
         ('collector_2', 86, 'discrete', 5), ('collector_3', 86, 'discrete', 5), ('collector_4',
         86, 'discrete', 5), ('collector_5', 86, 'discrete', 5), ('deposit_0', 84, 'discrete', 5),
         ('deposit_1', 84, 'discrete', 5)]),
        ({'num_collectors': 3, 'num_deposits': 3, 'num_treasures': 4}, 453, [('collector_0', 77,
         'discrete', 5), ('collector_1', 77, 'discrete', 5), ('collector_2', 77, 'discrete', 5),
         ('deposit_0', 74, 'discrete', 5), ('deposit_1', 74, 'discrete', 5), ('deposit_2', 74,
         'discrete', 5)]),
        ({'continuous_actions': True}, 684, [('collector_0', 86, 'box', 5), ('collector_1', 86,
         'box', 5), ('collector_2', 86, 'box', 5), ('collector_3', 86, 'box', 5), ('collector_4',
         86, 'box', 5), ('collector_5', 86, 'box', 5), ('deposit_0', 84, 'box', 5), ('deposit_1',
         84, 'box', 5)]),
    ],
    'simple_formation_v1': [
        ({}, 24, [('agent_0', 6, 'discrete', 5), ('agent_1', 6, 'discrete', 5), ('agent_2', 6,
         'discrete', 5), ('agent_3', 6, 'discrete', 5)]),
        ({'N': 6, 'terminate_on_success': True}, 36, [('agent_0', 6, 'discrete', 5), ('agent_1', 6,
         'discrete', 5), ('agent_2', 6, 'discrete', 5), ('agent_3', 6, 'discrete', 5), ('agent_4',
         6, 'discrete', 5), ('agent_5', 6, 'discrete', 5)]),
        ({'N': 1}, 6, [('agent_0', 6, 'discrete', 5)]),
        ({'continuous_actions': True}, 24, [('agent_0', 6, 'box', 5), ('agent_1', 6, 'box', 5),
         ('agent_2', 6, 'box', 5), ('agent_3', 6, 'box', 5)]),
    ],
    'simple_line_v1': [
        ({}, 32, [('agent_0', 8, 'discrete', 5), ('agent_1', 8, 'discrete', 5), ('agent_2', 8,
         'discrete', 5), ('agent_3', 8, 'discrete', 5)]),
        ({'N': 3}, 24, [('agent_0', 8, 'discrete', 5), ('agent_1', 8, 'discrete', 5), ('agent_2',
         8, 'discrete', 5)]),
        ({'N': 1}, 8, [('agent_0', 8, 'discrete', 5)]),
        ({'continuous_actions': True, 'terminate_on_success': True}, 32, [('agent_0', 8, 'box', 5),
         ('agent_1', 8, 'box', 5), ('agent_2', 8, 'box', 5), ('agent_3', 8, 'box', 5)]),
    ],
}

CASES = [(module, options) for module, rows in MPE2_SPACES.items() for options, _, _ in rows]


def case_id(case):
    module, options = case
    return module + "".join(f"-{k}={v}" for k, v in options.items())


def built(module):
    """Whether coral's C++ port of `module` is built (its engineers may still be writing it)."""
    from coral import _coral
    try:
        _coral.mpe.Scenario(module, {})
    except _coral.Error as error:
        if "not built yet" in str(error):
            return False
        raise
    return True


def need(module):
    """Fails the calling test when coral's `module` is not built (every MPE2 module is)."""
    assert built(module), f"coral's C++ {module} is not built"
