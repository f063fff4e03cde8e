"""Render worker processes, kept in a module that imports little (spawned workers import it afresh).

A worker exits on its own when the process that started it is gone (killed with SIGKILL, say):
it checks its parent every second while it waits on a queue, so a killed ``render-features``
leaves no orphans rendering into a queue that nobody reads.
"""

from __future__ import annotations

import os
import queue
from pathlib import Path

POLL_S = 1.0


class ParentGone(Exception):
    """The process that started this worker has exited."""


def _check(parent: int) -> None:
    if os.getppid() != parent:
        raise ParentGone


def _get(q, parent: int):
    while True:
        try:
            return q.get(timeout=POLL_S)
        except queue.Empty:
            _check(parent)


def _put(q, item, parent: int) -> None:
    while True:
        try:
            q.put(item, timeout=POLL_S)
            return
        except queue.Full:
            _check(parent)


def render_worker(scenes_dir: str, resolution: int, vfov: float, tasks, results, condition: str = "default") -> None:
    """Worker process: render chunks of (scan, viewpoint, position) until it receives None."""
    from ..sim.render import PanoramaRenderer

    parent = os.getppid()
    renderer, current = None, None
    try:
        while True:
            chunk = _get(tasks, parent)
            if chunk is None:
                break
            for scan, vp, pos in chunk:
                _check(parent)
                if scan != current:
                    if renderer is not None:
                        renderer.close()
                    renderer = PanoramaRenderer(Path(scenes_dir) / scan / "scene.xml", resolution, vfov, condition=condition)
                    current = scan
                rgb, _ = renderer.render_panorama(pos)
                _put(results, (scan, vp, rgb), parent)
    except ParentGone:
        # Nobody reads the result pipe any more: do not wait at exit for its feeder thread to flush.
        results.cancel_join_thread()
        tasks.cancel_join_thread()
        return
    except BaseException as e:  # report, so the parent does not wait forever
        from ..errors import VlnclError

        expected = isinstance(e, VlnclError)
        _put(results, ("__error__", str(e) if expected else repr(e), expected), parent)
        if not expected:
            raise
    finally:
        if renderer is not None:
            renderer.close()
        if os.getppid() == parent:
            try:
                _put(results, ("__done__", None, None), parent)
            except ParentGone:
                results.cancel_join_thread()
