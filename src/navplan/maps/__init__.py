"""Maps stage: topological maps and everything about them, before any dataset or model.

The map: graph.py (Map, walks, the ``.graph`` line), position.py (a corridor position's name),
layout.py (corridor geometry rebuilt from plans, position graphs; its solvers in solvers.py),
rebuild.py (which plans build which example's graph), frame.py + poses.py (where a node stands,
in metres), route.py (the shortest plan to a named place).

Map files: mapfile.py (the one registry of formats and the front door: load_map, check_map,
save_map), one module a format: format_layout.py + format_layout_write.py (layout maps written
by people), format_nodes_edges.py (bare graphs), format_graph_line.py (``.graph`` files),
format_route_server.py + format_route_server_plain.py (Nav2 Route Server GeoJSON); what they
share: mapdoc.py (MapDoc), layoutdoc.py (LayoutDoc and its graph), yaml_loader.py (the hardened
JSON and YAML loader), problems.py (the located problems every check reports), confusables.py
(ids that look alike). See docs/architecture.md."""
