name: kingsmead-fire-station
notes:
  - "A fire station shaped as an E. The spine C-1 runs north along the west side from a corner
    at its south end (slot 0) to a corner at its north end (slot 8). Three wings run east from
    it: the south wing C-2 from the south corner (slot 0, where C-1 turns into it) to a dead
    end at the breathing-apparatus room (slot 5); the middle wing C-3 from the spine's slot 4
    (a T: the spine runs on both ways, and its west wall there is a window, no door) to the
    appliance bay, a hall at C-3's slot 4; the north wing C-4 from the north corner (slot 0) to
    a dead end at the fire safety office (slot 5). Out of the appliance bay the workshop
    corridor C-5 goes on east and the radio corridor C-6 leaves to the north, both dead ends.
    The corners and the bay hold no doors; every other slot side is a door."
rooms:
  O-501: office       # watch room
  R-401: room         # station office
  R-402: room         # front office (the public door)
  O-502: office
  B-401: bathroom
  O-503: office
  O-505: office
  O-506: office
  R-403: room         # lecture room
  K-401: kitchen      # the mess
  B-402: bathroom
  O-507: office
  R-404: room         # gym
  O-508: office
  B-403: bathroom     # showers
  R-405: room         # locker room
  O-509: office
  R-406: room         # laundry
  R-407: room         # drying room
  O-510: office
  R-408: room         # breathing-apparatus room
  O-511: office
  O-512: office
  O-513: office
  R-409: room         # control room
  O-514: office
  O-515: office
  B-404: bathroom
  O-516: office
  R-410: room         # workshop
  O-517: office
  R-411: room         # hose store
  R-412: room         # fuel store
  O-518: office
  O-519: office
  O-520: office
  R-413: room         # radio room
  O-521: office
  O-522: office
  R-414: room         # dormitory 1
  O-523: office
  O-524: office
  B-405: bathroom
  R-415: room         # dormitory 2
  O-525: office
  O-526: office
  O-527: office       # fire safety office
  O-528: office       # station commander
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the south corner (C-2 slot 0)
      - {left: O-501, right: R-401}
      - {left: R-402, right: O-502}
      - {left: B-401, right: O-503, landmarks: [clock]}
      - {landmarks: [window]}                          # 4: the T (C-3 slot 0); west wall a window
      - {left: O-505, right: O-506}
      - {left: R-403, right: K-401}
      - {left: B-402, right: O-507, landmarks: [tv]}
      - {}                                             # 8: the north corner (C-4 slot 0)
  C-2:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the south corner
      - {left: R-404, right: O-508}
      - {left: B-403, right: R-405, landmarks: [locker]}
      - {left: O-509, right: R-406}
      - {left: R-407, right: O-510}
      - {left: R-408, right: O-511}                    # 5: east dead end
  C-3:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the T on the spine
      - {left: O-512, right: O-513}
      - {left: R-409, right: O-514}
      - {left: O-515, right: B-404, landmarks: [sofa]}
      - {}                                             # 4: the appliance bay
  C-5:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the appliance bay
      - {left: O-516, right: R-410}
      - {left: O-517, right: R-411}
      - {left: R-412, right: O-518}                    # 3: east dead end
  C-6:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the appliance bay
      - {left: O-519, right: O-520}
      - {left: R-413, right: O-521}                    # 2: north dead end
  C-4:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the north corner
      - {left: O-522, right: R-414}
      - {left: O-523, right: O-524}
      - {left: B-405, right: R-415}
      - {left: O-525, right: O-526, landmarks: [printer]}
      - {left: O-527, right: O-528}                    # 5: east dead end
junctions:
  - [C-1@0, C-2@0]
  - [C-1@4, C-3@0]
  - [C-1@8, C-4@0]
halls:
  - [C-3@4, C-5@0, C-6@0]
places:
  watch room: O-501
  station office: R-401
  front office: R-402
  lecture room: R-403
  mess: K-401
  gym: R-404
  showers: B-403
  locker room: R-405
  laundry: R-406
  drying room: R-407
  BA room: R-408
  control room: R-409
  workshop: R-410
  hose store: R-411
  fuel store: R-412
  radio room: R-413
  dormitory 1: R-414
  dormitory 2: R-415
  fire safety office: O-527
  station commander: O-528
