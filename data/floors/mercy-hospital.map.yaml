name: mercy-hospital
notes:
  - "A hospital floor with two halls (lobbies) joined by a corridor. The entrance corridor C-1
    runs east from the lifts into the west hall; from the west hall C-2 runs north, C-3 south
    and C-4 east to the east hall, from which C-5 runs north and C-6 south. Every outer end is a
    dead end; hall slots hold no doors. Every other slot side has a door."
rooms:
  R-101: room         # waiting room
  O-831: office       # reception / admissions
  O-832: office
  K-81: kitchen
  R-102: room
  R-103: room
  B-82: bathroom
  R-104: room
  R-105: room
  O-833: office       # ward manager
  R-111: lab           # blood lab
  O-834: office
  R-106: room         # x-ray
  O-835: office
  O-836: office
  O-837: office
  R-107: room         # day room
  B-83: bathroom
  O-838: office
  O-839: office
  R-108: room
  O-840: office
  O-841: office
  R-109: room
  R-110: room
  O-842: office
  O-843: office
  O-844: office       # pharmacy
  O-845: office
  O-846: office
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: R-101, right: O-831, landmarks: [chair]}  # 0: west dead end, by the lifts
      - {left: O-832, right: K-81}
      - {}                                             # 2: the west hall
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the west hall
      - {left: R-102, right: R-103}
      - {left: B-82, right: R-104, landmarks: [sink]}
      - {left: R-105, right: O-833}                    # 3: north dead end
  C-3:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the west hall
      - {left: R-111, right: O-834}
      - {left: R-106, right: O-835}                    # 2: south dead end
  C-4:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the west hall
      - {left: O-836, right: O-837}
      - {left: R-107, right: B-83, landmarks: [tv]}
      - {left: O-838, right: O-839}
      - {}                                             # 4: the east hall
  C-5:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the east hall
      - {left: R-108, right: O-840}
      - {left: O-841, right: R-109, landmarks: [clock]}
      - {left: R-110, right: O-842}                    # 3: north dead end
  C-6:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the east hall
      - {left: O-843, right: O-844}
      - {left: O-845, right: O-846}                    # 2: south dead end
halls:
  - [C-1@2, C-2@0, C-3@0, C-4@0]
  - [C-4@4, C-5@0, C-6@0]
places:
  reception: O-831
  waiting room: R-101
  ward manager: O-833
  blood lab: R-111
  x-ray: R-106
  day room: R-107
  pharmacy: O-844
