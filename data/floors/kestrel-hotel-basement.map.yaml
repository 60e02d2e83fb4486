name: kestrel-hotel-basement
notes:
  - "The basement (back of house) of the Kestrel Hotel: one service corridor that steps down
    like a staircase, four straight runs joined by three corners of alternating hands, and a
    dead-end stub. C-1 runs east from the staff entrance (slot 0, a dead end by security) to a
    corner at its slot 5, where C-2 turns right (south); C-2 runs south to a corner at its slot
    4, where C-3 turns left (east); C-3 runs east to a corner at its slot 6, where C-4 turns
    right (south) and runs to a dead end at the goods inward door (slot 4). Partway along C-3,
    at its slot 3, the accounts stub C-5 leaves it to the north (on the left going east), a
    dead end after two slots; straight across from its opening, on C-3's south wall, is the
    print room (R-911). Corners hold no doors; every other slot side is a door."
rooms:
  O-901: office       # security
  O-902: office       # time office
  R-901: room         # men's locker room
  R-902: room         # women's locker room
  B-901: bathroom     # staff toilets
  O-903: office       # HR
  K-901: kitchen      # staff canteen
  R-903: room         # uniform room
  O-904: office       # duty manager
  R-904: room         # training room
  R-905: room         # laundry
  O-905: office       # housekeeping
  R-906: room         # linen store
  B-902: bathroom     # staff showers
  O-906: office       # head housekeeper
  R-907: room         # sewing room
  R-908: room         # boiler room
  O-907: office       # chief engineer
  R-909: room         # maintenance workshop
  O-908: office       # IT
  R-911: room         # print room
  K-902: kitchen      # pastry kitchen
  O-909: office       # head chef
  R-910: room         # dry store
  K-903: kitchen      # butchery
  R-912: room         # cold store
  O-910: office       # purchasing
  R-913: room         # wine cellar
  O-911: office       # receiving office
  B-903: bathroom     # drivers' toilet
  R-914: room         # waste room
  O-912: office       # goods inward
  O-913: office
  O-914: office       # accounts
  O-915: office       # payroll
  O-916: office
  B-904: bathroom
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-901, right: O-902, landmarks: [clock]}   # 0: the staff entrance (dead end)
      - {left: R-901, right: R-902, landmarks: [locker]}
      - {left: B-901, right: O-903}
      - {left: K-901, right: R-903}
      - {left: O-904, right: R-904}
      - {}                                             # 5: corner (C-2 slot 0)
  C-2:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: corner
      - {left: R-905, right: O-905}
      - {left: R-906, right: B-902}
      - {left: O-906, right: R-907, landmarks: [table]}
      - {}                                             # 4: corner (C-3 slot 0)
  C-3:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: corner
      - {left: R-908, right: O-907}
      - {left: R-909, right: O-908, landmarks: [computer]}
      - {right: R-911}                                 # 3: the accounts stub's opening on the north
      - {left: K-902, right: O-909, landmarks: [fridge]}
      - {left: R-910, right: K-903}
      - {}                                             # 6: corner (C-4 slot 0)
  C-4:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: corner
      - {left: R-912, right: O-910}
      - {left: R-913, right: O-911}
      - {left: B-903, right: R-914, landmarks: [dustbin]}
      - {left: O-912, right: O-913}                    # 4: goods inward (dead end)
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: its opening on C-3 (slot 3)
      - {left: O-914, right: O-915}
      - {left: O-916, right: B-904}                    # 2: dead end
junctions:
  - [C-1@5, C-2@0]
  - [C-2@4, C-3@0]
  - [C-3@6, C-4@0]
  - [C-3@3, C-5@0]
places:
  security: O-901
  time office: O-902
  men's locker room: R-901
  women's locker room: R-902
  HR: O-903
  staff canteen: K-901
  uniform room: R-903
  duty manager: O-904
  training room: R-904
  laundry: R-905
  housekeeping: O-905
  linen store: R-906
  staff showers: B-902
  head housekeeper: O-906
  sewing room: R-907
  boiler room: R-908
  chief engineer: O-907
  maintenance workshop: R-909
  IT: O-908
  print room: R-911
  pastry kitchen: K-902
  head chef: O-909
  dry store: R-910
  butchery: K-903
  cold store: R-912
  purchasing: O-910
  wine cellar: R-913
  receiving office: O-911
  waste room: R-914
  goods inward: O-912
  accounts: O-914
  payroll: O-915
