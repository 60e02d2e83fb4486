# A two-storey clinic: two storeys of two corridors each, joined by a lift and a staircase.
# Written by hand for the storeys example (docs/maps.md, "Buildings of several storeys").
name: clinic
storeys:
  - level: 0
    name: ground floor
    rooms: {R-1: room, O-1: office, O-2: office, B-1: bathroom, K-1: kitchen, O-3: office,
            O-4: office, O-5: office, O-6: office, R-2: room}
    places: {reception: R-1, pharmacy: R-2}
    corridors:
      C-1:
        direction: E
        slots:
          - {left: R-1, right: O-1}
          - {left: O-2, right: B-1}
          - {right: K-1}
          - {right: O-3}             # the lift's door is on the left here (links below)
          - {}
          - {left: O-4}
      C-2:
        slots:
          - {}
          - {left: O-5, right: O-6}
          - {right: R-2}             # the stairs' door is on the left here
    junctions:
      - [C-1@end, C-2@0, left]
  - level: 1
    name: first floor
    rooms: {O-10: office, O-11: office, O-12: office, R-3: room, B-2: bathroom, O-13: office,
            O-14: office, O-15: office, O-16: office, R-4: room}
    places: {ward: R-3, x-ray: R-4}
    corridors:
      C-3:
        direction: E
        slots:
          - {left: O-10, right: O-11}
          - {left: O-12, right: R-3}
          - {right: B-2}
          - {right: O-13}            # the lift
          - {}
          - {left: O-14, right: O-15}
      C-4:
        slots:
          - {}
          - {left: O-16, right: R-4}
          - {}                       # the stairs
    junctions:
      - [C-3@end, C-4@0, left]
links:
  lift-A: {kind: lift, at: {0: C-1@3 left, 1: C-3@3 left}}
  stairs-A: {kind: stairs, at: {0: C-2@2 left, 1: C-4@2 left}}
