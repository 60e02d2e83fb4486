name: riverside-clinic
notes:
  - "A clinic in an L. The long arm C-1 runs east from a dead end (consulting rooms 101-110) to
    the waiting area at its slot 11, an open hall at the corner; there the short arm C-2 leaves
    north to a dead end (staff room). At C-1's slot 5 the radiology corridor C-3 leaves the long
    arm partway along to the south, a dead end with radiology at its end. C-1's north wall at
    slot 5, facing the radiology corridor, has no door (a noticeboard hangs there); the waiting
    area's slots hold no doors. Landmarks are one word each: cooler (water cooler),
    noticeboard, plant, extinguisher (fire extinguisher), wheelchairs, lockers."
rooms:
  R-101: room
  R-102: room
  R-103: room
  R-104: room
  R-105: room
  WC-71: bathroom
  R-107: room
  R-106: room
  R-109: room
  R-108: room
  R-110: room
  O-701: office
  R-122: room
  O-702: office
  O-703: office
  O-704: office
  WC-72: bathroom
  O-705: office
  R-121: room
  O-710: office
  O-706: office
  O-707: office
  R-123: room
  O-708: office
  WC-73: bathroom
  O-709: office
  O-711: office
  O-712: office
  K-71: kitchen
  O-713: office
  R-124: room
  O-714: office
  O-715: office
  O-716: office
  WC-74: bathroom
  O-717: office
  R-120: room
  O-718: office
corridors:
  C-1:
    direction: E                                       # the long arm; left is the north wall
    slots:
      - {left: R-101, right: R-102}                    # 0: west dead end
      - {left: R-103, right: R-104}
      - {left: R-105, right: WC-71, landmarks: [cooler]}
      - {left: R-107, right: R-106}
      - {left: R-109, right: R-108}
      - {landmarks: [noticeboard]}                     # 5: C-3 opens to the south
      - {left: R-110, right: O-701}
      - {left: R-122, right: O-702, landmarks: [plant]}  # R-122: treatment room
      - {left: O-703, right: O-704}
      - {left: WC-72, right: O-705, landmarks: [extinguisher]}
      - {left: R-121, right: O-710}                    # R-121: pharmacy; O-710: reception
      - {}                                             # 11: the waiting area
  C-2:
    direction: N                                       # the short arm; left is the west wall
    slots:
      - {}                                             # 0: the waiting area
      - {left: O-706, right: O-707}
      - {left: R-123, right: O-708, landmarks: [wheelchairs]}  # R-123: ultrasound
      - {left: WC-73, right: O-709}
      - {left: O-711, right: O-712}
      - {left: K-71, right: O-713}                     # 5: north dead end; K-71: staff room
  C-3:
    direction: S                                       # radiology corridor; left is the east wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: R-124, right: O-714}                    # R-124: blood tests
      - {left: O-715, right: O-716, landmarks: [lockers]}
      - {left: WC-74, right: O-717}
      - {left: R-120, right: O-718}                    # 4: south dead end; R-120: radiology
junctions:
  - [C-1@5, C-3@0, right]
halls:
  - [C-1@end, C-2@0]
places:
  pharmacy: R-121
  reception: O-710
  radiology: R-120
  treatment room: R-122
  ultrasound: R-123
  blood tests: R-124
  staff room: K-71
  waiting area: C-1@end
