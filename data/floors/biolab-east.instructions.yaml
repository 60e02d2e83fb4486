# Instructions on biolab-east.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: biolab-east.map.yaml
instructions:
  - id: be-01
    start: O-416
    instruction: Could you take this sample to the microscopy lab please? Thanks!
    plan: ool cf cf cf cf cf chs cf cf iol
    goal: lab-4b
    kinds: [goal-only, names, halls, polite]
  - id: be-02
    start: R-44
    instruction: Come out of the glass wash room at the end of the autoclave corridor and turn right. Walk up to the main east wing corridor and turn left there, towards the lobby; you'll pass the lifts just before you get to it. Go straight through the lobby into the west wing. Office 415 is the fourth door on your right, just by the fire extinguisher. If you see the kitchen on your left you're on the right track.
    plan: oor cf cf cf lt cf cf cf cf chs cf cf cf cf ior
    goal: O-415
    kinds: [careful, long, turns, halls, side-corridors, after-turn, ordinals, high-ordinals, landmarks, names]
  - id: be-03
    start: O-411
    instruction: okay so uh go out and turn left and um go straight through the lobby into the east wing and it's the it's the sixth door on your left
    plan: ool cf chs cf cf cf cf cf cf cf iol
    goal: lab-4f
    kinds: [spoken, lowercase, halls, after-turn, ordinals, high-ordinals, side-corridors]
  - id: be-04
    start: lab-4i
    instruction: out R, round the corner, 3rd L
    plan: oor cf lt cf cf cf iol
    goal: O-433
    kinds: [terse, turns, after-turn, ordinals]
  - id: be-05
    start: O-420
    instruction: Go out from office 420 and make right, go until end of corridor. Enter in last room on right side, is the seminar room.
    plan: oor cf cf cf cf cf cf cf ior
    goal: R-42
    kinds: [non-native, last, dead-end, names, side-corridors]
  - id: be-06
    start: lab-4c
    instruction: Would you mind heading out of lab 4c to the left? Go past the corridor on your right, then pass two doors on the right and go into the next one, by the plant. Thank you!
    plan: ool cf cf cf cf ior
    goal: O-425
    kinds: [polite, side-corridors, cardinals, next, landmarks]
  - id: be-07
    start: O-424
    instruction: exit ofice 424 and trun left, take the frist left, the cold room is the secnod door on you're left
    plan: ool cf cf lt cf cf iol
    goal: lab-4h
    kinds: [typos, lowercase, turns, side-corridors, after-turn, ordinals, names]
  - id: be-08
    start: lab-4k
    instruction: from lab 4k just go across the corridor into office 442
    plan: oio
    goal: O-442
    kinds: [lowercase, across, names, simple]
  - id: be-09
    start: O-433
    instruction: Leave office 433 to the left and go down to the lobby. Don't take the west wing; turn left into the east wing, and it's the second lab on your left.
    plan: ool cf cf chl cf cf iol
    goal: lab-4b
    kinds: [negation, halls, after-turn, ordinals]
  - id: be-10
    start: O-430
    instruction: so you come out turn right and then uh in the lobby go right no sorry left and it's the first door on your left
    plan: oor cf chl cf iol
    goal: lab-4a
    kinds: [spoken, lowercase, correction, halls, after-turn, ordinals]
  - id: be-11
    start: lab-4g
    instruction: Come out of lab 4g, right at the dead end of the east wing, and turn right so you're heading back towards the lobby. Partway along you'll pass the little autoclave corridor on your left; ignore it and keep going. Office 420 is the sixth door on your left, next to the lifts. If you end up in the lobby you've gone too far.
    plan: oor cf cf cf cf cf cf cf iol
    goal: O-420
    kinds: [careful, side-corridors, negation, ordinals, high-ordinals, landmarks, names]
  - id: be-12
    start: O-442
    instruction: um hi where's the uh autoclave room
    plan: ool cf cf cf lt cf cf cf cf cf chl cf cf cf cf rt cf iol
    goal: R-43
    kinds: [spoken, lowercase, goal-only, names, long, turns, halls, side-corridors]
  - id: be-13
    start: O-412
    instruction: go out of 412, turn right and take the next door on the right after the fire extinguisher.
    plan: oor cf cf cf ior
    goal: O-416
    kinds: [lowercase, landmarks, next]
  - id: be-14
    start: WC-42
    instruction: tissue culture lab pls
    plan: ool cf cf rt cf iol
    goal: lab-4d
    kinds: [terse, goal-only, names, turns, side-corridors]
  - id: be-15
    start: O-417
    instruction: Leave 417, go right, and take the first door on your left after the kitchen.
    plan: oor cf cf cf cf iol
    goal: O-411
    kinds: [named-anchor, ordinals, names]
  - id: be-16
    start: O-426
    instruction: Go out from office 426 and make left, then make right at the big corridor. After tissue culture lab you pass one lab more on left side and enter in the next one.
    plan: ool cf rt cf cf cf iol
    goal: lab-4f
    kinds: [non-native, turns, after-turn, side-corridors, named-anchor, cardinals, next, names]
  - id: be-17
    start: O-414
    instruction: Could you please drop this off at the office across from the kitchen? Thanks a lot!
    plan: oor cf iol
    goal: O-412
    kinds: [polite, goal-only, named-anchor, across, names]
  - id: be-18
    start: lab-4b
    instruction: go out of microscopy, trun left, take the first rigth and go to the end, glass wash is the last dorr on you're left
    plan: ool cf cf rt cf cf cf iol
    goal: R-44
    kinds: [typos, lowercase, turns, side-corridors, last, dead-end, names]
  - id: be-19
    start: O-437
    instruction: Leave office 437 and turn left, go round the corner and take the fourth, wait, no, the fifth door on your left.
    plan: ool cf rt cf cf cf cf cf iol
    goal: lab-4m
    kinds: [correction, turns, after-turn, ordinals, high-ordinals]
  - id: be-20
    start: O-410
    instruction: Exit office 410, turn left, and enter the third door on your left.
    plan: ool cf cf cf iol
    goal: WC-41
    kinds: [simple, ordinals]
  - id: be-21
    start: R-47
    instruction: Leave the store room and go back along the corridor. Turn left at the corner and walk all the way down to the lobby, then turn right into the west wing. Skip the first two doors on your right and go into the third.
    plan: ool cf cf cf cf cf lt cf cf cf cf cf chr cf cf cf ior
    goal: O-413
    kinds: [long, turns, halls, after-turn, cardinals, ordinals]
  - id: be-22
    start: lab-4d
    instruction: out L. not the 1st door on R - the 2nd
    plan: ool cf cf ior
    goal: O-425
    kinds: [terse, negation, ordinals]
  - id: be-23
    start: O-435
    instruction: Go out of office 435 and turn left. Office 433 will be on your left; take the next door after it on the same side.
    plan: ool cf cf iol
    goal: O-431
    kinds: [named-anchor, next, names]
  - id: be-24
    start: O-431
    instruction: turn right out of 431, go past the printer and it's the first door on your left after it
    plan: oor cf cf iol
    goal: O-434
    kinds: [lowercase, landmarks, ordinals]
  - id: be-25
    start: lab-4h
    instruction: Step out of the cold room and go straight into the toilet across from it.
    plan: oio
    goal: WC-42
    kinds: [across, names, simple]
  - id: be-26
    start: WC-41
    instruction: When you leave the toilets, turn right and walk back past the water cooler to the lobby. Take the corridor on your left there, the north one, and follow it all the way up, past the printer and the vending machine, until it bends to the right. Go round the bend. Lab 4k is the third door on your left, right by the nitrogen tanks; if you reach the cryo lab at the dead end you have gone too far.
    plan: oor cf cf cf cf chl cf cf cf cf cf rt cf cf cf iol
    goal: lab-4k
    kinds: [careful, long, halls, turns, after-turn, ordinals, landmarks, names]
  - id: be-27
    start: O-441
    instruction: Could you head out of office 441 to the left, go round the corner, and then at the lobby turn left into the east wing? Go past two doors on your right; office 422 is the next one. Thanks!
    plan: ool cf cf lt cf cf cf cf cf chl cf cf cf ior
    goal: O-422
    kinds: [polite, long, turns, halls, after-turn, cardinals, next, names]
  - id: be-28
    start: O-427
    instruction: Exit the office 427, go until the main corridor and make left, then you go straight in lobby and enter to fifth door in right side, at end of west wing.
    plan: ool cf cf cf lt cf cf cf cf chs cf cf cf cf cf ior
    goal: O-416
    kinds: [non-native, long, turns, halls, side-corridors, after-turn, ordinals, high-ordinals, dead-end]
  - id: be-29
    start: O-430
    instruction: turn left out of 430 and take the last door on teh left before the corner
    plan: ool cf cf cf iol
    goal: O-437
    kinds: [typos, lowercase, last]
