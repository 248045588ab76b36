"""Bounds on the environments' sizes, checked before anything is allocated."""

from __future__ import annotations

from .errors import EnvConfigError

#: Padded node count of one DijkstraExpansion-v0: the 64 x 1000 benchmark mesh has 64 002 nodes.
MAX_CAPACITY = 1_000_000
#: Bytes per padded node: observation (distance 4, settled/frontier/node_mask/action_mask 4,
#: position 12, layer 4) and episode state (dist 8, pred 8, frontier/settled 2, improved 8), twice
#: (the state and the fresh observation copies).
BYTES_PER_NODE = 2 * (24 + 26)


def check_capacity(capacity: int) -> None:
    if capacity > MAX_CAPACITY:
        raise EnvConfigError(f"capacity {capacity:,} nodes would need about {capacity * BYTES_PER_NODE / 2**20:.0f} MiB "
                             f"per environment; the limit is {MAX_CAPACITY:,} nodes")
