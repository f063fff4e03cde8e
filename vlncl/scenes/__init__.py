"""Scenes: procedural houses (or a user's mesh) -> trimesh meshes -> MJCF + viewpoint graph.

Public entry points (imported lazily, so that light users such as render
workers do not pay for trimesh and shapely):

* :func:`build_set` - build a registered, versioned scene set (``tiny``, ``default``);
* :func:`build_from_mesh` - turn any mesh trimesh loads into a scene;
* :func:`draw_map` - a top-down map of a scene;
* :func:`load_graph` - read a Matterport-format ``connectivity.json`` into a networkx graph.
"""

import importlib

_EXPORTS = {
    "load_connectivity": "connectivity", "load_graph": "connectivity", "connectivity_files": "connectivity",
    "read_scene_ids": "folder", "read_scene": "folder", "scene_dir": "folder",
    "build_from_mesh": "from_mesh",
    "build_set": "sets", "get_set": "sets", "registered_sets": "sets",
    "draw_map": "show",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
