# Instructions on north-wing.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: north-wing.map.yaml
instructions:
  - id: nw-01
    start: O-103
    instruction: Exit office 103 and turn left. Enter the second door on your right.
    plan: ool cf cf ior
    goal: O-106
    kinds: [ordinals]
  - id: nw-02
    start: O-102
    instruction: Go out of the office and turn right. Take the fourth door on the left.
    plan: oor cf cf cf cf cf iol
    goal: O-109
    kinds: [ordinals, side-corridors]
  - id: nw-03
    start: O-112
    instruction: Exit Office-112 and turn left. Take the first right, then go to the end of that hallway; office 116 is the last door on your right.
    plan: ool cf cf cf rt cf cf cf ior
    goal: O-116
    kinds: [names, turns, last, side-corridors]
  - id: nw-04
    start: O-116
    instruction: Leave office 116 and turn left. At the end of the hall turn right, the kitchen is the third door on your left.
    plan: ool cf cf cf rt cf cf iol
    goal: K-12
    kinds: [ordinals, turns, names, side-corridors]
  - id: nw-05
    start: O-107
    instruction: Exit office 107, turn right, and enter the kitchen on your left.
    plan: oor cf iol
    goal: K-12
    kinds: [names, simple]
  - id: nw-06
    start: O-105
    instruction: Walk out of office 105 and straight across the corridor into the kitchen.
    plan: oio
    goal: K-12
    kinds: [across, names, simple]
  - id: nw-07
    start: B-11
    instruction: Exit the bathroom and turn left. Pass two doors on your right and enter the third one.
    plan: ool cf cf cf ior
    goal: O-103
    kinds: [cardinals, ordinals]
  - id: nw-08
    start: O-101
    instruction: Go out, turn left and walk all the way down the corridor, past the hallway on your left. Room 20 is the last door on your left, by the window.
    plan: ool cf cf cf cf cf cf cf iol
    goal: R-20
    kinds: [last, names, landmarks, side-corridors]
  - id: nw-09
    start: R-20
    instruction: Turn right out of room 20, then take the first right. The lab is the second door on the left.
    plan: oor cf cf cf rt cf cf iol
    goal: R-40
    kinds: [turns, ordinals, names, side-corridors]
  - id: nw-10
    start: O-115
    instruction: Leave office 115 and go left, then turn right at the main corridor. Go past the printer and enter the next door on your right.
    plan: ool cf cf rt cf cf cf ior
    goal: O-103
    kinds: [landmarks, turns, side-corridors]
  - id: nw-11
    start: O-110
    instruction: Exit Office 110 to the left and take the first right. Office 117 is at the very end of that hall on the left.
    plan: ool cf cf rt cf cf cf iol
    goal: O-117
    kinds: [turns, names, last, side-corridors]
  - id: nw-12
    start: O-104
    instruction: Exit office 104 and turn right. Enter the first door on your right, the kitchen.
    plan: oor cf ior
    goal: K-12
    kinds: [simple, ordinals, names]
  - id: nw-13
    start: O-109
    instruction: Go out of office 109, turn right and take the first door on your left.
    plan: oor cf iol
    goal: B-11
    kinds: [ordinals, simple]
  - id: nw-14
    start: O-114
    instruction: Exit office 114 turning left. At the end turn right, and enter the fifth door on your left.
    plan: ool cf rt cf cf cf cf iol
    goal: O-102
    kinds: [ordinals, turns, side-corridors]
  - id: nw-15
    start: O-106
    instruction: exit ofice 106 and trun right, take the frist left, then the secnod door on you're right
    plan: oor cf lt cf cf ior
    goal: O-115
    kinds: [typos, turns, ordinals, side-corridors]
  - id: nw-16
    start: O-108
    instruction: Exit 108 and turn right. Enter the last door on the right before the end of the corridor.
    plan: oor cf cf ior
    goal: O-112
    kinds: [last]
  - id: nw-17
    start: K-12
    instruction: Exit the kitchen and turn right. Walk past the side hallway on your left; the office right after it on the left is office 109.
    plan: oor cf cf cf iol
    goal: O-109
    kinds: [names, side-corridors]
  - id: nw-18
    start: O-113
    instruction: Exit office 113, turn right, at the corridor turn left and go to the very end. Enter the door on your left, by the window.
    plan: oor cf lt cf cf cf iol
    goal: R-20
    kinds: [landmarks, turns, last, side-corridors]
  - id: nw-19
    start: R-40
    instruction: Leave the lab and go right. Make a right at the end of the hallway and walk to the reception, the fourth door on your right.
    plan: oor cf cf rt cf cf cf cf ior
    goal: O-101
    kinds: [ordinals, turns, names, side-corridors]
  - id: nw-20
    start: O-111
    instruction: Exit office 111 and turn left; enter room 20 at the end on the left.
    plan: ool cf iol
    goal: R-20
    kinds: [simple, names, last]
