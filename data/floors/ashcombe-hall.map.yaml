name: ashcombe-hall
notes:
  - "A university building with two T junctions in sequence. The entrance corridor C-1 runs
    east from the main doors (slot 0, a dead end) and ends at slot 5 against C-2, which runs
    north and passes the first T at its slot 3 as one corridor (straight along it is 'cf');
    the T's far wall (C-2 slot 3, east) is a window, no door. C-2 runs on north and ends at
    slot 6 against the middle of C-3, which runs east and passes the second T at its slot 3
    as one corridor; the second T's far wall (C-3 slot 3, north) is a notice board, no door.
    C-2's south end and both ends of C-3 are dead ends. Every other slot side is a door."
rooms:
  R-91: room         # reception
  R-92: room         # porters' lodge
  O-101: office
  O-102: office
  R-93: room         # lecture theatre A
  B-91: bathroom
  O-103: office
  O-104: office      # Dr Osei
  O-105: office
  K-91: kitchen      # the cafe
  O-106: office
  R-95: lab          # chemistry lab
  O-107: office      # Prof. Marsh
  R-96: lab          # physics lab
  B-92: bathroom
  O-108: office
  O-109: office
  O-110: office
  R-97: room         # seminar room 1
  R-98: room         # seminar room 2
  O-111: office
  R-99: room         # library
  O-112: office
  O-113: office      # Dr Novak
  R-100: lab         # computer lab
  O-114: office
  O-116: office
  O-117: office
  R-102: room        # server room
  K-92: kitchen      # staff kitchen
  O-118: office      # the Dean
  O-119: office
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: R-91, right: R-92}                      # 0: the main doors (dead end)
      - {left: O-101, right: O-102}
      - {left: R-93, right: B-91}
      - {left: O-103, right: O-104, landmarks: [printer]}
      - {left: O-105, right: K-91}
      - {}                                             # 5: the first T (C-2 slot 3)
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {left: O-106, right: R-95}                     # 0: south dead end
      - {left: O-107, right: R-96}
      - {left: B-92, right: O-108}
      - {landmarks: [window]}                          # 3: the first T; east wall a window
      - {left: O-109, right: O-110}
      - {left: R-97, right: R-98, landmarks: [lift]}
      - {}                                             # 6: the second T (C-3 slot 3)
  C-3:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-111, right: R-99}                     # 0: west dead end
      - {left: O-112, right: O-113}
      - {left: R-100, right: O-114, landmarks: [plant]}
      - {landmarks: [noticeboard]}                     # 3: the second T; north wall a notice board
      - {left: O-116, right: O-117}
      - {left: R-102, right: K-92}
      - {left: O-118, right: O-119, landmarks: [window]}   # 6: east dead end
junctions:
  - [C-1@5, C-2@3]
  - [C-2@6, C-3@3]
places:
  reception: R-91
  porters: R-92
  lecture theatre A: R-93
  Dr Osei: O-104
  cafe: K-91
  chemistry lab: R-95
  Prof Marsh: O-107
  physics lab: R-96
  seminar room 1: R-97
  seminar room 2: R-98
  library: R-99
  Dr Novak: O-113
  computer lab: R-100
  server room: R-102
  staff kitchen: K-92
  dean: O-118
