"""``smmp demo``: a scene's story (``services.core.story_file``) driven through the REST API
(``story``), recorded, printed and plotted (``plots``); ``run`` starts the stack and tells it."""

from services.demo.run import run_demo, triggers

__all__ = ["run_demo", "triggers"]
