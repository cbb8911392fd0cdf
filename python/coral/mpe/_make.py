"""The constructors of an MPE scenario module (parallel_env, env, raw_env, vector_env), with
MPE2's keyword arguments: every option of the scenario's MPE2 raw_env, in MPE2's order and
with MPE2's defaults (mpe2 1.1.0), all of them implemented.

- ``parallel_env(**options)`` and ``env(**options)`` take keywords only, as MPE2's (which are
  ``parallel_wrapper_fn(env)`` and ``make_env(raw_env)``); ``raw_env(*options)`` takes them by
  position too. ``inspect.signature`` shows MPE2's parameters and defaults.
- The options go to coral's registry of scenarios (envs/mpe/registry.h), which checks each one's
  type and range: a value it refuses raises ``coral.Error`` naming the option and what it
  accepts; an unknown keyword raises TypeError listing the module's options.
- ``render_mode`` (None, "human" or "rgb_array") is Python's; ``dynamic_rescaling`` changes the
  drawing only and ``benchmark_data`` the infos only (coral.mpe._parallel), as in MPE2.
- ``vector_env(num_envs=1, threads=1, seed=None, **options)``: E environments stepped together
  in C++ (coral.mpe._vector); it does not render and has no benchmark_data infos.
"""
import inspect

from coral.mpe._aec import AECEnv
from coral.mpe._parallel import ParallelEnv
from coral.mpe import _vector
from coral.mpe._vector import VectorEnv

# MPE2's raw_env parameters (name, default), in MPE2's order, per module.
_COMMON = [("max_cycles", 25), ("continuous_actions", False), ("render_mode", None),
           ("dynamic_rescaling", False), ("benchmark_data", False)]
_NEIGHBOURS = [("num_agent_neighbors", None), ("num_landmark_neighbors", None)]
SIGNATURES = {
    "simple_v3": _COMMON,
    "simple_adversary_v3": [("N", 2)] + _COMMON + _NEIGHBOURS,
    "simple_crypto_v3": _COMMON,
    "simple_push_v3": _COMMON,
    "simple_reference_v3": [("local_ratio", 0.5)] + _COMMON,
    "simple_speaker_listener_v4": _COMMON,
    "simple_spread_v3": [("N", 3), ("local_ratio", 0.5)] + _COMMON
                        + [("curriculum", False), ("terminate_on_success", False)] + _NEIGHBOURS,
    "simple_tag_v3": [("num_good", 1), ("num_adversaries", 3), ("num_obstacles", 2)] + _COMMON
                     + [("curriculum", False), ("terminate_on_success", False)] + _NEIGHBOURS,
    "simple_world_comm_v3": [("num_good", 2), ("num_adversaries", 4), ("num_obstacles", 1),
                             ("num_food", 2), ("max_cycles", 25), ("num_forests", 2),
                             ("continuous_actions", False), ("render_mode", None),
                             ("dynamic_rescaling", False), ("benchmark_data", False)],
    "collect_treasure_v1": [("num_collectors", 6), ("num_deposits", 2), ("num_treasures", 6)]
                           + _COMMON,
    "simple_formation_v1": [("N", 4)] + _COMMON + [("terminate_on_success", False)],
    "simple_line_v1": [("N", 4)] + _COMMON + [("terminate_on_success", False)],
}


def _parameters(module, kind):
    return [inspect.Parameter(name, kind, default=default) for name, default in SIGNATURES[module]]


def options_of(module, function, args=(), kwargs=None):
    """Every MPE2 option of `module`, the given ones over the defaults, as a dict in MPE2's
    order; TypeError for an unknown keyword (listing the module's) or too many positions."""
    kind = inspect.Parameter.POSITIONAL_OR_KEYWORD if args else inspect.Parameter.KEYWORD_ONLY
    signature = inspect.Signature(_parameters(module, kind))
    kwargs = kwargs or {}
    unknown = [k for k in kwargs if k not in dict(SIGNATURES[module])]
    if unknown:
        raise TypeError(f"{module}.{function}() got an unexpected keyword argument "
                        f"{unknown[0]!r}; MPE2's {module} options: "
                        f"{', '.join(name for name, _ in SIGNATURES[module])}")
    bound = signature.bind(*args, **kwargs)
    bound.apply_defaults()
    return dict(bound.arguments)


def constructors(module):
    """parallel_env, env, raw_env and vector_env of MPE2's module `module` (e.g.
    "simple_tag_v3")."""

    def parallel_env(**kwargs):
        return ParallelEnv(module, options_of(module, "parallel_env", (), kwargs))

    def env(**kwargs):
        return AECEnv(module, options_of(module, "env", (), kwargs))

    def raw_env(*args, **kwargs):
        return AECEnv(module, options_of(module, "raw_env", args, kwargs))

    def vector_env(num_envs=1, threads=1, seed=None, **kwargs):
        options = options_of(module, "vector_env", (), kwargs)
        if options["render_mode"] is not None:
            raise ValueError(f"{module}.vector_env does not render; use "
                             f"parallel_env(render_mode={options['render_mode']!r})")
        return VectorEnv(module, options, num_envs, threads, seed)

    keyword = inspect.Parameter.KEYWORD_ONLY
    positional = inspect.Parameter.POSITIONAL_OR_KEYWORD
    parallel_env.__signature__ = inspect.Signature(_parameters(module, keyword))
    env.__signature__ = inspect.Signature(_parameters(module, keyword))
    raw_env.__signature__ = inspect.Signature(_parameters(module, positional))
    vector_env.__signature__ = inspect.Signature(
        [inspect.Parameter("num_envs", positional, default=1),
         inspect.Parameter("threads", positional, default=1),
         inspect.Parameter("seed", positional, default=None)]
        + [p for p in _parameters(module, keyword) if p.name != "render_mode"])
    for function, kind in ((parallel_env, "parallel_env"), (env, "env"), (raw_env, "raw_env"),
                           (vector_env, "vector_env")):
        function.__name__ = function.__qualname__ = kind
        function.__module__ = f"coral.mpe.{module}"
    parallel_env.__doc__ = f"{module} under PettingZoo's parallel API.\n\n" + ParallelEnv.__doc__
    env.__doc__ = f"{module} under PettingZoo's AEC API.\n\n" + AECEnv.__doc__
    raw_env.__doc__ = env.__doc__
    vector_env.__doc__ = f"E environments of {module} stepped together.\n\n" + _vector.__doc__
    return parallel_env, env, raw_env, vector_env
