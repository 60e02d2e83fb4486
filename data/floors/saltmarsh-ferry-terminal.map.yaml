name: saltmarsh-ferry-terminal
notes:
  - "A ferry terminal shaped as a barbell on a stem. The entrance corridor C-1 runs north from
    the landside doors (slot 0, a dead end by the ticket office) and ends at its slot 4 in a T
    against the middle of the concourse C-2, which runs east from the West Hall (its slot 0) to
    the East Hall (its slot 8), both halls open areas; the concourse runs through the T as one
    corridor (straight along it is 'cf'), and on its north wall, straight across from the end
    of the entrance corridor, is duty free (O-611). Out of the West Hall two piers leave: C-3
    north to a dead end at gate 1 (slot 3) and C-4 south to a dead end at the freight office
    (slot 3); out of the East Hall C-5 north to a dead end at gate 4 (slot 3) and C-6 south to
    a dead end (slot 3). Halls hold no doors; every other slot side is a door."
rooms:
  R-601: room         # ticket office
  O-601: office       # left luggage
  O-602: office       # information desk
  B-601: bathroom     # toilets
  O-603: office       # lost property
  K-601: kitchen      # cafe
  R-602: room         # check-in
  O-604: office       # security office
  O-605: office       # newsagent
  R-603: room         # family room
  O-606: office       # bureau de change
  K-602: kitchen      # sandwich bar
  O-607: office       # car hire
  O-608: office
  O-609: office       # passport control
  O-610: office       # customs
  O-611: office       # duty free
  O-612: office       # chemist
  O-613: office       # bag shop
  R-604: room         # quiet lounge
  O-614: office
  O-615: office       # harbour master
  B-602: bathroom     # baby change
  R-605: room         # chapel
  R-606: room         # gate 2
  R-607: room         # gate 1
  O-616: office       # pilots' room
  O-617: office       # freight office
  R-608: room         # crew room
  O-618: office
  R-609: room         # lorry drivers' lounge
  B-603: bathroom     # showers
  R-610: room         # gate 3
  O-619: office       # port police
  K-603: kitchen      # bar
  R-611: room         # gate 4
  R-612: room         # gate 5
  O-620: office       # operations
  R-613: room         # first aid
  O-621: office       # marine engineers
  K-604: kitchen      # crew mess
  O-622: office       # port manager
  B-604: bathroom
  O-623: office
  O-624: office
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {left: R-601, right: O-601}                    # 0: the landside doors (dead end)
      - {left: O-602, right: B-601}
      - {left: O-603, right: K-601, landmarks: [table]}
      - {left: R-602, right: O-604}
      - {}                                             # 4: the T with the concourse (C-2 slot 4)
  C-2:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the West Hall
      - {left: O-605, right: R-603}
      - {left: O-606, right: K-602}
      - {left: O-607, right: O-608, landmarks: [clock]}
      - {left: O-611}                                  # 4: the T: the entrance corridor's end on the south
      - {left: O-609, right: O-610}
      - {left: O-612, right: O-613, landmarks: [sofa]}
      - {left: R-604, right: O-614}
      - {}                                             # 8: the East Hall
  C-3:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the West Hall
      - {left: O-615, right: B-602}
      - {left: R-605, right: R-606, landmarks: [window]}
      - {left: R-607, right: O-616}                    # 3: dead end, gate 1
  C-4:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the West Hall
      - {left: R-608, right: O-618}
      - {left: R-609, right: B-603}
      - {left: O-617, right: O-619}                    # 3: dead end, the freight office
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the East Hall
      - {left: R-610, right: K-603}
      - {left: R-612, right: O-620, landmarks: [tv]}
      - {left: R-611, right: R-613}                    # 3: dead end, gate 4
  C-6:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the East Hall
      - {left: O-621, right: K-604}
      - {left: O-622, right: B-604, landmarks: [locker]}
      - {left: O-623, right: O-624}                    # 3: dead end
junctions:
  - [C-1@4, C-2@4]
halls:
  - [C-2@0, C-3@0, C-4@0]
  - [C-2@8, C-5@0, C-6@0]
places:
  ticket office: R-601
  left luggage: O-601
  information desk: O-602
  toilets: B-601
  lost property: O-603
  cafe: K-601
  check-in: R-602
  security office: O-604
  newsagent: O-605
  family room: R-603
  bureau de change: O-606
  sandwich bar: K-602
  car hire: O-607
  passport control: O-609
  customs: O-610
  duty free: O-611
  chemist: O-612
  bag shop: O-613
  quiet lounge: R-604
  harbour master: O-615
  baby change: B-602
  chapel: R-605
  gate 2: R-606
  gate 1: R-607
  pilots' room: O-616
  freight office: O-617
  crew room: R-608
  drivers' lounge: R-609
  showers: B-603
  gate 3: R-610
  port police: O-619
  bar: K-603
  gate 4: R-611
  gate 5: R-612
  operations: O-620
  first aid: R-613
  marine engineers: O-621
  crew mess: K-604
  port manager: O-622
