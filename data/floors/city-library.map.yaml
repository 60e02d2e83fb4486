name: city-library
notes:
  - "A public library floor. One long corridor C-1 runs north from the entrance (slot 0, by
    reception) to a dead end at slot 9. Three dead-end side corridors leave it partway along:
    C-2 to the east at slot 2, C-3 to the west at slot 5, C-4 to the east at slot 7, so going
    north the corridors on the right are C-2 then C-4 and the one on the left is C-3. Every door
    is on the map: a slot side without a door is a side corridor's opening."
rooms:
  R-90: room          # cloakroom
  O-801: office       # reception desk office
  B-80: bathroom      # toilets
  O-802: office
  O-803: office
  O-804: office
  R-91: room          # children's library
  K-80: kitchen       # staff kitchen
  O-805: office
  O-806: office
  O-807: office
  R-92: room          # study room
  O-808: office
  R-93: room          # periodicals
  O-809: office       # head librarian
  O-810: office
  O-811: office
  R-94: room          # archive
  O-812: office
  O-813: office
  R-95: room          # reading room
  O-814: office
  O-815: office
  R-96: room          # stores
  B-81: bathroom
  O-816: office
  O-817: office
  O-818: office
  O-819: office
  R-97: lab           # media lab
  O-820: office
  O-821: office
  R-98: room          # quiet room
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {left: R-90, right: O-801, landmarks: [sofa]}    # 0: south end, the entrance
      - {left: B-80, right: O-802}
      - {left: O-803}                                  # 2: C-2 opens to the east
      - {left: O-804, right: R-91, landmarks: [bookshelf]}
      - {left: K-80, right: O-805, landmarks: [printer]}
      - {right: O-806}                                 # 5: C-3 opens to the west
      - {left: O-807, right: R-92, landmarks: [clock]}
      - {left: O-808}                                  # 7: C-4 opens to the east
      - {left: R-93, right: O-809, landmarks: [window]}
      - {left: O-810, right: O-811}                    # 9: north dead end
  C-2:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: R-94, right: O-812}
      - {left: O-813, right: R-95}                     # 2: east dead end
  C-3:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: O-814, right: O-815}
      - {left: R-96, right: B-81}
      - {left: O-816, right: O-817}                    # 3: west dead end
  C-4:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: O-818, right: O-819}
      - {left: R-97, right: O-820, landmarks: [computer]}
      - {left: O-821, right: R-98}                     # 3: east dead end
junctions:
  - [C-1@2, C-2@0, right]
  - [C-1@5, C-3@0, left]
  - [C-1@7, C-4@0, right]
places:
  reception: O-801
  cloakroom: R-90
  children's library: R-91
  study room: R-92
  periodicals: R-93
  head librarian: O-809
  archive: R-94
  reading room: R-95
  stores: R-96
  media lab: R-97
  quiet room: R-98
  printer: C-1@4
