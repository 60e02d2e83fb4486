name: hartley-museum
notes:
  - "A museum floor drawn as a loop. The entrance corridor C-5 runs north from the main doors
    to the Entrance Hall (a hall). From the hall the South Gallery C-1 runs east to the
    south-east corner, where the East Link C-4 comes down from the Rotunda (a hall); C-4 runs
    south from the Rotunda. The West Link C-3 runs north from the Entrance Hall to the
    north-west corner, where the North Gallery C-2 starts and runs east to the Rotunda. The
    cafe wing C-6 runs east from the Rotunda to a dead end. Going round the loop clockwise
    (C-3 north, C-2 east, C-4 south, C-1 west) the inside of the loop is on the right. Halls
    and corners hold no doors; every other slot side is a door."
rooms:
  R-201: room        # cloakroom
  R-202: room        # museum shop
  B-31: bathroom     # toilets by the entrance
  R-203: room        # ticket office
  O-55: office       # security
  R-205: room        # first aid
  O-31: office       # gallery rooms, "Room 31" .. "Room 52"
  O-32: office
  O-33: office
  O-34: office
  O-35: office
  O-36: office
  O-37: office
  O-38: office
  O-39: office
  O-40: office
  O-41: office
  O-42: office
  B-32: bathroom     # toilets on the East Link
  R-206: lab         # conservation lab
  O-43: office
  O-44: office
  O-45: office
  O-46: office
  O-47: office
  O-48: office
  O-49: office
  O-50: office
  O-51: office
  O-52: office
  K-31: kitchen      # the cafe
  B-33: bathroom     # toilets by the cafe
  R-207: room        # education room
  O-53: office       # the director
  R-208: room        # lecture theatre
  R-209: room        # archive
  R-210: room        # library
  O-54: office       # the curator
  R-211: room        # children's room
  K-32: kitchen      # staff kitchen
corridors:
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {left: R-201, right: R-202}                    # 0: the main doors (dead end)
      - {left: B-31, right: R-203}
      - {left: O-55, right: R-205, landmarks: [lift]}
      - {}                                             # 3: the Entrance Hall
  C-1:
    direction: E                                       # left is the north (inner) wall
    slots:
      - {}                                             # 0: the Entrance Hall
      - {left: O-31, right: O-32}
      - {left: O-33, right: O-34, landmarks: [statue]}
      - {left: O-35, right: O-36}
      - {left: O-37, right: O-38, landmarks: [bench]}
      - {left: O-39, right: O-40}
      - {}                                             # 6: south-east corner
  C-4:
    direction: S                                       # left is the east (outer) wall
    slots:
      - {}                                             # 0: the Rotunda
      - {left: O-41, right: O-42}
      - {left: B-32, right: R-206, landmarks: [plant]}
      - {}                                             # 3: south-east corner
  C-3:
    direction: N                                       # left is the west (outer) wall
    slots:
      - {}                                             # 0: the Entrance Hall
      - {left: R-210, right: O-54}
      - {left: R-211, right: K-32, landmarks: [printer]}
      - {}                                             # 3: north-west corner
  C-2:
    direction: E                                       # left is the north (outer) wall
    slots:
      - {}                                             # 0: north-west corner
      - {left: O-43, right: O-44}
      - {left: O-45, right: O-46, landmarks: [vase]}
      - {left: O-47, right: O-48}
      - {left: O-49, right: O-50, landmarks: [clock]}
      - {left: O-51, right: O-52}
      - {}                                             # 6: the Rotunda
  C-6:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the Rotunda
      - {left: K-31, right: B-33}
      - {left: R-207, right: O-53}
      - {left: R-208, right: R-209, landmarks: [window]}   # 3: dead end
junctions:
  - [C-1@6, C-4@3]
  - [C-3@3, C-2@0]
halls:
  - [C-5@3, C-1@0, C-3@0]
  - [C-2@6, C-4@0, C-6@0]
places:
  cloakroom: R-201
  shop: R-202
  ticket office: R-203
  security: O-55
  first aid: R-205
  conservation lab: R-206
  cafe: K-31
  education room: R-207
  director: O-53
  lecture theatre: R-208
  archive: R-209
  library: R-210
  curator: O-54
  children's room: R-211
  staff kitchen: K-32
