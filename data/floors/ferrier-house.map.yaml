name: ferrier-house
notes:
  - "An office building with two parallel corridors joined by two rungs, a ladder. The
    entrance corridor C-5 runs north from the main doors (slot 0, a dead end) into the atrium
    (a hall), from which the south corridor C-1 runs east and the short west wing C-6 runs
    west. C-1 runs east to a dead end at the boardroom (slot 8); the north corridor C-2 runs
    east above it, dead ends at both ends (slot 0 and slot 8). The west rung C-3 leaves C-1 at
    its slot 2 and runs north into the middle of C-2 at its slot 2; the east rung C-4 leaves C-1
    at its slot 6 and runs north into C-2 at its slot 6. C-1 and C-2 pass every rung as one
    corridor (straight along is 'cf'). The rungs and the two corridors make a loop. Straight
    across each rung's opening is a door (C-1 slot 2 south, C-1 slot 6 south is the kitchen),
    except on C-2, whose south wall at a rung is the rung. The atrium holds no doors; every
    other slot side is a door. Meeting rooms are named after trees."
rooms:
  O-401: office
  O-402: office
  O-403: office
  O-404: office
  O-405: office
  O-406: office
  R-301: room         # Ash room
  O-407: office
  O-408: office
  K-301: kitchen      # the kitchen
  O-409: office
  B-301: bathroom
  O-410: office
  R-302: room         # boardroom
  O-411: office
  O-412: office
  R-303: room         # print room
  B-302: bathroom
  O-413: office
  R-304: room         # quiet room
  O-414: office
  O-415: office
  O-416: office
  R-305: room         # archive
  O-417: office
  O-418: office
  R-306: room         # server room
  O-419: office
  O-420: office
  R-307: room         # Larch room
  O-421: office
  O-422: office
  K-302: kitchen      # tea point
  O-423: office
  O-424: office
  B-303: bathroom
  O-425: office       # the director
  R-308: room         # Willow room
  O-426: office       # security
  R-309: room         # reception
  B-304: bathroom
  O-427: office
  K-303: kitchen      # the cafe
  R-310: room         # post room
  B-305: bathroom
  O-428: office
  R-311: room         # gym
  R-312: room         # showers
corridors:
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {left: O-426, right: R-309}                    # 0: the main doors (dead end)
      - {left: B-304, right: O-427}
      - {}                                             # 2: the atrium
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the atrium
      - {left: O-401, right: O-402}
      - {right: O-403}                                 # 2: the west rung's opening on the north
      - {left: O-404, right: O-405, landmarks: [sofa]}
      - {left: O-406, right: R-301}
      - {left: O-407, right: O-408}
      - {right: K-301}                                 # 6: the east rung's opening on the north
      - {left: O-409, right: B-301}
      - {left: O-410, right: R-302}                    # 8: east dead end
  C-3:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: on C-1 (slot 2)
      - {left: O-411, right: O-412}
      - {left: R-303, right: B-302, landmarks: [printer]}
      - {}                                             # 3: on C-2 (slot 2)
  C-4:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: on C-1 (slot 6)
      - {left: O-413, right: R-304}
      - {left: O-414, right: O-415, landmarks: [clock]}
      - {}                                             # 3: on C-2 (slot 6)
  C-2:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-416, right: R-305}                    # 0: west dead end
      - {left: O-417, right: O-418}
      - {left: R-306}                                  # 2: the west rung's opening on the south
      - {left: O-419, right: O-420}
      - {left: R-307, right: O-421, landmarks: [vase]}
      - {left: O-422, right: K-302}
      - {left: O-423}                                  # 6: the east rung's opening on the south
      - {left: O-424, right: B-303}
      - {left: O-425, right: R-308}                    # 8: east dead end
  C-6:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the atrium
      - {left: K-303, right: R-310}
      - {left: B-305, right: O-428}
      - {left: R-311, right: R-312}                    # 3: west dead end
junctions:
  - [C-1@2, C-3@0]
  - [C-3@3, C-2@2]
  - [C-1@6, C-4@0]
  - [C-4@3, C-2@6]
halls:
  - [C-5@2, C-1@0, C-6@0]
places:
  security: O-426
  reception: R-309
  Ash room: R-301
  kitchen: K-301
  boardroom: R-302
  print room: R-303
  quiet room: R-304
  archive: R-305
  server room: R-306
  Larch room: R-307
  tea point: K-302
  director: O-425
  Willow room: R-308
  cafe: K-303
  post room: R-310
  gym: R-311
  showers: R-312
