name: ashgrove-vet-hospital
notes:
  - "A veterinary hospital: an entrance corridor into a waiting area, a spine, and a wing with
    a hook. The entrance corridor C-1 runs north from the front doors (slot 0, a dead end by
    reception) into the waiting area, a hall at its slot 3. Out of the waiting area the spine
    C-2 runs on north (straight across the hall) to a dead end at the two operating theatres
    (slot 8), and the pharmacy wing C-3 runs west (left) to a dead end (slot 3). Partway along
    the spine, at its slot 4, the ward corridor C-4 leaves it to the east (on the right going
    north); straight across from its opening, on the spine's west wall, is the x-ray room
    (R-408). C-4 runs east to a corner at its slot 3, where C-5 turns left (north) and runs
    up beside the spine to a dead end (slot 3). The waiting area and the corner hold no doors;
    every other slot side is a door."
rooms:
  O-501: office       # reception
  R-401: room         # consulting room 1
  R-402: room         # consulting room 2
  R-403: room         # consulting room 3
  B-401: bathroom     # client toilet
  O-502: office       # nurses' office
  R-404: room         # pharmacy
  O-503: office       # practice manager
  O-504: office
  K-401: kitchen      # staff room
  R-405: room         # grooming room
  B-402: bathroom
  O-505: office       # Dr Hughes
  O-506: office       # Dr Mensah
  R-406: lab          # the lab
  O-507: office
  O-508: office
  R-407: room         # dental suite
  R-408: room         # x-ray room
  O-509: office
  O-510: office
  R-409: room         # prep room
  B-403: bathroom     # scrub room
  O-511: office
  R-410: room         # recovery ward
  R-411: room         # theatre 1
  R-412: room         # theatre 2
  R-413: room         # isolation ward
  O-512: office
  O-513: office
  K-402: kitchen      # feed kitchen
  O-514: office
  R-414: room         # dog kennels
  R-415: room         # cat ward
  O-515: office
  O-516: office       # head nurse
  B-404: bathroom
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {left: O-501, right: R-401}                    # 0: the front doors (dead end)
      - {left: R-402, right: R-403}
      - {left: B-401, right: O-502, landmarks: [sofa]}
      - {}                                             # 3: the waiting area (a hall)
  C-3:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the waiting area
      - {left: R-404, right: O-503}
      - {left: O-504, right: K-401}
      - {left: R-405, right: B-402}                    # 3: west dead end
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the waiting area
      - {left: O-505, right: O-506}
      - {left: R-406, right: O-507, landmarks: [sink]}
      - {left: O-508, right: R-407}
      - {left: R-408}                                  # 4: the ward corridor's opening on the east
      - {left: O-509, right: O-510, landmarks: [printer]}
      - {left: R-409, right: B-403}
      - {left: O-511, right: R-410}
      - {left: R-411, right: R-412}                    # 8: north dead end
  C-4:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: its opening on the spine (slot 4)
      - {left: R-413, right: O-512}
      - {left: O-513, right: K-402}
      - {}                                             # 3: the corner (C-5 slot 0)
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the corner
      - {left: O-514, right: R-414}
      - {left: R-415, right: O-515, landmarks: [bed]}
      - {left: O-516, right: B-404}                    # 3: north dead end
junctions:
  - [C-2@4, C-4@0]
  - [C-4@3, C-5@0]
halls:
  - [C-1@3, C-2@0, C-3@0]
places:
  reception: O-501
  consulting room 1: R-401
  consulting room 2: R-402
  consulting room 3: R-403
  nurses' office: O-502
  pharmacy: R-404
  practice manager: O-503
  staff room: K-401
  grooming room: R-405
  Dr Hughes: O-505
  Dr Mensah: O-506
  dental suite: R-407
  x-ray room: R-408
  prep room: R-409
  scrub room: B-403
  recovery ward: R-410
  theatre 1: R-411
  theatre 2: R-412
  isolation ward: R-413
  feed kitchen: K-402
  dog kennels: R-414
  cat ward: R-415
  head nurse: O-516
