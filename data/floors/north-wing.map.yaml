name: north-wing
notes:
  - "A straight corridor C-1 running east with dead ends at both ends, and a side corridor C-2
    leaving it to the north at slot 4, partway along (a dead end too). Every door is on the map:
    a slot side without a door is a wall, or the opening of the side corridor (C-1 slot 4, north)."
rooms:
  O-101: office
  O-102: office
  O-103: office
  O-104: office
  O-105: office
  K-12: kitchen
  O-106: office
  O-107: office
  B-11: bathroom
  O-108: office
  O-109: office
  O-110: office
  O-111: office
  R-20: room
  O-112: office
  O-113: office
  O-114: office
  R-40: lab
  O-115: office
  O-116: office
  O-117: office
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-101, right: O-102, landmarks: [sofa]}   # 0: west end
      - {left: O-103, right: O-104}
      - {left: O-105, right: K-12, landmarks: [printer]}
      - {left: O-107, right: O-106}
      - {right: B-11}                                  # 4: C-2 opens to the north
      - {left: O-109, right: O-108}
      - {left: O-111, right: O-110, landmarks: [clock]}
      - {left: R-20, right: O-112, landmarks: [window]}  # 7: east end
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: where it leaves C-1
      - {left: O-113, right: O-114}
      - {left: R-40, right: O-115}
      - {left: O-117, right: O-116}                    # 3: north end
junctions:
  - [C-1@4, C-2@0, left]
places:
  reception: O-101
  printer: C-1@2
