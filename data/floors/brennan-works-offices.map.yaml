name: brennan-works-offices
notes:
  - "The office block of a factory: one long spine with short branches. The spine C-1 runs
    east from reception (slot 0, a dead end) to the shop floor door (slot 13, a dead end). At
    its slot 3 it crosses two short corridors in line, the directors' corridor C-2 north and
    the IT corridor C-3 south (a four-way crossing: the spine runs through it as one corridor,
    straight along is 'cf'; straight across from C-2 into C-3 or back is 'sp'). At its slot 7
    the purchasing corridor C-4 leaves it to the north (on the left going east), a dead end;
    straight across its opening, on the spine's south wall, is O-608. At its slot 10 the works
    corridor C-5 leaves it to the south (on the right going east) and ends after three slots
    in a T against C-6, which runs east-west past it (C-6 slot 2) to dead ends both ways; the
    T's far wall (C-6 slot 2, south) is a window, no door. Every other slot side is a door."
rooms:
  O-601: office       # reception
  R-501: room         # visitors' waiting room
  O-602: office
  B-501: bathroom
  R-502: room         # training room
  O-603: office
  O-604: office       # payroll
  O-605: office
  K-501: kitchen      # canteen
  O-606: office
  O-607: office       # health and safety
  R-503: room         # first aid room
  O-608: office       # the quality office
  O-609: office
  O-610: office
  R-504: room         # drawing office
  O-611: office
  O-612: office
  O-613: office       # works manager
  R-505: lab          # QA lab
  B-502: bathroom
  O-614: office
  R-506: room         # shop floor
  O-615: office       # shift supervisor
  O-616: office       # sales
  O-617: office       # marketing
  R-507: room         # boardroom
  O-618: office       # managing director
  O-619: office       # IT
  R-508: room         # server room
  B-503: bathroom
  O-620: office       # accounts
  O-621: office       # purchasing
  O-622: office
  K-502: kitchen      # tea point
  R-509: room         # archive
  O-623: office
  R-510: lab          # test lab
  R-511: room         # sample store
  O-624: office
  O-625: office       # maintenance
  R-512: room         # tool room
  O-626: office
  R-513: room         # electrical workshop
  O-627: office       # stores manager
  R-514: room         # goods store
  B-504: bathroom
  R-515: room         # despatch office
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-601, right: R-501}                    # 0: reception (west dead end)
      - {left: O-602, right: B-501}
      - {left: R-502, right: O-603}
      - {}                                             # 3: the crossing (C-2 north, C-3 south)
      - {left: O-604, right: O-605}
      - {left: K-501, right: O-606, landmarks: [clock]}
      - {left: O-607, right: R-503}
      - {right: O-608}                                 # 7: the purchasing corridor's opening on the north
      - {left: O-609, right: O-610, landmarks: [printer]}
      - {left: R-504, right: O-611}
      - {left: O-612}                                  # 10: the works corridor's opening on the south
      - {left: O-613, right: R-505}
      - {left: B-502, right: O-614}
      - {left: R-506, right: O-615}                    # 13: the shop floor door (east dead end)
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the crossing
      - {left: O-616, right: O-617}
      - {left: R-507, right: O-618}                    # 2: dead end
  C-3:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the crossing
      - {left: O-619, right: R-508}
      - {left: B-503, right: O-620}                    # 2: dead end
  C-4:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: its opening on the spine (slot 7)
      - {left: O-621, right: O-622}
      - {left: K-502, right: R-509, landmarks: [vase]} # 2: dead end
  C-5:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: its opening on the spine (slot 10)
      - {left: O-623, right: R-510}
      - {left: R-511, right: O-624}
      - {}                                             # 3: the T against C-6 (C-6 slot 2)
  C-6:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-625, right: R-512}                    # 0: west dead end
      - {left: O-626, right: R-513}
      - {landmarks: [window]}                          # 2: the T; its south wall is a window
      - {left: O-627, right: R-514}
      - {left: B-504, right: R-515}                    # 4: east dead end
junctions:
  - [C-1@3, C-2@0, C-3@0]
  - [C-1@7, C-4@0]
  - [C-1@10, C-5@0]
  - [C-5@3, C-6@2]
places:
  reception: O-601
  waiting room: R-501
  training room: R-502
  payroll: O-604
  canteen: K-501
  health and safety: O-607
  first aid: R-503
  quality office: O-608
  drawing office: R-504
  works manager: O-613
  QA lab: R-505
  shop floor: R-506
  shift supervisor: O-615
  sales: O-616
  marketing: O-617
  boardroom: R-507
  managing director: O-618
  IT: O-619
  server room: R-508
  accounts: O-620
  purchasing: O-621
  tea point: K-502
  archive: R-509
  test lab: R-510
  sample store: R-511
  maintenance: O-625
  tool room: R-512
  electrical workshop: R-513
  stores manager: O-627
  goods store: R-514
  despatch: R-515
