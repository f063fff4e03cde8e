"""The base agent: a structured-transformer navigator (TD-STP style), its environment and training.

The agent reads observations only through an observation provider
(:mod:`vlncl.features.observations`); it never imports MuJoCo.
"""
