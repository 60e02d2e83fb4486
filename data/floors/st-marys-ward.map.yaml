name: st-marys-ward
notes:
  - "St Mary's ward, a U open to the south. The west arm C-1 runs north from a dead end (slot 0)
    to the waiting area, an open hall at the north-west corner; the short north corridor C-2
    leaves the waiting area to the east and turns south at its slot 4 (a corner without doors)
    into the east arm C-3, which runs south to a dead end (slot 9). Partway along the east arm,
    at C-3 slot 5, the lift corridor C-4 leaves to the east (a dead end, the lifts at its end).
    Patient rooms 201-214 are on the west arm, 215-230 on the east arm; the nurses' station and
    the pharmacy face each other just east of the waiting area. Every door is on the map: a slot
    side without a door is a wall, a corner or the lift corridor's opening (C-3 slot 5, east)."
rooms:
  R-201: room
  R-202: room
  R-203: room
  R-204: room
  R-205: room
  B-32: bathroom
  R-206: room
  R-207: room
  R-208: room
  R-240: room
  R-209: room
  R-210: room
  R-211: room
  B-33: bathroom
  R-212: room
  R-213: room
  R-214: room
  K-32: kitchen
  R-244: room
  O-241: office
  R-243: room
  R-242: room
  O-245: office
  R-247: room
  B-34: bathroom
  R-246: room
  R-248: room
  R-215: room
  R-216: room
  R-217: room
  R-218: room
  R-219: room
  R-220: room
  R-221: room
  R-222: room
  R-223: room
  R-224: room
  R-225: room
  R-226: room
  R-227: room
  R-228: room
  B-36: bathroom
  R-229: room
  R-230: room
  B-35: bathroom
  R-249: room
  R-250: room
  O-252: office
corridors:
  C-1:
    direction: N                                          # west arm; left is the west (outer) wall
    slots:
      - {left: R-201, right: R-202, landmarks: [window]}    # 0: south dead end
      - {left: R-203, right: R-204}
      - {left: R-205, right: B-32}
      - {left: R-206, right: R-207}
      - {left: R-208, right: R-240, landmarks: [fire-extinguisher]}   # R-240: sluice room
      - {left: R-209, right: R-210}
      - {left: R-211, right: B-33}                          # B-33: shower room
      - {left: R-212, right: R-213, landmarks: [plant]}
      - {left: R-214, right: K-32}                          # K-32: staff kitchen
      - {left: R-244, right: O-241}                         # 9: treatment room, ward manager; the waiting area beyond
  C-2:
    direction: E                                          # north corridor; left is the north wall
    slots:
      - {left: R-243, right: R-242, landmarks: [noticeboard]}   # 0: pharmacy, nurses' station
      - {left: O-245, right: R-247}                         # doctors' office, store room
      - {left: B-34, right: R-246, landmarks: [vending-machine]} # visitors' toilet, relatives' room
      - {left: R-248}                                       # day room; the south wall is blank
      - {}                                                  # 4: the north-east corner
  C-3:
    direction: S                                          # east arm; left is the east (outer) wall
    slots:
      - {}                                                  # 0: the north-east corner
      - {left: R-215, right: R-216}
      - {left: R-217, right: R-218}
      - {left: R-219, right: R-220}
      - {left: R-221, right: R-222, landmarks: [water-cooler]}
      - {right: R-223}                                      # 5: the lift corridor C-4 opens to the east
      - {left: R-224, right: R-225}
      - {left: R-226, right: R-227}
      - {left: R-228, right: B-36}
      - {left: R-229, right: R-230, landmarks: [window]}    # 9: south dead end
  C-4:
    direction: E                                          # lift corridor; left is the north wall
    slots:
      - {}                                                  # 0: where it leaves C-3
      - {left: B-35, right: R-249}                          # staff toilet, staff changing room
      - {right: R-250}                                      # on-call room; the north wall is blank
      - {left: O-252, landmarks: [lifts]}                   # 3: dead end at the lifts; porters' office
junctions:
  - [C-2@4, C-3@0, right]
  - [C-3@5, C-4@0, left]
halls:
  - [C-1@end, C-2@0]                                       # the waiting area at the north-west corner
places:
  sluice room: R-240
  shower room: B-33
  staff kitchen: K-32
  treatment room: R-244
  ward manager: O-241
  pharmacy: R-243
  nurses station: R-242
  doctors office: O-245
  store room: R-247
  visitors toilet: B-34
  relatives room: R-246
  day room: R-248
  staff toilet: B-35
  changing room: R-249
  on-call room: R-250
  porters office: O-252
  lifts: C-4@3
