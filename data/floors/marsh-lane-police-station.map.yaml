name: marsh-lane-police-station
notes:
  - "A police station whose corridor is a square spiral. The public corridor C-1 runs east
    from the front counter (slot 0, a dead end by the public entrance) to a corner at its slot
    6, where C-2 turns left (north); C-2 runs north to a corner at its slot 5, where C-3 turns
    left (west); C-3 runs west to a corner at its slot 5, where C-4 turns left (south) and runs
    to a dead end inside the spiral at its slot 3 (the control room and the superintendent).
    So walking in every corner is a left turn, walking out every corner is a right turn, and
    the inside of the spiral is always on the left going in. Partway along C-3, at its slot 2,
    the cell corridor C-5 leaves it to the north (on the right going in) to a dead end at the
    cells office; straight across from its opening, on C-3's south wall, is the custody desk
    (R-308). The corners hold no doors; every other slot side is a door."
rooms:
  O-401: office       # front counter
  R-301: room         # public waiting room
  B-301: bathroom     # public toilets
  O-402: office       # enquiries
  R-302: room         # interview room 1
  R-303: room         # interview room 2
  K-301: kitchen      # canteen
  O-403: office
  O-404: office       # CID office
  R-304: room         # briefing room
  O-405: office
  O-406: office
  O-407: office       # duty sergeant
  O-408: office
  R-305: room         # locker room
  R-306: room         # gym
  O-409: office
  B-302: bathroom     # showers
  O-410: office       # the inspector
  R-307: room         # radio room
  O-411: office
  O-412: office
  R-308: room         # custody desk
  O-413: office       # detective inspector
  O-414: office
  K-302: kitchen      # staff kitchen
  R-309: room         # property store
  O-415: office
  O-416: office
  R-310: room         # evidence room
  O-417: office
  O-418: office       # superintendent
  R-311: room         # control room
  R-312: room         # cell 1
  R-313: room         # cell 2
  R-314: room         # cell 3
  B-303: bathroom
  O-419: office       # cells office
  R-315: room         # medical room
corridors:
  C-1:
    direction: E                                       # left is the north wall (inside)
    slots:
      - {left: O-401, right: R-301}                    # 0: the public entrance (dead end)
      - {left: B-301, right: O-402}
      - {left: R-302, right: R-303}
      - {left: K-301, right: O-403, landmarks: [clock]}
      - {left: O-404, right: R-304}
      - {left: O-405, right: O-406}
      - {}                                             # 6: the first corner (C-2 slot 0)
  C-2:
    direction: N                                       # left is the west wall (inside)
    slots:
      - {}                                             # 0: the first corner
      - {left: O-407, right: O-408}
      - {left: R-305, right: R-306, landmarks: [locker]}
      - {left: O-409, right: B-302}
      - {left: O-410, right: R-307}
      - {}                                             # 5: the second corner (C-3 slot 0)
  C-3:
    direction: W                                       # left is the south wall (inside)
    slots:
      - {}                                             # 0: the second corner
      - {left: O-411, right: O-412}
      - {left: R-308}                                  # 2: the cell corridor's opening on the north
      - {left: O-413, right: O-414, landmarks: [printer]}
      - {left: K-302, right: R-309}
      - {}                                             # 5: the third corner (C-4 slot 0)
  C-4:
    direction: S                                       # left is the east wall (inside)
    slots:
      - {}                                             # 0: the third corner
      - {left: O-415, right: O-416}
      - {left: R-310, right: O-417}
      - {left: O-418, right: R-311}                    # 3: dead end inside the spiral
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: its opening on C-3 (slot 2)
      - {left: R-312, right: R-313}
      - {left: R-314, right: B-303, landmarks: [sink]}
      - {left: O-419, right: R-315}                    # 3: north dead end
junctions:
  - [C-1@6, C-2@0]
  - [C-2@5, C-3@0]
  - [C-3@5, C-4@0]
  - [C-3@2, C-5@0]
places:
  front counter: O-401
  waiting room: R-301
  enquiries: O-402
  interview room 1: R-302
  interview room 2: R-303
  canteen: K-301
  CID: O-404
  briefing room: R-304
  duty sergeant: O-407
  locker room: R-305
  gym: R-306
  showers: B-302
  inspector: O-410
  radio room: R-307
  custody desk: R-308
  detective inspector: O-413
  staff kitchen: K-302
  property store: R-309
  evidence room: R-310
  superintendent: O-418
  control room: R-311
  cell 1: R-312
  cell 2: R-313
  cell 3: R-314
  cells office: O-419
  medical room: R-315
