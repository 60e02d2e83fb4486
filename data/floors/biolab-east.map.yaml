name: biolab-east
notes:
  - "A research lab building around an entrance lobby (a hall) that joins three corridors: the
    west wing C-1 (offices, kitchen, toilets) runs west from the lobby to a dead end; the east
    wing C-2 (labs lab-4a..lab-4g on its north wall) runs east to a dead end, and at its slot 4
    the short autoclave corridor C-5 leaves it partway along to the south (a dead end: autoclave
    room, cold room); the north corridor C-3 runs north from the lobby to a corner at its slot 5,
    where the L-shaped arm C-4 turns right (east) to a dead end (cryo lab at the end). Lobby and
    corner slots hold no doors; C-2's north wall at slot 4, facing the autoclave corridor, has
    no door (the eyewash station hangs there). Landmarks are one word each: cooler (water cooler), extinguisher, noticeboard, eyewash, vending (vending machine), tanks (nitrogen tanks)."
rooms:
  O-410: office
  O-411: office
  K-41: kitchen
  O-412: office
  O-414: office
  O-413: office
  WC-41: bathroom
  O-415: office
  O-417: office
  O-416: office
  lab-4a: lab
  O-420: office
  lab-4b: lab
  O-421: office
  lab-4c: lab
  O-422: office
  lab-4d: lab
  O-423: office
  lab-4e: lab
  O-424: office
  lab-4f: lab
  O-425: office
  lab-4g: lab
  R-42: room
  R-43: room
  O-426: office
  lab-4h: lab
  WC-42: bathroom
  R-44: room
  O-427: office
  O-430: office
  O-431: office
  O-432: office
  O-433: office
  O-434: office
  O-435: office
  O-437: office
  O-436: office
  lab-4i: lab
  O-440: office
  lab-4j: lab
  O-441: office
  lab-4k: lab
  O-442: office
  lab-4l: lab
  O-443: office
  lab-4m: lab
  R-47: room
corridors:
  C-1:
    direction: W                                       # west wing; left is the south wall
    slots:
      - {}                                             # 0: the lobby
      - {left: O-410, right: O-411}
      - {left: K-41, right: O-412, landmarks: [cooler]}
      - {left: O-414, right: O-413}
      - {left: WC-41, right: O-415, landmarks: [extinguisher]}
      - {left: O-417, right: O-416}                    # 5: west dead end
  C-2:
    direction: E                                       # east wing; left is the north wall
    slots:
      - {}                                             # 0: the lobby
      - {left: lab-4a, right: O-420, landmarks: [lifts]}
      - {left: lab-4b, right: O-421}                   # lab-4b: microscopy
      - {left: lab-4c, right: O-422, landmarks: [noticeboard]}
      - {landmarks: [eyewash]}                 # 4: C-5 opens to the south
      - {left: lab-4d, right: O-423}                   # lab-4d: tissue culture
      - {left: lab-4e, right: O-424}
      - {left: lab-4f, right: O-425, landmarks: [plant]}
      - {left: lab-4g, right: R-42}                    # 8: east dead end; R-42: seminar room
  C-5:
    direction: S                                       # autoclave corridor; left is the east wall
    slots:
      - {}                                             # 0: where it leaves C-2
      - {left: R-43, right: O-426}                     # R-43: autoclave room
      - {left: lab-4h, right: WC-42}                   # lab-4h: cold room
      - {left: R-44, right: O-427}                     # 3: south dead end; R-44: glass wash
  C-3:
    direction: N                                       # north corridor; left is the west wall
    slots:
      - {}                                             # 0: the lobby
      - {left: O-430, right: O-431}
      - {left: O-432, right: O-433, landmarks: [printer]}
      - {left: O-434, right: O-435}
      - {left: O-437, right: O-436, landmarks: [vending]}
      - {}                                             # 5: the corner
  C-4:
    direction: E                                       # the L's arm; left is the north wall
    slots:
      - {}                                             # 0: the corner
      - {left: lab-4i, right: O-440}
      - {left: lab-4j, right: O-441}
      - {left: lab-4k, right: O-442, landmarks: [tanks]}
      - {left: lab-4l, right: O-443}
      - {left: lab-4m, right: R-47}                    # 5: east dead end; lab-4m: cryo lab
junctions:
  - [C-2@4, C-5@0, right]
  - [C-3@end, C-4@0, right]
halls:
  - [C-1@0, C-2@0, C-3@0]
places:
  microscopy: lab-4b
  tissue culture: lab-4d
  cold room: lab-4h
  cryo lab: lab-4m
  autoclave room: R-43
  seminar room: R-42
  glass wash: R-44
  store room: R-47
  lobby: C-1@0
