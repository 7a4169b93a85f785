"""Harnesses shared by the tests and the benchmarks (not part of the product): the Fig. 5
scenarios in closed loop (``fig5``) and their plots (``fig5_plots``), and the motion
planner's action cases from random free starts (``action_cases``)."""
