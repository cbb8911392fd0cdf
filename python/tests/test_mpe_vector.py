"""coral.mpe's vector_env: shapes and dtypes, arrays that are views of the C++ batch's buffers
(the same objects at every step, whose base is the batch and whose data pointer is the
buffer's), no allocation and no memory growth over 10^5 steps, auto-reset, the same numbers on
two threads as on one (`make test-sanitize` runs this file under ThreadSanitizer too), and the
errors of bad actions."""
import resource
import tracemalloc

import numpy as np
import pytest

import coral
from coral import _coral
from coral.mpe import simple_spread_v3


def rss_kib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


@pytest.mark.parametrize("n", [3, 8])
def test_shapes_dtypes_and_spaces(n):
    env = simple_spread_v3.vector_env(num_envs=16, N=n, seed=0)
    observations, infos = env.reset()
    assert observations.shape == (16, n, 6 * n) and observations.dtype == np.float32
    assert env.observation_space.contains(observations)
    assert env.single_observation_space.contains(observations[3, 1])
    actions = env.action_space.sample()
    assert actions.shape == (16, n)
    observations, rewards, terminations, truncations, infos = env.step(actions)
    assert rewards.shape == (16, n) and rewards.dtype == np.float64
    assert terminations.shape == truncations.shape == (16, n)
    assert terminations.dtype == truncations.dtype == np.bool_
    assert not terminations.any() and not truncations.any()
    assert infos["final_obs"].shape == observations.shape and infos["_final_obs"].shape == (16,)


def test_outputs_are_views_of_the_batch_buffers():
    env = simple_spread_v3.vector_env(num_envs=64, N=3, seed=1)
    observations, _ = env.reset()
    assert observations.base is env._core  # the batch object owns the memory
    assert observations.ctypes.data == env._core.observation_address
    assert not observations.flags.owndata and observations.flags.c_contiguous
    actions = np.zeros((64, 3), dtype=np.int32)
    result = env.step(actions)
    for before, after in zip((env.observations, env.rewards, env.terminations, env.truncations),
                             result[:4]):
        assert before is after  # the very same arrays, written in place
    kept = observations.copy()
    env.step(np.full((64, 3), 2, dtype=np.int32))
    assert not np.array_equal(kept, observations)  # overwritten by the next step, as documented
    assert observations.ctypes.data == env._core.observation_address


def test_auto_reset_in_the_same_step():
    env = simple_spread_v3.vector_env(num_envs=4, N=3, max_cycles=5, seed=2)
    env.reset()
    actions = np.ones((4, 3), dtype=np.int64)
    for t in range(1, 11):
        observations, rewards, terminations, truncations, infos = env.step(actions)
        ended = t % 5 == 0
        assert truncations.all() == ended and infos["_final_obs"].all() == ended
        if ended:
            assert not np.array_equal(infos["final_obs"], observations)
            assert (observations[:, :, :2] == 0).all()  # a new episode: velocities 0
    assert all(env._core.episodes(e) == 3 for e in range(4))


def stepper(kind):
    """A function that plays `count` steps of a vector_env (one environment) or a parallel_env,
    from actions made in advance, warmed up by 2000 steps."""
    if kind == "vector":
        env = simple_spread_v3.vector_env(num_envs=1, N=3, seed=3)
        env.reset()
        blocks = [np.random.default_rng(0).integers(0, 5, (1, 3)).astype(np.int32) for _ in range(8)]

        def steps(count):
            for k in range(count):
                env.step(blocks[k & 7])
    else:
        env = simple_spread_v3.parallel_env(N=3)
        env.reset(seed=3)
        blocks = [dict(zip(env.possible_agents, row)) for row in
                  np.random.default_rng(0).integers(0, 5, (8, 3)).tolist()]

        def steps(count):
            for k in range(count):
                if not env.agents:
                    env.reset()
                env.step(blocks[k & 7])

    steps(2000)  # warm up
    return steps


@pytest.mark.parametrize("kind", ["vector", "parallel"])
def test_no_allocation_growth_over_100000_steps(kind):
    steps = stepper(kind)
    tracemalloc.start()
    before, _ = tracemalloc.get_traced_memory()
    steps(100_000)
    after, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert after - before < 4096, f"{after - before} bytes still held by Python after 1e5 steps"


# A sanitizer's allocator keeps freed memory in quarantine and adds shadow memory: the resident
# size grows whatever the code does, so it says nothing about coral's allocations there.
@pytest.mark.skipif(_coral.sanitizer != "",
                    reason=f"resident memory is not the program's own under {_coral.sanitizer}"
                           " sanitizer (quarantine, shadow memory)")
@pytest.mark.parametrize("kind", ["vector", "parallel"])
def test_no_resident_memory_growth_over_100000_steps(kind):
    steps = stepper(kind)
    rss_before = rss_kib()
    steps(100_000)
    assert rss_kib() - rss_before < 2048, "the process grew by more than 2 MiB over 1e5 steps"


def test_vector_step_allocates_no_python_object():
    env = simple_spread_v3.vector_env(num_envs=256, N=3, seed=4)
    env.reset()
    actions = np.zeros((256, 3), dtype=np.int32)
    env.step(actions)
    tracemalloc.start()
    for _ in range(1000):
        env.step(actions)
    current, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 2048, f"a step allocated {peak} bytes of Python objects"


@pytest.mark.parametrize("continuous", [False, True])
def test_two_threads_step_the_numbers_of_one(continuous):
    # 64 environments: four chunks of 16, so both threads step environments (envs/mpe/batch.cc).
    envs, n = 64, 3
    runs = []
    for threads in (1, 2):
        env = simple_spread_v3.vector_env(num_envs=envs, N=n, max_cycles=10, seed=11, threads=threads,
                                          continuous_actions=continuous)
        assert env.threads == threads
        observations, _ = env.reset()
        trace = [observations.copy()]
        rng = np.random.default_rng(7)
        for _ in range(25):  # through two auto-resets
            if continuous:
                actions = rng.random((envs, n, 5), dtype=np.float32)
            else:
                actions = rng.integers(0, 5, (envs, n)).astype(np.int32)
            observations, rewards, terminations, truncations, infos = env.step(actions)
            trace += [observations.copy(), rewards.copy(), truncations.copy(), infos["final_obs"].copy()]
        runs.append(trace)
    assert not np.array_equal(runs[0][0], runs[0][-4])  # the environments moved
    assert sum(truncations.all() for truncations in runs[0][3::4]) == 2  # and ended twice
    for one, two in zip(*runs):
        assert np.array_equal(one, two)


def test_int64_and_float64_actions_are_converted():
    env = simple_spread_v3.vector_env(num_envs=8, N=3, seed=5)
    env.reset(seed=5)
    env.step(np.full((8, 3), 2, dtype=np.int64))
    by_int64 = env.observations.copy()
    env.reset(seed=5)
    env.step(np.full((8, 3), 2, dtype=np.int32))
    assert np.array_equal(by_int64, env.observations)
    env.step([[1, 2, 3]] * 8)  # lists too
    continuous = simple_spread_v3.vector_env(num_envs=8, N=3, seed=5, continuous_actions=True)
    continuous.reset()
    continuous.step(np.full((8, 3, 5), 0.5))  # float64
    continuous.step(np.full((8, 3, 5), 0.5, dtype=np.float32)[:, :, :])


def test_bad_actions_raise_clear_errors():
    env = simple_spread_v3.vector_env(num_envs=4, N=3, seed=6)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros((4, 3), dtype=np.int32))
    env.reset()
    with pytest.raises(ValueError, match=r"shape \(4, 2\).*\(E, N\) int array of shape \(4, 3\)"):
        env.step(np.zeros((4, 2), dtype=np.int32))
    with pytest.raises(TypeError, match="float64.*discrete actions are integers"):
        env.step(np.zeros((4, 3)))
    with pytest.raises(coral.Error, match="action 9 of agent 1 in environment 2"):
        bad = np.zeros((4, 3), dtype=np.int32)
        bad[2, 1] = 9
        env.step(bad)
    with pytest.raises(TypeError, match="str"):
        env.step("up")
    continuous = simple_spread_v3.vector_env(num_envs=4, N=3, seed=6, continuous_actions=True)
    continuous.reset()
    with pytest.raises(ValueError, match=r"\(E, N, 5\) float32 array of shape \(4, 3, 5\)"):
        continuous.step(np.zeros((4, 3), dtype=np.float32))
    with pytest.raises(TypeError, match="bool"):
        continuous.step(np.zeros((4, 3, 5), dtype=bool))
