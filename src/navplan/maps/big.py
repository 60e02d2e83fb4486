"""Big legitimate layout maps, for measuring how map checking and translation grow with a
map's size (scripts/big_maps.py) and for the tests of the service's memory budget."""
from __future__ import annotations


def big_layout(rooms: int = 5000, per_corridor: int = 100) -> dict:
    """A legitimate layout map of ``rooms`` offices, two doors a slot on a chain of corridors;
    names past the dataset's ranges, so a model's check warns once a name."""
    corridors: dict[str, dict] = {}
    k = c = 0
    while k < rooms:
        c += 1
        slots = []
        for _ in range(per_corridor // 2):
            row = {}
            for side in ("left", "right"):
                if k < rooms:
                    k += 1
                    row[side] = f"O-{k}"
            slots.append(row)
        corridors[f"C-{c}"] = {"slots": slots}
    corridors["C-1"]["direction"] = "E"
    junctions = [[f"C-{i}@end", f"C-{i + 1}@0", "left"] for i in range(1, c)]
    return {"name": "big", "corridors": corridors, "junctions": junctions}


def big_layout_yaml(rooms: int = 5000) -> str:
    """:func:`big_layout` as compact YAML (flow style, ~60 KB for 5,000 rooms)."""
    obj = big_layout(rooms)
    out = [f"name: {obj['name']}", "corridors:"]
    for c, spec in obj["corridors"].items():
        slots = ", ".join("{" + ", ".join(f"{k}: {v}" for k, v in row.items()) + "}"
                          for row in spec["slots"])
        out.append(f"  {c}: {{{'direction: E, ' if 'direction' in spec else ''}slots: [{slots}]}}")
    out.append("junctions:")
    out += [f"  - [{a}, {b}, {t}]" for a, b, t in obj["junctions"]]
    return "\n".join(out) + "\n"
