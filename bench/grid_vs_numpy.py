#!/usr/bin/env python3
"""Value iteration on the thesis' gridworld: coral against numpy, side by side in one run.

The numpy version is the vectorised synchronous sweep an experienced user would write: the four
neighbour values by slicing (a move off the grid stays in place), u = r + γ v for each direction,
the four action values with one (4×4)·(4×N) product (slip 0.8 / 0.1 / 0.1), max over actions.
A second numpy variant uses coral's factored backup (half the arithmetic); the table shows the
faster of the two. In-place (Gauss–Seidel) sweeps cannot be vectorised in numpy; coral's in-place figure is shown
for reference only. Usage: grid_vs_numpy.py CORAL_GRID_BENCH [SECONDS]."""
import json
import subprocess
import sys
import time

import numpy as np


def make_grid(n):
    f = n // 30
    goal, obstacle = (25 * f - 1, 25 * f - 1), (15 * f - 1, 15 * f - 1)
    reward = np.zeros((n, n))
    reward[goal], reward[obstacle] = 1.0, -1.0
    terminal = np.zeros((n, n), dtype=bool)
    terminal[goal] = terminal[obstacle] = True
    return reward, terminal


def neighbours(a, out):
    """out[d] = a at the neighbour in direction d (+i, +j, -i, -j); off the grid: a itself."""
    out[0, :-1], out[0, -1] = a[1:], a[-1]
    out[1, :, :-1], out[1, :, -1] = a[:, 1:], a[:, -1]
    out[2, 1:], out[2, 0] = a[:-1], a[0]
    out[3, :, 1:], out[3, :, 0] = a[:, :-1], a[:, 0]
    return out


class NumpyValueIteration:
    def __init__(self, n, gamma=0.9):
        self.reward, self.terminal = make_grid(n)
        self.gamma = gamma
        self.r = neighbours(self.reward, np.empty((4, n, n)))
        self.u = np.empty((4, n, n))
        # q[a] = 0.8 u[a] + 0.1 u[a+1] + 0.1 u[a+3]
        self.mix = np.zeros((4, 4))
        for a in range(4):
            self.mix[a, a], self.mix[a, (a + 1) % 4], self.mix[a, (a + 3) % 4] = 0.8, 0.1, 0.1
        self.v = np.zeros((n, n))

    def sweep(self):
        u = neighbours(self.v, self.u)
        u *= self.gamma
        u += self.r
        q = (self.mix @ u.reshape(4, -1)).reshape(u.shape)
        new = q.max(axis=0)
        new[self.terminal] = 0.0
        delta = np.abs(new - self.v).max()
        self.v = new
        return delta


class FactoredNumpyValueIteration(NumpyValueIteration):
    """The same sweep with coral's factoring: actions a and a+2 share their side term, so
    max(q0, q2) = 0.8 max(u0, u2) + 0.1 (u1 + u3), and likewise for q1, q3."""

    def sweep(self):
        u = neighbours(self.v, self.u)
        u *= self.gamma
        u += self.r
        a = np.maximum(u[0], u[2])
        a *= 0.8
        a += 0.1 * (u[1] + u[3])
        b = np.maximum(u[1], u[3])
        b *= 0.8
        b += 0.1 * (u[0] + u[2])
        new = np.maximum(a, b, out=a)
        new[self.terminal] = 0.0
        delta = np.abs(new - self.v).max()
        self.v = new
        return delta


VARIANTS = (NumpyValueIteration, FactoredNumpyValueIteration)


def numpy_sweeps_per_second(n, min_seconds, repeats=3):
    """The best rate of either numpy variant."""
    return max(variant_sweeps_per_second(v, n, min_seconds, repeats) for v in VARIANTS)


def variant_sweeps_per_second(variant, n, min_seconds, repeats):
    best = 0.0
    for _ in range(repeats):
        vi = variant(n)
        sweeps, start = 0, time.perf_counter()
        while time.perf_counter() - start < min_seconds:
            vi.sweep()
            sweeps += 1
        best = max(best, sweeps / (time.perf_counter() - start))
    return best


def numpy_converged_sweeps(n, variant=NumpyValueIteration):
    vi = variant(n)
    sweeps = 1
    while vi.sweep() >= 1e-4:
        sweeps += 1
    return sweeps, vi.v


def main():
    binary = sys.argv[1]
    seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 0.5
    # Sanity: the numpy sweep is the same computation (value at (25,26) = 0.95 at the optimum).
    sweeps, v = numpy_converged_sweeps(30)
    assert abs(v[24, 25] - 0.95) < 0.01, v[24, 25]
    sweeps_factored, v_factored = numpy_converged_sweeps(30, FactoredNumpyValueIteration)
    assert sweeps_factored == sweeps and np.abs(v - v_factored).max() < 1e-12
    numpy_rate = {30: numpy_sweeps_per_second(30, seconds), 300: numpy_sweeps_per_second(300, seconds)}
    coral = json.loads(subprocess.run([binary, str(seconds)], capture_output=True, text=True, check=True).stdout)
    numpy_rate_after = {30: numpy_sweeps_per_second(30, seconds), 300: numpy_sweeps_per_second(300, seconds)}
    print(f"numpy {np.__version__}; numpy synchronous value iteration converges in {sweeps} sweeps at 30x30")
    print("| grid | sweep | coral sweeps/s | numpy sweeps/s | coral / numpy |")
    print("|---|---|---:|---:|---:|")
    for row in coral["value_iteration"]:
        n = row["size"]
        numpy_best = max(numpy_rate[n], numpy_rate_after[n])
        ratio = row["sweeps_per_second"] / numpy_best
        label = row["sweep"] if row["sweep"] == "synchronous" else "in-place (numpy: synchronous)"
        print(f"| {n}x{n} | {label} | {row['sweeps_per_second']:,.0f} | {numpy_best:,.0f} | {ratio:.1f}x |")
    print(f"\ntabular Q-learning, one core: {coral['q_learning_steps_per_second'] / 1e6:.1f} M environment steps/s")


if __name__ == "__main__":
    main()
