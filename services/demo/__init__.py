"""``smmp demo``: the Fig. 6 story driven through the REST API (``story``), recorded, printed
and plotted (``plots``); ``run`` starts the stack and tells the story."""

from services.demo.run import GOAL, fig6_triggers, run_demo

__all__ = ["GOAL", "fig6_triggers", "run_demo"]
