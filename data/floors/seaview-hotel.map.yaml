name: seaview-hotel
notes:
  - "A hotel floor: a ring of corridors round a core, with the lift lobby (a hall) on the ring's
    south side and a short service corridor C-6 running south from it. Clockwise from the
    lobby: C-1 west to the south-west corner, C-2 north, C-3 east along the sea front, C-4
    south, C-5 west back to the lobby. Going clockwise the inner (core) side is always on the
    right. Corners hold no doors; the lobby holds none."
rooms:
  O-701: office       # guest rooms are O- (a kind the format has); the words say "room 701"
  O-702: office
  O-703: office
  R-151: room         # housekeeping
  O-704: office
  O-705: office
  O-706: office
  B-88: bathroom      # public toilets
  O-707: office
  O-708: office
  O-709: office
  O-710: office
  O-711: office
  K-85: kitchen       # room-service kitchen
  O-712: office
  O-713: office
  O-714: office
  R-152: room         # ice machine room
  O-715: office
  O-716: office
  O-717: office
  O-718: office
  O-719: office
  O-720: office
  O-721: office
  R-153: room         # luggage room
  O-722: office
  R-154: room         # gym
  R-155: room         # laundry
  O-723: office
corridors:
  C-1:
    direction: W                                       # left is the south (outer) wall
    slots:
      - {}                                             # 0: the lift lobby
      - {left: O-701, right: O-702}
      - {left: O-703, right: R-151, landmarks: [vase]}
      - {}                                             # 3: south-west corner
  C-2:
    direction: N                                       # left is the west (outer) wall
    slots:
      - {}                                             # 0: south-west corner
      - {left: O-704, right: O-705}
      - {left: O-706, right: B-88}
      - {}                                             # 3: north-west corner
  C-3:
    direction: E                                       # left is the north (sea) wall
    slots:
      - {}                                             # 0: north-west corner
      - {left: O-707, right: O-708}
      - {left: O-709, right: O-710}
      - {left: O-711, right: K-85, landmarks: [window]}
      - {left: O-712, right: O-713}
      - {left: O-714, right: R-152, landmarks: [sofa]}
      - {}                                             # 6: north-east corner
  C-4:
    direction: S                                       # left is the east (outer) wall
    slots:
      - {}                                             # 0: north-east corner
      - {left: O-715, right: O-716}
      - {left: O-717, right: O-718}
      - {}                                             # 3: south-east corner
  C-5:
    direction: W                                       # left is the south (outer) wall
    slots:
      - {}                                             # 0: south-east corner
      - {left: O-719, right: O-720}
      - {left: O-721, right: R-153, landmarks: [clock]}
      - {}                                             # 3: the lift lobby
  C-6:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the lift lobby
      - {left: O-722, right: R-154, landmarks: [lamp]}
      - {left: R-155, right: O-723}                    # 2: south dead end
junctions:
  - [C-1@3, C-2@0]
  - [C-2@3, C-3@0]
  - [C-3@6, C-4@0]
  - [C-4@3, C-5@0]
halls:
  - [C-1@0, C-5@3, C-6@0]
places:
  housekeeping: R-151
  ice machine: R-152
  luggage room: R-153
  gym: R-154
  laundry: R-155
