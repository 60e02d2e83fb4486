map: ferrier-house.map.yaml
instructions:
  - id: rung-01
    start: R-309
    instruction: Boardroom please.
    plan: oor cf cf chr cf cf cf cf cf cf cf cf ior
    goal: R-302
    kinds: [goal-only, polite, names, halls, side-corridors]
  - id: rung-02
    start: O-426
    instruction: Out of security turn left, through the atrium and go right. After office 401, pass one door on your left and take the next.
    plan: ool cf cf chr cf cf cf cf iol
    goal: O-406
    kinds: [named-anchor, cardinals, next, names, halls, side-corridors]
  - id: rung-03
    start: O-404
    instruction: Go across the corridor from 404 to 405.
    plan: oio
    goal: O-405
    kinds: [across, simple, names]
  - id: rung-04
    start: O-401
    instruction: Turn left, sorry, right out of office 401, go straight across the atrium into the west wing, and the cafe is the first door on your left.
    plan: oor cf chs cf iol
    goal: K-303
    kinds: [correction, names, halls, ordinals]
  - id: rung-05
    start: O-402
    instruction: ok so you're in 402, right, the one you want is just over the corridor, straight across, 401
    plan: oio
    goal: O-401
    kinds: [spoken, across, lowercase, names]
  - id: rung-06
    start: O-411
    instruction: Turn left out of 411, at the end turn right, the first door on the right after the vase.
    plan: ool cf cf rt cf cf cf ior
    goal: K-302
    kinds: [landmarks, turns, side-corridors, ordinals, names]
  - id: rung-07
    start: O-416
    instruction: L out, 2nd corrdior R, 1st dor R
    plan: ool cf cf cf cf cf cf rt cf ior
    goal: O-414
    kinds: [terse, typos, ordinals, turns, side-corridors]
  - id: rung-08
    start: R-311
    instruction: Hello, sorry to bother you, could you take these forms from the gym up to the director for me? Go right out of the gym and straight through the atrium, don't turn there, and keep along that corridor until the second turning on the left. Go up it to the end, turn right, and the director is in the very last office on the left, right at the end. Thanks ever so much, I owe you one.
    plan: oor cf cf cf chs cf cf cf cf cf cf lt cf cf cf rt cf cf iol
    goal: O-425
    kinds: [polite, long, names, halls, turns, side-corridors, ordinals, last, dead-end]
  - id: rung-09
    start: K-301
    instruction: You come out from kitchen and turn to left side, then immediately you turn right into the small corridor. The quiet room is first door on right side.
    plan: ool rt cf ior
    goal: R-304
    kinds: [non-native, names, turns, side-corridors, ordinals]
  - id: rung-10
    start: R-306
    instruction: "Leave the server room, go right, no sorry, left, and walk to the end: the Willow room is the last door on your right."
    plan: ool cf cf cf cf cf cf ior
    goal: R-308
    kinds: [correction, names, last, dead-end, side-corridors]
  - id: rung-11
    start: O-420
    instruction: Go right out of office 420; it's the fifth door on your left.
    plan: oor cf cf cf cf cf iol
    goal: O-425
    kinds: [high-ordinals, ordinals, names, simple, side-corridors]
  - id: rung-12
    start: O-403
    instruction: Go right out of 403, walk past four doors on your right and go in the fifth, the toilets.
    plan: oor cf cf cf cf cf ior
    goal: B-301
    kinds: [cardinals, high-ordinals, ordinals, names, side-corridors]
  - id: rung-13
    start: O-405
    instruction: erm, from 405 you go right, and it's the first one on the left after the Ash room, I think, yeah
    plan: oor cf cf iol
    goal: O-407
    kinds: [spoken, named-anchor, ordinals, names]
  - id: rung-14
    start: O-412
    instruction: Please, where I can find quiet room?
    plan: ool cf lt cf cf cf cf lt cf ior
    goal: R-304
    kinds: [goal-only, non-native, polite, names, turns, side-corridors]
  - id: rung-15
    start: O-427
    instruction: were is the arcive
    plan: oor cf chr cf cf lt cf cf cf lt cf cf iol
    goal: R-305
    kinds: [goal-only, typos, lowercase, names, halls, turns, side-corridors]
  - id: rung-16
    start: B-301
    instruction: "Turn left out of the toilets. Not the first door on the left after the kitchen, the one after it: the Ash room."
    plan: ool cf cf cf iol
    goal: R-301
    kinds: [negation, named-anchor, names, ordinals, side-corridors]
  - id: rung-17
    start: O-413
    instruction: Go out of 413 to the left, then left at the top, and it's the door by the vase, not the one on the right, the one on the left.
    plan: ool cf cf lt cf cf iol
    goal: O-421
    kinds: [landmarks, negation, turns, side-corridors, names]
  - id: rung-18
    start: O-421
    instruction: right so you come out of your office and go left, yeah, and there's a little corridor going down on your left, opposite the server room, you go down that, past the print room, all the way to the bottom, and then you go right along the main corridor, back to the atrium, and straight across it, don't turn, into the bit with the cafe, and the post room's right there, first door on your right
    plan: ool cf cf lt cf cf cf rt cf cf chs cf ior
    goal: R-310
    kinds: [spoken, long, lowercase, names, turns, halls, side-corridors, ordinals, negation]
  - id: rung-19
    start: O-410
    instruction: Go out of 410 to the left, sorry, right; walk past one door on your right and take the corridor after it, on your right, then the next door on your left.
    plan: oor cf cf rt cf iol
    goal: O-413
    kinds: [correction, cardinals, next, turns, side-corridors, names]
  - id: rung-20
    start: R-310
    instruction: "post room: L out, straight over atrium, 4th L"
    plan: ool cf chs cf cf cf cf cf iol
    goal: O-407
    kinds: [terse, high-ordinals, ordinals, names, halls, side-corridors]
  - id: rung-21
    start: R-303
    instruction: trun rihgt out of the print room, then lfet at the botom, and the nxet door on yuor left after the sofa
    plan: oor cf cf lt cf cf iol
    goal: O-406
    kinds: [typos, next, landmarks, turns, side-corridors, names, lowercase]
  - id: rung-22
    start: O-425
    instruction: You go out from director office and turn to right side. You take the first corridor of left side, go until the end of it and turn right side. Go straight until the atrium, there you turn on left and go to the main doors, reception is the last room on left side. Please, it is for the visitor who is waiting there since one hour.
    plan: oor cf cf lt cf cf cf rt cf cf cf cf cf cf chl cf cf iol
    goal: R-309
    kinds: [non-native, long, names, turns, halls, side-corridors, ordinals, last, dead-end]
  - id: rung-23
    start: R-305
    instruction: archive > R, 1st R, to the end, L, last on L
    plan: oor cf cf rt cf cf cf lt cf cf cf cf cf cf iol
    goal: O-410
    kinds: [terse, ordinals, turns, side-corridors, last, dead-end, names]
  - id: rung-24
    start: O-417
    instruction: Could you pop across to the office opposite, please?
    plan: oio
    goal: O-418
    kinds: [across, polite, simple]
