# Instructions on long-corridor.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: long-corridor.map.yaml
instructions:
  - id: lc-01
    start: R-70
    instruction: Exit room 70 and turn left. Enter the fifth door on your left.
    plan: ool cf cf cf cf cf iol
    goal: R-78
    kinds: [ordinals]
  - id: lc-02
    start: R-71
    instruction: Leave room 71, turn right, the fourth door on the right.
    plan: oor cf cf cf cf ior
    goal: R-77
    kinds: [ordinals]
  - id: lc-03
    start: R-79
    instruction: Exit room 79 and go right, all the way to the end. Room 87 is the last door on your right.
    plan: oor cf cf cf cf ior
    goal: R-87
    kinds: [last, names]
  - id: lc-04
    start: R-87
    instruction: Exit room 87 and turn left. Take the first door on your right.
    plan: ool cf ior
    goal: R-84
    kinds: [ordinals, simple]
  - id: lc-05
    start: R-84
    instruction: Exit room 84, turn right and walk past the windows. The first door on your left is room 79.
    plan: oor cf cf cf iol
    goal: R-79
    kinds: [ordinals, landmarks, names]
  - id: lc-06
    start: B-70
    instruction: Exit the bathroom to the left, walk straight and enter room 72 on your right.
    plan: ool cf ior
    goal: R-72
    kinds: [simple, names]
  - id: lc-07
    start: R-76
    instruction: Come out of room 76 and turn left. Pass the kitchen, then pass two more doors on the left and enter the next one.
    plan: ool cf cf cf cf iol
    goal: R-82
    kinds: [cardinals]
  - id: lc-08
    start: K-70
    instruction: Exit the kitchen and turn right. The second door on the left is the bathroom.
    plan: oor cf cf iol
    goal: B-70
    kinds: [ordinals, names]
  - id: lc-09
    start: R-75
    instruction: exit room 75 and go straight across the corridor into room 76
    plan: oio
    goal: R-76
    kinds: [across, names, simple]
  - id: lc-10
    start: R-73
    instruction: Exit room 73 and turn right. Go down the hall until you pass the fridge, then enter the first door on your left after it.
    plan: oor cf cf cf cf iol
    goal: R-78
    kinds: [landmarks]
  - id: lc-11
    start: R-72
    instruction: Exit room 72 turning left and pass three doors on your right. Go into the fourth.
    plan: ool cf cf cf cf ior
    goal: R-79
    kinds: [cardinals, ordinals]
  - id: lc-12
    start: R-86
    instruction: Leave room 86, turn right. Walk past three doors on your left, then enter the next door on the left.
    plan: oor cf cf cf cf cf cf cf iol
    goal: B-70
    kinds: [cardinals]
