"""Continual streams: what a task domain is.

* ``houses`` (the paper's): every domain is one house of the split, seen as built.
* ``conditions``: every domain is one appearance condition (:mod:`vlncl.sim.conditions`) applied to
  all the split's houses. The task stays the same; only what the agent sees changes.
* ``mixed``: every domain is one house under a condition drawn for it (seeded by the data seed, so
  every method and seed meets the same pairs; the order of the domains is the run seed's).

A house under a condition is a *virtual scan* ``<scan>@<condition>``: its graph is the house's, its
observations come from the condition's features, and its episodes are the house's with
``path_id`` ``<id>@<condition>`` (so instruction ids stay unique across domains). In the
``conditions`` stream one split of the paths into adaptation and held-out parts is shared by every
condition, so a held-out path is never learned under any look: forward transfer measures the new
look, not a route seen elsewhere.
"""

from __future__ import annotations

import numpy as np

from ..errors import VlnclError

STREAMS = ("houses", "conditions", "mixed")
SEP = "@"


def virtual(scan: str, condition: str) -> str:
    return scan if condition == "default" else f"{scan}{SEP}{condition}"


def split_virtual(scan: str) -> tuple[str, str]:
    base, _, cond = scan.partition(SEP)
    return base, cond or "default"


def conditioned(ep: dict, condition: str) -> dict:
    if condition == "default":
        return ep
    return {**ep, "scan": virtual(ep["scan"], condition), "path_id": f"{ep['path_id']}{SEP}{condition}"}


def check_stream(stream: str, conditions: list[str] | None) -> list[str]:
    """The stream's conditions (all but ``default`` when none are named); unknown names are errors listing the known."""
    from ..sim.conditions import condition_names, get_condition

    if stream not in STREAMS:
        raise VlnclError(f"unknown stream {stream!r}; known streams: {', '.join(STREAMS)}")
    if stream == "houses":
        if conditions:
            raise VlnclError("--conditions goes with --stream conditions or mixed (the houses stream sees every house as built)")
        return []
    names = conditions or [c for c in condition_names() if c != "default"]
    for c in names:
        get_condition(c)
    if len(set(names)) != len(names):
        raise VlnclError(f"--conditions: a condition is named twice ({', '.join(names)})")
    if stream == "conditions" and len(names) < 2:
        raise VlnclError("--stream conditions needs at least 2 conditions (each is a domain)")
    return list(names)


class ConditionedGraphs:
    """The house's graph for a virtual scan (``Graphs``' interface)."""

    def __init__(self, graphs):
        self.base, self.root, self.files = graphs, graphs.root, graphs.files

    def __contains__(self, scan: str) -> bool:
        return split_virtual(scan)[0] in self.base

    def __getitem__(self, scan: str):
        return self.base[split_virtual(scan)[0]]


class ConditionedObservations:
    """Features of a virtual scan from its condition's provider (a store, or live observations)."""

    def __init__(self, providers: dict):
        self.providers = providers
        dims = {p.dim for p in providers.values()}
        if len(dims) != 1:
            raise VlnclError(f"the conditions' features differ in size ({sorted(dims)})")
        self.dim = dims.pop()

    def features(self, scan: str, viewpoint: str):
        base, cond = split_virtual(scan)
        return self.providers[cond].features(base, viewpoint)

    def close(self) -> None:
        for p in self.providers.values():
            p.close()


def stream_domains(stream: str, episodes: list[dict], conditions: list[str], data_seed: int, adapt_ratio: float):
    """The stream's task domains, unordered (the run orders them by its seed)."""
    from ..data.r2r import Domain, domains

    if stream == "houses":
        return domains(episodes, seed=data_seed, adapt_ratio=adapt_ratio)
    if stream == "mixed":
        rng = np.random.default_rng([data_seed, 13])
        out = []
        for d in domains(episodes, seed=data_seed, adapt_ratio=adapt_ratio):
            c = conditions[int(rng.integers(len(conditions)))]
            out.append(Domain(virtual(d.scan, c), [conditioned(e, c) for e in d.adapt], [conditioned(e, c) for e in d.held_out]))
        return out
    eps = sorted(episodes, key=lambda e: str(e["path_id"]))
    perm = np.random.default_rng([data_seed, 14]).permutation(len(eps))
    n_adapt = min(len(eps) - 1, max(1, int(round(adapt_ratio * len(eps)))))
    adapt, held = [eps[i] for i in perm[:n_adapt]], [eps[i] for i in perm[n_adapt:]]
    return [Domain(c, [conditioned(e, c) for e in adapt], [conditioned(e, c) for e in held]) for c in conditions]
