name: northgate-pier
notes:
  - "An airport pier: one long corridor C-1 running north from the security exit (slot 0, a
    dead end at its south end) to the pier's end (slot 12, a window). Gates are rooms, odd
    numbers on the west (left) side, even on the east (right). Three dead-end side corridors
    leave it partway along: C-2 east at slot 4 (toilets, prayer room, first aid), C-3 west at
    slot 9 (lounge, airline office, staff rooms), C-4 east at slot 11 (toilets, lost
    property). Walking along C-1 past a side corridor is 'cf'. Every slot side is a door
    except the side corridors' openings."
rooms:
  K-51: kitchen      # the cafe by security
  R-51: room         # duty free shop
  O-31: office       # gates: O-31 is gate 31, ... O-50 is gate 50
  O-32: office
  O-33: office
  O-34: office
  O-35: office
  O-36: office
  O-37: office
  O-39: office
  O-38: office
  O-41: office
  O-40: office
  O-43: office
  O-42: office
  R-52: room         # pharmacy
  O-44: office
  O-46: office
  O-45: office
  O-48: office
  O-47: office
  O-49: office
  O-50: office
  B-51: bathroom     # toilets (C-2)
  B-52: bathroom     # accessible toilet / baby change (C-2)
  R-54: room         # prayer room
  R-55: room         # first aid
  R-56: room         # business lounge
  O-51: office       # airline office
  K-52: kitchen      # staff kitchen
  R-57: room         # staff room
  B-53: bathroom     # toilets (C-4)
  R-58: room         # lost property
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {left: K-51, right: R-51, landmarks: [board]}  # 0: from security (dead end)
      - {left: O-31, right: O-32}
      - {left: O-33, right: O-34, landmarks: [plant]}
      - {left: O-35, right: O-36}
      - {left: O-37}                                   # 4: C-2 opens east
      - {left: O-39, right: O-38}
      - {left: O-41, right: O-40, landmarks: [cooler]}
      - {left: O-43, right: O-42}
      - {left: R-52, right: O-44}
      - {right: O-46}                                  # 9: C-3 opens west
      - {left: O-45, right: O-48}
      - {left: O-47}                                   # 11: C-4 opens east
      - {left: O-49, right: O-50, landmarks: [window]} # 12: the pier's end
  C-2:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: B-51, right: B-52}
      - {left: R-54, right: R-55}                      # 2: dead end
  C-3:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: R-56, right: O-51}
      - {left: K-52, right: R-57, landmarks: [lift]}   # 2: dead end
  C-4:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: B-53, right: R-58}                      # 1: dead end
junctions:
  - [C-1@4, C-2@0]
  - [C-1@9, C-3@0]
  - [C-1@11, C-4@0]
places:
  cafe: K-51
  duty free: R-51
  gate 31: O-31
  gate 32: O-32
  gate 33: O-33
  gate 34: O-34
  gate 35: O-35
  gate 36: O-36
  gate 37: O-37
  gate 38: O-38
  gate 39: O-39
  gate 40: O-40
  gate 41: O-41
  gate 42: O-42
  gate 43: O-43
  gate 44: O-44
  gate 45: O-45
  gate 46: O-46
  gate 47: O-47
  gate 48: O-48
  gate 49: O-49
  gate 50: O-50
  pharmacy: R-52
  prayer room: R-54
  first aid: R-55
  lounge: R-56
  airline office: O-51
  staff kitchen: K-52
  staff room: R-57
  lost property: R-58
