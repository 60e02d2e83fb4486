name: grand-hotel-7
notes:
  - "The seventh floor of a hotel: a ring of four corridors round an atrium, walked clockwise
    C-1 (north side, east) -> C-2 (east side, south) -> C-3 (south side, west) -> C-4 (west
    side, north). Going clockwise the guest rooms on the outside of the ring (odd numbers,
    701..739) are on the left and those on the atrium side (even numbers, 702..740) on the
    right. The NE, SE and SW corners (C-1@7 = C-2@0, C-2@5 = C-3@0, C-3@7 = C-4@0) hold no
    doors. The NW corner is the lounge, a small open seating area (a hall) between C-4's north
    end and C-1's west end. A short dead-end stub, C-5, leaves C-1 at its slot 3 to the north
    (outside) and leads to the lifts: the laundry and the ice machine halfway, housekeeping
    and the lifts at its end. C-2@2 has a window on its outer wall instead of a door; the
    Garden Suite (atrium side of C-3) has no number; the public restrooms are next to the
    lounge."
rooms:
  R-701: room
  R-702: room
  R-703: room
  R-704: room
  R-705: room
  R-706: room
  R-708: room
  R-707: room
  R-710: room
  R-709: room
  R-712: room
  R-711: room
  R-714: room
  R-713: room
  R-716: room
  R-718: room
  R-715: room
  R-720: room
  R-717: room
  R-722: room
  R-719: room
  R-724: room
  R-721: room
  R-726: room
  R-723: room
  R-750: room
  R-725: room
  R-728: room
  R-727: room
  R-730: room
  R-729: room
  R-732: room
  R-731: room
  R-734: room
  R-733: room
  R-736: room
  R-735: room
  R-738: room
  R-737: room
  R-740: room
  R-739: room
  B-71: bathroom
  R-751: room
  R-752: room
corridors:
  C-1:
    direction: E                                        # north side; left is the outside (N)
    slots:
      - {left: R-701, right: R-702}                     # 0: just out of the lounge
      - {left: R-703, right: R-704, landmarks: [plant]}
      - {left: R-705, right: R-706}
      - {right: R-708}                                  # 3: the lift stub C-5 opens north
      - {left: R-707, right: R-710}
      - {left: R-709, right: R-712}
      - {left: R-711, right: R-714}
      - {}                                              # 7: NE corner
  C-2:
    direction: S                                        # east side; left is the outside (E)
    slots:
      - {}                                              # 0: NE corner
      - {left: R-713, right: R-716}
      - {right: R-718, landmarks: [window]}             # 2: a window on the outer wall
      - {left: R-715, right: R-720, landmarks: [fire_extinguisher]}
      - {left: R-717, right: R-722}
      - {}                                              # 5: SE corner
  C-3:
    direction: W                                        # south side; left is the outside (S)
    slots:
      - {}                                              # 0: SE corner
      - {left: R-719, right: R-724}
      - {left: R-721, right: R-726}
      - {left: R-723, right: R-750}                     # 3: the Garden Suite, atrium side
      - {left: R-725, right: R-728, landmarks: [vending_machine]}
      - {left: R-727, right: R-730}
      - {left: R-729, right: R-732}
      - {}                                              # 7: SW corner
  C-4:
    direction: N                                        # west side; left is the outside (W)
    slots:
      - {}                                              # 0: SW corner
      - {left: R-731, right: R-734}
      - {left: R-733, right: R-736}
      - {left: R-735, right: R-738}
      - {left: R-737, right: R-740}
      - {left: R-739, right: B-71}                      # 5: by the lounge
  C-5:
    direction: N                                        # the lift stub; left is W
    slots:
      - {}                                              # 0: where it leaves C-1
      - {left: R-751, landmarks: [ice_machine]}         # the laundry
      - {right: R-752, landmarks: [lifts]}              # 2: dead end, housekeeping, the lifts
junctions:
  - [C-1@7, C-2@0]
  - [C-2@5, C-3@0]
  - [C-3@7, C-4@0]
  - [C-1@3, C-5@0]
halls:
  - [C-4@end, C-1@0]
places:
  garden suite: R-750
  laundry: R-751
  housekeeping: R-752
  restrooms: B-71
  lifts: C-5@2
