#!/usr/bin/python3
"""PyTorch baselines for one update of coral's off-policy learners on simple_spread (N agents,
observation 6N, global state the N observations), written as a PyTorch user would write them,
vectorized over the minibatch and the agents, with the same networks, losses and optimizer as
`coral mpe train`:

- ``--algo qmix`` (algos/marl/value_decomposition.h): agent network obs→64→64→5 (ReLU, shared by
  the agents) and its target; double-Q targets over the allowed actions; the QMIX mixer
  (hypernetworks state→64→N·32 and state→64→32 made non-negative by abs, b1 state→32,
  V state→32→1, ELU) and its target mixer; mean squared TD error on the team reward; every
  network's gradient norm clipped to 10 together; Adam lr 5e-4 (ε 1e-5).
- ``--algo maddpg`` (algos/marl/actor_critic.h): actor obs→64→64→5 squashed onto [0, 1] by
  (tanh + 1)/2, critic (state, joint action, agent one-hot)→64→64→1, both shared by the agents,
  with target copies; critic on r_i + γ·Q′(s′, μ′(o′)), actor on −Q(s, μ(o)); gradients clipped
  to 0.5; Adam lr 1e-3 (ε 1e-5); Polyak targets (τ 0.01).

The minibatch of 256 transitions is drawn from a replay of random numbers each update (the cost
does not depend on them). Prints one JSON object: seconds per update, threads and the BLAS library
torch loaded. Run with Debian's /usr/bin/python3."""
import argparse
import copy
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ppo_torch import blas_in_use, mlp  # noqa: E402  (sets OpenBLAS's threads, loads torch)

import torch  # noqa: E402


class Mixer(torch.nn.Module):
    def __init__(self, agents, state, embed=32, hyper=64):
        super().__init__()
        self.agents, self.embed = agents, embed
        self.w1 = torch.nn.Sequential(torch.nn.Linear(state, hyper), torch.nn.ReLU(),
                                      torch.nn.Linear(hyper, agents * embed))
        self.b1 = torch.nn.Linear(state, embed)
        self.w2 = torch.nn.Sequential(torch.nn.Linear(state, hyper), torch.nn.ReLU(),
                                      torch.nn.Linear(hyper, embed))
        self.v = torch.nn.Sequential(torch.nn.Linear(state, embed), torch.nn.ReLU(),
                                     torch.nn.Linear(embed, 1))

    def forward(self, q, s):  # q [B, N], s [B, S] → [B]
        w1 = self.w1(s).abs().view(-1, self.agents, self.embed)
        h = torch.nn.functional.elu(torch.bmm(q.unsqueeze(1), w1).squeeze(1) + self.b1(s))
        return (h * self.w2(s).abs()).sum(1) + self.v(s).squeeze(1)


def qmix_update(n, batch, capacity):
    obs_size, state_size = 6 * n, 6 * n * n
    agent, mixer = mlp(obs_size, 5, 1.0), Mixer(n, state_size)
    target_agent, target_mixer = copy.deepcopy(agent), copy.deepcopy(mixer)
    params = list(agent.parameters()) + list(mixer.parameters())
    opt = torch.optim.Adam(params, lr=5e-4, eps=1e-5)
    replay = {"o": torch.randn(capacity, n, obs_size), "o2": torch.randn(capacity, n, obs_size),
              "s": torch.randn(capacity, state_size), "s2": torch.randn(capacity, state_size),
              "a": torch.randint(0, 5, (capacity, n)), "r": torch.randn(capacity),
              "done": torch.zeros(capacity), "mask2": torch.ones(capacity, n, 5, dtype=torch.bool)}

    def update():
        idx = torch.randint(0, capacity, (batch,))
        o, o2, s, s2 = replay["o"][idx], replay["o2"][idx], replay["s"][idx], replay["s2"][idx]
        a, r, done, mask2 = replay["a"][idx], replay["r"][idx], replay["done"][idx], replay["mask2"][idx]
        with torch.no_grad():
            online_next = agent(o2).masked_fill(~mask2, -float("inf"))
            choice = online_next.argmax(2, keepdim=True)
            q_next = target_agent(o2).gather(2, choice).squeeze(2)
            y = r + 0.99 * (1 - done) * target_mixer(q_next, s2)
        q = agent(o).gather(2, a.unsqueeze(2)).squeeze(2)
        loss = ((mixer(q, s) - y) ** 2).mean()
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(params, 10.0)
        opt.step()
    return update


def maddpg_update(n, batch, capacity):
    obs_size, state_size, width = 6 * n, 6 * n * n, 5
    actor, critic = mlp(obs_size, width, 0.01), mlp(state_size + n * width + n, 1, 1.0)
    target_actor, target_critic = copy.deepcopy(actor), copy.deepcopy(critic)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=1e-3, eps=1e-5)
    critic_opt = torch.optim.Adam(critic.parameters(), lr=1e-3, eps=1e-5)
    onehot = torch.eye(n).expand(batch, n, n)
    replay = {"o": torch.randn(capacity, n, obs_size), "o2": torch.randn(capacity, n, obs_size),
              "s": torch.randn(capacity, state_size), "s2": torch.randn(capacity, state_size),
              "a": torch.rand(capacity, n * width), "r": torch.randn(capacity, n),
              "done": torch.zeros(capacity, n)}
    online = list(actor.parameters()) + list(critic.parameters())
    targets = list(target_actor.parameters()) + list(target_critic.parameters())

    def critic_input(s, joint):  # [B, S], [B, N·W] → [B, N, S + N·W + N]
        return torch.cat([s.unsqueeze(1).expand(-1, n, -1), joint.unsqueeze(1).expand(-1, n, -1),
                          onehot], 2)

    def act(net, o):
        return ((torch.tanh(net(o)) + 1) / 2).reshape(o.shape[0], n * width)

    def update():
        idx = torch.randint(0, capacity, (batch,))
        o, o2, s, s2 = replay["o"][idx], replay["o2"][idx], replay["s"][idx], replay["s2"][idx]
        a, r, done = replay["a"][idx], replay["r"][idx], replay["done"][idx]
        with torch.no_grad():
            y = r + 0.95 * (1 - done) * target_critic(critic_input(s2, act(target_actor, o2))).squeeze(2)
        critic_loss = ((critic(critic_input(s, a)).squeeze(2) - y) ** 2).mean()
        critic_opt.zero_grad()
        critic_loss.backward()
        torch.nn.utils.clip_grad_norm_(critic.parameters(), 0.5)
        critic_opt.step()
        actor_loss = -critic(critic_input(s, act(actor, o))).mean()
        actor_opt.zero_grad()
        actor_loss.backward()
        torch.nn.utils.clip_grad_norm_(actor.parameters(), 0.5)
        actor_opt.step()
        with torch.no_grad():
            torch._foreach_mul_(targets, 0.99)
            torch._foreach_add_(targets, online, alpha=0.01)
    return update


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--algo", choices=("qmix", "maddpg"), required=True)
    parser.add_argument("--agents", type=int, default=3)
    parser.add_argument("--batch", type=int, default=256)
    parser.add_argument("--updates", type=int, default=500)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    make = qmix_update if args.algo == "qmix" else maddpg_update
    update = make(args.agents, args.batch, 100_000)
    for _ in range(20):  # warm-up
        update()
    start = time.perf_counter()
    for _ in range(args.updates):
        update()
    seconds = (time.perf_counter() - start) / args.updates
    print(json.dumps({"runner": "pytorch", "algo": args.algo, "agents": args.agents,
                      "batch": args.batch, "threads": args.threads, "seconds_per_update": seconds,
                      "blas": blas_in_use(), "torch": torch.__version__}))


if __name__ == "__main__":
    main()
