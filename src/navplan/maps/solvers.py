"""The two small solvers :func:`~navplan.maps.layout.reconstruct` rebuilds a layout with: GF(2)
elimination for the signs (which way a run goes, which side a door is on) and union-find with
offsets for the slots along a corridor."""
from __future__ import annotations


class GF2:
    """Incremental Gaussian elimination over GF(2); rows are int bitmasks plus a constant bit."""

    def __init__(self):
        self.rows: dict[int, tuple[int, int]] = {}     # pivot bit -> (mask, const)

    def reduce(self, mask: int, const: int) -> tuple[int, int]:
        while mask:
            top = mask.bit_length() - 1
            row = self.rows.get(top)
            if row is None:
                break
            mask ^= row[0]
            const ^= row[1]
        return mask, const

    def add(self, mask: int, const: int) -> bool | None:
        """True: new information; None: already implied; False: contradicts the span."""
        mask, const = self.reduce(mask, const)
        if not mask:
            return None if const == 0 else False
        self.rows[mask.bit_length() - 1] = (mask, const)
        return True

    def value(self, var: int) -> int | None:
        """The variable's value if the equations so far determine it, else None. The rows are in
        echelon form (distinct top bits), so e_var is in their span iff reducing it top bit by
        top bit ends at zero; the constants picked up on the way are its value."""
        mask, const = self.reduce(1 << var, 0)
        return const if mask == 0 else None


class UnionFind:
    """Union-find with offsets: pos(x) = pos(root) + offset(x)."""

    def __init__(self):
        self.parent: dict = {}
        self.offset: dict = {}

    def find(self, x):
        if x not in self.parent:
            self.parent[x], self.offset[x] = x, 0
            return x, 0
        path = []
        while self.parent[x] != x:
            path.append(x)
            x = self.parent[x]
        root, acc = x, 0
        for y in reversed(path):           # compress: offsets relative to the root
            acc += self.offset[y]
            self.offset[y] = acc
            self.parent[y] = root
        return root, (self.offset[path[0]] if path else 0)

    def union(self, a, b, delta) -> bool | None:
        """Record pos(b) - pos(a) = delta. None: implied; False: contradicts; True: merged."""
        ra, oa = self.find(a)
        rb, ob = self.find(b)
        if ra == rb:
            return None if ob - oa == delta else False
        self.parent[rb] = ra
        self.offset[rb] = oa + delta - ob
        return True
