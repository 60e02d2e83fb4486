name: wavelength-radio-house
notes:
  - "A radio station shaped as a windmill round its newsroom, an open-plan hall. The entrance
    corridor C-1 runs north from the front doors (slot 0, a dead end by reception) into the
    newsroom at its slot 4. Out of the newsroom: straight on, the north arm C-4 runs north to
    a corner at its slot 5, where C-5 turns right (east) to a dead end at the managing
    director (slot 4); to the left, the west arm C-2 runs west to a corner at its slot 4,
    where C-3 turns right (north) to a dead end at the record archive (slot 4); to the right,
    the east arm C-6 runs east to a dead end (slot 4). So both bent arms turn right going out
    and left coming back. The newsroom and the corners hold no doors; every other slot side is
    a door."
rooms:
  O-801: office       # reception
  R-701: room         # guest waiting room
  B-701: bathroom
  O-802: office       # security
  R-702: room         # studio 1
  R-703: room         # studio 2
  O-803: office
  K-701: kitchen      # cafe
  O-804: office       # news editor
  O-805: office
  R-704: room         # studio 3
  O-806: office
  O-807: office       # sports desk
  R-705: room         # edit suite 1
  R-706: room         # edit suite 2
  O-808: office
  O-809: office       # travel desk
  B-702: bathroom
  R-707: room         # music library
  O-810: office
  O-811: office       # head of music
  R-708: room         # record archive
  O-812: office
  O-813: office       # weather centre
  R-709: room         # master control
  O-814: office
  O-815: office       # programme controller
  R-710: room         # studio 4
  K-702: kitchen      # staff kitchen
  O-816: office
  O-817: office       # station manager
  R-711: room         # boardroom
  O-818: office       # finance
  O-819: office       # HR
  B-703: bathroom
  O-820: office       # marketing
  R-712: room         # green room
  O-821: office       # managing director
  R-713: room         # engineering workshop
  O-822: office
  O-823: office       # IT
  R-714: room         # server room
  O-824: office       # podcast team
  R-715: room         # podcast studio
  O-825: office       # chief engineer
  B-704: bathroom
corridors:
  C-1:
    direction: N                                       # left is the west wall
    slots:
      - {left: O-801, right: R-701, landmarks: [sofa]} # 0: the front doors (dead end)
      - {left: B-701, right: O-802}
      - {left: R-702, right: R-703}
      - {left: O-803, right: K-701}
      - {}                                             # 4: the newsroom (a hall)
  C-2:
    direction: W                                       # left is the south wall
    slots:
      - {}                                             # 0: the newsroom
      - {left: O-804, right: O-805}
      - {left: R-704, right: O-806, landmarks: [clock]}
      - {left: O-807, right: R-705}
      - {}                                             # 4: the west corner (C-3 slot 0)
  C-3:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the west corner
      - {left: R-706, right: O-808}
      - {left: O-809, right: B-702}
      - {left: R-707, right: O-810, landmarks: [bookshelf]}
      - {left: O-811, right: R-708}                    # 4: north dead end
  C-4:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the newsroom
      - {left: O-812, right: O-813}
      - {left: R-709, right: O-814, landmarks: [tv]}
      - {left: O-815, right: R-710}
      - {left: K-702, right: O-816}
      - {}                                             # 5: the north corner (C-5 slot 0)
  C-5:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the north corner
      - {left: O-817, right: R-711}
      - {left: O-818, right: O-819}
      - {left: B-703, right: O-820, landmarks: [vase]}
      - {left: R-712, right: O-821}                    # 4: east dead end
  C-6:
    direction: E                                       # left is the north wall
    slots:
      - {}                                             # 0: the newsroom
      - {left: R-713, right: O-822}
      - {left: O-823, right: R-714}
      - {left: O-824, right: R-715, landmarks: [printer]}
      - {left: O-825, right: B-704}                    # 4: east dead end
junctions:
  - [C-2@4, C-3@0]
  - [C-4@5, C-5@0]
halls:
  - [C-1@4, C-2@0, C-4@0, C-6@0]
places:
  reception: O-801
  waiting room: R-701
  security: O-802
  studio 1: R-702
  studio 2: R-703
  cafe: K-701
  news editor: O-804
  studio 3: R-704
  sports desk: O-807
  edit suite 1: R-705
  edit suite 2: R-706
  travel desk: O-809
  music library: R-707
  head of music: O-811
  record archive: R-708
  weather centre: O-813
  master control: R-709
  programme controller: O-815
  studio 4: R-710
  staff kitchen: K-702
  station manager: O-817
  boardroom: R-711
  finance: O-818
  HR: O-819
  marketing: O-820
  green room: R-712
  managing director: O-821
  engineering workshop: R-713
  IT: O-823
  server room: R-714
  podcast studio: R-715
  chief engineer: O-825
