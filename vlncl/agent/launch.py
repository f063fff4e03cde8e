"""Training on several CPU cores as several processes: ``vlncl train-base --procs N``.

On a small CPU machine one training process with N torch threads spends much of its time waking and
parking threads (the default model's operations are small). N processes of one thread each, every
one taking its slice of each batch (DistributedDataParallel over gloo, the code path ``torchrun``
already uses), keep the cores busy instead: on 2 cores the default preset trains 1.44x faster than
one process with 2 threads (``bench/bench_threads.py``, README 'Speed of the agent').

:func:`run_ranks` starts the ranks as children of this process, as ``torchrun --standalone`` would,
and owns them: a signal to this process stops them, a dying parent takes them along (Linux's parent
death signal), rank 0 speaks for the run (its error line and exit status are the command's), and
another rank's output is shown only when that rank alone failed.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import tempfile
import time


def default_procs(device: str, preset: str, threads: int) -> int:
    """The number of training processes when ``--procs`` is not given.

    Two (or the cores this process may use, if fewer) on a CPU for the default and paper presets; one
    under torchrun (the ranks are already there), on a GPU, for the tiny preset (tests, seconds of
    work: starting a second process costs more than it saves) and when ``--threads`` is given.
    """
    if os.environ.get("WORLD_SIZE") or device != "cpu" or preset == "tiny" or threads:
        return 1
    return max(1, min(2, cpu_count()))


def cpu_count() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _die_with_parent() -> None:
    """In the child, before exec: ask Linux for SIGTERM when the parent dies (a kill -9 of the command)."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _status(rc: int) -> int:
    """A child's exit status as a shell gives it (a signal N is 128 + N)."""
    return rc if rc >= 0 else 128 - rc


def run_ranks(argv: list[str], procs: int, threads: int = 1, stdout_to_stderr: bool = False) -> int:
    """Run ``vlncl <argv> --procs 1 --threads <threads>`` as ``procs`` DDP ranks on this machine; return the exit status.

    The ranks find their inputs built (the caller builds them first), so only rank 0 writes. Rank 0's
    stdout and stderr are this process's; the other ranks run quietly, their stderr kept in a temporary
    file that is shown only if one of them fails first (a rank that loses its peer fails too, and
    that failure is the first one's story). When one fails the others are stopped rather than left
    waiting for it until gloo's timeout. ``stdout_to_stderr`` sends rank 0's
    stdout to this process's stderr (a command that trains the base agent on the way to its own output).
    """
    port = _free_port()
    base = {**os.environ, "WORLD_SIZE": str(procs), "LOCAL_WORLD_SIZE": str(procs), "MASTER_ADDR": "127.0.0.1",
            "MASTER_PORT": str(port), "OMP_NUM_THREADS": str(threads)}
    base.setdefault("TORCH_CPP_LOG_LEVEL", "ERROR")  # not DDP's one-off note on find_unused_parameters
    cmd = [sys.executable, "-m", "vlncl.cli", *argv, "--procs", "1", "--threads", str(threads)]
    children: list[tuple[subprocess.Popen, object]] = []
    old = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)}

    def stop(signum, _frame):
        for p, _ in children:
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p, _ in children:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
        raise KeyboardInterrupt if signum == signal.SIGINT else SystemExit(128 + signum)

    for s in old:
        signal.signal(s, stop)
    try:
        for rank in range(procs):
            env = {**base, "RANK": str(rank), "LOCAL_RANK": str(rank)}
            if rank == 0:
                out = sys.stderr.fileno() if stdout_to_stderr else None
                p, log = subprocess.Popen(cmd, env=env, stdout=out, preexec_fn=_die_with_parent), None
            else:
                log = tempfile.TemporaryFile(mode="w+")
                p = subprocess.Popen([*cmd, "-q"], env=env, stdout=subprocess.DEVNULL, stderr=log,
                                     preexec_fn=_die_with_parent)
            children.append((p, log))
        first = None  # the rank that failed first: its story is the run's
        while any(p.poll() is None for p, _ in children):
            failed = [r for r, (p, _) in enumerate(children) if p.poll() not in (None, 0)]
            if failed:  # the others would wait for their peer until gloo's timeout
                first = failed[0]
                for p, _ in children:
                    if p.poll() is None:
                        p.terminate()
                break
            time.sleep(0.2)
        codes = [_status(p.wait()) for p, _ in children]
        if first is None:
            first = next((r for r, c in enumerate(codes) if c != 0), None)
        if first is None:
            return 0
        if first != 0:  # rank 0 said nothing of it (or only that it lost its peer): show what the rank said
            log = children[first][1]
            log.seek(0)
            print(f"vlncl: error: training rank {first} of {procs} failed (exit {codes[first]}); what it said:\n"
                  f"{log.read()[-3000:]}", file=sys.stderr)
        return codes[first]
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        for _, log in children:
            if log is not None:
                log.close()

