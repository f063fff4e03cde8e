"""Scenes: procedural houses (or a user's mesh) -> trimesh meshes -> MJCF + viewpoint graph.

Public entry points:

* :func:`build_set` - build a registered, versioned scene set (``tiny``, ``default``);
* :func:`build_from_mesh` - turn any mesh trimesh loads into a scene;
* :func:`draw_map` - a top-down map of a scene;
* :func:`load_graph` - read a Matterport-format ``connectivity.json`` into a networkx graph.
"""

from .connectivity import load_connectivity, load_graph
from .folder import read_scene_ids, scene_dir
from .from_mesh import build_from_mesh
from .sets import build_set, get_set, registered_sets
from .show import draw_map

__all__ = [
    "build_from_mesh", "build_set", "draw_map", "get_set", "load_connectivity", "load_graph",
    "read_scene_ids", "registered_sets", "scene_dir",
]
