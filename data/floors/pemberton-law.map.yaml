name: pemberton-law
notes:
  - "A law firm on one floor shaped like a U, open to the north. The west arm C-1 runs south
    from reception (its north end, a dead end) to the south-west corner; the bottom C-2 runs
    east to the south-east corner; the east arm C-3 runs north to a dead end. Going round
    (C-1 south, C-2 east, C-3 north) the inside of the U is always on the left. Corners hold
    no doors; every other slot side is a door."
rooms:
  R-61: room         # reception
  R-62: room         # waiting room
  O-61: office       # Ms Patel
  O-62: office       # Mr Okafor
  R-63: room         # the Oak room (meeting room)
  O-63: office
  B-61: bathroom
  O-64: office
  O-65: office
  O-66: office       # Ms Lindqvist
  R-64: room         # the Elm room (meeting room)
  O-67: office
  K-61: kitchen
  O-68: office
  R-65: room         # library
  O-69: office
  R-66: room         # file room
  O-70: office       # accounts
  R-67: room         # server room
  O-71: office       # IT
  O-72: office
  O-73: office
  R-68: room         # the Birch room (meeting room)
  O-74: office       # Mr Adeyemi
  B-62: bathroom
  O-75: office
  O-76: office
  O-77: office
  O-78: office
  O-79: office
  R-69: room         # the boardroom
  O-80: office       # Mr Reid, senior partner
corridors:
  C-1:
    direction: S                                       # left is the east (inner) wall
    slots:
      - {left: R-61, right: R-62, landmarks: [plant]}  # 0: reception end (dead end)
      - {left: O-61, right: O-62}
      - {left: R-63, right: O-63, landmarks: [printer]}
      - {left: B-61, right: O-64}
      - {left: O-65, right: O-66}
      - {left: R-64, right: O-67, landmarks: [extinguisher]}
      - {}                                             # 6: south-west corner
  C-2:
    direction: E                                       # left is the north (inner) wall
    slots:
      - {}                                             # 0: south-west corner
      - {left: K-61, right: O-68}
      - {left: R-65, right: O-69, landmarks: [cooler]}
      - {left: R-66, right: O-70}
      - {left: R-67, right: O-71}
      - {}                                             # 5: south-east corner
  C-3:
    direction: N                                       # left is the west (inner) wall
    slots:
      - {}                                             # 0: south-east corner
      - {left: O-72, right: O-73}
      - {left: R-68, right: O-74, landmarks: [window]}
      - {left: B-62, right: O-75}
      - {left: O-76, right: O-77, landmarks: [clock]}
      - {left: O-78, right: O-79}
      - {left: R-69, right: O-80}                      # 6: north end (dead end)
junctions:
  - [C-1@6, C-2@0]
  - [C-2@5, C-3@0]
places:
  reception: R-61
  waiting room: R-62
  Ms Patel: O-61
  Mr Okafor: O-62
  Oak room: R-63
  Ms Lindqvist: O-66
  Elm room: R-64
  library: R-65
  file room: R-66
  accounts: O-70
  server room: R-67
  IT: O-71
  Birch room: R-68
  Mr Adeyemi: O-74
  boardroom: R-69
  Mr Reid: O-80
