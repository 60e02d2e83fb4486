name: openplan-office
notes:
  - "An office floor whose two corridors are joined across an open-plan area (a hall). The
    entrance corridor C-1 runs east from reception (west dead end) to the open-plan area at its
    slot 7; at its slot 3 the short toilets corridor C-4 leaves it partway along to the south (a
    dead end). Across the open-plan area the far corridor C-2 runs on east to a dead end (the
    board room); at its slot 4 the server corridor C-3 leaves it partway along to the north, a
    dead end with the server room at its end. Meeting rooms are named after mountains. The
    open-plan slots hold no doors; the walls facing the two side corridors (C-1 slot 3 north,
    C-2 slot 4 south) have no door. Landmarks are one word each: extinguisher (fire
    extinguisher), coffee (coffee machine), cooler (water cooler), vending (vending machines),
    noticeboard."
rooms:
  R-531: room
  O-501: office
  O-502: office
  O-503: office
  R-532: room
  O-504: office
  R-533: room
  O-505: office
  O-506: office
  O-507: office
  R-534: room
  K-51: kitchen
  WC-51: bathroom
  R-535: room
  O-508: office
  O-509: office
  R-536: room
  O-510: office
  O-511: office
  O-512: office
  R-537: room
  O-513: office
  O-514: office
  O-515: office
  O-517: office
  O-518: office
  R-538: room
  O-519: office
  O-520: office
  O-521: office
  O-522: office
  O-523: office
  R-539: room
  O-524: office
  O-525: office
  O-526: office
  O-527: office
  O-528: office
  R-540: room
corridors:
  C-1:
    direction: E                                       # entrance corridor; left is the north wall
    slots:
      - {left: R-531, right: O-501}                    # 0: west dead end; R-531: reception
      - {left: O-502, right: O-503}
      - {left: R-532, right: O-504, landmarks: [plant]}  # R-532: Everest
      - {landmarks: [extinguisher]}                    # 3: C-4 opens to the south
      - {left: R-533, right: O-505}                    # R-533: Kilimanjaro
      - {left: O-506, right: O-507}
      - {left: R-534, right: K-51, landmarks: [coffee]}  # R-534: print room
      - {}                                             # 7: the open-plan area
  C-4:
    direction: S                                       # toilets corridor; left is the east wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: WC-51, right: R-535}                    # R-535: Fuji
      - {left: O-508, right: O-509}
      - {left: R-536, right: O-510}                    # 3: south dead end; R-536: Denali
  C-2:
    direction: E                                       # far corridor; left is the north wall
    slots:
      - {}                                             # 0: the open-plan area
      - {left: O-511, right: O-512}
      - {left: R-537, right: O-513, landmarks: [cooler]}  # R-537: Matterhorn
      - {left: O-514, right: O-515}
      - {landmarks: [vending]}                         # 4: C-3 opens to the north
      - {left: O-517, right: O-518}
      - {left: R-538, right: O-519, landmarks: [noticeboard]}  # R-538: Annapurna
      - {left: O-520, right: O-521}
      - {left: O-522, right: O-523}
      - {left: R-539, right: O-524}                    # 9: east dead end; R-539: board room
  C-3:
    direction: N                                       # server corridor; left is the west wall
    slots:
      - {}                                             # 0: where it leaves C-2
      - {left: O-525, right: O-526}
      - {left: O-528, right: O-527}                    # O-528: IT helpdesk
      - {left: R-540}                                  # 3: north dead end; R-540: server room
junctions:
  - [C-1@3, C-4@0, right]
  - [C-2@4, C-3@0, left]
halls:
  - [C-1@end, C-2@0]
places:
  reception: R-531
  Everest: R-532
  Kilimanjaro: R-533
  print room: R-534
  Fuji: R-535
  Denali: R-536
  Matterhorn: R-537
  Annapurna: R-538
  board room: R-539
  server room: R-540
  IT helpdesk: O-528
  open plan: C-1@end
