name: twin-halls
notes:
  - "Two pairs of parallel corridors joined by two halls (lobbies) and a connector. South:
    C-1 (west part) and C-4 (east part) both run east and meet at the south hall, where the
    connector C-3 leaves north. North: C-3 ends at the north hall, where C-2 leaves to the west
    and C-5 to the east. Every outer end is a dead end. Hall slots hold no doors."
rooms:
  O-201: office
  O-202: office
  O-203: office
  O-204: office
  K-20: kitchen
  O-206: office
  O-205: office
  B-20: bathroom
  O-207: office
  O-208: office
  O-209: office
  O-210: office
  O-211: office
  O-212: office
  R-21: room
  O-214: office
  O-215: office
  O-216: office
  B-21: bathroom
  O-218: office
  O-221: office
  O-222: office
  O-223: office
  O-224: office
  lab-2a: lab
  O-226: office
  O-227: office
  K-21: kitchen
  O-231: office
  O-232: office
  O-233: office
  O-234: office
  R-23: room
  O-236: office
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-201, right: O-202}                    # 0: west dead end
      - {left: O-203, right: O-204}
      - {left: K-20, right: O-206}
      - {left: O-205, right: B-20, landmarks: [vase]}
      - {}                                             # 4: the south hall
  C-4:
    direction: E
    slots:
      - {}                                             # 0: the south hall
      - {left: O-207, right: O-208}
      - {left: O-209, right: O-210, landmarks: [tv]}
      - {left: O-211, right: O-212}
      - {left: R-21, right: O-214}                     # 4: east dead end
  C-3:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the south hall
      - {left: O-215, right: O-216}
      - {left: B-21, right: O-218}
      - {}                                             # 3: the north hall
  C-2:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the north hall
      - {left: O-221, right: O-222}
      - {left: O-223, right: O-224, landmarks: [bookshelf]}
      - {left: lab-2a, right: O-226}
      - {left: O-227, right: K-21}                     # 4: west dead end
  C-5:
    direction: E
    slots:
      - {}                                             # 0: the north hall
      - {left: O-231, right: O-232}
      - {left: O-233, right: O-234}
      - {left: R-23, right: O-236}                     # 3: east dead end
halls:
  - [C-1@4, C-4@0, C-3@0]
  - [C-3@3, C-2@0, C-5@0]
