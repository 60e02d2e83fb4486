map: seaview-hotel.map.yaml
notes:
  - "Held out (README.md): written blind, gold plans by hand before any model saw them.
    Guest rooms are O- ids (the format's kinds have no bedroom); the instructions call them
    rooms, as hotel guests do."
instructions:
  - id: htl-01
    start: O-701
    instruction: "Exit room 701, turn left, and go into the next door on your left."
    plan: ool cf iol
    goal: O-703
    kinds: [simple, next, names]
  - id: htl-02
    start: O-702
    instruction: "Turn right out of 702, go round the corner to the right and enter the second room on your left."
    plan: oor cf cf rt cf cf iol
    goal: O-706
    kinds: [turns, ordinals, names]
  - id: htl-03
    start: O-719
    instruction: "gym please"
    plan: ool cf cf chl cf ior
    goal: R-154
    kinds: [goal-only, names, halls, polite, lowercase]
  - id: htl-04
    start: O-720
    instruction: "Leave 720 to the right, go straight through the lift lobby and take the first door on the right."
    plan: oor cf cf chs cf ior
    goal: O-702
    kinds: [halls, ordinals, names]
  - id: htl-05
    start: O-707
    instruction: "Leave 707 and turn left. Go along the sea-front corridor to the fourth door on your right."
    plan: ool cf cf cf cf ior
    goal: R-152
    kinds: [ordinals, high-ordinals, names]
  - id: htl-06
    start: O-711
    instruction: "From 711, go across the corridor to the kitchen."
    plan: oio
    goal: K-85
    kinds: [across, names]
  - id: htl-07
    start: O-709
    instruction: "Turn left out of 709 and take the first door on the left after the big window."
    plan: ool cf cf iol
    goal: O-712
    kinds: [landmarks, ordinals, names]
  - id: htl-08
    start: O-705
    instruction: "out of 705 go left, then left again round the corner, it's the door on the right by the vase"
    plan: ool cf lt cf ior
    goal: O-703
    kinds: [landmarks, turns, lowercase, names]
  - id: htl-09
    start: O-716
    instruction: "Exit 716 turning left - no, sorry, right - follow the corridor round to the right and take the first door on your left."
    plan: oor cf cf rt cf iol
    goal: O-719
    kinds: [correction, turns, ordinals, names]
  - id: htl-10
    start: R-151
    instruction: "okay so from housekeeping you're gonna go left, toward the lifts, and then um go right in the lobby, down the little corridor, and the laundry's like the last door on the left"
    plan: ool cf cf chr cf cf iol
    goal: R-155
    kinds: [spoken, halls, last, names, lowercase]
  - id: htl-11
    start: O-717
    instruction: "L, R, 2nd L"
    plan: ool cf rt cf cf iol
    goal: O-721
    kinds: [terse, turns, ordinals]
  - id: htl-12
    start: O-714
    instruction: "Turn right out of 714 and walk all the way along the sea-front corridor; go round the corner to the left, and room 704 is the last door on the right before the next corner."
    plan: oor cf cf cf cf cf lt cf cf ior
    goal: O-704
    kinds: [turns, last, names]
  - id: htl-13
    start: O-722
    instruction: "exti rihgt and go up to teh lobby, turn rigth there and its the secnod door on yuor left"
    plan: oor cf chr cf cf iol
    goal: O-720
    kinds: [typos, lowercase, halls, ordinals]
  - id: htl-14
    start: O-708
    instruction: "Turn right out of 708. The room is on your right, but not the first or the second door - the third."
    plan: oor cf cf cf ior
    goal: O-713
    kinds: [negation, ordinals, names]
  - id: htl-15
    start: O-723
    instruction: "Good evening! A guest in room 715 has asked for fresh towels, could you take these up to them, please? Come out of the room and turn left to go back up to the lift lobby. In the lobby turn right and follow the corridor to the end, then turn left round the corner. Room 715 is the second door on your right. Thank you!"
    plan: ool cf cf chr cf cf cf lt cf cf ior
    goal: O-715
    kinds: [long, polite, halls, turns, ordinals, names]
  - id: htl-16
    start: O-706
    instruction: "You go out of the room to the left, in the corner you turn to the right, and you walk until the window. The kitchen is there on your right hand."
    plan: ool cf rt cf cf cf ior
    goal: K-85
    kinds: [non-native, turns, landmarks, names]
  - id: htl-17
    start: O-710
    instruction: "Exit 710 and turn right. Enter the second door on the left after the kitchen."
    plan: oor cf cf cf iol
    goal: O-714
    kinds: [named-anchor, ordinals, names]
  - id: htl-18
    start: R-154
    instruction: "From the gym turn right and go into the last door on your right at the end of the corridor."
    plan: oor cf ior
    goal: O-723
    kinds: [dead-end, last, names]
  - id: htl-19
    start: O-713
    instruction: "where are the toilets? take me there"
    plan: ool cf cf cf cf lt cf iol
    goal: B-88
    kinds: [goal-only, terse, names, lowercase, turns]
  - id: htl-20
    start: O-703
    instruction: "Turn right out of 703 towards the lifts, carry straight on through the lobby and take the first door on the left."
    plan: oor cf cf chs cf iol
    goal: R-153
    kinds: [halls, ordinals, names]
  - id: htl-21
    start: O-718
    instruction: "Turn left out of 718, round the corner and take the next door on the left."
    plan: ool cf cf lt cf iol
    goal: R-152
    kinds: [next, turns, names]
  - id: htl-22
    start: O-704
    instruction: "From 704 go left, turn right at the corner, pass two doors on the left and go in the next one."
    plan: ool cf cf rt cf cf cf iol
    goal: O-711
    kinds: [cardinals, turns, next, names]
  - id: htl-23
    start: O-712
    instruction: "can you go to room 717"
    plan: ool cf cf rt cf cf iol
    goal: O-717
    kinds: [goal-only, names, lowercase, turns]
  - id: htl-24
    start: R-155
    instruction: "Leave the laundry turning right, go up into the lift lobby and turn left. Go past housekeeping, round the corner to the right, and into the second door on your right."
    plan: oor cf cf chl cf cf cf rt cf cf ior
    goal: B-88
    kinds: [halls, turns, ordinals, names]
