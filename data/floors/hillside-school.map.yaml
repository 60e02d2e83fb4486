name: hillside-school
notes:
  - "Hillside school, a T. The main corridor C-1 runs east from a dead end at the music room
    (slot 0, window) to a dead end at the art room (slot 11, trophy cabinet). Partway along, at
    C-1 slot 5, the stem C-2 leaves it to the south, straight across from the library. The stem
    runs south to the entrance hall (a lobby), from which two short wings leave: the west wing
    C-3 (reception and offices) and the east wing C-4 (canteen, changing rooms, the gym at its
    end); both are dead ends. Classrooms are 111-127 on the main corridor and 128-130 on the
    stem. Every door is on the map: a slot side without a door is a wall or the stem's opening
    (C-1 slot 5, south)."
rooms:
  R-162: room
  R-111: room
  R-112: room
  B-37: bathroom
  R-113: room
  B-38: bathroom
  R-114: room
  R-115: room
  R-116: room
  R-117: room
  R-161: room
  R-118: room
  R-119: room
  R-120: room
  R-121: room
  R-122: room
  R-123: room
  R-124: room
  L-171: lab
  R-125: room
  R-126: room
  R-127: room
  R-172: room
  R-128: room
  R-129: room
  R-130: room
  L-173: lab
  R-164: room
  WC-3: bathroom
  O-163: office
  R-174: room
  O-175: office
  O-176: office
  R-178: room
  WC-4: bathroom
  R-179: room
  R-180: room
  R-183: room
  K-33: kitchen
  R-184: room
  R-185: room
  O-186: office
  R-160: room
corridors:
  C-1:
    direction: E                                          # main corridor; left is the north wall
    slots:
      - {left: R-162, right: R-111, landmarks: [window]}    # 0: west dead end; music room
      - {left: R-112, right: B-37}                          # boys' toilets
      - {left: R-113, right: B-38}                          # girls' toilets
      - {left: R-114, right: R-115, landmarks: [water-fountain]}
      - {left: R-116, right: R-117}
      - {left: R-161, landmarks: [noticeboard]}             # 5: library; the stem C-2 opens to the south
      - {left: R-118, right: R-119}
      - {left: R-120, right: R-121, landmarks: [lockers]}
      - {left: R-122, right: R-123}
      - {left: R-124, right: L-171}                         # science lab
      - {left: R-125, right: R-126, landmarks: [fire-extinguisher]}
      - {left: R-127, right: R-172, landmarks: [trophy-cabinet]}  # 11: east dead end; art room
  C-2:
    direction: S                                          # the stem; left is the east wall
    slots:
      - {}                                                  # 0: where it leaves C-1
      - {left: R-128, right: R-129}
      - {left: R-130, right: L-173, landmarks: [display-case]}   # computer lab
      - {left: R-164, right: WC-3}                          # staff room, staff toilet
      - {left: O-163, right: R-174}                         # 4: head teacher's office, medical room; the entrance hall beyond
  C-3:
    direction: W                                          # west wing; left is the south wall
    slots:
      - {left: O-175, right: O-176}                         # 0: reception, deputy head's office
      - {left: R-178, right: WC-4, landmarks: [plant]}      # meeting room, accessible toilet
      - {right: R-179}                                      # drama studio; the south wall is blank
      - {left: R-180}                                       # 3: dead end; learning support room
  C-4:
    direction: E                                          # east wing; left is the north wall
    slots:
      - {left: R-183, right: K-33, landmarks: [vending-machine]}  # 0: canteen, kitchen
      - {left: R-184, right: R-185}                         # boys' and girls' changing rooms
      - {right: O-186}                                      # PE office; the north wall is blank
      - {left: R-160}                                       # 3: dead end; the gym
junctions:
  - [C-1@5, C-2@0, right]
halls:
  - [C-2@end, C-3@0, C-4@0]                                # the entrance hall
places:
  music room: R-162
  boys toilets: B-37
  girls toilets: B-38
  library: R-161
  science lab: L-171
  art room: R-172
  computer lab: L-173
  staff room: R-164
  staff toilet: WC-3
  head teachers office: O-163
  medical room: R-174
  reception: O-175
  deputy head: O-176
  meeting room: R-178
  accessible toilet: WC-4
  drama studio: R-179
  learning support: R-180
  canteen: R-183
  kitchen: K-33
  boys changing room: R-184
  girls changing room: R-185
  pe office: O-186
  gym: R-160
