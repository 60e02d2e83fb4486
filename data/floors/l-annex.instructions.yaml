# Instructions on l-annex.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: l-annex.map.yaml
instructions:
  - id: la-01
    start: R-31
    instruction: "Leave room #31 and turn right. Go to the end of the hallway and turn right. Enter the second door on the right."
    plan: oor cf cf cf cf cf cf rt cf cf ior
    goal: R-32
    kinds: [names, turns, ordinals]
  - id: la-02
    start: O-304
    instruction: Exit office 304 and turn right, at the corner turn right, the first door on your left.
    plan: oor cf cf cf rt iol
    goal: O-319
    kinds: [turns, ordinals]
  - id: la-03
    start: O-319
    instruction: Exit office 319, turn left, and take the fourth door on the right.
    plan: ool cf cf cf cf ior
    goal: O-316
    kinds: [ordinals]
  - id: la-04
    start: O-316
    instruction: Go out of office 316 and turn left. Turn left at the corner. After the fridge, take the next door on the left, the bathroom.
    plan: ool cf cf cf cf lt cf cf cf cf iol
    goal: B-30
    kinds: [landmarks, turns, names]
  - id: la-05
    start: K-30
    instruction: exit the kitchen to the right, go to the end and enter room 30 on the right
    plan: oor cf cf cf cf ior
    goal: R-30
    kinds: [names, last, simple]
  - id: la-06
    start: K-30
    instruction: Go across the hall from the kitchen into office 306.
    plan: oio
    goal: O-306
    kinds: [across, names]
  - id: la-07
    start: O-301
    instruction: Exit office 301 and turn left. Pass three doors on your right and enter the fourth one.
    plan: ool cf cf cf cf ior
    goal: O-308
    kinds: [cardinals, ordinals]
  - id: la-08
    start: R-33
    instruction: Leave room 33, go right, follow the corridor around the corner to the left and enter the fifth door on your left.
    plan: oor cf cf cf cf cf lt cf cf cf cf cf iol
    goal: O-302
    kinds: [ordinals, turns]
  - id: la-09
    start: O-302
    instruction: Exit 302 and turn right, then right at the end of the hall. Office 313 is on your left, across from the printer room.
    plan: oor cf cf cf cf cf rt cf cf iol
    goal: O-313
    kinds: [names, turns, landmarks]
  - id: la-10
    start: O-313
    instruction: exit office 313 and turn left, enter the last door on the left
    plan: ool cf cf cf iol
    goal: R-33
    kinds: [last]
  - id: la-11
    start: O-310
    instruction: Exit office 310 and turn right. Walk down to the window at the end and enter office 318 on your right.
    plan: oor cf cf cf cf ior
    goal: O-318
    kinds: [landmarks, names, last]
  - id: la-12
    start: O-307
    instruction: Go out of office 307 and turn right, enter the third door on your right.
    plan: oor cf cf cf ior
    goal: O-303
    kinds: [ordinals]
  - id: la-13
    start: B-30
    instruction: leave the bathroom, go right down to the end of the hallway. turn right and the second door on your left is office 311.
    plan: oor cf cf cf cf rt cf iol
    goal: O-311
    kinds: [turns, ordinals, names]
  - id: la-14
    start: O-318
    instruction: Exit office 318 to the left. At the end of the corridor turn left and keep going to the very end; room 30 is the last door on the right.
    plan: ool cf cf cf cf cf lt cf cf cf cf cf cf ior
    goal: R-30
    kinds: [turns, last, names]
  - id: la-15
    start: O-305
    instruction: Exit office 305 and turn left. Enter the last door on the left before the corner.
    plan: ool cf cf iol
    goal: O-307
    kinds: [last]
  - id: la-16
    start: R-32
    instruction: From the printer room turn right and go into the room at the end on the left.
    plan: oor cf cf cf iol
    goal: R-33
    kinds: [names, last, simple]
  - id: la-17
    start: O-303
    instruction: go out of the offce and turn lef, walk to the end and turn rigth, enter office 315 on your left
    plan: ool cf cf cf cf rt cf cf cf iol
    goal: O-315
    kinds: [typos, turns, names]
  - id: la-18
    start: O-314
    instruction: Exit Office-314 and turn left. At the corner make a left; Office-305 is the third door on your right.
    plan: ool cf cf cf lt cf cf cf ior
    goal: O-305
    kinds: [names, turns, ordinals]
