"""MPE2's benchmark_data (the infos of a step with benchmark_data=True: ``infos[agent] =
{"benchmark_data": ...}``), computed here from the world after the step with MPE2's own numpy
expressions, per scenario (mpe2 1.1.0's Scenario.benchmark_data):

- simple_spread_v3: (rew, collisions, min_dists, occupied_landmarks): −Σ over landmarks of the
  nearest agent's distance minus the agent's collisions, its collisions (other agents closer than
  the sum of the sizes), Σ of those nearest distances, the landmarks with an agent within 0.1.
- simple_tag_v3, simple_world_comm_v3: an adversary's collisions with good agents; 0 for a good
  agent.
- simple_adversary_v3: the adversary's squared distance to the goal; a good agent's squared
  distances to each landmark then to the goal (a tuple).
- simple_crypto_v3: (the agent's communication state, the goal's colour: one-hot in dim_c); the
  state is float32 with continuous actions (MPE2 keeps the action's slice), float64 otherwise.
- simple_speaker_listener_v4: the agent's reward.
- collect_treasure_v1: (what a collector holds, None for nothing, live treasures) or, for a
  deposit, (collectors holding its type, live treasures).
- simple_v3, simple_push_v3, simple_reference_v3, simple_formation_v1, simple_line_v1: {}
  (MPE2's BaseScenario.benchmark_data).
Only environments made with benchmark_data=True compute them (a few numpy calls per agent per
step); vector_env has none.
"""
import numpy as np


def _distance(a, b):
    return np.sqrt(np.sum(np.square(a - b)))


def _collides(positions, sizes, a, b):
    return _distance(positions[a], positions[b]) < sizes[a] + sizes[b]


def benchmark(spec, positions, comm, memory, rewards):
    """{agent: benchmark_data} after a step of the scenario of `spec` (positions (M, 2) of every
    entity, comm (N, dim_c), memory {field: [numbers]}, rewards {agent: reward})."""
    n, agents, sizes = spec.num_agents, spec.agents, spec.sizes
    landmarks = range(n, spec.entities)
    role = [a.rsplit("_", 1)[0] for a in agents]
    module = spec.module
    out = {}
    if module == "simple_spread_v3":
        for i, agent in enumerate(agents):
            rew, collisions, occupied, min_dists = 0, 0, 0, 0
            for j in landmarks:
                nearest = min(_distance(positions[k], positions[j]) for k in range(n))
                min_dists += nearest
                rew -= nearest
                if nearest < 0.1:
                    occupied += 1
            for k in range(n):
                if k != i and _collides(positions, sizes, k, i):
                    rew -= 1
                    collisions += 1
            out[agent] = (rew, collisions, min_dists, occupied)
    elif module in ("simple_tag_v3", "simple_world_comm_v3"):
        good = [k for k in range(n) if role[k] == "agent"]
        for i, agent in enumerate(agents):
            out[agent] = (sum(1 for k in good if _collides(positions, sizes, k, i))
                          if role[i] != "agent" else 0)
    elif module == "simple_adversary_v3":
        goal = positions[n + memory["goal"][0]]
        for i, agent in enumerate(agents):
            to_goal = np.sum(np.square(positions[i] - goal))
            if i == 0:
                out[agent] = to_goal
            else:
                out[agent] = tuple([np.sum(np.square(positions[i] - positions[j]))
                                    for j in landmarks] + [to_goal])
    elif module == "simple_crypto_v3":
        colour = np.zeros(spec.dim_c)
        colour[memory["goal"][0]] = 1.0
        kind = np.float32 if spec.continuous else np.float64  # MPE2 keeps the action's float32
        for i, agent in enumerate(agents):
            out[agent] = (comm[i].astype(kind), colour.copy())
    elif module == "simple_speaker_listener_v4":
        for agent in agents:
            out[agent] = np.float64(rewards[agent])
    elif module == "collect_treasure_v1":
        alive = int(sum(1 for a in memory["alive"] if a))
        holding = memory["holding"]
        collectors = [i for i in range(n) if role[i] == "collector"]
        deposit = 0
        for i, agent in enumerate(agents):
            if role[i] == "collector":
                out[agent] = (holding[i] if holding[i] >= 0 else None, alive)
            else:
                out[agent] = (sum(1 for c in collectors if holding[c] == deposit), alive)
                deposit += 1
    else:
        out = {agent: {} for agent in agents}
    return out
