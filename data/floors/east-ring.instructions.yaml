# Instructions on east-ring.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: east-ring.map.yaml
instructions:
  - id: er-01
    start: O-602
    instruction: Exit office 602 and turn right. At the corner turn left and enter the second door on your left.
    plan: oor cf cf cf cf lt cf cf iol
    goal: B-60
    kinds: [turns, ordinals]
  - id: er-02
    start: O-605
    instruction: Exit Office-605 and turn right, go to the end of the hallway, turn right and take the last door on the left before the next corner.
    plan: oor cf cf cf cf rt cf cf cf iol
    goal: O-642
    kinds: [turns, last, names]
  - id: er-03
    start: O-642
    instruction: Go out of office 642 to the right and follow the corridor around the corner to the left. Walk past the TV and enter Office-608 on your right.
    plan: oor cf cf cf lt cf cf cf cf ior
    goal: O-608
    kinds: [turns, landmarks, names]
  - id: er-04
    start: O-613
    instruction: Exit office 613, turn left, at the corner turn left, then take the first right into the short hallway. Room 62 is at the end on the right.
    plan: ool cf lt cf cf rt cf cf ior
    goal: R-62
    kinds: [turns, side-corridors, names, last]
  - id: er-05
    start: R-62
    instruction: Leave room 62 and go left. At the end of this hallway turn right and enter the third door on the left.
    plan: ool cf cf rt cf cf iol
    goal: O-625
    kinds: [turns, ordinals, side-corridors]
  - id: er-06
    start: O-621
    instruction: Exit office 621 and go into the office straight across.
    plan: oio
    goal: O-622
    kinds: [across, simple]
  - id: er-07
    start: O-601
    instruction: Exit office 601 and turn left. Enter the kitchen, the second door on the left.
    plan: ool cf cf iol
    goal: K-60
    kinds: [ordinals, names, simple]
  - id: er-08
    start: K-60
    instruction: Leave the kitchen, turn left, then left again at the end; go past the bathroom and enter the next office on the left.
    plan: ool cf cf lt cf cf cf iol
    goal: O-613
    kinds: [turns, names]
  - id: er-09
    start: O-616
    instruction: Exit office 616 and turn right, then left at the corner. Walk past the short hallway on your right; office 624 is the next door on your right.
    plan: oor cf lt cf cf cf ior
    goal: O-624
    kinds: [turns, side-corridors, names]
  - id: er-10
    start: O-626
    instruction: Exit office 626 turning right and follow the corridor around the corner to the left. Enter the bathroom by the window, on your left.
    plan: oor cf lt cf cf iol
    goal: B-61
    kinds: [turns, landmarks, names]
  - id: er-11
    start: O-644
    instruction: Exit office 644 and turn left. Turn right at the corner and take the fourth door on your right.
    plan: ool cf cf rt cf cf cf cf ior
    goal: O-621
    kinds: [turns, ordinals]
  - id: er-12
    start: O-633
    instruction: Exit 633 and turn right. At the end turn left, and at the corner turn right. The third door on your right.
    plan: oor cf cf lt cf cf rt cf cf cf ior
    goal: O-611
    kinds: [turns, ordinals, side-corridors, long]
  - id: er-13
    start: O-608
    instruction: exit office 608 and turn left. walk to the end, past the TV. the last door on the left before the corner is office 602
    plan: ool cf cf cf iol
    goal: O-602
    kinds: [last, landmarks, names]
  - id: er-14
    start: R-61
    instruction: Leave room 61 and turn left; at the corner go left, and then left again at the next one. Enter the first door on the right.
    plan: ool cf cf lt cf cf cf cf lt cf ior
    goal: O-602
    kinds: [turns, ordinals, long]
  - id: er-15
    start: O-612
    instruction: exit office 612 to the rigt and walk to the corner, turn lft. the second dor on you're left.
    plan: oor cf cf cf lt cf cf iol
    goal: O-623
    kinds: [typos, turns, ordinals]
  - id: er-16
    start: O-604
    instruction: Exit Office-604 and turn right, turn left at the corner and pass the first two doors on your left; enter the third.
    plan: oor cf cf cf lt cf cf cf iol
    goal: O-613
    kinds: [cardinals, turns]
  - id: er-17
    start: O-641
    instruction: Exit office 641 to the left. Walk down to the corner and turn left, then straight on to the end; the last door on your left before the corner is office 605.
    plan: ool cf cf cf lt cf cf cf cf iol
    goal: O-605
    kinds: [turns, last, names]
  - id: er-18
    start: O-623
    instruction: Turn right out of office 623 and make an immediate left into the short hallway. Office 631 is the first door on your left.
    plan: oor lt cf iol
    goal: O-631
    kinds: [turns, side-corridors, ordinals, names]
  - id: er-19
    start: O-606
    instruction: exit 606 and turn left, go into office 604 on your left
    plan: ool cf iol
    goal: O-604
    kinds: [simple, names]
  - id: er-20
    start: O-614
    instruction: Leave office 614 to the left and turn right at the corner. Go past the TV and the kitchen, and enter the door on your right after the kitchen.
    plan: ool cf cf rt cf cf cf ior
    goal: O-603
    kinds: [turns, landmarks]
