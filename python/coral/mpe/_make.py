"""The constructors of an MPE scenario module (parallel_env, env, raw_env, vector_env), with
MPE2's keyword arguments. MPE2 options coral does not implement are accepted at their default
values only; another value raises NotImplementedError naming the option.
"""
from coral.mpe._aec import AECEnv
from coral.mpe._parallel import ParallelEnv
from coral.mpe._vector import VectorEnv


def _refuse(name, unsupported):
    for option, (value, default) in unsupported.items():
        if value != default:
            raise NotImplementedError(f"{name}: the MPE2 option {option}={value!r} is not "
                                      f"implemented by coral (only {option}={default!r})")


def spread_arguments(N=3, local_ratio=0.5, max_cycles=25, continuous_actions=False,
                     render_mode=None, dynamic_rescaling=False, benchmark_data=False,
                     curriculum=False, terminate_on_success=False, num_agent_neighbors=None,
                     num_landmark_neighbors=None):
    _refuse("simple_spread_v3", {"dynamic_rescaling": (dynamic_rescaling, False),
                                 "benchmark_data": (benchmark_data, False),
                                 "curriculum": (curriculum, False),
                                 "terminate_on_success": (terminate_on_success, False),
                                 "num_agent_neighbors": (num_agent_neighbors, None),
                                 "num_landmark_neighbors": (num_landmark_neighbors, None)})
    return ("simple_spread_v3", N, local_ratio, max_cycles, continuous_actions, render_mode)


def simple_arguments(max_cycles=25, continuous_actions=False, render_mode=None,
                     dynamic_rescaling=False):
    _refuse("simple_v3", {"dynamic_rescaling": (dynamic_rescaling, False)})
    return ("simple_v3", 1, 0.0, max_cycles, continuous_actions, render_mode)


def constructors(arguments):
    """parallel_env, env, raw_env and vector_env for the scenario whose MPE2 keyword arguments
    `arguments` reads."""

    def parallel_env(**kwargs):
        name, n, local_ratio, max_cycles, continuous, render_mode = arguments(**kwargs)
        return ParallelEnv(name, name, n, local_ratio, max_cycles, continuous, render_mode)

    def env(**kwargs):
        name, n, local_ratio, max_cycles, continuous, render_mode = arguments(**kwargs)
        return AECEnv(name, name, n, local_ratio, max_cycles, continuous, render_mode)

    def vector_env(num_envs=1, threads=1, seed=None, **kwargs):
        name, n, local_ratio, max_cycles, continuous, render_mode = arguments(**kwargs)
        if render_mode is not None:
            raise ValueError("vector_env does not render; use parallel_env(render_mode=...)")
        return VectorEnv(name, name, num_envs, n, local_ratio, max_cycles, continuous, threads, seed)

    parallel_env.__doc__ = ParallelEnv.__doc__
    env.__doc__ = AECEnv.__doc__ or "The AEC API (see coral.mpe._aec)."
    vector_env.__doc__ = VectorEnv.__doc__
    return parallel_env, env, env, vector_env
