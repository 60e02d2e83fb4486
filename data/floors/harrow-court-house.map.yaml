name: harrow-court-house
notes:
  - "A court house whose public corridor is a Z. The entrance corridor C-1 runs east from the
    public entrance (slot 0, a dead end by security) to a corner at its slot 5, where C-2 turns
    left (north); C-2 runs north to a second corner at its slot 5, where C-3 turns right (east)
    and runs on to a dead end by the court manager (slot 5). So walking in, the first corner is
    a left turn and the second a right turn; walking out, the other way round. Partway along
    C-2, at its slot 2, the custody corridor C-4 leaves it to the west (a dead end: the
    consultation rooms and the cells office); straight across from its opening, on C-2's east
    wall, is the ushers' office (O-307). The corners hold no doors; every other slot side is a
    door."
rooms:
  O-301: office       # enquiries desk
  R-201: room         # security
  B-201: bathroom     # public toilets
  O-302: office       # victim support
  R-202: room         # court 1
  R-203: room         # witness room
  K-201: kitchen      # the cafe
  O-303: office
  R-204: room         # court 2
  O-304: office       # probation service
  O-305: office
  O-306: office       # legal advisers
  O-307: office       # ushers' office
  R-205: room         # court 3
  O-308: office       # clerk's office
  R-206: room         # jury room
  B-202: bathroom
  O-309: office       # Judge Okafor
  O-310: office
  R-207: room         # robing room
  K-202: kitchen      # staff kitchen
  O-311: office
  O-312: office
  R-208: room         # law library
  O-313: office
  O-314: office       # court manager
  R-209: room         # magistrates' retiring room
  R-210: room         # consultation room 1
  R-211: room         # consultation room 2
  B-203: bathroom
  O-315: office       # cells office
  R-212: room         # custody suite
  O-316: office
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-301, right: R-201, landmarks: [table]} # 0: the public entrance (dead end)
      - {left: B-201, right: O-302}
      - {left: R-202, right: R-203}
      - {left: K-201, right: O-303, landmarks: [clock]}
      - {left: R-204, right: O-304}
      - {}                                             # 5: the first corner (C-2 slot 0)
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the first corner
      - {left: O-305, right: O-306}
      - {right: O-307}                                 # 2: the custody corridor's opening on the west
      - {left: R-205, right: O-308, landmarks: [photo]}
      - {left: R-206, right: B-202}
      - {}                                             # 5: the second corner (C-3 slot 0)
  C-3:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the second corner
      - {left: O-309, right: O-310}
      - {left: R-207, right: K-202}
      - {left: O-311, right: O-312, landmarks: [printer]}
      - {left: R-208, right: O-313}
      - {left: O-314, right: R-209}                    # 5: east dead end
  C-4:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: its opening on C-2 (slot 2)
      - {left: R-210, right: R-211}
      - {left: B-203, right: O-315}
      - {left: R-212, right: O-316}                    # 3: west dead end
junctions:
  - [C-1@5, C-2@0]
  - [C-2@5, C-3@0]
  - [C-2@2, C-4@0]
places:
  enquiries: O-301
  security: R-201
  victim support: O-302
  court 1: R-202
  witness room: R-203
  cafe: K-201
  court 2: R-204
  probation: O-304
  legal advisers: O-306
  ushers: O-307
  court 3: R-205
  clerk's office: O-308
  jury room: R-206
  Judge Okafor: O-309
  robing room: R-207
  staff kitchen: K-202
  law library: R-208
  court manager: O-314
  magistrates' retiring room: R-209
  consultation room 1: R-210
  consultation room 2: R-211
  cells office: O-315
  custody suite: R-212
