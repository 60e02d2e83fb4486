map: kingsmead-fire-station.map.yaml
instructions:
  - id: fire-01
    start: R-402
    instruction: where's the radio room
    plan: ool cf cf rt cf cf cf cf chl cf cf iol
    goal: R-413
    kinds: [goal-only, names, lowercase, turns, halls, side-corridors]
  - id: fire-02
    start: O-501
    instruction: Leave the watch room, turn left, walk past one door on your left and go into the next.
    plan: ool cf cf iol
    goal: B-401
    kinds: [simple, cardinals, next, names]
  - id: fire-03
    start: O-512
    instruction: From 512 go straight across the corridor.
    plan: oio
    goal: O-513
    kinds: [across, simple, names]
  - id: fire-04
    start: O-514
    instruction: "514: R out, straight through the bay, 2nd R"
    plan: oor cf cf chs cf cf ior
    goal: R-411
    kinds: [terse, halls, ordinals, names]
  - id: fire-05
    start: R-408
    instruction: Hi there, would you mind taking the breathing apparatus report from the BA room up to the station commander? Come out and turn right, go along to the corner and turn right, then walk the whole length of the main corridor, past the mess and the lecture room, and turn right again at the far corner. The commander's office is the very last door on the right. Many thanks.
    plan: oor cf cf cf cf cf rt cf cf cf cf cf cf cf cf rt cf cf cf cf cf ior
    goal: O-528
    kinds: [polite, long, names, turns, side-corridors, last, dead-end]
  - id: fire-06
    start: K-401
    instruction: You go out of the mess and turn to left side. You go to the first corridor in your left and you enter. Control room is in the second door of left side.
    plan: ool cf cf lt cf cf iol
    goal: R-409
    kinds: [non-native, names, turns, side-corridors, ordinals]
  - id: fire-07
    start: R-403
    instruction: Turn right out of the lecture room, and it's the first door on your left after the clock.
    plan: oor cf cf cf cf iol
    goal: O-502
    kinds: [landmarks, ordinals, names, side-corridors]
  - id: fire-08
    start: O-519
    instruction: Out of 519 turn right, sorry, left, and at the dead end it's the door on your right.
    plan: ool cf ior
    goal: O-521
    kinds: [correction, dead-end, last, names]
  - id: fire-09
    start: O-522
    instruction: You exit from 522 to left side and you count the doors of right side, the fourth one is the station commander.
    plan: ool cf cf cf cf ior
    goal: O-528
    kinds: [non-native, high-ordinals, ordinals, names]
  - id: fire-10
    start: R-404
    instruction: Leave the gym to the left, walk past three doors on your right, then go in the fourth.
    plan: ool cf cf cf cf ior
    goal: O-511
    kinds: [cardinals, high-ordinals, ordinals, names]
  - id: fire-11
    start: O-508
    instruction: Turn left out of 508, sorry, right; it's the second door on the left after the showers.
    plan: oor cf cf cf iol
    goal: R-407
    kinds: [correction, named-anchor, ordinals, names]
  - id: fire-12
    start: O-516
    instruction: so you're in 516 yeah, you come out and go right, back into the appliance bay, and you just go straight across it, don't go up the radio corridor, straight on, along past the control room, right to the end where it meets the main corridor, go right there, and up, past the mess and the telly, and at the top it only goes right, so go right, and dorm two is the third door on your right, just before the printer
    plan: oor cf chs cf cf cf cf rt cf cf cf cf rt cf cf cf ior
    goal: R-415
    kinds: [spoken, long, lowercase, names, halls, turns, side-corridors, ordinals, landmarks, negation]
  - id: fire-13
    start: O-513
    instruction: tunr left out of 513, rigth at the end, and the scond door on yuor right, rigt before the tv
    plan: ool cf rt cf cf ior
    goal: K-401
    kinds: [typos, lowercase, names, turns, side-corridors, ordinals, landmarks]
  - id: fire-14
    start: R-407
    instruction: Turn right out of the drying room. Not the laundry, the next door on your left, the locker room.
    plan: oor cf cf iol
    goal: R-405
    kinds: [negation, next, named-anchor, names]
  - id: fire-15
    start: R-412
    instruction: fire safety office?
    plan: oor cf cf cf chs cf cf cf cf rt cf cf cf cf rt cf cf cf cf cf iol
    goal: O-527
    kinds: [goal-only, names, halls, turns, side-corridors, lowercase]
  - id: fire-16
    start: O-505
    instruction: right, from 505, yeah, you come out and go right, so you're heading down towards the front, past the front office and the watch room, keep going to the bottom where it turns, it only goes left, so go left into the south wing, past the gym, the showers, the laundry, all of that, and the BA room is the very last door on your left, at the end
    plan: oor cf cf cf cf cf lt cf cf cf cf cf iol
    goal: R-408
    kinds: [spoken, long, last, dead-end, names, turns, side-corridors]
  - id: fire-17
    start: O-520
    instruction: ok so out of 520 you go left, into the bay, and then left again, not right, like into the workshop bit, and the workshop is the first door on the right
    plan: ool cf chl cf ior
    goal: R-410
    kinds: [spoken, lowercase, negation, halls, names, ordinals]
  - id: fire-18
    start: O-518
    instruction: Come out of 518, go left to the bay and turn right, then the next door on your left.
    plan: ool cf cf cf chr cf iol
    goal: O-519
    kinds: [next, halls, names]
  - id: fire-19
    start: R-414
    instruction: Please could you go over to the office right across from dormitory 1?
    plan: oio
    goal: O-522
    kinds: [across, polite, names, simple]
  - id: fire-20
    start: R-406
    instruction: laundry -> go stright accross to 509
    plan: oio
    goal: O-509
    kinds: [across, typos, terse, names, lowercase]
  - id: fire-21
    start: R-401
    instruction: You exit from station office and you go to right side, then straight, straight. The lecture room is the fourth door on left hand.
    plan: oor cf cf cf cf cf iol
    goal: R-403
    kinds: [non-native, high-ordinals, ordinals, names, side-corridors]
  - id: fire-22
    start: O-526
    instruction: "526: L out, L at the corner, 2nd R, sorry, 3rd R"
    plan: ool cf cf cf cf lt cf cf cf ior
    goal: O-505
    kinds: [correction, terse, ordinals, turns, names]
  - id: fire-23
    start: O-524
    instruction: Could you please turn left out of 524, go left round the corner and, after the lecture room, walk past one more door on your right and go into the next one on that side?
    plan: ool cf cf lt cf cf cf cf cf ior
    goal: B-401
    kinds: [polite, named-anchor, cardinals, next, turns, side-corridors, names]
  - id: fire-24
    start: O-511
    instruction: dryign room pls
    plan: ool cf ior
    goal: R-407
    kinds: [goal-only, typos, lowercase, names, polite]
