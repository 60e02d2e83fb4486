name: maths-department
notes:
  - "A university maths department shaped as an H. Two long parallel corridors run north, C-1
    (west) and C-2 (east), each with a dead end at both ends. A short crossbar joins them at
    their slot 3: C-3 leaves C-1 to the east (a T, C-1 runs on both ways), ends in the foyer,
    an open area (a hall), and C-4 goes on east from the foyer to a four-way crossing with C-2
    (C-2@3). C-2 runs straight through the crossing as one corridor (cf); the crossbar goes on
    past it as C-5 (straight across is sp), a dead end with the library at its far end. A third,
    short dead-end corridor, C-6, leaves the foyer to the south (lecture theatre, department
    office, computer lab). Offices are O-601..O-629 by number; seminar rooms are named (the
    Turing room on C-1, the Noether room just east of the foyer). C-2@0 and C-1@7 have a door
    on one side only; C-1@3 (east) and C-2@3 (both sides) are corridor openings."
rooms:
  O-601: office
  O-602: office
  O-603: office
  O-604: office
  O-605: office
  R-61: room
  O-607: office
  O-609: office
  O-606: office
  O-611: office
  O-608: office
  O-613: office
  B-61: bathroom
  O-615: office
  R-63: room
  O-610: office
  K-61: kitchen
  O-612: office
  O-616: office
  R-67: room
  R-60: lab
  R-62: room
  O-614: office
  R-65: room
  O-617: office
  O-618: office
  O-619: office
  O-620: office
  O-621: office
  O-622: office
  O-623: office
  R-66: room
  O-625: office
  O-624: office
  O-627: office
  O-626: office
  R-68: room
  O-629: office
  R-69: room
  R-64: room
corridors:
  C-1:
    direction: N                                        # west leg; left is the west wall
    slots:
      - {left: O-601, right: O-602, landmarks: [window]}  # 0: south dead end
      - {left: O-603, right: O-604}
      - {left: O-605, right: R-61, landmarks: [notice_board]}   # the Turing room
      - {left: O-607, landmarks: [water_cooler]}        # 3: the crossbar C-3 opens east
      - {left: O-609, right: O-606}
      - {left: O-611, right: O-608, landmarks: [printer]}
      - {left: O-613, right: B-61}                      # the toilets
      - {left: O-615}                                   # 7: north dead end
  C-3:
    direction: E                                        # crossbar, west half; left is north
    slots:
      - {}                                              # 0: the T with C-1
      - {left: R-63, right: O-610}                      # the common room
      - {left: K-61, right: O-612}                      # 2: the kitchen; the foyer is next
  C-4:
    direction: E                                        # crossbar, east half; left is north
    slots:
      - {left: R-62, right: O-614}                      # 0: the Noether room, by the foyer
      - {left: R-65}                                    # the PhD room
      - {}                                              # 2: the crossing with C-2
  C-6:
    direction: S                                        # from the foyer south; left is east
    slots:
      - {left: O-616, right: R-67}                      # 0: department office, lecture theatre
      - {left: R-60, landmarks: [vending_machine]}      # 1: computer lab; dead end
  C-2:
    direction: N                                        # east leg; left is the west wall
    slots:
      - {right: O-617}                                  # 0: south dead end
      - {left: O-618, right: O-619, landmarks: [plant]}
      - {left: O-620, right: O-621}
      - {}                                              # 3: the crossing (C-4 west, C-5 east)
      - {left: O-622, right: O-623}
      - {left: R-66, right: O-625, landmarks: [fire_extinguisher]}   # the store room
      - {left: O-624, right: O-627}
      - {left: O-626}                                   # 7: north dead end
  C-5:
    direction: E                                        # past the crossing; left is north
    slots:
      - {}                                              # 0: the crossing
      - {left: R-68, right: O-629}                      # the reading room
      - {right: R-69}                                   # the archive
      - {left: R-64}                                    # 3: the library; dead end
junctions:
  - [C-1@3, C-3@0]
  - [C-4@end, C-2@3, C-5@0]
halls:
  - [C-3@end, C-4@0, C-6@0]
places:
  turing room: R-61
  noether room: R-62
  common room: R-63
  library: R-64
  phd room: R-65
  store room: R-66
  lecture theatre: R-67
  reading room: R-68
  archive: R-69
  toilets: B-61
  kitchen: K-61
  computer lab: R-60
  department office: O-616
  head of department: O-615
