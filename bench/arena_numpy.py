#!/usr/bin/env python3
"""MAAC on the benchmark arena (SPEC §4) in numpy, for the side-by-side benchmark with
`coral arena train` — adapted from bench/marl_numpy.py's MAAC.

Same task (400 × 400, moves of 4 units, agent 1 moves first, r = −0.1 / +100 / −1000, γ = 1,
success at distance < 5 of different goals, collision closer than 10, cap 3000 steps, random
starts ceil(400·U) with the stations as the fall-back), same features (10 bearings; the critic's
assigned-goal distances over d_max = 399√2), same updates (actor lr 0.0025, critic lr 0.05).

Usage: arena_numpy.py TASK EPISODES SEED  → prints JSON {task, episodes, steps, seconds,
ns_per_step, final_block_mean, final_block_success}."""
import json
import math
import sys
import time

import numpy as np

LANDMARKS = np.array([[200.0, 200.0], [300.0, 200.0]])
STATIONS = np.array([[100.0, 100.0], [100.0, 300.0]])
GOALS = LANDMARKS
STARTS = np.array([[100, 100], [100, 300]])
MOVES = 4 * np.array([[1, 0], [0, 1], [-1, 0], [0, -1]])
D_MAX = 399 * math.sqrt(2)
PAIRS_FROM = np.array([0, 0, 1, 1, 0])  # a1→g1, a1→g2, a2→g1, a2→g2, a1→a2


def bearings(pos):
    """The 10 bearing features: sin θ/π, cos θ/π of the five pairs (θ = 0 for the zero vector)."""
    p = pos.astype(float)
    targets = np.array([GOALS[0], GOALS[1], GOALS[0], GOALS[1], p[1]])
    d = targets - p[PAIRS_FROM]
    theta = np.arctan2(d[:, 1], d[:, 0])  # arctan2(0, 0) = 0
    out = np.empty(10)
    out[0::2] = np.sin(theta) / math.pi
    out[1::2] = np.cos(theta) / math.pi
    return out


def critic_features(pos):
    p = pos.astype(float)
    d = np.linalg.norm(p[:, None, :] - GOALS[None, :, :], axis=2)
    straight, crossed = d[0, 0] + d[1, 1], d[0, 1] + d[1, 0]
    da, db = (d[0, 1], d[1, 0]) if crossed < straight else (d[0, 0], d[1, 1])
    return np.array([1.0, da / D_MAX, db / D_MAX, np.linalg.norm(p[0] - p[1]) / D_MAX])


def step_env(pos, actions):
    pos = pos.copy()
    for i in range(2):  # agent 1 moves first; a move that would leave the area is not made
        new = pos[i] + MOVES[actions[i]]
        if (new >= 1).all() and (new <= 400).all():
            pos[i] = new
    d = np.linalg.norm(pos[:, None, :].astype(float) - GOALS[None, :, :], axis=2)
    success = (d[0, 0] < 5 and d[1, 1] < 5) or (d[0, 1] < 5 and d[1, 0] < 5)
    if np.linalg.norm((pos[0] - pos[1]).astype(float)) < 10:
        return pos, -1000.0, True, -1
    if success:
        return pos, 100.0, True, 1
    return pos, -0.1, False, 0


def random_start(rng):
    pos = np.ceil(400 * rng.random((2, 2))).astype(int)
    goals = GOALS.astype(int)
    if (pos[0] == pos[1]).all() or any((p == g).all() for p in pos for g in goals):
        return STARTS.copy()
    return pos


def values(w, phi, actions):
    """q or preferences for every action: bias + block_a · phi, one matrix product."""
    return w[0] + w[1:].reshape(actions, 10) @ phi


def train(algo, episodes, seed):
    rng = np.random.default_rng(seed)
    gamma, alpha, beta, actor_lr, critic_lr = 1.0, 0.05, 0.005, 0.0025, 0.05
    if algo == "cq":
        w = [rng.uniform(size=161)]
    else:
        w = [rng.uniform(size=41), rng.uniform(size=41)]
    critic = rng.uniform(size=4)
    returns, outcomes, steps = [], [], 0
    for episode in range(episodes):
        eps = 0.8 + (0.1 - 0.8) * episode / (episodes - 1)
        pos = random_start(rng)
        phi = bearings(pos)
        psi = critic_features(pos) if algo == "maac" else None
        ret, t = 0.0, 0
        while True:
            t += 1
            if algo == "cq":
                q = values(w[0], phi, 16)
                joint = int(rng.integers(16)) if rng.random() < eps else int(np.argmax(q))
                actions = np.array([joint // 4, joint % 4])
            elif algo == "hq":
                actions = np.empty(2, dtype=int)
                for i in range(2):
                    actions[i] = rng.integers(4) if rng.random() < eps else int(np.argmax(values(w[i], phi, 4)))
            else:
                probs = []
                actions = np.empty(2, dtype=int)
                for i in range(2):
                    h = values(w[i], phi, 4)
                    e = np.exp(h - h.max())
                    p = e / e.sum()
                    probs.append(p)
                    actions[i] = min(int(np.searchsorted(np.cumsum(p), rng.random(), side="right")), 3)
            pos, r, terminal, outcome = step_env(pos, actions)
            ret += r
            phi_next = bearings(pos)
            if algo == "cq":
                target = r if terminal else r + gamma * values(w[0], phi_next, 16).max()
                delta = target - q[joint]
                w[0][0] += alpha * delta
                w[0][1 + 10 * joint:11 + 10 * joint] += alpha * delta * phi
            elif algo == "hq":
                for i in range(2):
                    a = actions[i]
                    q = w[i][0] + w[i][1 + 10 * a:11 + 10 * a] @ phi
                    target = r if terminal else r + gamma * values(w[i], phi_next, 4).max()
                    delta = target - q
                    rate = alpha if delta >= 0 else beta
                    w[i][0] += rate * delta
                    w[i][1 + 10 * a:11 + 10 * a] += rate * delta * phi
            else:
                psi_next = critic_features(pos)
                v = critic @ psi
                delta = (r if terminal else r + gamma * (critic @ psi_next)) - v
                critic += critic_lr * delta * psi
                for i in range(2):
                    grad = -np.outer(probs[i], phi)
                    grad[actions[i]] += phi
                    w[i][1:] += actor_lr * delta * grad.ravel()
                psi = psi_next
            phi = phi_next
            if terminal or t >= 3000:
                break
        steps += t
        returns.append(ret)
        outcomes.append(outcome if terminal else 0)
    return returns, outcomes, steps


def main():
    global GOALS
    task, episodes, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    GOALS = LANDMARKS if task == "landmarks" else STATIONS
    algo = "maac"
    start = time.perf_counter()
    returns, outcomes, steps = train(algo, episodes, seed)
    seconds = time.perf_counter() - start
    tail = returns[-200:]
    print(json.dumps({"task": task, "episodes": episodes, "steps": steps, "seconds": seconds,
                      "ns_per_step": seconds / steps * 1e9, "final_block_mean": float(np.mean(tail)),
                      "final_block_success": float(np.mean(np.array(outcomes[-200:]) == 1))}))


if __name__ == "__main__":
    main()
