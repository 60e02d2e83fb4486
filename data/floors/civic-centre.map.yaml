name: civic-centre
notes:
  - "A plus: two corridors cross at a four-way crossing in the middle, each running through it
    as one corridor (straight on across the crossing is 'cf'). C-1 runs east from a west dead
    end (slot 0) through the crossing at its slot 3 to the waiting area, a hall at its east end
    (slot 8, where the ticket machine stands). C-2 runs north from a south dead end (slot 0)
    through the crossing at its slot 3 to a north dead end (slot 8): the council side, with the
    committee room, the council chamber and meeting rooms. The arms differ: west 3 slots, south
    3, north 5, east 5 and then the waiting area. Out of the waiting area C-3 goes on east to a
    dead end (the records room at its end, north wall) and a short C-4 leaves it to the north
    (the passport desk at its first slot, east wall) to a dead end. The crossing's slots have no
    doors (four openings); C-1 slot 7 north, C-2 slot 6 east and C-4 slot 0 west are walls."
rooms:
  O-801: office
  O-802: office
  O-803: office
  B-81: bathroom
  O-805: office
  O-804: office
  R-81: room
  K-81: kitchen
  O-807: office
  O-806: office
  O-809: office
  O-808: office
  O-810: office
  O-811: office
  O-812: office
  O-813: office
  O-814: office
  O-815: office
  R-87: room
  R-88: room
  O-816: office
  O-817: office
  K-82: kitchen
  R-82: room
  O-818: office
  R-83: room
  O-819: office
  O-820: office
  O-821: office
  R-84: room
  R-89: room
  O-822: office
  O-823: office
  O-824: office
  O-825: office
  B-82: bathroom
  R-90: room
  O-826: office
  O-827: office
  O-828: office
  R-86: room
  R-85: room
  R-92: room
  R-93: room
  R-94: room
  R-95: room
  K-83: kitchen
corridors:
  C-1:
    direction: E                                        # left is the north wall
    slots:
      - {left: O-801, right: O-802}                     # 0: west dead end
      - {left: O-803, right: B-81}                      # B-81: the toilets
      - {left: O-805, right: O-804, landmarks: [plants]}
      - {}                                              # 3: the crossing (C-2 slot 3)
      - {left: R-81, right: K-81}                       # the registry, across from the cafe
      - {left: O-807, right: O-806}
      - {left: O-809, right: O-808, landmarks: [noticeboard]}
      - {right: O-810}                                  # north wall: no door
      - {left: O-811, right: O-812, landmarks: [ticket-machine]}  # 8: into the waiting area
  C-3:
    direction: E                                        # left is the north wall
    slots:
      - {left: O-813, right: O-814}                     # 0: out of the waiting area
      - {left: O-815, right: R-87}                      # R-87: the post room
      - {left: R-88, right: O-816, landmarks: [water-cooler]}  # R-88: the print room
      - {left: O-817, right: K-82}                      # K-82: the staff kitchen
      - {left: R-82, right: O-818}                      # 4: east dead end; R-82: the records room
  C-4:
    direction: N                                        # left is the west wall
    slots:
      - {right: R-83}                                   # 0: out of the waiting area; the passport desk
      - {left: O-819, right: O-820}
      - {left: O-821, right: R-84}                      # R-84: the interview room
      - {left: R-89, right: O-822}                      # 3: north dead end; R-89: the quiet room
  C-2:
    direction: N                                        # left is the west wall
    slots:
      - {left: O-823, right: O-824}                     # 0: south dead end
      - {left: O-825, right: B-82}                      # B-82: baby changing
      - {left: R-90, right: O-826, landmarks: [lifts]}  # R-90: the first aid room
      - {}                                              # 3: the crossing (C-1 slot 3)
      - {left: O-827, right: O-828}
      - {left: R-86, right: R-85}                       # the committee room, the council chamber
      - {left: R-92}                                    # east wall: no door; the training room
      - {left: R-93, right: R-94, landmarks: [vending-machine]}  # meeting room, members' room
      - {left: R-95, right: K-83}                       # 8: north dead end; IT helpdesk, tea point
junctions:
  - [C-1@3, C-2@3]
halls:
  - [C-1@end, C-3@0, C-4@0]                             # the waiting area
places:
  toilets: B-81
  registry: R-81
  cafe: K-81
  post room: R-87
  print room: R-88
  staff kitchen: K-82
  records room: R-82
  passport desk: R-83
  interview room: R-84
  quiet room: R-89
  baby changing: B-82
  first aid room: R-90
  committee room: R-86
  council chamber: R-85
  training room: R-92
  meeting room: R-93
  members room: R-94
  IT helpdesk: R-95
  tea point: K-83
