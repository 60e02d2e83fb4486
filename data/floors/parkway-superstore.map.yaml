name: parkway-superstore
notes:
  - "The back of house of a supermarket: a comb. The service corridor C-1 runs east behind the
    shop floor from a dead end at the cash office (slot 0) to the loading bay, a hall at its
    slot 10. Three dead-end corridors leave it to the north partway along, all on its left
    going east: the bakery corridor C-2 at slot 2, the staff corridor C-3 at slot 5 and the
    cold corridor C-4 at slot 8. C-1 passes them as one corridor (straight along is 'cf').
    Straight across C-2's and C-4's openings is a door (C-1 slot 2 south, slot 8 south);
    across C-3's opening is the staff noticeboard on a wall (C-1 slot 5 south, a table below
    it: no door). Out of the loading bay the goods-in corridor C-5 runs south to the dock and
    the drivers' corridor C-6 runs north, both dead ends. The bay holds no doors; every other
    slot side is a door."
rooms:
  O-601: office       # cash office
  R-501: room         # customer services
  B-501: bathroom
  O-602: office
  R-502: room         # pharmacy stockroom
  O-603: office
  O-604: office
  R-503: room         # staff room
  O-605: office
  O-606: office
  R-504: room         # print room
  K-501: kitchen      # the canteen
  B-502: bathroom
  O-607: office
  R-505: room         # recycling room
  O-608: office
  R-506: room         # bakery
  O-609: office
  R-507: room         # flour store
  O-610: office
  O-611: office
  R-508: room         # oven room
  O-612: office       # store manager
  O-613: office       # deputy manager
  B-503: bathroom     # staff toilets
  R-509: room         # locker room
  O-614: office       # HR
  O-615: office       # training room
  K-502: kitchen      # staff kitchen
  R-510: room         # first aid
  R-511: room         # chiller
  R-512: room         # freezer
  O-616: office
  R-513: room         # butchery
  O-617: office       # goods-in office
  R-514: room         # returns
  O-618: office
  B-504: bathroom
  O-619: office
  R-515: room         # the dock
  O-620: office       # security
  O-621: office
  O-622: office       # drivers' rest room
  B-505: bathroom
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-601, right: R-501}                    # 0: west dead end
      - {left: B-501, right: O-602}
      - {right: R-502}                                 # 2: the bakery corridor's opening on the north
      - {left: O-603, right: O-604, landmarks: [clock]}
      - {left: R-503, right: O-605}
      - {landmarks: [table]}                           # 5: the staff corridor's opening; south wall the noticeboard
      - {left: O-606, right: R-504, landmarks: [printer]}
      - {left: K-501, right: B-502}
      - {right: O-607}                                 # 8: the cold corridor's opening on the north
      - {left: R-505, right: O-608}
      - {}                                             # 10: the loading bay
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: on C-1 (slot 2)
      - {left: R-506, right: O-609}
      - {left: R-507, right: O-610}
      - {left: O-611, right: R-508}                    # 3: north dead end
  C-3:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: on C-1 (slot 5)
      - {left: O-612, right: O-613}
      - {left: B-503, right: R-509, landmarks: [locker]}
      - {left: O-614, right: O-615}
      - {left: K-502, right: R-510}                    # 4: north dead end
  C-4:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: on C-1 (slot 8)
      - {left: R-511, right: R-512}
      - {left: O-616, right: R-513}                    # 2: north dead end
  C-5:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the loading bay
      - {left: O-617, right: R-514}
      - {left: O-618, right: B-504}
      - {left: O-619, right: R-515}                    # 3: south dead end, the dock
  C-6:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the loading bay
      - {left: O-620, right: O-621}
      - {left: O-622, right: B-505}                    # 2: north dead end
junctions:
  - [C-1@2, C-2@0]
  - [C-1@5, C-3@0]
  - [C-1@8, C-4@0]
halls:
  - [C-1@10, C-5@0, C-6@0]
places:
  cash office: O-601
  customer services: R-501
  pharmacy stockroom: R-502
  staff room: R-503
  print room: R-504
  canteen: K-501
  recycling room: R-505
  bakery: R-506
  flour store: R-507
  oven room: R-508
  store manager: O-612
  deputy manager: O-613
  staff toilets: B-503
  locker room: R-509
  HR: O-614
  training room: O-615
  staff kitchen: K-502
  first aid: R-510
  chiller: R-511
  freezer: R-512
  butchery: R-513
  goods-in office: O-617
  returns: R-514
  dock: R-515
  security: O-620
  drivers' rest room: O-622
