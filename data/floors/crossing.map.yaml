name: crossing
notes:
  - "A four-way crossing. The east-west corridor is two corridors in line, C-1 (west) and C-3
    (east), so going straight on across is 'sp', as the dataset's maps draw it. The north-south
    corridor C-2 passes through the crossing at its slot 3 as one corridor, so going straight on
    along it is 'cf', as a user draws a corridor. All four ends are dead ends."
rooms:
  O-401: office
  O-402: office
  O-403: office
  O-404: office
  O-405: office
  K-40: kitchen
  O-407: office
  O-406: office
  O-409: office
  O-408: office
  B-40: bathroom
  O-410: office
  O-411: office
  L-41: lab
  R-41: room
  R-42: room
  O-413: office
  O-412: office
  O-415: office
  O-414: office
  O-417: office
  O-416: office
  B-41: bathroom
  O-418: office
  O-419: office
  R-43: room
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-401, right: O-402}                    # 0: west dead end
      - {left: O-403, right: O-404}
      - {left: O-405, right: K-40, landmarks: [fridge]}
      - {left: O-407, right: O-406}
      - {}                                             # 4: the crossing
  C-3:
    direction: E
    slots:
      - {}                                             # 0: the crossing
      - {left: O-409, right: O-408}
      - {left: B-40, right: O-410, landmarks: [sink]}
      - {left: O-411, right: L-41}                     # 3: east dead end
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {left: R-41, right: R-42}                      # 0: south dead end
      - {left: O-413, right: O-412}
      - {left: O-415, right: O-414, landmarks: [vase]}
      - {}                                             # 3: the crossing
      - {left: O-417, right: O-416}
      - {left: B-41, right: O-418}
      - {left: O-419, right: R-43}                     # 6: north dead end
junctions:
  - [C-1@4, C-3@0, C-2@3]
places:
  mail room: R-41
  reception: R-43
