map: marsh-lane-police-station.map.yaml
instructions:
  - id: pol-01
    start: R-301
    instruction: Leave the waiting room and turn right. The canteen is the first door on your left after interview room 1.
    plan: oor cf cf cf iol
    goal: K-301
    kinds: [names, ordinals, simple, named-anchor]
  - id: pol-02
    start: O-401
    instruction: where's the briefing room please
    plan: ool cf cf cf cf ior
    goal: R-304
    kinds: [names, goal-only, polite, lowercase]
  - id: pol-03
    start: O-402
    instruction: you go out of enquiries to right side, walk to end of corridor and turn left, duty sergeant is first door of left side
    plan: oor cf cf cf cf cf lt cf iol
    goal: O-407
    kinds: [non-native, lowercase, names, ordinals, turns]
  - id: pol-04
    start: O-405
    instruction: L out, L at corener, 3rd R
    plan: ool cf lt cf cf cf ior
    goal: B-302
    kinds: [terse, typos, ordinals, turns]
  - id: pol-05
    start: R-301
    instruction: Come out of the waiting room, turn right, walk past four doors on the left and go into the fifth.
    plan: oor cf cf cf cf cf iol
    goal: O-405
    kinds: [names, ordinals, high-ordinals, cardinals]
  - id: pol-06
    start: O-404
    instruction: right so you're in CID yeah, you come out and go left, towards the end where it bends, and you follow it round to the left, then it's a long bit going up past the gym and the showers and that, and at the top it bends left again, and you just keep going along there and the property store is on your right, it's the one straight after the printer, just before the next corner
    plan: ool cf cf lt cf cf cf cf cf lt cf cf cf cf ior
    goal: R-309
    kinds: [spoken, long, names, landmarks, turns, side-corridors]
  - id: pol-07
    start: O-407
    instruction: Exit the duty sergeant's office and turn left, sorry, I mean right. At the corner go right, and interview room 1 is the fourth door on your right.
    plan: oor cf rt cf cf cf cf ior
    goal: R-302
    kinds: [correction, names, ordinals, high-ordinals, turns]
  - id: pol-08
    start: O-413
    instruction: From the detective inspector's office, just go straight across the corridor into the office opposite.
    plan: oio
    goal: O-414
    kinds: [across, names, simple]
  - id: pol-09
    start: O-411
    instruction: Exit ofice 411 to the lefft, take the frist corridor on your rigth, and cell 2 is the first door on the right.
    plan: ool cf rt cf ior
    goal: R-313
    kinds: [typos, names, ordinals, side-corridors, turns]
  - id: pol-10
    start: R-311
    instruction: come out of the contorl room, go rigth at every corner, there's three of them, and after the last corner the canteen is the thrid door on yuor right
    plan: ool cf cf cf rt cf cf cf cf cf rt cf cf cf cf cf rt cf cf cf ior
    goal: K-301
    kinds: [typos, lowercase, names, ordinals, turns, side-corridors]
  - id: pol-11
    start: O-409
    instruction: Exit office 409 and turn right. Not the first door on your right, the second one.
    plan: oor cf cf ior
    goal: O-407
    kinds: [negation, ordinals, names]
  - id: pol-12
    start: O-415
    instruction: Turn left out of office 415 and walk to the dead end. The control room is the door on your right at the end.
    plan: ool cf cf ior
    goal: R-311
    kinds: [dead-end, names, last, simple]
  - id: pol-13
    start: R-304
    instruction: Come out of the briefing room and go left, sorry, right. Turn left at the corner, then take the first door on the left after the lockers.
    plan: oor cf cf lt cf cf cf iol
    goal: O-409
    kinds: [correction, landmarks, turns, ordinals, names]
  - id: pol-14
    start: O-412
    instruction: you go out from office 412 and you turn on right side, you walk until the corridor is finish and turn to left, evidence room is the door of left side after office 415
    plan: oor cf cf cf cf lt cf cf iol
    goal: R-310
    kinds: [non-native, lowercase, names, named-anchor, turns, side-corridors]
  - id: pol-15
    start: B-301
    instruction: Could you please head out of the toilets to the left, walk past three doors on your right and go into the fourth one? Thanks.
    plan: ool cf cf cf cf ior
    goal: O-406
    kinds: [polite, cardinals, ordinals, high-ordinals]
  - id: pol-16
    start: O-408
    instruction: Out of 408 go right, towards the top end. The next door on your right after the gym is the showers.
    plan: oor cf cf ior
    goal: B-302
    kinds: [next, named-anchor, names, simple]
  - id: pol-17
    start: O-419
    instruction: wheres the medicla room
    plan: oio
    goal: R-315
    kinds: [goal-only, typos, lowercase, across, names]
  - id: pol-18
    start: O-410
    instruction: Leave the inspector's office to the left and turn left at the corner. Go all the way along, left at the next corner, and it's the last door on the left.
    plan: ool cf lt cf cf cf cf cf lt cf cf cf iol
    goal: O-418
    kinds: [names, last, dead-end, turns, side-corridors]
  - id: pol-19
    start: O-403
    instruction: Turn right out of office 403. Not CID, the next door on your left.
    plan: oor cf cf iol
    goal: O-405
    kinds: [negation, next, named-anchor, names]
  - id: pol-20
    start: K-302
    instruction: staff kitchen -> R out, 1st L, 2nd L by the sink = cell 3
    plan: oor cf cf lt cf cf iol
    goal: R-314
    kinds: [terse, names, ordinals, landmarks, side-corridors, turns]
  - id: pol-21
    start: R-306
    instruction: Hello, sorry to bother you, I'm in the gym and I need to get back to the front counter to collect a visitor's pass. Would you mind telling me the way? I think I came out of the door and turned left, then there was a corner where I went right, and the corridor just goes straight on all the way to the public entrance, and the front counter is the sixth and very last door on the right there. Thank you ever so much.
    plan: ool cf cf rt cf cf cf cf cf cf ior
    goal: O-401
    kinds: [polite, long, names, last, dead-end, high-ordinals, ordinals, turns]
  - id: pol-22
    start: R-313
    instruction: ok so from cell two you come out and go left, um, down to the main corridor, and you turn left there, and it's the next door on your right after the custody desk, office 411
    plan: ool cf lt cf ior
    goal: O-411
    kinds: [spoken, lowercase, names, next, named-anchor, side-corridors, turns]
  - id: pol-23
    start: O-416
    instruction: you exit office 416 to left side, at corner go right, then you pass two door on left and enter in the third door on left, it is office 412
    plan: ool cf rt cf cf cf cf iol
    goal: O-412
    kinds: [non-native, lowercase, cardinals, ordinals, names, turns, side-corridors]
  - id: pol-24
    start: O-414
    instruction: Out of 414 go right, no wait, left, then take the next left into the cells and walk to the end. The cells office is on the left at the dead end.
    plan: ool cf lt cf cf cf iol
    goal: O-419
    kinds: [correction, next, names, dead-end, last, side-corridors, turns]
