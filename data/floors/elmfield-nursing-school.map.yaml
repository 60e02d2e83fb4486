name: elmfield-nursing-school
notes:
  - "A nursing school shaped as a cross with a bar on top. The entrance corridor C-1 runs
    north from the main doors (slot 0, a dead end by reception) to a four-way crossing at its
    slot 4, where four corridors end: straight on north is C-2 ('sp', as is straight across
    between the west arm C-3 and the east arm C-4), C-3 runs west to a dead end and C-4 east to
    a dead end. C-2 runs north from the crossing to the skills foyer, a hall at its slot 4, with
    no way straight on: out of it the labs corridor C-5 runs west and the practice corridor C-6
    east, both to dead ends. The crossing and the foyer hold no doors; every other slot side is
    a door. Labs are R- rooms of kind lab."
rooms:
  R-601: room         # reception
  O-701: office       # admissions
  B-601: bathroom
  O-702: office
  R-602: room         # library
  O-703: office
  O-704: office
  K-601: kitchen      # the cafe
  R-603: room         # lecture theatre 1
  O-705: office
  R-604: room         # lecture theatre 2
  O-706: office
  O-707: office
  B-602: bathroom
  O-708: office
  O-709: office
  R-605: room         # seminar room A
  R-606: room         # seminar room B
  O-710: office       # the dean
  O-711: office
  O-712: office
  R-607: room         # IT room
  O-713: office
  O-714: office
  K-602: kitchen      # staff kitchen
  O-715: office
  B-603: bathroom
  O-716: office
  R-608: lab          # simulation ward
  R-609: lab          # clinical skills lab
  O-717: office
  R-610: lab          # anatomy lab
  O-718: office
  B-604: bathroom
  R-611: room         # community care flat
  O-719: office
  R-612: lab          # pharmacology lab
  O-720: office
  O-721: office
  R-613: room         # changing room
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {left: R-601, right: O-701, landmarks: [sofa]} # 0: the main doors (dead end)
      - {left: B-601, right: O-702}
      - {left: R-602, right: O-703, landmarks: [bookshelf]}
      - {left: O-704, right: K-601}
      - {}                                             # 4: the crossing
  C-3:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the crossing
      - {left: R-603, right: O-705}
      - {left: R-604, right: O-706}
      - {left: O-707, right: B-602}                    # 3: west dead end
  C-4:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the crossing
      - {left: O-708, right: O-709}
      - {left: R-605, right: R-606, landmarks: [clock]}
      - {left: O-710, right: O-711}
      - {left: O-712, right: R-607}                    # 4: east dead end
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the crossing
      - {left: O-713, right: O-714}
      - {left: K-602, right: O-715, landmarks: [printer]}
      - {left: B-603, right: O-716}
      - {}                                             # 4: the skills foyer
  C-5:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the skills foyer
      - {left: R-608, right: R-609}
      - {left: O-717, right: R-610, landmarks: [bed]}
      - {left: O-718, right: B-604}                    # 3: west dead end
  C-6:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the skills foyer
      - {left: R-611, right: O-719}
      - {left: R-612, right: O-720, landmarks: [sink]}
      - {left: O-721, right: R-613}                    # 3: east dead end
junctions:
  - [C-1@4, C-2@0, C-3@0, C-4@0]
halls:
  - [C-2@4, C-5@0, C-6@0]
places:
  reception: R-601
  admissions: O-701
  library: R-602
  cafe: K-601
  lecture theatre 1: R-603
  lecture theatre 2: R-604
  seminar room A: R-605
  seminar room B: R-606
  dean: O-710
  IT room: R-607
  staff kitchen: K-602
  simulation ward: R-608
  clinical skills lab: R-609
  anatomy lab: R-610
  community care flat: R-611
  pharmacology lab: R-612
  changing room: R-613
