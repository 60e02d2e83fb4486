name: harbour-hotel-4
notes:
  - "The fourth floor of the Harbour Hotel. One long corridor C-1 runs east, twelve slots, from
    a dead end at a window (slot 0) to a dead end at the fire exit (slot 11), guest rooms on
    both sides: odd numbers on the north wall, even on the south. Partway along, at C-1 slot 5,
    the lift corridor C-2 leaves it to the north, straight across from room 412; it holds room
    423, the guest laundry with the ice machine and the meeting room by the lifts, and ends in
    the lift lobby, a small hall. Straight across the lobby the service corridor C-3 runs on
    north to a dead end (housekeeping, linen room, staff rooms). Every door is on the map: a
    slot side without a door is a wall or the lift corridor's opening (C-1 slot 5, north)."
rooms:
  R-401: room
  R-402: room
  R-403: room
  R-404: room
  R-405: room
  R-406: room
  R-407: room
  R-408: room
  R-409: room
  R-410: room
  R-412: room
  R-411: room
  R-414: room
  R-413: room
  R-416: room
  R-415: room
  R-418: room
  R-417: room
  R-420: room
  R-419: room
  R-422: room
  R-421: room
  R-424: room
  R-423: room
  R-435: room
  R-436: room
  R-437: room
  O-439: office
  R-440: room
  R-441: room
  B-44: bathroom
  R-442: room
  R-443: room
corridors:
  C-1:
    direction: E                                          # left is the north wall (odd numbers)
    slots:
      - {left: R-401, right: R-402, landmarks: [window]}    # 0: west dead end
      - {left: R-403, right: R-404}
      - {left: R-405, right: R-406}
      - {left: R-407, right: R-408, landmarks: [fire-extinguisher]}
      - {left: R-409, right: R-410}
      - {right: R-412}                                      # 5: the lift corridor C-2 opens to the north
      - {left: R-411, right: R-414}
      - {left: R-413, right: R-416, landmarks: [painting]}
      - {left: R-415, right: R-418}
      - {left: R-417, right: R-420, landmarks: [mirror]}
      - {left: R-419, right: R-422}
      - {left: R-421, right: R-424, landmarks: [fire-exit]} # 11: east dead end
  C-2:
    direction: N                                          # lift corridor; left is the west wall
    slots:
      - {}                                                  # 0: where it leaves C-1
      - {left: R-423, right: R-435, landmarks: [ice-machine]}    # guest laundry
      - {right: R-436, landmarks: [vending-machine]}        # luggage room; the west wall is blank
      - {left: R-437, landmarks: [lifts]}                   # 3: meeting room; the lift lobby beyond
  C-3:
    direction: N                                          # service corridor; left is the west wall
    slots:
      - {left: O-439, right: R-440}                         # 0: housekeeping, linen room
      - {left: R-441, right: B-44}                          # staff room, staff toilet
      - {left: R-442, landmarks: [trolleys]}                # store room; the east wall is blank
      - {right: R-443}                                      # 3: north dead end; maintenance room
junctions:
  - [C-1@5, C-2@0, left]
halls:
  - [C-2@end, C-3@0]                                       # the lift lobby
places:
  guest laundry: R-435
  luggage room: R-436
  meeting room: R-437
  housekeeping: O-439
  linen room: R-440
  staff room: R-441
  staff toilet: B-44
  store room: R-442
  maintenance room: R-443
  ice machine: C-2@1
  lifts: C-2@3
