"""The document every map format reads into and writes from: :class:`MapDoc`."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .graph import Map, Triplet
from .layoutdoc import LayoutDoc
from ..core.domain import KINDS, node_kind
from ..core.errors import NavplanError


@dataclass
class MapDoc:
    """A map file's content, whatever its format: declared nodes (with kinds, isolated ones
    included) and edges, and for a map with geometry its layout document (then the edges are
    the layout's position graph). What the checks report on and the writers write;
    :meth:`to_map` is the :class:`Map` the model reads, made once."""
    name: str = ""
    nodes: dict[str, str] = field(default_factory=dict)        # id -> kind, in file order
    edges: list[Triplet] = field(default_factory=list)
    layout: LayoutDoc | None = None    # for maps with geometry (then edges derive)
    # where each node is declared in the document it was read from (its index under 'nodes'),
    # for the locations of problems about it; empty for a document not read from one
    node_index: dict[str, int] = field(default_factory=dict, repr=False, compare=False)
    # the Map of these edges, made once (by the check that read them, or by to_map)
    _map: Map | None = field(default=None, repr=False, compare=False)
    # a building of several storeys (maps.building.Building): its storeys' documents hold the
    # maps, and this document has no edges of its own
    building: Any = field(default=None, repr=False, compare=False)

    def to_map(self) -> Map:
        """The map the model reads: made once per document (the edges are not changed after
        a document is read), carrying the layout document where there is one. A building of
        one storey is that storey's map; one of several has no single map (NavplanError)."""
        if self.building is not None:
            storeys = list(self.building.storeys.values())
            if len(storeys) == 1:
                return storeys[0].map
            raise NavplanError(f"map {self.name or '?'} is a building of {len(storeys)} storeys "
                               f"({self.building.describe_storeys()}): `navplan route`, "
                               "`navplan translate` and `map check` read it; this command "
                               "reads a map of one storey")
        if self._map is None:
            self._map = Map(list(self.edges), name=self.name)
        self._map.layout = self.layout
        if self.layout is None:     # a graph document's kinds (Q-7: kitchen) ride with its map
            self._map.kinds = {n: k for n, k in self.nodes.items() if k in KINDS}
        return self._map

    def name_if_unnamed(self, name: str) -> "MapDoc":
        """Give a document without a name ``name`` (its file's), and so its layout and its map:
        the one place a document read from a file or an upload gets its name."""
        if not self.name:
            self.name = name
            if self.building is not None:
                self.building.name = name
            if self.layout is not None:
                self.layout.layout.name = name
            if self._map is not None:
                self._map.name = name
        return self

    @classmethod
    def from_layout(cls, ldoc: LayoutDoc, m: Map | None = None) -> "MapDoc":
        """The document of a layout map; ``m``: its position graph where the check that read
        it has made it already (format_layout.check_layout_doc)."""
        m = ldoc.to_map() if m is None else m
        nodes = dict(ldoc.kinds)
        nodes.update({n: "corridor" for n in m.nodes if n not in nodes})
        return cls(ldoc.name, nodes, list(m.triplets), ldoc, _map=m)

    def to_obj(self) -> dict:
        return {"name": self.name,
                "nodes": [{"id": n, "kind": k} for n, k in self.nodes.items()],
                "edges": [{"from": t.src, "behavior": t.behavior, "to": t.dst,
                           **({"landmarks": list(t.attributes)} if t.attributes else {})}
                          for t in self.edges]}

    @classmethod
    def from_map(cls, m: Map) -> "MapDoc":
        kinds = getattr(m, "kinds", None) or {}
        return cls(m.name, {n: kinds.get(n) or node_kind(n) for n in m.nodes}, list(m.triplets),
                   _map=m)
