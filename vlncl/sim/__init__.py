"""Simulation: off-screen MuJoCo rendering of Matterport-style views and a MatterSim-like simulator.

Names are imported lazily (render workers import only what they use).
"""

import importlib

_EXPORTS = {
    "N_VIEWS": "render", "PanoramaRenderer": "render", "camera_axes": "render", "select_backend": "render",
    "view_angles": "render", "Location": "simulator", "SimState": "simulator", "Simulator": "simulator",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
