name: halvard-conference-centre
notes:
  - "A conference centre shaped as a trident. The main corridor C-1 runs north from the front
    doors (slot 0, a dead end by registration) to a dead end at the auditorium (slot 8), and
    at its slot 4 it crosses the crossbar: the west arm C-2 and the east arm C-3 both start at
    that crossing and run away from it (C-1 runs through as one corridor, so straight on along
    it is 'cf'; straight across from one arm into the other is 'sp'). The west arm runs west to
    a corner at its slot 3, where the west prong C-4 turns right (north) to a dead end (slot
    4); the east arm runs east to a corner at its slot 3, where the east prong C-5 turns left
    (north) to a dead end (slot 4). So the three prongs all point north, the middle one being
    C-1's north half. The crossing and the corners hold no doors; every other slot side is a
    door."
rooms:
  R-301: room         # registration
  O-301: office       # cloakroom
  O-302: office       # organisers' office
  B-301: bathroom     # toilets
  O-303: office       # press office
  R-302: room         # first aid
  K-301: kitchen      # coffee point
  O-304: office       # business centre
  O-305: office       # speakers' lounge
  R-303: room         # prayer room
  O-306: office       # AV control
  O-307: office
  K-302: kitchen      # catering kitchen
  R-304: room         # green room
  R-305: room         # auditorium
  R-306: room         # exhibition hall
  O-308: office       # Elm room
  O-309: office       # Ash room
  O-310: office       # Birch room
  B-302: bathroom
  O-311: office       # Oak room
  O-312: office       # Maple room
  O-313: office       # breakout 1
  O-314: office       # breakout 2
  O-315: office       # breakout 3
  O-316: office       # breakout 4
  R-307: room         # quiet room
  O-317: office       # venue manager
  O-318: office       # breakout 5
  O-319: office       # breakout 6
  O-320: office       # Willow room
  O-321: office       # Hazel room
  R-308: room         # ballroom
  K-303: kitchen      # banqueting kitchen
  O-322: office       # sales office
  B-303: bathroom
  O-323: office       # interpreters
  O-324: office       # Rowan room
  R-309: room         # seminar room
  O-325: office
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {left: R-301, right: O-301}                    # 0: the front doors (dead end)
      - {left: O-302, right: B-301}
      - {left: O-303, right: R-302, landmarks: [sofa]}
      - {left: K-301, right: O-304}
      - {}                                             # 4: the crossing with the crossbar
      - {left: O-305, right: R-303}
      - {left: O-306, right: O-307, landmarks: [clock]}
      - {left: K-302, right: R-304}
      - {left: R-305, right: R-306}                    # 8: dead end, the auditorium
  C-2:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the crossing
      - {left: O-308, right: O-309}
      - {left: O-310, right: B-302}
      - {}                                             # 3: corner (C-4 slot 0)
  C-4:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: corner
      - {left: O-311, right: O-312}
      - {left: O-313, right: O-314, landmarks: [printer]}
      - {left: O-315, right: O-316}
      - {left: R-307, right: O-317}                    # 4: dead end
  C-3:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the crossing
      - {left: O-318, right: O-319}
      - {left: O-320, right: O-321, landmarks: [window]}
      - {}                                             # 3: corner (C-5 slot 0)
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: corner
      - {left: R-308, right: K-303}
      - {left: O-322, right: B-303}
      - {left: O-323, right: O-324, landmarks: [vase]}
      - {left: R-309, right: O-325}                    # 4: dead end
junctions:
  - [C-1@4, C-2@0, C-3@0]
  - [C-2@3, C-4@0]
  - [C-3@3, C-5@0]
places:
  registration: R-301
  cloakroom: O-301
  organisers' office: O-302
  press office: O-303
  first aid: R-302
  coffee point: K-301
  business centre: O-304
  speakers' lounge: O-305
  prayer room: R-303
  AV control: O-306
  catering kitchen: K-302
  green room: R-304
  auditorium: R-305
  exhibition hall: R-306
  Elm room: O-308
  Ash room: O-309
  Birch room: O-310
  Oak room: O-311
  Maple room: O-312
  breakout 1: O-313
  breakout 2: O-314
  breakout 3: O-315
  breakout 4: O-316
  quiet room: R-307
  venue manager: O-317
  breakout 5: O-318
  breakout 6: O-319
  Willow room: O-320
  Hazel room: O-321
  ballroom: R-308
  banqueting kitchen: K-303
  sales office: O-322
  interpreters: O-323
  Rowan room: O-324
  seminar room: R-309
