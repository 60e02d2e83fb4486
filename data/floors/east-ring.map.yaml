name: east-ring
notes:
  - "A ring of four corridors round a courtyard, joined at four corners (slots without doors):
    C-1 runs east along the south, C-2 north along the east, C-3 west along the north, C-4
    south along the west. A short dead-end corridor C-5 leaves C-3 to the north at C-3's
    slot 2, partway along. Inner rooms face the courtyard, outer rooms the street."
rooms:
  O-601: office
  O-602: office
  O-603: office
  O-604: office
  K-60: kitchen
  O-606: office
  O-605: office
  O-608: office
  O-611: office
  O-612: office
  B-60: bathroom
  O-614: office
  O-613: office
  O-616: office
  O-621: office
  O-622: office
  O-623: office
  R-61: room
  O-624: office
  O-625: office
  O-626: office
  O-631: office
  O-632: office
  O-633: office
  R-62: room
  O-641: office
  O-642: office
  B-61: bathroom
  O-644: office
  O-643: office
  R-63: room
corridors:
  C-1:
    direction: E                                       # left is the north (courtyard) wall
    slots:
      - {}                                             # 0: south-west corner
      - {left: O-601, right: O-602}
      - {left: O-603, right: O-604}
      - {left: K-60, right: O-606, landmarks: [tv]}
      - {left: O-605, right: O-608}
      - {}                                             # 5: south-east corner
  C-2:
    direction: N                                       # left is the west (courtyard) wall
    slots:
      - {}                                             # 0: south-east corner
      - {left: O-611, right: O-612}
      - {left: B-60, right: O-614}
      - {left: O-613, right: O-616, landmarks: [vase]}
      - {}                                             # 4: north-east corner
  C-3:
    direction: W                                       # left is the south (courtyard) wall
    slots:
      - {}                                             # 0: north-east corner
      - {left: O-621, right: O-622}
      - {left: O-623}                                  # 2: C-5 opens to the north
      - {left: R-61, right: O-624, landmarks: [bookshelf]}
      - {left: O-625, right: O-626}
      - {}                                             # 5: north-west corner
  C-4:
    direction: S                                       # left is the east (courtyard) wall
    slots:
      - {}                                             # 0: north-west corner
      - {left: O-641, right: O-642}
      - {left: B-61, right: O-644, landmarks: [window]}
      - {left: O-643, right: R-63}
      - {}                                             # 4: south-west corner
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: where it leaves C-3
      - {left: O-631, right: O-632}
      - {left: O-633, right: R-62}                     # 2: north dead end
junctions:
  - [C-1@5, C-2@0]
  - [C-2@4, C-3@0]
  - [C-3@5, C-4@0]
  - [C-4@4, C-1@0]
  - [C-3@2, C-5@0]
