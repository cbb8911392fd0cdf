#!/usr/bin/python3
"""PyTorch baseline for bench/dqn_bench.cc: the thesis' DQN update (thesis §2.3.5, SPEC §2.3) written
as a PyTorch user would write it. Network 2700-40-40-4, sigmoid hidden units, linear outputs,
weights N(0,1)/sqrt(fan_in), biases 0, plain SGD with rate 0.1, squared error on the taken
action, no target network; each update draws one transition from a full 30 000-transition replay
buffer and applies it alone (the thesis applies 3000 such updates after each episode).

The inputs are the three one-hot 30x30 planes, looked up from a precomputed 900 x 2700 table
(the cheapest honest way to build them); targets are computed under torch.no_grad().
Prints one JSON object: updates/s, dtype, threads, and the BLAS library torch loaded.
Run with Debian's /usr/bin/python3 (python3-torch)."""
import argparse
import json
import random
import time

import torch


def blas_in_use():
    libs = set()
    with open("/proc/self/maps") as maps:
        for line in maps:
            path = line.split()[-1] if len(line.split()) >= 6 else ""
            if "blas" in path or "mkl" in path:
                libs.add(path)
    return sorted(libs)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--updates", type=int, default=30000)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--dtype", choices=["float32", "float64"], default="float32")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    rng = random.Random(args.seed)
    dtype = torch.float32 if args.dtype == "float32" else torch.float64
    torch.set_default_dtype(dtype)

    rows = cols = 30
    n = rows * cols
    goal, obstacle = 24 * cols + 24, 14 * cols + 14
    planes = torch.zeros(n, 3 * n)
    for s in range(n):
        planes[s, s] = 1
        planes[s, n + goal] = 1
        planes[s, 2 * n + obstacle] = 1

    net = torch.nn.Sequential(torch.nn.Linear(3 * n, 40), torch.nn.Sigmoid(),
                              torch.nn.Linear(40, 40), torch.nn.Sigmoid(),
                              torch.nn.Linear(40, 4))
    with torch.no_grad():
        for layer in net:
            if isinstance(layer, torch.nn.Linear):
                layer.weight.normal_(0.0, 1.0 / layer.in_features ** 0.5)
                layer.bias.zero_()
    optimizer = torch.optim.SGD(net.parameters(), lr=0.1)
    gamma = 0.9

    # A full buffer of 30 000 random-walk transitions (as dqn_bench.cc fills its own).
    capacity = 30000
    moves = [(1, 0), (0, 1), (-1, 0), (0, -1)]
    buffer = []
    i, j = 5, 5
    while len(buffer) < capacity:
        a = rng.randrange(4)
        ni, nj = min(max(i + moves[a][0], 1), rows), min(max(j + moves[a][1], 1), cols)
        s, s2 = (i - 1) * cols + j - 1, (ni - 1) * cols + nj - 1
        terminal = s2 in (goal, obstacle)
        reward = 1.0 if s2 == goal else -1.0 if s2 == obstacle else 0.0
        buffer.append((s, a, reward, s2, terminal))
        i, j = (5, 5) if terminal else (ni, nj)

    def update():
        s, a, r, s2, terminal = buffer[rng.randrange(capacity)]
        with torch.no_grad():
            y = r if terminal else r + gamma * net(planes[s2]).max().item()
        q = net(planes[s])[a]
        loss = 0.5 * (q - y) ** 2
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()

    for _ in range(min(1000, args.updates)):  # warm-up
        update()
    start = time.perf_counter()
    for _ in range(args.updates):
        update()
    seconds = time.perf_counter() - start
    print(json.dumps({"updates": args.updates, "seconds": seconds, "updates_per_second": args.updates / seconds,
                      "dtype": args.dtype, "threads": torch.get_num_threads(), "torch": torch.__version__,
                      "blas": blas_in_use()}))


if __name__ == "__main__":
    main()
