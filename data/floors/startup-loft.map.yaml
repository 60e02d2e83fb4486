name: startup-loft
notes:
  - "An open-plan area (a hall) in the middle with three corridors leaving it. C-1 goes west
    from the open area (the phone booth and the kitchen at its first slot) to a dead end at the
    games room (slot 5). C-2 goes north from the open area (Gemini at its first slot), past the
    printer, to a corner at its slot 5, where it turns right into C-4, which runs east to a dead
    end at the server room (slot 4). C-3 goes east from the open area, past Voyager, the sofa and
    the bikes, and ends at its slot 4 in a T on C-5, which runs north-south past it, partway
    along (C-5 slot 2): C-5 is a dead end both ways (the focus room at its south end, the mail
    room and the snack bar at its north end). The corner and the T have no doors (C-5 slot 2
    east, facing C-3, is a wall); C-2 slot 3 east and C-3 slot 3 north are walls."
rooms:
  R-95: room
  K-91: kitchen
  O-901: office
  O-902: office
  O-903: office
  R-91: room
  O-905: office
  O-904: office
  B-91: bathroom
  O-906: office
  R-96: room
  O-907: office
  R-92: room
  O-908: office
  O-909: office
  O-910: office
  O-911: office
  O-912: office
  O-913: office
  O-915: office
  O-914: office
  O-916: office
  O-917: office
  R-93: room
  O-918: office
  O-919: office
  B-92: bathroom
  R-97: room
  O-920: office
  O-921: office
  O-922: office
  R-94: room
  O-923: office
  O-924: office
  O-925: office
  O-926: office
  O-927: office
  R-98: room
  O-928: office
  B-93: bathroom
  R-99: room
  K-92: kitchen
corridors:
  C-1:
    direction: W                                        # left is the south wall
    slots:
      - {left: R-95, right: K-91, landmarks: [coffee-machine]}  # 0: at the open area; phone booth, kitchen
      - {left: O-901, right: O-902}
      - {left: O-903, right: R-91, landmarks: [whiteboard]}     # R-91: Apollo
      - {left: O-905, right: O-904}
      - {left: B-91, right: O-906}
      - {left: R-96, right: O-907}                      # 5: west dead end; R-96: the games room
  C-2:
    direction: N                                        # left is the west wall
    slots:
      - {left: R-92, right: O-908}                      # 0: at the open area; R-92: Gemini
      - {left: O-909, right: O-910}
      - {left: O-911, right: O-912, landmarks: [printer]}
      - {left: O-913}                                   # east wall: no door
      - {left: O-915, right: O-914}
      - {}                                              # 5: the corner
  C-4:
    direction: E                                        # left is the north wall
    slots:
      - {}                                              # 0: the corner
      - {left: O-916, right: O-917}
      - {left: R-93, right: O-918, landmarks: [plant]}  # R-93: Mercury
      - {left: O-919, right: B-92}
      - {left: R-97, right: O-920}                      # 4: east dead end; R-97: the server room
  C-3:
    direction: E                                        # left is the north wall
    slots:
      - {left: O-921, right: O-922}                     # 0: at the open area
      - {left: R-94, right: O-923, landmarks: [sofa]}   # R-94: Voyager
      - {left: O-924, right: O-925}
      - {right: O-926, landmarks: [bikes]}              # north wall: no door
      - {}                                              # 4: the T on C-5
  C-5:
    direction: N                                        # left is the west wall
    slots:
      - {left: O-927, right: R-98}                      # 0: south dead end; R-98: the focus room
      - {left: O-928, right: B-93}
      - {}                                              # 2: the T (C-3 from the west; east wall)
      - {left: R-99, right: K-92}                       # 3: north dead end; the mail room, the snack bar
junctions:
  - [C-2@end, C-4@0]
  - [C-3@end, C-5@2]
halls:
  - [C-1@0, C-2@0, C-3@0]                               # the open-plan area
places:
  phone booth: R-95
  kitchen: K-91
  Apollo: R-91
  games room: R-96
  Gemini: R-92
  Mercury: R-93
  server room: R-97
  Voyager: R-94
  focus room: R-98
  mail room: R-99
  snack bar: K-92
