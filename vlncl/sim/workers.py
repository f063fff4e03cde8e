"""Render worker processes, kept in a module that imports little (spawned workers import it afresh)."""

from __future__ import annotations

from pathlib import Path


def render_worker(scenes_dir: str, resolution: int, vfov: float, tasks, results) -> None:
    """Worker process: render chunks of (scan, viewpoint, position) until it receives None."""
    from ..sim.render import PanoramaRenderer

    renderer, current = None, None
    try:
        while True:
            chunk = tasks.get()
            if chunk is None:
                break
            for scan, vp, pos in chunk:
                if scan != current:
                    if renderer is not None:
                        renderer.close()
                    renderer = PanoramaRenderer(Path(scenes_dir) / scan / "scene.xml", resolution, vfov)
                    current = scan
                rgb, _ = renderer.render_panorama(pos)
                results.put((scan, vp, rgb))
    except BaseException as e:  # report, so the parent does not wait forever
        results.put(("__error__", repr(e), None))
        raise
    finally:
        if renderer is not None:
            renderer.close()
        results.put(("__done__", None, None))
