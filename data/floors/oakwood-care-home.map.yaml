name: oakwood-care-home
notes:
  - "A U open to the north, round a courtyard. The west wing C-1 runs south from a dead end
    (slot 0) to the south-west corner (slot 7); the base C-2 runs east from that corner (its
    slot 0) past the dining room, the kitchen, the lounge and the nurses' station to the
    south-east corner (slot 10); the east wing C-3 runs north from that corner (its slot 0) up to
    the day area, a hall at its north end (slot 5). Partway along the base, at C-2 slot 5, a short
    side corridor C-4 leaves to the south (a dead end): the hairdresser, the manager's office, the
    visitors' toilet, and the garden room and the laundry at its end. Out of the day area the
    staff corridor C-5 goes on north and C-6 leaves to the east to the conservatory, both dead
    ends. Resident rooms are 101-130 (R-101..R-130); C-1 and C-3 have left on their courtyard
    side. The corners have no doors; C-2 slot 8 north (courtyard windows), C-4 slot 2 east, C-5
    slot 0 west and C-6 slots 0 and 3 south and slot 2 north are walls."
rooms:
  R-101: room
  R-102: room
  R-103: room
  R-104: room
  B-101: bathroom
  R-105: room
  R-106: room
  R-107: room
  R-108: room
  R-109: room
  R-110: room
  R-111: room
  R-112: room
  R-113: room
  R-132: room
  R-114: room
  K-101: kitchen
  R-115: room
  R-131: room
  B-102: bathroom
  R-133: room
  R-116: room
  R-117: room
  R-118: room
  R-119: room
  R-120: room
  R-121: room
  R-122: room
  B-103: bathroom
  R-123: room
  R-135: room
  O-101: office
  B-104: bathroom
  R-134: room
  R-137: room
  R-124: room
  R-125: room
  R-126: room
  R-127: room
  R-128: room
  B-105: bathroom
  R-129: room
  R-130: room
  R-136: room
  O-102: office
  K-102: kitchen
  O-103: office
  O-104: office
  B-106: bathroom
  O-105: office
  R-139: room
  O-106: office
  R-138: room
  R-140: room
  R-141: room
  O-107: office
  R-142: room
corridors:
  C-1:
    direction: S                                        # the west wing; left is the east (courtyard) wall
    slots:
      - {left: R-101, right: R-102}                     # 0: north dead end
      - {left: R-103, right: R-104}
      - {left: B-101, right: R-105}
      - {left: R-106, right: R-107, landmarks: [armchair]}
      - {left: R-108, right: R-109}
      - {left: R-110, right: R-111, landmarks: [fire-extinguisher]}
      - {left: R-112, right: R-113}
      - {}                                              # 7: the south-west corner
  C-2:
    direction: E                                        # the base; left is the north (courtyard) wall
    slots:
      - {}                                              # 0: the south-west corner
      - {left: R-132, right: R-114}                     # R-132: the dining room
      - {left: K-101, right: R-115}
      - {left: R-131, right: B-102}                     # R-131: the lounge; B-102: the shower room
      - {left: R-133, right: R-116, landmarks: [nurses-station]}  # R-133: the treatment room
      - {left: R-117}                                   # 5: C-4 leaves to the south
      - {left: R-118, right: R-119}
      - {left: R-120, right: R-121, landmarks: [fish-tank]}
      - {right: R-122}                                  # north wall: courtyard windows
      - {left: B-103, right: R-123}
      - {}                                              # 10: the south-east corner
  C-4:
    direction: S                                        # the garden corridor; left is the east wall
    slots:
      - {}                                              # 0: where it leaves C-2
      - {left: R-135, right: O-101}                     # the hairdresser, the manager's office
      - {right: B-104, landmarks: [plant]}              # the visitors' toilet
      - {left: R-134, right: R-137}                     # 3: dead end; the garden room, the laundry
  C-3:
    direction: N                                        # the east wing; left is the west (courtyard) wall
    slots:
      - {}                                              # 0: the south-east corner
      - {left: R-124, right: R-125}
      - {left: R-126, right: R-127}
      - {left: R-128, right: B-105}                     # B-105: the assisted bathroom
      - {left: R-129, right: R-130, landmarks: [clock]}
      - {left: R-136, right: O-102}                     # 5: into the day area; activity room, nurses' office
  C-5:
    direction: N                                        # the staff corridor; left is the west wall
    slots:
      - {right: K-102, landmarks: [noticeboard]}        # 0: out of the day area; the staff kitchen
      - {left: O-103, right: O-104}
      - {left: B-106, right: O-105}                     # B-106: the staff toilet
      - {left: R-139, right: O-106}                     # 3: dead end; R-139: the staff room
  C-6:
    direction: E                                        # left is the north wall
    slots:
      - {left: R-138, landmarks: [piano]}               # 0: out of the day area; the quiet room
      - {left: R-140, right: R-141}                     # the chapel, the library
      - {right: O-107}                                  # the activities office
      - {left: R-142}                                   # 3: dead end; the conservatory
junctions:
  - [C-1@end, C-2@0]
  - [C-2@5, C-4@0]
  - [C-2@end, C-3@0]
halls:
  - [C-3@end, C-5@0, C-6@0]                             # the day area
places:
  dining room: R-132
  kitchen: K-101
  lounge: R-131
  shower room: B-102
  treatment room: R-133
  hairdresser: R-135
  manager's office: O-101
  visitors' toilet: B-104
  garden room: R-134
  laundry: R-137
  assisted bathroom: B-105
  activity room: R-136
  nurses' office: O-102
  staff kitchen: K-102
  staff toilet: B-106
  staff room: R-139
  quiet room: R-138
  chapel: R-140
  library: R-141
  activities office: O-107
  conservatory: R-142
