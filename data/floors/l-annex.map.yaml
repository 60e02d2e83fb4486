name: l-annex
notes:
  - "An L: C-1 runs north from a dead end to the corner at its slot 6, where C-2 turns east to
    another dead end. At the corner C-1's west wall has no door (its east side is the opening to
    C-2); C-2's first slot has a door on its north wall (O-319), just round the corner."
rooms:
  R-30: room
  R-31: room
  O-301: office
  O-302: office
  O-303: office
  B-30: bathroom
  O-305: office
  O-304: office
  K-30: kitchen
  O-306: office
  O-307: office
  O-308: office
  O-319: office
  O-311: office
  O-310: office
  O-313: office
  R-32: room
  O-315: office
  O-314: office
  O-317: office
  O-316: office
  R-33: room
  O-318: office
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {left: R-30, right: R-31}                      # 0: south dead end
      - {left: O-301, right: O-302}
      - {left: O-303, right: B-30}
      - {left: O-305, right: O-304, landmarks: [fridge]}
      - {left: K-30, right: O-306}
      - {left: O-307, right: O-308}
      - {}                                             # 6: the corner
  C-2:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-319}                                  # 0: the corner
      - {left: O-311, right: O-310}
      - {left: O-313, right: R-32, landmarks: [printer]}
      - {left: O-315, right: O-314}
      - {left: O-317, right: O-316}
      - {left: R-33, right: O-318, landmarks: [window]}  # 5: east dead end
junctions:
  - [C-1@6, C-2@0, right]
places:
  printer room: R-32
