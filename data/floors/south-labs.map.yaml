name: south-labs
notes:
  - "A T over a lobby, with corridor and room names the dataset never has (C-11..C-14, lab-3a,
    WC-1). The stem C-11 runs north from the lobby to the T at its slot 5, where it meets the
    bar C-12 (running east) at C-12's slot 3; C-12's north wall has a door at the T (O-517).
    The lobby joins C-11, C-13 (west) and C-14 (east). Every outer end is a dead end."
rooms:
  lab-3a: lab
  O-502: office
  lab-3b: lab
  O-504: office
  lab-3c: lab
  O-506: office
  O-507: office
  WC-1: bathroom
  O-511: office
  O-510: office
  O-513: office
  O-512: office
  O-515: office
  K-50: kitchen
  O-517: office
  O-519: office
  O-518: office
  O-521: office
  WC-2: bathroom
  R-50: room
  O-522: office
  O-531: office
  O-532: office
  O-533: office
  O-534: office
  R-51: room
  O-536: office
  O-541: office
  O-542: office
  O-543: office
  O-544: office
  O-545: office
  K-51: kitchen
corridors:
  C-11:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the lobby
      - {left: lab-3a, right: O-502}
      - {left: lab-3b, right: O-504, landmarks: [locker]}
      - {left: lab-3c, right: O-506}
      - {left: O-507, right: WC-1}
      - {}                                             # 5: the T
  C-12:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-511, right: O-510}                    # 0: west dead end
      - {left: O-513, right: O-512}
      - {left: O-515, right: K-50, landmarks: [fridge]}
      - {left: O-517}                                  # 3: the T (C-11 opens to the south)
      - {left: O-519, right: O-518}
      - {left: O-521, right: WC-2}
      - {left: R-50, right: O-522}                     # 6: east dead end
  C-13:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the lobby
      - {left: O-531, right: O-532}
      - {left: O-533, right: O-534}
      - {left: R-51, right: O-536}                     # 3: west dead end
  C-14:
    direction: E
    slots:
      - {}                                             # 0: the lobby
      - {left: O-541, right: O-542, landmarks: [sofa]}
      - {left: O-543, right: O-544}
      - {left: O-545, right: K-51}                     # 3: east dead end
junctions:
  - [C-11@5, C-12@3]
halls:
  - [C-11@0, C-13@0, C-14@0]
places:
  reception: O-541
  copy room: O-534
