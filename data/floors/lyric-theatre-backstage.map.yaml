name: lyric-theatre-backstage
notes:
  - "The backstage floor of a theatre: a ring of four corridors round the stage, cut in two by
    a crossover corridor behind it. Anticlockwise, C-1 runs east along the south side from the
    south-west corner (its slot 0) to the south-east corner (slot 8), C-2 north along the east
    side to the north-east corner (slot 4), C-3 west along the north side to the north-west
    corner (slot 8) and C-4 south along the west side back to the south-west corner (slot 4);
    every corner is a left turn going anticlockwise, a right turn going clockwise, and
    anticlockwise the inside of the ring is on the left. The crossover C-5 runs north from
    C-1's slot 4 (a T on the inside wall) to C-3's slot 4 (a T on its inside wall); straight
    across its south end, on C-1's south wall, is the wardrobe (O-702), and across its north
    end, on C-3's north wall, the production manager (O-711). The stage door corridor C-6
    leaves C-1 at its slot 6 to the south (on the right going east) to a dead end at the stage
    door; across its opening, on C-1's north wall, is the stage manager (O-704). The corners
    hold no doors; every other slot side is a door."
rooms:
  R-601: room         # dressing room 1
  R-602: room         # dressing room 2
  R-603: room         # dressing room 3
  B-601: bathroom
  O-701: office       # company manager
  R-604: room         # dressing room 4
  O-702: office       # wardrobe
  R-605: room         # wig room
  O-703: office
  O-704: office       # stage manager
  K-601: kitchen      # green room
  R-606: room         # laundry
  O-705: office
  R-607: room         # rehearsal room 1
  R-608: room         # props store
  O-706: office
  O-707: office
  R-609: room         # rehearsal room 2
  O-708: office       # lighting office
  O-709: office
  R-610: room         # sound room
  B-602: bathroom
  O-710: office
  R-611: room         # scenery workshop
  O-711: office       # production manager
  O-712: office
  R-612: room         # paint shop
  O-713: office
  O-714: office
  K-602: kitchen      # crew kitchen
  R-613: room         # fly floor store
  O-715: office
  R-614: room         # band room
  B-603: bathroom
  O-716: office       # musical director
  O-717: office
  R-615: room         # costume store
  O-718: office
  O-719: office
  O-720: office       # prompt desk office
  O-721: office
  O-722: office
  K-603: kitchen      # tea room
  O-723: office       # stage door keeper
  B-604: bathroom
  O-724: office       # security
  O-725: office       # fire officer
corridors:
  C-1:
    direction: E                                       # left is the north wall (inside)
    slots:
      - {}                                             # 0: the south-west corner
      - {left: R-601, right: R-602}
      - {left: R-603, right: B-601}
      - {left: O-701, right: R-604, landmarks: [sofa]}
      - {right: O-702}                                 # 4: the crossover's opening on the north
      - {left: R-605, right: O-703}
      - {left: O-704}                                  # 6: the stage door corridor's opening on the south
      - {left: K-601, right: R-606}
      - {}                                             # 8: the south-east corner
  C-2:
    direction: N                                       # left is the west wall (inside)
    slots:
      - {}                                             # 0: the south-east corner
      - {left: O-705, right: R-607}
      - {left: R-608, right: O-706, landmarks: [table]}
      - {left: O-707, right: R-609}
      - {}                                             # 4: the north-east corner
  C-3:
    direction: W                                       # left is the south wall (inside)
    slots:
      - {}                                             # 0: the north-east corner
      - {left: O-708, right: O-709}
      - {left: R-610, right: B-602}
      - {left: O-710, right: R-611, landmarks: [clock]}
      - {right: O-711}                                 # 4: the crossover's opening on the south
      - {left: O-712, right: R-612}
      - {left: O-713, right: O-714}
      - {left: K-602, right: R-613}
      - {}                                             # 8: the north-west corner
  C-4:
    direction: S                                       # left is the east wall (inside)
    slots:
      - {}                                             # 0: the north-west corner
      - {left: O-715, right: R-614}
      - {left: B-603, right: O-716}
      - {left: O-717, right: R-615}
      - {}                                             # 4: the south-west corner
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the T on C-1 (slot 4)
      - {left: O-718, right: O-719}
      - {left: O-720, right: O-721, landmarks: [tv]}
      - {left: O-722, right: K-603}
      - {}                                             # 4: the T on C-3 (slot 4)
  C-6:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: its opening on C-1 (slot 6)
      - {left: O-723, right: B-604}
      - {left: O-724, right: O-725}                    # 2: the stage door (dead end)
junctions:
  - [C-1@8, C-2@0]
  - [C-2@4, C-3@0]
  - [C-3@8, C-4@0]
  - [C-4@4, C-1@0]
  - [C-1@4, C-5@0]
  - [C-3@4, C-5@4]
  - [C-1@6, C-6@0]
places:
  dressing room 1: R-601
  dressing room 2: R-602
  dressing room 3: R-603
  company manager: O-701
  dressing room 4: R-604
  wardrobe: O-702
  wig room: R-605
  stage manager: O-704
  green room: K-601
  laundry: R-606
  rehearsal room 1: R-607
  props store: R-608
  rehearsal room 2: R-609
  lighting office: O-708
  sound room: R-610
  scenery workshop: R-611
  production manager: O-711
  paint shop: R-612
  crew kitchen: K-602
  fly floor store: R-613
  band room: R-614
  musical director: O-716
  costume store: R-615
  prompt office: O-720
  tea room: K-603
  stage door: O-723
  security: O-724
  fire officer: O-725
