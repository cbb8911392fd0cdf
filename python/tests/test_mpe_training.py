"""A short REINFORCE loop in plain numpy on coral.mpe's vector_env, through the Python API only:
a linear softmax policy over the observation learns to go to the landmark (simple_spread_v3 with
one agent), halving the random policy's distance cost in well under a second of stepping."""
import numpy as np

from coral.mpe import simple_spread_v3

ENVS, STEPS = 256, 25


def probabilities(features, weights):
    logits = features @ weights
    p = np.exp(logits - logits.max(-1, keepdims=True))
    return p / p.sum(-1, keepdims=True)


def episodes(env, weights, rng):
    """One episode in every environment: features (T, E, N, D + 1), actions, rewards (T, E, N)."""
    observations, _ = env.reset()
    features, actions, rewards = [], [], []
    for _ in range(STEPS):
        x = np.concatenate([observations, np.ones(observations.shape[:-1] + (1,), np.float32)], -1)
        p = probabilities(x, weights)
        a = (p.cumsum(-1) > rng.random(p.shape[:-1] + (1,))).argmax(-1).astype(np.int32)
        observations, r, _, _, _ = env.step(a)
        features.append(x)
        actions.append(a)
        rewards.append(r.copy())  # the views are overwritten by the next step
    return np.array(features), np.array(actions), np.array(rewards)


def test_reinforce_learns_to_reach_the_landmark():
    env = simple_spread_v3.vector_env(num_envs=ENVS, N=1, seed=0)
    rng = np.random.default_rng(0)
    weights = np.zeros((env.single_observation_space.shape[0] + 1, 5))
    random_return = episodes(env, weights, rng)[2].sum(0).mean()
    for _ in range(60):
        features, actions, rewards = episodes(env, weights, rng)
        to_go = np.cumsum(rewards[::-1], 0)[::-1]
        advantage = (to_go - to_go.mean(1, keepdims=True)) / (to_go.std(1, keepdims=True) + 1e-8)
        score = (np.eye(5)[actions] - probabilities(features, weights)) * advantage[..., None]
        weights += 0.05 * np.einsum("teni,tenk->ik", features, score) / ENVS
    learned_return = episodes(env, weights, rng)[2].sum(0).mean()
    print(f"REINFORCE: random {random_return:.2f}, learned {learned_return:.2f}")
    assert learned_return > 0.6 * random_return, (random_return, learned_return)  # returns < 0
