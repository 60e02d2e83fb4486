name: long-corridor
notes:
  - "One long corridor C-21 running south, ten slots, dead ends at both ends. Its west wall is
    windows from slot 6 to slot 8 (no doors there); every other slot side has a door."
rooms:
  R-70: room
  R-71: room
  R-72: room
  R-73: room
  R-74: room
  B-70: bathroom
  R-76: room
  R-75: room
  K-70: kitchen
  R-77: room
  R-78: room
  R-79: room
  R-80: room
  R-82: room
  R-84: room
  R-86: room
  R-87: room
corridors:
  C-21:
    direction: S                                       # left is the east wall
    slots:
      - {left: R-70, right: R-71}                      # 0: north dead end
      - {left: R-72, right: R-73}
      - {left: R-74, right: B-70}
      - {left: R-76, right: R-75}
      - {left: K-70, right: R-77, landmarks: [fridge]}
      - {left: R-78, right: R-79}
      - {left: R-80, landmarks: [window]}
      - {left: R-82, landmarks: [window]}
      - {left: R-84, landmarks: [window]}
      - {left: R-86, right: R-87}                      # 9: south dead end
