"""Single-agent environments under Gymnasium's Env API."""
from coral.gym.gridworld import GridWorld

__all__ = ["GridWorld"]
