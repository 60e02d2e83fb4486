name: aldous-university-library
notes:
  - "A university library floor whose corridor snakes back and forth between the stacks, a
    serpentine of five runs and four corners. C-1 runs east from the entrance (slot 0, a dead
    end by the issue desk) to a corner at its slot 6, where C-2 turns left (north); C-2 runs
    north to a corner at its slot 3, where C-3 turns left (west); C-3 runs west to a corner at
    its slot 6, where C-4 turns right (north); C-4 runs north to a corner at its slot 3, where
    C-5 turns right (east) and runs to a dead end at special collections (slot 5). So walking
    in, the first two corners turn left and the last two right. Partway along C-1, at its slot
    3, the short study corridor C-6 leaves it to the south (on the right going east), a dead
    end after two slots; straight across from its opening, on C-1's north wall, is the
    enquiry desk (O-703). Corners hold no doors; every other slot side is a door."
rooms:
  O-701: office       # issue desk
  B-701: bathroom     # toilets
  R-701: room         # short loan
  O-702: office       # IT help desk
  R-702: room         # stack A
  R-703: room         # stack B
  O-703: office       # enquiry desk
  R-704: room         # stack C
  O-704: office       # subject librarians
  O-705: office
  R-705: room         # print room
  O-706: office       # group study 1
  O-707: office       # group study 2
  O-708: office       # group study 3
  O-709: office       # group study 4
  R-706: room         # silent reading room
  O-710: office
  K-701: kitchen      # staff room
  O-711: office       # cataloguing
  R-707: room         # law library
  O-712: office
  R-708: room         # music library
  O-713: office       # acquisitions
  R-709: room         # map room
  O-714: office       # seminar room 1
  O-715: office       # seminar room 2
  B-702: bathroom
  R-710: room         # periodicals
  R-711: room         # microfilm room
  O-716: office       # head librarian
  O-717: office       # deputy librarian
  R-712: lab          # conservation lab
  O-718: office       # archivist
  R-713: lab          # digitisation lab
  O-719: office
  R-714: room         # rare books
  O-720: office       # reading room 2
  K-702: kitchen      # cafe
  B-703: bathroom
  O-721: office       # seminar room 3
  R-715: room         # special collections
  O-722: office
  O-723: office
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-701, right: B-701}                    # 0: the entrance (dead end)
      - {left: R-701, right: O-702, landmarks: [computer]}
      - {left: R-702, right: R-703, landmarks: [bookshelf]}
      - {left: O-703}                                  # 3: the study corridor's opening on the south
      - {left: R-704, right: O-704}
      - {left: O-705, right: R-705, landmarks: [printer]}
      - {}                                             # 6: corner (C-2 slot 0)
  C-6:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: its opening on C-1 (slot 3)
      - {left: O-706, right: O-707}
      - {left: O-708, right: O-709}                    # 2: dead end
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: corner
      - {left: R-706, right: O-710, landmarks: [lamp]}
      - {left: K-701, right: O-711}
      - {}                                             # 3: corner (C-3 slot 0)
  C-3:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: corner
      - {left: R-707, right: O-712}
      - {left: R-708, right: O-713}
      - {left: R-709, right: O-714, landmarks: [photo]}
      - {left: O-715, right: B-702}
      - {left: R-710, right: R-711}
      - {}                                             # 6: corner (C-4 slot 0)
  C-4:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: corner
      - {left: O-716, right: O-717}
      - {left: R-712, right: O-718}
      - {}                                             # 3: corner (C-5 slot 0)
  C-5:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: corner
      - {left: R-713, right: O-719}
      - {left: R-714, right: O-720, landmarks: [book]}
      - {left: K-702, right: B-703, landmarks: [chair]}
      - {left: O-721, right: O-722}
      - {left: R-715, right: O-723}                    # 5: dead end, special collections
junctions:
  - [C-1@6, C-2@0]
  - [C-2@3, C-3@0]
  - [C-3@6, C-4@0]
  - [C-4@3, C-5@0]
  - [C-1@3, C-6@0]
places:
  issue desk: O-701
  short loan: R-701
  IT help desk: O-702
  stack A: R-702
  stack B: R-703
  enquiry desk: O-703
  stack C: R-704
  subject librarians: O-704
  print room: R-705
  group study 1: O-706
  group study 2: O-707
  group study 3: O-708
  group study 4: O-709
  silent reading room: R-706
  staff room: K-701
  cataloguing: O-711
  law library: R-707
  music library: R-708
  acquisitions: O-713
  map room: R-709
  seminar room 1: O-714
  seminar room 2: O-715
  periodicals: R-710
  microfilm room: R-711
  head librarian: O-716
  deputy librarian: O-717
  conservation lab: R-712
  archivist: O-718
  digitisation lab: R-713
  rare books: R-714
  reading room 2: O-720
  cafe: K-702
  seminar room 3: O-721
  special collections: R-715
