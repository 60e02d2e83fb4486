"""Maps stage: topological maps and everything about them, before any dataset or model.

graph.py (Map, walks, the ``.graph`` line format), layout.py (corridor geometry rebuilt from
plans, position graphs), rebuild.py (which plans build which example's graph), usermap.py (layout
maps written by people), mapfile.py (map files: the one registry of formats, graph documents),
routegraph.py (Nav2 Route Server graphs), poses.py (where a node stands, in metres),
problems.py (the located problems every map check reports). See docs/architecture.md."""
