"""vlncl: Vision-Language Navigation with Continual Learning on rendered MuJoCo scenes.

The package is a one-directional pipeline (see DESIGN.md):
scenes -> sim -> features -> data -> agent -> continual.
"""

__version__ = "0.1.0"
