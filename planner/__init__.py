"""Planning and acting: STRIPS tasks solved by pyperplan, and the goal manager that runs them."""
from planner.goal_manager import GoalManager, Task
from planner.strips import Fact, Goal, GroundAction, fact_str, parse_fact, plan

__all__ = ["GoalManager", "Task", "Fact", "Goal", "GroundAction", "fact_str", "parse_fact", "plan"]
