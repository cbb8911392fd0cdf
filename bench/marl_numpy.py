#!/usr/bin/env python3
"""The thesis' multi-agent methods in numpy, for the side-by-side benchmarks with coral.

Tasks: "grid", the two-agent gridworld of SPEC §3 (30×30, agents at (7,7) and (7,21), goals
(14,14) and (21,14), r = −1 / +10 / −100, γ 0.99), and "landmarks" / "stations", the arena of
SPEC §4 (400×400, moves of 4, r = −0.1 / +100 / −1000, γ 1, success < 5, collision < 10, random
starts ceil(400·U) with the stations as the fall-back); cap 3000. Same features (the 10 bearing
features, the MAAC critic's distance features), updates and hyperparameters as algos/marl. Each
step's linear algebra is vectorised with numpy (one matrix product for all actions' values or
preferences, one arctan2 over the five pairs); what remains in Python is the per-step control
flow any implementation needs.

Usage: marl_numpy.py ALGO EPISODES SEED [TASK]  → prints JSON {algo, task, episodes, steps,
seconds, ns_per_step, final_block_mean, final_block_success}."""
import json
import math
import sys
import time

import numpy as np

TASKS = {
    "grid": dict(size=30, move=1, goals=[[14, 14], [21, 14]], starts=[[7, 7], [7, 21]], random_start=False,
                 rewards=(-1.0, 10.0, -100.0), success=2.0, collision=1.0, gamma=0.99),
    "landmarks": dict(size=400, move=4, goals=[[200, 200], [300, 200]], starts=[[100, 100], [100, 300]],
                      random_start=True, rewards=(-0.1, 100.0, -1000.0), success=5.0, collision=10.0, gamma=1.0),
    "stations": dict(size=400, move=4, goals=[[100, 100], [100, 300]], starts=[[100, 100], [100, 300]],
                     random_start=True, rewards=(-0.1, 100.0, -1000.0), success=5.0, collision=10.0, gamma=1.0),
}
PAIRS_FROM = np.array([0, 0, 1, 1, 0])  # a1→g1, a1→g2, a2→g1, a2→g2, a1→a2
# The task in use (set by use_task).
SIZE = MOVES = GOALS = STARTS = D_MAX = RANDOM_START = REWARDS = SUCCESS = COLLISION = GAMMA = None


def use_task(name):
    global SIZE, MOVES, GOALS, STARTS, D_MAX, RANDOM_START, REWARDS, SUCCESS, COLLISION, GAMMA
    t = TASKS[name]
    SIZE, GOALS, STARTS = t["size"], np.array(t["goals"], dtype=float), np.array(t["starts"])
    MOVES = t["move"] * np.array([[1, 0], [0, 1], [-1, 0], [0, -1]])
    D_MAX = (SIZE - 1) * math.sqrt(2)
    RANDOM_START, REWARDS, SUCCESS, COLLISION, GAMMA = (t["random_start"], t["rewards"], t["success"],
                                                        t["collision"], t["gamma"])


use_task("grid")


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
    """Both agents move (a move that would leave the area is not made); collision overrides success."""
    new = pos + MOVES[actions]
    inside = (new >= 1).all(axis=1) & (new <= SIZE).all(axis=1)
    pos = np.where(inside[:, None], new, pos)
    d = np.linalg.norm(pos[:, None, :].astype(float) - GOALS[None, :, :], axis=2)
    success = (d[0, 0] < SUCCESS and d[1, 1] < SUCCESS) or (d[0, 1] < SUCCESS and d[1, 0] < SUCCESS)
    step, goal, crash = REWARDS
    if np.linalg.norm((pos[0] - pos[1]).astype(float)) < COLLISION:
        return pos, crash, True, -1
    if success:
        return pos, goal, True, 1
    return pos, step, False, 0


def start_positions(rng):
    """The fixed starts, or ceil(SIZE·U) per coordinate with the fixed starts as the fall-back."""
    if not RANDOM_START:
        return STARTS.copy()
    pos = np.ceil(SIZE * rng.random((2, 2))).astype(int)
    goals = GOALS.astype(int)
    if (pos[0] == pos[1]).all() or any((p == g).all() for p in pos for g in goals):
        return STARTS.copy()
    return pos


def values(w, phi, actions):
    """q or preferences for every action: bias + block_a · phi, one matrix product."""
    return w[0] + w[1:].reshape(actions, 10) @ phi


def train(algo, episodes, seed):
    rng = np.random.default_rng(seed)
    gamma, alpha, beta, actor_lr, critic_lr = GAMMA, 0.05, 0.005, 0.0025, 0.05
    if algo == "cq":
        w = [rng.uniform(size=161)]
    else:
        w = [rng.uniform(size=41), rng.uniform(size=41)]
    critic = rng.uniform(size=4)
    returns, outcomes, steps = [], [], 0
    for episode in range(episodes):
        eps = 0.8 + (0.1 - 0.8) * episode / (episodes - 1)
        pos = start_positions(rng)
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
    algo, episodes, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    task = sys.argv[4] if len(sys.argv) > 4 else "grid"
    use_task(task)
    start = time.perf_counter()
    returns, outcomes, steps = train(algo, episodes, seed)
    seconds = time.perf_counter() - start
    tail = returns[-200:]
    print(json.dumps({"algo": algo, "task": task, "episodes": episodes, "steps": steps, "seconds": seconds,
                      "ns_per_step": seconds / steps * 1e9, "final_block_mean": float(np.mean(tail)),
                      "final_block_success": float(np.mean(np.array(outcomes[-200:]) == 1))}))


if __name__ == "__main__":
    main()
