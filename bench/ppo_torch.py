#!/usr/bin/python3
"""PyTorch baseline for the MAPPO update of `coral mpe train` (algos/marl/mappo.h), written as a
PyTorch user would write it: the same networks (actor obs→64→64→5 and MAPPO's concatenated
critic N·obs→64→64→1, ReLU, orthogonal init), the same loss (clipped surrogate, entropy bonus
0.01, clipped Huber value loss on normalized targets), Adam (ε 1e-5), gradient norms clipped to
10, `--epochs` full-batch steps on a rollout of `--envs` × 25 steps × N agents.

The rollout's numbers are random (the update's cost does not depend on them); only the update is
timed, as `coral mpe train` reports `update_seconds`. Prints one JSON object: seconds per
update, threads and the BLAS library torch loaded. Run with Debian's /usr/bin/python3."""
import argparse
import json
import os
import sys
import time

# OpenBLAS's own thread pool is sized to the threads asked for before torch loads it: left at
# its default (every core) it fights torch's threads on a shared machine (3-4x slower here).
if "--threads" in sys.argv:
    os.environ.setdefault("OPENBLAS_NUM_THREADS", sys.argv[sys.argv.index("--threads") + 1])
else:
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import torch  # noqa: E402


def blas_in_use():
    libs = set()
    with open("/proc/self/maps") as maps:
        for line in maps:
            parts = line.split()
            path = parts[-1] if len(parts) >= 6 else ""
            if "blas" in path or "mkl" in path:
                libs.add(path)
    return sorted(libs)


def mlp(inputs, outputs, gain):
    net = torch.nn.Sequential(torch.nn.Linear(inputs, 64), torch.nn.ReLU(),
                              torch.nn.Linear(64, 64), torch.nn.ReLU(),
                              torch.nn.Linear(64, outputs))
    for k, layer in enumerate(l for l in net if isinstance(l, torch.nn.Linear)):
        torch.nn.init.orthogonal_(layer.weight, gain=gain if k == 2 else 2 ** 0.5)
        torch.nn.init.zeros_(layer.bias)
    return net


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--agents", type=int, default=3)
    parser.add_argument("--envs", type=int, default=128)
    parser.add_argument("--epochs", type=int, default=5)
    parser.add_argument("--updates", type=int, default=20)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    n, obs_size = args.agents, 6 * args.agents
    samples = args.envs * 25 * n
    actor, critic = mlp(obs_size, 5, 0.01), mlp(n * obs_size, 1, 1.0)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=7e-4, eps=1e-5)
    critic_opt = torch.optim.Adam(critic.parameters(), lr=7e-4, eps=1e-5)
    obs = torch.randn(samples, obs_size)
    state = torch.randn(samples, n * obs_size)
    actions = torch.randint(0, 5, (samples,))
    old_logp = torch.full((samples,), -1.6)
    adv = torch.randn(samples)
    old_values = torch.randn(samples)
    targets = torch.randn(samples)

    def update():
        for _ in range(args.epochs):
            logits = actor(obs)
            logp_all = torch.log_softmax(logits, dim=1)
            logp = logp_all.gather(1, actions[:, None]).squeeze(1)
            entropy = -(logp_all.exp() * logp_all).sum(1).mean()
            ratio = torch.exp(logp - old_logp)
            surrogate = torch.min(ratio * adv, torch.clamp(ratio, 0.8, 1.2) * adv).mean()
            actor_loss = -surrogate - 0.01 * entropy
            actor_opt.zero_grad()
            actor_loss.backward()
            torch.nn.utils.clip_grad_norm_(actor.parameters(), 10.0)
            actor_opt.step()
            values = critic(state).squeeze(1)
            clipped = old_values + torch.clamp(values - old_values, -0.2, 0.2)
            huber = torch.nn.functional.huber_loss
            value_loss = torch.max(huber(values, targets, reduction="none", delta=10.0),
                                   huber(clipped, targets, reduction="none", delta=10.0)).mean()
            critic_opt.zero_grad()
            value_loss.backward()
            torch.nn.utils.clip_grad_norm_(critic.parameters(), 10.0)
            critic_opt.step()

    update()  # warm-up
    start = time.perf_counter()
    for _ in range(args.updates):
        update()
    seconds = (time.perf_counter() - start) / args.updates
    print(json.dumps({"runner": "pytorch", "agents": n, "envs": args.envs, "epochs": args.epochs,
                      "threads": args.threads, "seconds_per_update": seconds,
                      "blas": blas_in_use(), "torch": torch.__version__}))


if __name__ == "__main__":
    main()
