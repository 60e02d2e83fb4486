name: merrow-shopping-centre
notes:
  - "A shopping centre: one mall threaded through three courts (open halls) in a row, each
    court with a short arm of its own. The mall runs east: C-1 from the west entrance (slot 0,
    a dead end at the glass doors) to the West Court, a hall at its slot 4; C-2 on east from
    the West Court to the Central Court (its slot 5); C-4 on east from the Central Court to the
    East Court (its slot 4), where the mall ends (the East Court's east and north sides are
    walls). Out of the West Court the cinema arm C-3 runs north to a dead end (slot 3); out of
    the Central Court the services arm C-5 runs south to a dead end (slot 3); out of the East
    Court the food arm C-6 runs south to a dead end (slot 3). So walking east, the first arm is
    on the left and the other two on the right. Courts hold no doors; every other slot side is
    a door (shop units are offices and rooms)."
rooms:
  O-201: office       # unit 1
  O-202: office       # unit 2
  O-203: office       # unit 3, the phone shop
  O-204: office       # unit 4
  R-201: room         # pharmacy
  O-205: office       # unit 6
  R-202: room         # bank
  O-206: office       # unit 8
  O-207: office       # unit 9, the shoe shop
  O-208: office       # unit 10
  O-209: office       # unit 11, the bookshop
  O-210: office       # unit 12
  R-203: room         # opticians
  O-211: office       # unit 14
  O-212: office       # unit 15, the toy shop
  O-213: office       # unit 16
  R-204: room         # cinema box office
  R-205: room         # screen 1
  O-214: office       # unit 19, the games shop
  R-206: room         # bowling alley
  R-207: room         # screen 2
  K-201: kitchen      # the ice cream parlour
  O-215: office       # unit 20
  O-216: office       # unit 21, the jeweller
  R-208: room         # department store
  O-217: office       # unit 23
  O-218: office       # unit 24, the electronics shop
  O-219: office       # unit 25
  R-209: room         # customer services
  O-220: office       # centre management
  B-201: bathroom     # toilets
  R-210: room         # first aid
  B-202: bathroom     # baby change
  O-221: office       # security
  K-202: kitchen      # noodle bar
  K-203: kitchen      # burger bar
  R-211: room         # the play area
  K-204: kitchen      # coffee shop
  O-222: office       # unit 30
  B-203: bathroom
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-201, right: O-202}                    # 0: the west entrance (dead end)
      - {left: O-203, right: O-204, landmarks: [tv]}
      - {left: R-201, right: O-205}
      - {left: R-202, right: O-206}
      - {}                                             # 4: the West Court (a hall)
  C-2:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the West Court
      - {left: O-207, right: O-208, landmarks: [shoes]}
      - {left: O-209, right: O-210, landmarks: [book]}
      - {left: R-203, right: O-211}
      - {left: O-212, right: O-213}
      - {}                                             # 5: the Central Court (a hall)
  C-3:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the West Court
      - {left: R-204, right: O-214}
      - {left: R-205, right: R-206}
      - {left: R-207, right: K-201}                    # 3: dead end
  C-4:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the Central Court
      - {left: O-215, right: O-216, landmarks: [clock]}
      - {left: R-208, right: O-217}
      - {left: O-218, right: O-219, landmarks: [computer]}
      - {}                                             # 4: the East Court (a hall), the mall's end
  C-5:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the Central Court
      - {left: R-209, right: O-220}
      - {left: B-201, right: R-210}
      - {left: B-202, right: O-221}                    # 3: dead end
  C-6:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the East Court
      - {left: K-202, right: K-203, landmarks: [table]}
      - {left: R-211, right: K-204, landmarks: [sofa]}
      - {left: O-222, right: B-203}                    # 3: dead end
halls:
  - [C-1@4, C-2@0, C-3@0]
  - [C-2@5, C-4@0, C-5@0]
  - [C-4@4, C-6@0]
places:
  unit 1: O-201
  unit 2: O-202
  phone shop: O-203
  unit 4: O-204
  pharmacy: R-201
  unit 6: O-205
  bank: R-202
  unit 8: O-206
  shoe shop: O-207
  unit 10: O-208
  bookshop: O-209
  unit 12: O-210
  opticians: R-203
  unit 14: O-211
  toy shop: O-212
  unit 16: O-213
  box office: R-204
  screen 1: R-205
  games shop: O-214
  bowling alley: R-206
  screen 2: R-207
  ice cream parlour: K-201
  unit 20: O-215
  jeweller: O-216
  department store: R-208
  unit 23: O-217
  electronics shop: O-218
  unit 25: O-219
  customer services: R-209
  centre management: O-220
  toilets: B-201
  first aid: R-210
  baby change: B-202
  security: O-221
  noodle bar: K-202
  burger bar: K-203
  play area: R-211
  coffee shop: K-204
  unit 30: O-222
