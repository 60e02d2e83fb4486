name: brookfield-school
notes:
  - "A school floor with a four-way crossing and a T. The main corridor C-1 runs east from the
    entrance (slot 0) through a crossing at its slot 2 to a T at its slot 7. At the crossing the
    north arm C-2 and the south arm C-3 are two corridors in line (straight across is 'sp');
    C-1 passes through as one corridor ('cf'). At the T C-1 ends against C-4, which runs north
    and passes the T at its slot 2 as one corridor; the T's east wall is a window, no door.
    Every outer end is a dead end."
rooms:
  O-901: office       # school office (reception)
  O-902: office       # head teacher
  R-131: room
  R-132: room
  R-133: room
  R-134: room
  B-86: bathroom
  B-87: bathroom
  R-135: room
  R-136: room
  R-146: lab           # computer lab
  R-137: room         # music room
  R-138: room
  R-139: room
  K-84: kitchen
  R-140: room         # canteen
  O-903: office       # nurse
  O-904: office       # staff room
  R-141: room         # library
  O-905: office
  R-147: lab           # science lab
  O-909: office
  O-906: office
  R-143: room
  O-907: office
  R-144: room         # art room
  O-908: office
  O-910: office
corridors:
  C-1:
    direction: E                                       # left is the north wall
    slots:
      - {left: O-901, right: O-902, landmarks: [photo]}  # 0: west end, the entrance
      - {left: R-131, right: R-132}
      - {}                                             # 2: the crossing (C-2 north, C-3 south)
      - {left: R-133, right: R-134, landmarks: [clock]}
      - {left: B-86, right: B-87}
      - {left: R-135, right: R-136}
      - {left: R-146, right: R-137, landmarks: [locker]}
      - {landmarks: [window]}                          # 7: the T (C-4 north and south)
  C-2:
    direction: N                                       # left is the west wall
    slots:
      - {}                                             # 0: the crossing
      - {left: R-138, right: R-139}
      - {left: K-84, right: R-140}                     # 2: north dead end
  C-3:
    direction: S                                       # left is the east wall
    slots:
      - {}                                             # 0: the crossing
      - {left: O-903, right: O-904}
      - {left: R-141, right: O-905}                    # 2: south dead end
  C-4:
    direction: N                                       # left is the west wall
    slots:
      - {left: R-147, right: O-909}                     # 0: south dead end
      - {left: O-906, right: R-143}
      - {}                                             # 2: the T (C-1 opens west; east wall a window)
      - {left: O-907, right: R-144, landmarks: [bookshelf]}
      - {left: O-908, right: O-910}                    # 4: north dead end
junctions:
  - [C-1@2, C-2@0, C-3@0]
  - [C-1@7, C-4@2]
places:
  reception: O-901
  head teacher: O-902
  music room: R-137
  computer lab: R-146
  canteen: R-140
  nurse: O-903
  staff room: O-904
  library: R-141
  science lab: R-147
  art room: R-144
