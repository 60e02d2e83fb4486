name: riverside-leisure
notes:
  - "A sports centre: a central foyer (a hall) with four corridors leaving it, each to a dead
    end. C-3 runs south from the foyer to the main entrance; C-1 north to the pool; C-2 east
    to the sports hall and squash courts; C-4 west to the gym and studios. The foyer holds
    no doors; every other slot side is a door."
rooms:
  B-71: bathroom     # men's changing room
  B-72: bathroom     # women's changing room
  R-71: room         # swimming pool
  R-72: room         # sauna
  O-81: office       # lifeguards
  R-73: room         # first aid
  R-74: room         # spectator gallery
  O-82: office       # pool manager
  R-75: room         # sports hall
  R-76: room         # equipment store
  O-83: office       # coaches' office
  O-84: office       # bookings
  R-77: room         # squash court 1
  R-78: room         # squash court 2
  O-85: office       # referees
  R-79: room         # climbing wall
  K-71: kitchen      # the cafe
  R-80: room         # reception
  B-73: bathroom     # public toilets
  O-87: office       # membership
  R-81: room         # creche
  O-88: office       # centre manager
  O-89: office       # cleaners
  R-82: room         # lost property
  R-83: room         # the gym
  R-84: room         # dance studio
  O-91: office       # physio
  O-92: office       # personal trainers
  R-85: room         # spin studio
  K-72: kitchen      # staff kitchen
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the foyer
      - {left: B-71, right: B-72}
      - {left: R-71, right: R-72, landmarks: [locker]}
      - {left: O-81, right: R-73}
      - {left: R-74, right: O-82, landmarks: [window]} # 4: dead end
  C-2:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the foyer
      - {left: R-75, right: R-76}
      - {left: O-83, right: O-84, landmarks: [bench]}
      - {left: R-77, right: R-78}
      - {left: O-85, right: R-79}                      # 4: dead end
  C-3:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the foyer
      - {left: K-71, right: R-80}
      - {left: B-73, right: O-87, landmarks: [vending]}
      - {left: R-81, right: O-88}
      - {left: O-89, right: R-82, landmarks: [statue]} # 4: the main entrance (dead end)
  C-4:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the foyer
      - {left: R-83, right: R-84, landmarks: [cooler]}
      - {left: O-91, right: O-92}
      - {left: R-85, right: K-72, landmarks: [extinguisher]}   # 3: dead end
halls:
  - [C-1@0, C-2@0, C-3@0, C-4@0]
places:
  men's changing room: B-71
  women's changing room: B-72
  pool: R-71
  sauna: R-72
  lifeguards: O-81
  first aid: R-73
  spectator gallery: R-74
  pool manager: O-82
  sports hall: R-75
  equipment store: R-76
  coaches: O-83
  bookings: O-84
  squash court 1: R-77
  squash court 2: R-78
  referees: O-85
  climbing wall: R-79
  cafe: K-71
  reception: R-80
  membership: O-87
  creche: R-81
  centre manager: O-88
  lost property: R-82
  gym: R-83
  dance studio: R-84
  physio: O-91
  personal trainers: O-92
  spin studio: R-85
  staff kitchen: K-72
