map: halvard-conference-centre.map.yaml
instructions:
  - id: conf-01
    start: R-301
    instruction: "From registration turn left, walk past two doors on your left, and the coffee point is the third."
    plan: ool cf cf cf iol
    goal: K-301
    kinds: [cardinals, ordinals, names, simple]
  - id: conf-02
    start: O-301
    instruction: Where is the Rowan room, please?
    plan: oor cf cf cf cf rt cf cf cf lt cf cf cf ior
    goal: O-324
    kinds: [goal-only, polite, turns, side-corridors, names]
  - id: conf-03
    start: O-309
    instruction: Out of the Ash room turn left, go straight across the main corridor, and breakout 6 is the first door on your right.
    plan: ool cf sp cf ior
    goal: O-319
    kinds: [turns, side-corridors, ordinals, names]
  - id: conf-04
    start: O-305
    instruction: "The prayer room is in front of the speakers' lounge, you only cross."
    plan: oio
    goal: R-303
    kinds: [non-native, across, names, simple]
  - id: conf-05
    start: B-301
    instruction: Come out of the gents and go right. At the crossroads turn left, follow the corridor round to the right, and the venue manager is the fourth door on your right, right at the end.
    plan: oor cf cf cf lt cf cf cf rt cf cf cf cf ior
    goal: O-317
    kinds: [high-ordinals, ordinals, turns, side-corridors, dead-end, last, names]
  - id: conf-06
    start: O-304
    instruction: "leave business centre turn left, oh no sorry, right, go straight over the crossroads and it's the door on the left by the clock"
    plan: oor cf cf cf iol
    goal: O-306
    kinds: [landmarks, side-corridors, correction, names, lowercase]
  - id: conf-07
    start: O-301
    instruction: registration?
    plan: oio
    goal: R-301
    kinds: [goal-only, terse, across, names, lowercase]
  - id: conf-08
    start: O-311
    instruction: Exit the Oak room to the left, no, to the right, and turn left round the corner. The Elm room is the second door on the right.
    plan: oor cf lt cf cf ior
    goal: O-308
    kinds: [correction, turns, ordinals, names]
  - id: conf-09
    start: K-302
    instruction: From catering kitchen you are going out on right, you go until the crossroad and turn on left, after you go to finish of this corridor and again to left, the banqueting kitchen is first door of right hand.
    plan: oor cf cf cf lt cf cf cf lt cf ior
    goal: K-303
    kinds: [non-native, turns, side-corridors, ordinals, names]
  - id: conf-10
    start: O-320
    instruction: "out of willow trun right, go strait over the crosroads, its the frist door on ur left after the elm room"
    plan: oor cf cf sp cf cf iol
    goal: O-310
    kinds: [typos, named-anchor, side-corridors, turns, ordinals, names, lowercase]
  - id: conf-11
    start: O-317
    instruction: "so er you're in the venue manager's office yeah, so you come out and go left, all the way down past the breakout rooms, and it bends round to the left, follow that, past the birch and the elm room, till you hit the main corridor, and there you go right, towards the front doors, and the press office is the second on your right, just past the coffee point, if you see registration you've overshot it"
    plan: ool cf cf cf cf lt cf cf cf rt cf cf ior
    goal: O-303
    kinds: [spoken, long, turns, side-corridors, ordinals, named-anchor, names, lowercase]
  - id: conf-12
    start: O-302
    instruction: "Leave the organisers' office to the left and don't turn off at the crossroads. Walk past three doors on your right; room 307 is the fourth, by the clock."
    plan: ool cf cf cf cf cf ior
    goal: O-307
    kinds: [negation, cardinals, high-ordinals, ordinals, side-corridors, landmarks, names]
  - id: conf-13
    start: O-318
    instruction: "breakout 5: L out, L at the corner, all the way to the end, on your L (not the R one)"
    plan: ool cf cf lt cf cf cf cf iol
    goal: R-309
    kinds: [terse, dead-end, last, turns, negation, names]
  - id: conf-14
    start: O-316
    instruction: "Turn left out of breakout 4; it's the next door on your left after the printer."
    plan: ool cf cf iol
    goal: O-312
    kinds: [landmarks, next, names]
  - id: conf-15
    start: R-306
    instruction: Would you be so kind as to walk me to the business centre? Out of the exhibition hall to the left, straight over the crossroads, and I believe it's the fourth door on the left.
    plan: ool cf cf cf cf cf iol
    goal: O-304
    kinds: [polite, high-ordinals, ordinals, side-corridors, names]
  - id: conf-16
    start: O-312
    instruction: "er turn left out of maple, then left round the corner, go past the toilets and ash is like the next door on your left"
    plan: ool cf lt cf cf iol
    goal: O-309
    kinds: [spoken, next, named-anchor, turns, names, lowercase]
  - id: conf-17
    start: R-304
    instruction: "OK, from the green room: come out and go left, back down the main corridor towards the entrance. At the crossroads turn left, no wait, right, into the west wing with the Elm and Ash rooms. Go round the bend to the right at the end of it, and then count the doors on your left: the quiet room is the fourth, at the very end, facing the venue manager."
    plan: ool cf cf cf rt cf cf cf rt cf cf cf cf iol
    goal: R-307
    kinds: [long, correction, high-ordinals, ordinals, turns, side-corridors, last, dead-end, names]
  - id: conf-18
    start: O-313
    instruction: "breakout 2 is opposite breakout 1"
    plan: oio
    goal: O-314
    kinds: [across, names, simple, lowercase, terse]
  - id: conf-19
    start: R-305
    instruction: "yeah the exhibition hall, it's just straight across from the auditorium doors, you can't miss it"
    plan: oio
    goal: R-306
    kinds: [across, spoken, names, lowercase]
  - id: conf-20
    start: O-323
    instruction: ballrom?
    plan: oor cf cf ior
    goal: R-308
    kinds: [goal-only, typos, names, terse, lowercase]
  - id: conf-21
    start: O-307
    instruction: "You go right from 307 and you pass the green room, exhibition hall is the next door of right, at the end where is closed."
    plan: oor cf cf ior
    goal: R-306
    kinds: [non-native, next, named-anchor, dead-end, names]
  - id: conf-22
    start: K-303
    instruction: Leave the banqueting kitchen to the left, turn right at the corner and go straight across the main corridor at the crossroads. Pass one door on your left, the Elm room, and go into the next one.
    plan: ool cf rt cf cf cf sp cf cf iol
    goal: O-310
    kinds: [cardinals, next, turns, side-corridors, names]
  - id: conf-23
    start: R-302
    instruction: "hi sorry im running late for the exhibitors briefing, im at first aid now, how do i get to the sales office? ok got it thanks. out of first aid turn right, at the crossroads right again, along past breakout 5 and the willow room to the corner, round to the left, and its the second door on the left after the corner, just past the ballroom"
    plan: oor cf cf rt cf cf cf lt cf cf iol
    goal: O-322
    kinds: [long, polite, typos, turns, side-corridors, ordinals, named-anchor, names, lowercase]
  - id: conf-24
    start: O-314
    instruction: "from breakout 2 go right, the venue manager is the door at the dead end on your right, after breakout 4, not the quiet room"
    plan: oor cf cf ior
    goal: O-317
    kinds: [negation, named-anchor, dead-end, names, lowercase]
