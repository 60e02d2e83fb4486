"""The drawing room: where every node stands (coords.py, the one coordinate function), layout
maps drawn to scale (floorplan.py) and the pictures of `navplan show` (show.py). The interfaces
use it; it imports none of them. matplotlib is imported only where a picture is drawn."""
