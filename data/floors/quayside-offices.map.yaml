name: quayside-offices
notes:
  - "An office floor shaped as an L, with a dead-end stub. C-1 runs west from the lifts (slot
    0, by reception) to the corner at slot 7, where C-2 turns south (a left turn) to a dead
    end. The stub C-3 leaves C-1 to the south at slot 4, partway along, and ends after two
    slots; across from its opening, on C-1's north wall, is O-868. The corner holds no door
    (its north wall is blank)."
rooms:
  O-861: office       # reception
  O-862: office
  O-863: office
  O-864: office
  K-82: kitchen
  O-865: office
  O-866: office       # HR
  O-867: office
  O-868: office
  O-869: office       # finance
  R-121: room         # meeting room
  O-870: office       # IT support
  O-871: office
  O-872: office
  O-873: office
  B-84: bathroom
  B-85: bathroom
  O-874: office
  R-122: room         # boardroom
  O-875: office
  O-876: office
  R-123: room         # stores
  O-877: office       # director
  O-878: office
  R-124: room         # printer room
  O-879: office
  O-880: office
corridors:
  C-1:
    direction: W                                       # left is the south wall
    slots:
      - {left: O-861, right: O-862, landmarks: [sofa]}   # 0: east end, by the lifts
      - {left: O-863, right: O-864}
      - {left: K-82, right: O-865, landmarks: [photo]}
      - {left: O-866, right: O-867}
      - {right: O-868}                                 # 4: the stub C-3 opens to the south
      - {left: O-869, right: R-121, landmarks: [printer]}
      - {left: O-870, right: O-871}
      - {}                                             # 7: the corner (C-2 opens south)
  C-2:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the corner
      - {left: O-872, right: O-873}
      - {left: B-84, right: B-85}
      - {left: O-874, right: R-122, landmarks: [window]}
      - {left: O-875, right: O-876}
      - {left: R-123, right: O-877}                    # 5: south dead end
  C-3:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: O-878, right: R-124}
      - {left: O-879, right: O-880}                    # 2: south dead end
junctions:
  - [C-1@4, C-3@0, left]
  - [C-1@7, C-2@0, left]
places:
  reception: O-861
  hr: O-866
  finance: O-869
  meeting room: R-121
  it support: O-870
  boardroom: R-122
  stores: R-123
  director: O-877
  printer room: R-124
